#include "written_marks.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry.hpp"
#include "real_measures.hpp"
#include "rng.hpp"

namespace gancnmp::cli {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 0.04;  // the glyph box is about 2 wide: 50 points across it

// One stroke of a glyph (y up, in a box about 2 wide), drawn by a pen that moves on from
// where it stopped: straight lines and elliptic arcs.
class Pen {
 public:
  explicit Pen(Point2 start) : points_{start} {}
  Pen& line_to(Point2 to) {
    const Point2 from = points_.back();
    const int n = std::max(2, static_cast<int>(distance(from, to) / kStep));
    for (int i = 1; i <= n; ++i) points_.push_back({from.x + (to.x - from.x) * i / n, from.y + (to.y - from.y) * i / n});
    return *this;
  }
  // From its start angle to its end (degrees, counter-clockwise), joined to the pen's point
  // by a line when it starts elsewhere.
  Pen& arc(double cx, double cy, double rx, double ry, double from_deg, double to_deg) {
    const Point2 start{cx + rx * std::cos(from_deg * kPi / 180), cy + ry * std::sin(from_deg * kPi / 180)};
    if (distance(start, points_.back()) > kStep) line_to(start);
    const double length = std::fabs(to_deg - from_deg) * kPi / 180 * std::max(rx, ry);
    const int n = std::max(8, static_cast<int>(std::ceil(length / kStep)));
    for (int i = 0; i <= n; ++i) {
      const double a = (from_deg + (to_deg - from_deg) * i / n) * kPi / 180;
      const Point2 p{cx + rx * std::cos(a), cy + ry * std::sin(a)};
      if (distance(p, points_.back()) > 1e-9) points_.push_back(p);
    }
    return *this;
  }
  Polyline points() const { return points_; }

