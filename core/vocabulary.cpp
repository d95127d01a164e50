#include "vocabulary.hpp"

#include <cmath>
#include <set>

#include "errors.hpp"

namespace gancnmp {

namespace {
constexpr double kPi = 3.14159265358979323846;

Polyline loop_of(std::vector<Point2> v) {
  v.push_back(v.front());
  return v;
}
Polyline regular(int corners, double first_deg, double radius = 1) {
  std::vector<Point2> v;
  for (int k = 0; k < corners; ++k) {
    const double a = (first_deg + 360.0 * k / corners) * kPi / 180;
    v.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return loop_of(v);
}
// |x|^e + |y|^e = 1: e = 2 is a circle, larger is fuller (how people draw circles).
Polyline superellipse(double e, int n = 96) {
  Polyline out;
  for (int k = 0; k <= n; ++k) {
    const double a = kPi / 2 - 2 * kPi * k / n, c = std::cos(a), s = std::sin(a);
    const double len = std::pow(std::pow(std::fabs(c), e) + std::pow(std::fabs(s), e), 1.0 / e);
    out.push_back({c / len, s / len});
  }
  return out;
}
// Five points on a circle, every second one joined: a pentagram (sharp points, radius 1).
Polyline pentagram() {
  std::vector<Point2> v;
  for (int k = 0; k < 5; ++k) {
    const double a = (90 + 144.0 * k) * kPi / 180;
    v.push_back({std::cos(a), std::sin(a)});
  }
  return loop_of(v);
}
// The pentagram's outline: ten corners, the inner ones at 0.382 of the radius.
Polyline star_outline() {
  std::vector<Point2> v;
  for (int k = 0; k < 10; ++k) {
    const double a = (90 + 36.0 * k) * kPi / 180, r = k % 2 ? 0.381966 : 1.0;
    v.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return loop_of(v);
}
// The classic heart curve, from the notch at the top, clockwise, scaled into [-1, 1]^2.
Polyline heart_curve(double from, double to, int n = 96) {
  Polyline out;
  for (int k = 0; k <= n; ++k) {
    const double t = from + (to - from) * k / n, s = std::sin(t);
    const double x = 16 * s * s * s, y = 13 * std::cos(t) - 5 * std::cos(2 * t) - 2 * std::cos(3 * t) - std::cos(4 * t);
    out.push_back({x / 16, (y + 6) / 11.5});
  }
  return out;
}
Polyline reversed(Polyline p) { return Polyline(p.rbegin(), p.rend()); }

ShapeSpec closed_shape(std::string name, std::vector<Polyline> outlines, int symmetry, bool turns,
                       std::vector<DrawnStyle> drawn = {}, double prior = 0) {
  ShapeSpec s;
  s.name = std::move(name);
  s.outlines = std::move(outlines);
  s.symmetry = symmetry;
  s.turns = turns;
  s.drawn = std::move(drawn);
  s.prior = prior;
  return s;
}
}  // namespace

int Vocabulary::find(const std::string& name) const {
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string Vocabulary::names() const {
  std::string out;
  for (const ShapeSpec& s : shapes) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

namespace {
[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw ModelFileError("model file: vocabulary: " + where + ": " + what);
}

void check_line(const Polyline& p, bool closed, const std::string& where) {
  if (p.size() > kMaxOutlinePoints) bad(where, "has more than " + std::to_string(kMaxOutlinePoints) + " points");
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i].x) || !std::isfinite(p[i].y) || std::fabs(p[i].x) > 1e6 || std::fabs(p[i].y) > 1e6)
      bad(where, "point " + std::to_string(i) + " is not a finite number within +-1e6");
    if (i == 0 || distance(p[i], p[i - 1]) > 0) ++distinct;
  }
  if (distinct < (closed ? 3u : 2u))
    bad(where, closed ? "needs at least 3 distinct points (a closed outline)" : "needs at least 2 distinct points");
  if (extent(p) <= 0) bad(where, "has zero size");
  if (closed && std::fabs(signed_area(p)) < 1e-3 * extent(p) * extent(p)) bad(where, "encloses no area (a closed outline must)");
}
}  // namespace

void validate_vocabulary(const Vocabulary& v) {
  if (v.shapes.empty()) bad("shapes", "there are none");
  if (v.shapes.size() > kMaxVocabulary) bad("shapes", "more than " + std::to_string(kMaxVocabulary));
  std::set<std::string> seen;
  for (std::size_t i = 0; i < v.shapes.size(); ++i) {
    const ShapeSpec& s = v.shapes[i];
    const std::string where = "shape " + std::to_string(i) + (s.name.empty() ? "" : " (" + s.name + ")");
    if (s.name.empty() || s.name.size() > 64) bad(where, "needs a name of 1 to 64 characters");
    if (!seen.insert(s.name).second) bad(where, "the name is used twice");
    if (s.outlines.empty()) bad(where, "has no clean outline");
    for (std::size_t k = 0; k < s.outlines.size(); ++k)
      check_line(s.outlines[k], s.closed, where + ": outline " + std::to_string(k));
    if (s.symmetry < 1 || s.symmetry > 12) bad(where, "symmetry must be 1 to 12");
    if (!(s.snap_deg > 0 && s.snap_deg <= 360)) bad(where, "snap_deg must be in (0, 360]");
    if (!(std::fabs(s.prior) <= kMaxShapePrior)) bad(where, "prior must be within +-0.1");
    if (!s.max_aspect.empty() && s.max_aspect.size() != s.outlines.size())
      bad(where, "max_aspect needs one number per outline (" + std::to_string(s.outlines.size()) + "), not " +
                     std::to_string(s.max_aspect.size()));
    if (!s.max_aspect.empty() && !s.closed) bad(where, "max_aspect is for closed shapes (an open mark keeps its proportions)");
    for (std::size_t k = 0; k < s.max_aspect.size(); ++k)
      if (!(s.max_aspect[k] > 0 && s.max_aspect[k] <= 1)) bad(where, "max_aspect " + std::to_string(k) + " must be in (0, 1]");
    for (std::size_t k = 0; k < s.drawn.size(); ++k) {
      const DrawnStyle& d = s.drawn[k];
      const std::string w = where + ": drawn style " + std::to_string(k);
      if (d.outline < 0 || d.outline >= static_cast<int>(s.outlines.size())) bad(w, "names an outline that does not exist");
      if (d.strokes.empty() || d.strokes.size() > 16) bad(w, "needs 1 to 16 strokes");
      if (d.clean && (!s.closed || d.strokes.size() != 1)) bad(w, "a clean style is one stroke of a closed shape");
      if (d.turn_deg && !(std::fabs(*d.turn_deg) <= 360)) bad(w, "turn_deg must be a number of degrees within +-360");
      for (std::size_t j = 0; j < d.strokes.size(); ++j) check_line(d.strokes[j], false, w + ": stroke " + std::to_string(j));
    }
  }
}

Vocabulary builtin_vocabulary() {
  Vocabulary v;
  const Polyline square = loop_of({{-1, 1}, {1, 1}, {1, -1}, {-1, -1}});
  const Polyline isosceles = loop_of({{0, 1}, {1, -1}, {-1, -1}});
  const Polyline right_angled = loop_of({{-1, 1}, {1, -1}, {-1, -1}});
  const Polyline rhombus = loop_of({{0, 1}, {1, 0}, {0, -1}, {-1, 0}});
  // How people draw them, beyond a noisy copy (seen in real drawings): circles fuller than
  // round, squares a little narrower at the top or bottom, diamonds as kites and gems.
  v.shapes.push_back(closed_shape("circle", {superellipse(2)}, 4, true,
                                  {{0, {superellipse(2)}}, {0, {superellipse(2.35)}}, {0, {superellipse(2.7)}}}));
  // Priors (pose.hpp), from the real drawings of ../shared/data (a margin kept on both sides):
  // real rectangles with corners cut round sit up to 0.005 nearer a circle than a rectangle,
  // real circles never less than 0.021 nearer a circle (square -0.008: rectangles read as
  // circles 12% -> 2%, no circle lost); sloppy stars sit far from any clean outline (star
  // -0.012: stars 73% -> 85% of the unistroke ones, no other shape lost; -0.016 starts to
  // take triangles). The upright prior (pose.cpp) outweighs the square's: a rhombus drawn
  // upright is still a diamond, unless its diagonals are equal (the diamond's max_aspect).
  v.shapes.push_back(closed_shape("square", {square}, 4, true,
                                  {{0, {square}},
                                   {0, {loop_of({{-0.93, 1}, {0.93, 1}, {1, -1}, {-1, -1}})}},
                                   {0, {loop_of({{-1, 1}, {1, 1}, {0.93, -1}, {-0.93, -1}})}}},
                                  -0.008));
  v.shapes.push_back(closed_shape("triangle", {isosceles, right_angled}, 1, true));
  // Diamonds as people draw them: a rhombus, a kite (the side corners higher), a gem (a flat
  // top above wide shoulders, often with facets inside, which the outline ignores).
  const Polyline kite = loop_of({{0, 1}, {1, 0.3}, {0, -1}, {-1, 0.3}});
  const Polyline gem = loop_of({{-0.5, 1}, {0.5, 1}, {1, 0.4}, {0, -1}, {-1, 0.4}});
  v.shapes.push_back(closed_shape("diamond", {rhombus, kite, gem}, 1, false));
  // Square or diamond? (README): a rhombus whose diagonals are equal within 10% is a square
  // turned 45 degrees, whatever turn it is drawn at. Real shapes turned by a random angle, right
  // class 93.1 / 92.7 / 92.4 -> 93.8 / 93.1 / 93.6% (realeval seeds 1-3), and one real diamond
  // drawn so, upright, is now a square; 0.92-0.97 gain less, 0.98 next to nothing (docs/RESULTS.md,
  // #10).
  v.shapes.back().max_aspect = {0.9, 1, 1};
  v.shapes.push_back(closed_shape("hexagon", {regular(6, 0)}, 2, true));
  v.shapes.push_back(closed_shape("star", {star_outline()}, 5, true, {{0, {pentagram()}, true}, {0, {star_outline()}}},
                                  -0.012));
  // A star snaps point up or point down (its period, 72 degrees, and 180 meet every 36), not
  // sideways too: with 90 it would look axis-aligned every 18 degrees and nearly every star
  // would snap.
  v.shapes.back().snap_deg = 180;
  // A heart from the notch round both lobes, or as two strokes from the notch to the point.
  v.shapes.push_back(closed_shape("heart", {heart_curve(0, 2 * kPi)}, 1, true,
                                  {{0, {heart_curve(0, 2 * kPi)}},
                                   {0, {heart_curve(0, kPi), reversed(heart_curve(kPi, 2 * kPi))}}}));

  ShapeSpec line;
  line.name = "line";
  line.closed = false;
  line.outlines = {{{-1, 0}, {1, 0}}};
  line.symmetry = 2;
  line.snap_deg = 45;
  line.bends = true;
  v.shapes.push_back(line);
  // An arrow: a shaft, then a head at its end, in one stroke (the head open or closed) or as
  // a shaft and a head of one or two strokes. Heads come small or large (real arrows' barbs
  // reach back from a fifth to half of the shaft).
  ShapeSpec arrow;
  arrow.name = "arrow";
  arrow.closed = false;
  arrow.symmetry = 1;
  arrow.snap_deg = 45;
  arrow.bends = true;
  const Point2 tail{-1, 0}, tip{1, 0};
  for (const Point2 barb : {Point2{0.55, 0.25}, Point2{0.15, 0.45}}) {
    const Point2 b1{barb.x, barb.y}, b2{barb.x, -barb.y};
    const int k = static_cast<int>(arrow.outlines.size());
    arrow.outlines.push_back({tail, tip, b1, tip, b2});
    arrow.drawn.push_back({k, {{tail, tip, b1, tip, b2}}});
    arrow.drawn.push_back({k, {{tail, tip, b1, b2, tip}}});
    arrow.drawn.push_back({k, {{tail, tip}, {b1, tip, b2}}});
    arrow.drawn.push_back({k, {{tail, tip}, {b1, tip}, {b2, tip}}});
  }
  v.shapes.push_back(arrow);
  return v;
}

Vocabulary paper_vocabulary() {
  Vocabulary v;
  v.shapes.push_back(closed_shape("circle", {superellipse(2)}, 4, false));
  v.shapes.push_back(closed_shape("square", {loop_of({{-1, 1}, {1, 1}, {1, -1}, {-1, -1}})}, 4, false));
  v.shapes.push_back(closed_shape("triangle", {loop_of({{0, 1}, {1, -1}, {-1, -1}})}, 1, false));
  v.shapes.push_back(closed_shape("diamond", {loop_of({{0, 1}, {1, 0}, {0, -1}, {-1, 0}})}, 4, false));
  return v;
}

}  // namespace gancnmp