 private:
  Polyline points_;
};

Pen at(double x, double y) { return Pen({x, y}); }
// A stroke that starts on an arc.
Pen arc(double cx, double cy, double rx, double ry, double from_deg, double to_deg) {
  const double a = from_deg * kPi / 180;
  return at(cx + rx * std::cos(a), cy + ry * std::sin(a)).arc(cx, cy, rx, ry, from_deg, to_deg);
}
Polyline line(Point2 a, Point2 b) { return Pen(a).line_to(b).points(); }

struct Glyph {
  const char* name;
  std::vector<Polyline> strokes;
};

// Letters, digits and signs as people write them. Only marks that are no shape of the
// vocabulary, joined or not: no O, no 0, no closed delta, no smiley (its face is a circle).
std::vector<Glyph> glyphs() {
  return {
      // one stroke
      {"C", {arc(0, 0, 1, 1, 45, 315).points()}},
      {"C wide open", {arc(0, 0, 1, 1, 60, 300).points()}},
      {"G", {arc(0, 0, 1, 1, 45, 350).line_to({0.4, 0}).points()}},
      {"U", {at(-1, 1).line_to({-1, -0.2}).arc(0, -0.2, 1, 0.8, 180, 360).line_to({1, 1}).points()}},
      {"V", {at(-0.7, 1).line_to({0, -1}).line_to({0.7, 1}).points()}},
      {"L", {at(0, 1).line_to({0, -1}).line_to({0.8, -1}).points()}},
      {"Z", {at(-0.7, 1).line_to({0.7, 1}).line_to({-0.7, -1}).line_to({0.7, -1}).points()}},
      {"N", {at(-0.7, -1).line_to({-0.7, 1}).line_to({0.7, -1}).line_to({0.7, 1}).points()}},
      {"M", {at(-1, -1).line_to({-0.8, 1}).line_to({0, -0.3}).line_to({0.8, 1}).line_to({1, -1}).points()}},
      {"W", {at(-1, 1).line_to({-0.5, -1}).line_to({0, 0.5}).line_to({0.5, -1}).line_to({1, 1}).points()}},
      {"S", {arc(0, 0.5, 0.6, 0.5, 30, 270).arc(0, -0.5, 0.6, 0.5, 90, -150).points()}},
      {"D", {at(-0.6, -1).line_to({-0.6, 1}).arc(-0.6, 0, 1.2, 1, 90, -90).points()}},
      {"D from the top", {at(-0.6, 1).line_to({-0.6, -1}).arc(-0.6, 0, 1.2, 1, -90, 90).points()}},
      {"P", {at(-0.6, -1).line_to({-0.6, 1}).arc(-0.6, 0.5, 0.9, 0.5, 90, -90).points()}},
      {"P big bowl", {at(-0.6, -1).line_to({-0.6, 1}).arc(-0.6, 0.3, 0.9, 0.7, 90, -90).points()}},
      {"B", {at(-0.6, -1).line_to({-0.6, 1}).arc(-0.6, 0.5, 0.8, 0.5, 90, -90).arc(-0.6, -0.5, 0.9, 0.5, 90, -90).points()}},
      {"R", {at(-0.6, -1).line_to({-0.6, 1}).arc(-0.6, 0.5, 0.8, 0.5, 90, -90).line_to({0.5, -1}).points()}},
      {"b", {at(-0.6, 1.5).line_to({-0.6, -0.5}).arc(0, -0.5, 0.6, 0.5, 180, -180).points()}},
      {"d", {arc(0, -0.5, 0.6, 0.5, 0, 360).line_to({0.6, 1}).line_to({0.6, -1}).points()}},
      {"q", {arc(0, 0.5, 0.6, 0.5, 0, 360).line_to({0.6, -1.5}).points()}},
      {"e", {at(-0.8, 0).line_to({0.8, 0}).arc(0, 0, 0.8, 0.8, 0, 300).points()}},
      {"a", {arc(0, 0, 0.6, 0.6, 30, 390).line_to({0.6, -0.6}).points()}},
      {"g", {arc(0, 0.3, 0.5, 0.5, 0, 360).line_to({0.5, -1}).arc(0, -1, 0.5, 0.4, 0, -180).points()}},
      {"J", {at(0.5, 1).line_to({0.5, -0.4}).arc(0, -0.4, 0.5, 0.6, 0, -180).points()}},
      {"Q", {arc(0, 0, 1, 1, 90, 450).line_to({0.3, -0.3}).line_to({1.1, -1.1}).points()}},
      {"8", {arc(0, 0.5, 0.5, 0.5, -90, 270).arc(0, -0.5, 0.6, 0.5, 90, -270).points()}},
      {"2", {arc(0, 0.4, 0.7, 0.6, 150, -30).line_to({-0.7, -1}).line_to({0.8, -1}).points()}},
      {"3", {arc(0, 0.5, 0.6, 0.5, 150, -90).arc(0, -0.5, 0.6, 0.5, 90, -150).points()}},
      {"4", {at(0.3, -1).line_to({0.3, 1}).line_to({-0.7, -0.2}).line_to({0.7, -0.2}).points()}},
      {"5", {at(0.6, 1).line_to({-0.5, 1}).line_to({-0.6, 0.1}).arc(0, -0.4, 0.6, 0.6, 120, -200).points()}},
      {"6", {arc(0, 0.3, 0.6, 0.9, 80, 180).arc(0, -0.5, 0.6, 0.5, 180, 540).points()}},
      {"7", {at(-0.7, 1).line_to({0.7, 1}).line_to({-0.2, -1}).points()}},
      {"9", {arc(0, 0.5, 0.6, 0.5, 0, 360).line_to({0.6, -1}).points()}},
      {"lambda (a caret without its bar)", {at(-0.8, -1).line_to({0, 1}).line_to({0.8, -1}).points()}},
      {"omega", {arc(-0.5, 0, 0.5, 0.8, 180, -90).points()}},
      {"@", {arc(0, 0, 0.4, 0.4, 0, 360).line_to({0.4, -0.3}).arc(0, 0, 0.9, 0.9, -20, 300).points()}},
      {"&", {at(0.8, -1).line_to({-0.6, 0.4}).arc(-0.2, 0.6, 0.4, 0.4, 200, -20).line_to({-0.7, -0.5})
                 .arc(-0.2, -0.6, 0.5, 0.4, 180, 360).line_to({0.8, -0.2}).points()}},
      {"spiral (three turns out)", {[] {
         Polyline p;
         for (int i = 0; i <= 600; ++i) {
           const double a = 6 * kPi * i / 600;
           p.push_back({0.064 * a * std::cos(a), 0.064 * a * std::sin(a)});
         }
         return p;
       }()}},
      // several strokes, in the order people write them
      {"D (stem, bowl)", {line({0, -1}, {0, 1}), arc(0, 0, 1, 1, 90, -90).points()}},
      {"D narrow (stem, bowl)", {line({0, -1}, {0, 1}), arc(0, 0, 0.7, 1, 90, -90).points()}},
      {"D (bowl, stem)", {arc(0, 0, 1, 1, 90, -90).points(), line({0, -1}, {0, 1})}},
      {"P (stem, bowl)", {line({0, -1}, {0, 1}), arc(0, 0.5, 0.5, 0.5, 90, -90).points()}},
      {"B (stem, bowls)", {line({0, -1}, {0, 1}), arc(0, 0.5, 0.7, 0.5, 90, -90).arc(0, -0.5, 0.8, 0.5, 90, -90).points()}},
      {"A", {at(-1, -1).line_to({0, 1}).line_to({1, -1}).points(), line({-0.5, -0.1}, {0.5, -0.1})}},
      {"E", {at(1, 1).line_to({-1, 1}).line_to({-1, -1}).line_to({1, -1}).points(), line({-1, 0}, {0.4, 0})}},
      {"F", {at(1, 1).line_to({-1, 1}).line_to({-1, -1}).points(), line({-1, 0}, {0.4, 0})}},
      {"H", {line({-1, 1}, {-1, -1}), line({1, 1}, {1, -1}), line({-1, 0}, {1, 0})}},
      {"I", {line({0, 1}, {0, -1}), line({-0.6, 1}, {0.6, 1}), line({-0.6, -1}, {0.6, -1})}},
      {"K", {line({-1, 1}, {-1, -1}), at(0.8, 1).line_to({-1, -0.1}).line_to({0.8, -1}).points()}},
      {"N (three strokes)", {line({-1, -1}, {-1, 1}), line({-1, 1}, {1, -1}), line({1, -1}, {1, 1})}},
      {"T", {line({-1, 1}, {1, 1}), line({0, 1}, {0, -1})}},
      {"X", {line({-1, 1}, {1, -1}), line({1, 1}, {-1, -1})}},
      {"plus", {line({0, 1}, {0, -1}), line({-1, 0}, {1, 0})}},
      {"equals (bars 30% apart)", {line({-1, 0.3}, {1, 0.3}), line({-1, -0.3}, {1, -0.3})}},
      {"pause (bars 30% apart)", {line({-0.3, 1}, {-0.3, -1}), line({0.3, 1}, {0.3, -1})}},
      {"asterisk", {line({0, 1}, {0, -1}), line({-0.86, 0.5}, {0.86, -0.5}), line({0.86, 0.5}, {-0.86, -0.5})}},
      {"hash", {line({-0.4, 1}, {-0.4, -1}), line({0.4, 1}, {0.4, -1}), line({-1, 0.4}, {1, 0.4}), line({-1, -0.4}, {1, -0.4})}},
      {"pitchfork", {line({-1, 1}, {-1, 0.2}), at(-1, 0.2).line_to({1, 0.2}).line_to({1, 1}).points(), line({0, 1}, {0, -1})}},
      {"question mark", {arc(0, 0.4, 0.6, 0.6, 180, -70).line_to({0, -0.5}).points(), line({0, -0.85}, {0.02, -0.9})}},
      {"exclamation mark", {line({0, 1}, {0, -0.5}), line({0, -0.85}, {0.02, -0.9})}},
      {"i", {line({0, 0.4}, {0, -1}), line({0, 0.85}, {0.02, 0.9})}},
      {"j", {at(0.3, 0.4).line_to({0.3, -0.6}).arc(0, -0.6, 0.3, 0.4, 0, -180).points(), line({0.3, 0.85}, {0.32, 0.9})}},
      {"half note (head, stem)", {arc(0, -0.75, 0.35, 0.25, 0, 360).points(), line({0.35, -0.75}, {0.35, 1})}},
      {"null sign (ring, slash)", {arc(0, 0, 0.8, 0.8, 90, 450).points(), line({-1, -1}, {1, 1})}},
  };
}

// The glyph written once: scaled to `size` px about its box, turned, placed, each stroke the
// other way round when `reversed`, every point jittered; 10 ms between points, 250 ms between
// strokes (the pen lifted).
Drawing written(const Glyph& g, double size, double turn_deg, Point2 at_px, bool reversed, Rng& rng) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Polyline& s : g.strokes)
    for (const Point2& p : s) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const double scale = size / std::max({x1 - x0, y1 - y0, 1e-9}), cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const double c = std::cos(turn_deg * kPi / 180), s = std::sin(turn_deg * kPi / 180);
  Drawing d;
  double t = 0;
  for (const Polyline& stroke : g.strokes) {
    Polyline p = stroke;
    if (reversed) std::reverse(p.begin(), p.end());
    Stroke out;
    for (const Point2& q : p) {
      const double x = (q.x - cx) * scale, y = (q.y - cy) * scale;  // y up
      out.push_back({at_px.x + c * x - s * y + rng.normal(0, 0.8), at_px.y - (s * x + c * y) + rng.normal(0, 0.8), t});
      t += 10;
    }
    d.push_back(std::move(out));
    t += 250;
  }
  return d;
}

}  // namespace

std::vector<WrittenMark> written_marks(std::uint64_t seed, int per_glyph) {
  Rng rng(seed);
  std::vector<WrittenMark> marks;
  for (const Glyph& g : glyphs()) {
    WrittenMark m{g.name, {}};
    for (int k = 0; k < per_glyph; ++k) {
      const double size = rng.uniform(60, 150);
      const double turn = 3 * k < 2 * per_glyph ? rng.uniform(-10, 10) : rng.uniform(0, 360);
      const Point2 at_px{rng.uniform(200, 600), rng.uniform(200, 600)};
      m.drawings.push_back(written(g, size, turn, at_px, k % 2 == 1, rng));
    }
    marks.push_back(std::move(m));
  }
  return marks;
}

WrittenOutcome judge_written(const Model& model, const WrittenMark& mark, const ShapeOptions& options) {
  WrittenOutcome out;
  for (const Drawing& d : mark.drawings) {
    const std::optional<ShapeResult> r = product_result(model, d, options);
    if (r && r->confidence >= kConfident) ++out.became[r->shape];
    else ++out.left;
    bool any = false;
    for (const DrawingShape& shape : correct_drawing(model, d, options))
      any = any || (shape.result && shape.result->confidence >= kConfident);
    out.left_split += !any;
  }
  return out;
}

}  // namespace gancnmp::cli
