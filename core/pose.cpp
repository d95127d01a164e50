#include "pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <numeric>
#include <optional>
#include <vector>

#include "missing_side.hpp"
#include "sharp_corners.hpp"
#include "smoothness.hpp"
#include "shapes.hpp"
#include "vectorised.hpp"

namespace gancnmp {

namespace {
// Steps of the pose search: the coarse grid of turns, how many shapes are refined from it,
// and the refining steps (each tried either way).
constexpr double kCoarseStep = 15;
constexpr int kRefined = 6;
// Of those, how many also refine their shape's turns nearest the stroke (fit(): the result is
// nearly always one of the best two), and how many such turns (turned real shapes closer than
// the stroke: one, the grid's nearest, 85.1%; the two lowest local minima 88.7%, three 88.4%;
// 79-80 -> 89% at two other seeds).
constexpr int kRefinedNearest = 2;
constexpr std::size_t kNearestTurns = 2;
// (The 1.25 step: at 2.5-degree steps a square turned 36 degrees was found at 35 with twice its
// distance at 36, and lost to a diamond tilted 9; turned real shapes' right class 91.8 -> 92.4%.)
constexpr double kRefineSteps[] = {5, 2.5, 1.25};
// When only the best shape matters (PoseScope::best_shape), a closed shape is refined only if
// it could still win: refining keeps its priors (but the turn's, which can only fall a little)
// and its outline's cost, replaces the coarse distance by the refined one and adds the dent
// and corner priors (at least 0). Its refined score is taken to be at least its priors plus
// kRefinedShare of its coarse distance; a shape whose bound is above the best refined score so
// far is not refined. With 0 the bound is exact; over the bench's 2,000 strokes the refined
// score less those priors was 0.08 of the coarse distance at the least, 0.29 at the 1st
// percentile, 0.94 at the median. At 0.25 (55% of the refinements passed over) the 2,000 answers and `realeval` at
// seeds 1-3 are unchanged; 0.3 changes 2 answers and one median error (seed 2, 0.011 ->
// 0.012), 0.5 turned shapes closer 88.7 -> 88.4%, 0.7 named rightly 89.7 -> 89.4%.
constexpr double kRefinedShare = 0.25;
constexpr int kMatchWindow = 3;
// Priors, in the units of the distance (model frame; a good fit is 0.01-0.03, another shape
// 0.05 and more): a full half-period away from upright costs kTurnPrior; an open stroke
// (ends more than kOpenGap of its size apart) is no closed shape, a closed one no open mark.
// kTurnPrior is larger than any shape's own prior in the built-in vocabulary (a square's
// -0.008), so that a rhombus drawn upright is a diamond, not a square at 45 degrees, unless its
// diagonals are equal (max_aspect, kAspectWeight) (0.004 before the shapes had priors; 0.012
// costs real shapes turned by a random angle 2 points of the right class, and gains 0.7 points
// upright).
constexpr double kTurnPrior = 0.012;
// A shape that does not turn (a diamond) may still be drawn tilted by up to kUprightTolerance,
// and pays kTurnPrior per kTiltDeg of tilt. A right-angled rhombus tilted by u is also a square
// turned by 45 - u (the same stroke; the aspect, equal diagonals, is what makes it both), which
// pays kTurnPrior * (45 - u) / 45 plus the square's prior: the two cost the same at u = 5
// degrees, so such a rhombus drawn within about 5 degrees of upright was a diamond and one
// tilted further the square turned as drawn; the rhombus's max_aspect (0.9) now makes it the
// square at any tilt. A rhombus of unequal diagonals fits no square and stays a diamond at any
// allowed tilt. When the tilt was
// charged as a turn of a shape of no symmetry (a full half turn for kTurnPrior), a tilt of 10
// degrees cost 0.0007 and real squares turned by 35-55 degrees became tilted diamonds: turned
// right class 91.1 -> 91.8% over all real sets, named rightly 88.8 -> 89.1%; 22.5-30 here
// change no upright diamond, 20 costs one, 10 five.
constexpr double kTiltDeg = 22.5;
constexpr double kOpenGap = 0.3, kClosedGap = 0.45, kGapPrior = 0.5;
// A drawing framed for an outline more nearly square than the outline's max_aspect
// (vocabulary.hpp) costs kAspectWeight per unit of aspect beyond it: a rhombus of equal
// diagonals (aspect 0.97) pays 0.07, more than the gap between a good fit and another shape's.
// (0.5 gives the same realeval figures at seeds 1-3; 0.3 one turned square fewer at seeds 1, 3.)
constexpr double kAspectWeight = 1.0;
// A shape's dents must be drawn (a heart's notch, a star's inner corners): a stroke whose loop
// dents less than the shape's clean outline by more than kDentSlack (in the frame's units)
// costs kDentWeight times the shortfall. On the real drawings, 9 in 10 circles, squares,
// triangles, diamonds and hexagons dent 0.09 or less, stars 0.17 and more, as do human-like
// hearts (a heart's outline 0.24, a star's 0.22): without it a sloppy triangle fitted a heart.
// A stroke denting kDentEnough or more pays nothing, however deep the shape's own dent: people
// draw a heart's notch shallower than the classic curve's. Hearts with round lobes and a notch
// of 5-18% of their height (a style the stroke generator does not make) were read as gems 27%
// of the time with the slack alone, 11% with this; no real star changed, one real triangle
// with a dented side (0.124) became a heart (ShippedModel.CorrectsAHeartWithRoundLobes...).
constexpr double kDentSlack = 0.06, kDentWeight = 0.2, kDentEnough = 0.13;
// The dent counted is the stroke's where the shape's outline dents deepest (within kDentReach of
// the loop either way: the loop and the target are sampled at the same clock angles of the
// pose's frame), not anywhere: a shaking hand dents a loop here and there, a heart's notch is
// at the top.
constexpr double kDentReach = 0.08;
// A stroke with no notch at all there (it dents less than kNotchDrawn) pays kNotchWeight times
// the shortfall more: the slope above weighs a shallow notch, this a missing one. A triangle
// with one side bulged round (a lobe) and a hook or a loop at a corner, turned, was a confident
// heart (0.91-0.93) denting 0.000-0.016 where the notch is: 3 of the real triangles' 576 turns
// and one upright (realeval seeds 1-3: turned right class +0.3-0.5 points, named rightly +0.2,
// no other change; under every perturbation the same or better). Human-like hearts dent 0.05 or
// more 99 times in 100 at roughness 2; of 3360 hearts drawn with round lobes, shallow notches
// and tilts 2538 stay hearts (2566 without; the 28 are tilted hearts whose lobes are 0.25 apart:
// hardly a notch), at 0.025 and weight 1 2429, at 0.05 and weight 0.5 2300.
constexpr double kNotchDrawn = 0.01, kNotchWeight = 3;
// And its corners: a stroke whose share of turning at corners (corner_share) differs from the
// shape's outline by more than kCornerSlack costs kCornerWeight times the excess. Drawn circles
// put 0.42-0.57 of their turning in the sharpest quarter of the loop, drawn polygons 0.65-0.9
// (9 in 10 of each on the real drawings); clean: a circle 0.25, polygons 0.97-1, a heart 0.6,
// a star 0.87. Without it a hexagon with soft corners fitted the circle.
constexpr double kCornerSlack = 0.35, kCornerWeight = 0.1;
// And its corners beyond the third (extra_corner_share): a stroke that turns less at its 4th
// and 5th sharpest corners than the shape's outline by more than kExtraCornerSlack costs
// kExtraCornerWeight times the shortfall. Drawn triangles put 0.2 or less of their turning
// there (median 0.07), drawn squares, diamonds and hexagons 0.12 and more (9 in 10; median
// 0.18-0.23); clean: a triangle 0, a square or a rhombus 0.25, a gem 0.28, a hexagon 0.33, a
// circle 0.12. Without it a triangle turned to point down fitted the gem (a flat top over a
// point) better than the triangle, which pays the full turn prior.
constexpr double kExtraCornerSlack = 0.14, kExtraCornerWeight = 0.2;
// That slack lets a stroke turning at three corners only onto a shape of four or more when it
// fits better there: a triangle turned to point down, its top corners drawn round, fitted a
// gem (a flat top over a point) or a kite tilted 10 degrees better than the triangle, which
// pays the full turn prior. So a shape whose outline turns at four corners or more (its share
// at least kCorneredOutline: a square or a rhombus 0.25, a kite 0.20, a gem 0.28, a hexagon
// 0.32, a star 0.26; not a triangle, 0, a heart, 0.14, a circle's sampled loop, 0.12) also
// costs kFewCornersWeight times what the stroke's share falls short of kFourthCorner. On the
// real single strokes (../shared/data, 9 in 10 of each) drawn triangles share 0.16 or less
// (median 0.07), drawn squares, hexagons and stars 0.13 or more. Quick, Draw!'s and the
// unistroke triangles mirrored top to bottom: a triangle 77 / 82% -> 87 / 95% of the time;
// real shapes turned by a random angle, right class +0.5-0.7 points at seeds 1-3 (docs/RESULTS.md,
// #10's session 25). Beside the slack rule, not in its place: a heavier slack made round
// hexagons (sharing 0.13-0.19) circles, and without it circles drawn with a tremor were hexagons.
constexpr double kCorneredOutline = 0.17, kFourthCorner = 0.12, kFewCornersWeight = 1.0;
// And how often it crosses itself: as often as one of the ways the shape is drawn in one
// stroke (its outlines never; a star also as a pentagram, 5 times), give or take
// kCrossingSlack (a loop drawn past its start crosses once more), else kCrossingWeight per
// crossing more or fewer. Without it a sloppy pentagram fitted a triangle, a diamond or a
// heart as well as the star's outline. The stroke is counted at kCrossingSteps steps, each
// the stroke's mean over the step (open_step_means): where a stroke runs along itself (a
// lead-in, a loop drawn past its start), a tremor of 2% of its size crossed it 5-6 times more
// at every 1% of it, and a triangle paid 0.05 against a heart's or a star's outline.
constexpr double kCrossingSlack = 1, kCrossingWeight = 0.01;
constexpr int kCrossingSteps = 48;
// A target is a polygon's when at least this share of its turning is at its corners
// (corner_share): clean polygons 0.97-1; a star 0.87 (its outline turns both ways, which the
// missing side's drawn sides may not), a heart 0.6, a circle 0.25.
constexpr double kPolygonCornerShare = 0.9;

double wrap(double deg, double period) { return deg - period * std::round(deg / period); }
double period_of(const ShapeSpec& s) { return 360.0 / s.symmetry; }
// The turns a closed shape is searched over: its period, made a multiple of a quarter turn. The
// frame stretches the stroke per axis (its box in the frame), which only quarter turns leave
// alone: a star's 72 degrees give the same clean star but another box of a drawn one, squashed
// along another line (searched over 72 degrees only, real stars turned by a random angle were
// framed 4-7% of their size off as often as not: closer than the stroke 38 -> 80%).
double search_period_of(const ShapeSpec& s) { return 360.0 / std::gcd(s.symmetry, 4); }
// Where the coarse grid of a turning closed shape starts: at the stroke's own main axis
// (OpenFramer::axis_deg, its second moments), brought into [0, kCoarseStep). The stroke turned
// by any angle then meets the same grid turned with it, so the search finds the same poses
// turned (but for the priors, which prefer upright on purpose); a grid fixed at 0 met each turn
// of a stroke at other places between its steps, and the 1.25-degree refining did not always
// make up for it (a star's points fall between the coarse framing's rays: a real star turned by
// a random angle came out 6-17 degrees off the turn found unturned). Turned real shapes closer
// than the stroke 88.7 / 89.2 / 88.9 -> 90.6 / 90.6 / 90.1% (realeval seeds 1 / 2 / 3), stars
// 87 -> 96-98%; upright results unchanged on the real sets but for one more left as drawn.
double grid_anchor_deg(double axis_deg) { return axis_deg - kCoarseStep * std::floor(axis_deg / kCoarseStep); }
// The coarse search samples closed loops at every third timestep when M allows (a third of
// the rays; an outline's corners still fall on rays within 4 degrees).
std::size_t coarse_stride(int M) { return (M - 1) % 3 == 0 && M > 30 ? 3 : 1; }

// Mean distance of loop a to loop b point by point; b may have `stride` times the steps of a
// (the coarse search's loops are sampled at every stride-th timestep).
double mean_pointwise(const Polyline& a, const Polyline& b, std::size_t stride = 1) {
  const std::size_t n = a.size() - 1;  // the last point repeats the first
  static thread_local std::vector<double> each;  // (kept: written in full below)
  each.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double dx = a[j].x - b[j * stride].x, dy = a[j].y - b[j * stride].y;
    each[j] = dx * dx + dy * dy;
  }
  square_roots(each.data(), n);
  double d = 0;
  for (const double e : each) d += e;  // (in order, as one at a time)
  return d / static_cast<double>(n);
}
}  // namespace

namespace {
double extra_of(const std::vector<double>& c) {
  double extra = 0;
  for (std::size_t k = 3; k < c.size(); ++k) extra += c[k];
  return extra;
}
}  // namespace

double extra_corner_share(const Polyline& loop) { return extra_of(corner_turnings(loop, 5)); }

Polyline canonical_target(const ShapeSpec& shape, int outline, int M) {
  const Polyline dense = clean_outline(shape, outline, 4 * M);
  return shape.closed ? ClosedFramer(dense, /*y_down=*/false).at(0, M).points
                      : OpenFramer(dense, /*y_down=*/false).at(0, M).points;
}

Polyline in_target_frame(const Polyline& reference, const Polyline& path) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Point2& q : reference) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  Polyline out;
  if (!(x1 > x0) || !(y1 > y0)) return out;
  out.reserve(path.size());
  for (const Point2& q : path) out.push_back({(q.x - x0) / (x1 - x0) - 0.5, (q.y - y0) / (y1 - y0) - 0.5});
  return out;
}

Targets canonical_targets(const Vocabulary& vocabulary, int M) {
  Targets t;
  for (const ShapeSpec& s : vocabulary.shapes) {
    t.emplace_back();
    for (int k = 0; k < static_cast<int>(s.outlines.size()); ++k) t.back().push_back(canonical_target(s, k, M));
  }
  return t;
}

double turn_prior(const ShapeSpec& shape, double turn_deg) {
  if (!shape.closed) return 0.0;  // lines and arrows go every way in a diagram
  const double p = period_of(shape);
  return kTurnPrior * std::fabs(wrap(turn_deg, p)) / (shape.turns ? 0.5 * p : kTiltDeg);
}

double aspect_prior(const ShapeSpec& shape, int outline, double aspect) {
  if (shape.max_aspect.empty()) return 0.0;
  return kAspectWeight * std::max(0.0, aspect - shape.max_aspect[outline]);
}

double closure_prior(const ShapeSpec& shape, double gap) {
  return (shape.closed ? kGapPrior * std::max(0.0, gap - kOpenGap) : kGapPrior * std::max(0.0, kClosedGap - gap));
}

namespace {
// A target's dent and corner share, the same for every stroke: worked out once per outline and
// kept with a copy of the outline, found again by its bits (so that a model loaded at another
// address, or a taught shape, never finds another's). Looked up first by where it was last
// asked for (the model's targets stay put), and the copy's bits decide: hashing the 100
// points on every prior call was 1.4% of `correct`'s time. A vocabulary has at most a few
// hundred outlines.
struct OutlineFeatures {
  const Point2* at;  // where it was last asked for: a hint, the bits decide
  Polyline outline;
  double dent, corners, extra_corners, straight;
  std::size_t deepest;  // the index of its deepest point inside its hull (0 when convex)
};
bool same_bits(const Polyline& a, const Polyline& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Point2)) == 0);
}
const OutlineFeatures& features_of(const Polyline& target) {
  thread_local std::vector<OutlineFeatures> known;
  for (const OutlineFeatures& f : known)
    if (f.at == target.data() && same_bits(f.outline, target)) return f;
  for (OutlineFeatures& f : known)
    if (same_bits(f.outline, target)) {
      f.at = target.data();
      return f;
    }
  if (known.size() >= 1024) known.clear();
  const std::vector<double> depth = depths_inside(convex_hull(target), target);
  const std::size_t deepest = static_cast<std::size_t>(std::max_element(depth.begin(), depth.end()) - depth.begin());
  known.push_back({target.data(), target, concavity_depth(target), corner_share(target), extra_corner_share(target),
                   longest_straight_share(target, kStraightSteps, kStraightReach), depth.empty() ? 0 : deepest});
  return known.back();
}
}  // namespace

double dent_prior(const Polyline& loop, const Polyline& target) {
  const double asked = std::min(features_of(target).dent - kDentSlack, kDentEnough);
  // A shape that dents less than the slack (every convex one) asks for nothing: no depth (at
  // least 0) could cost, so the stroke's hull is not wrapped (5% of correct()'s work outside
  // the network went there).
  if (!(asked > 0)) return 0.0;
  const double notch = notch_dent(loop, target);
  return kDentWeight * std::max(0.0, asked - notch) + kNotchWeight * std::max(0.0, kNotchDrawn - notch);
}

double notch_dent(const Polyline& loop, const Polyline& target) {
  if (target.empty() || features_of(target).dent <= kDentSlack) return 0.0;  // (asks for no dent)
  return dent_near(loop, features_of(target).deepest * loop.size() / target.size());
}

namespace {
// Every third point of a loop: what the dents are measured against (its hull).
Polyline every_third(const Polyline& loop) {
  Polyline sparse((loop.size() + 2) / 3);
  for (std::size_t i = 0; i < sparse.size(); ++i) sparse[i] = loop[3 * i];
  return sparse;
}
}  // namespace

double dent_near(const Polyline& loop, std::size_t at) {
  const std::size_t n = loop.size(), reach = static_cast<std::size_t>(kDentReach * static_cast<double>(n));
  if (n == 0) return 0.0;
  Polyline near(2 * reach + 1);
  for (std::size_t k = 0; k < near.size(); ++k) near[k] = loop[(n + at - reach + k) % n];
  double deepest = 0;
  for (double d : depths_inside(convex_hull(every_third(loop)), near)) deepest = std::max(deepest, d);
  return deepest;
}

double sparse_dent(const Polyline& loop) {
  // (the hull's wrapping and the depths both scale with points times corners)
  return concavity_depth(every_third(loop));
}

double target_dent(const Polyline& target) { return features_of(target).dent; }
double target_straight_share(const Polyline& target) { return features_of(target).straight; }

double corner_prior(const Polyline& loop, const Polyline& target) {
  return kCornerWeight * std::max(0.0, std::fabs(features_of(target).corners - corner_share(loop)) - kCornerSlack);
}

double extra_corner_prior(double stroke_extra, const Polyline& target) {
  const double outline = features_of(target).extra_corners;
  return kExtraCornerWeight * std::max(0.0, outline - stroke_extra - kExtraCornerSlack) +
         (outline >= kCorneredOutline ? kFewCornersWeight * std::max(0.0, kFourthCorner - stroke_extra) : 0.0);
}

double crossing_prior(const ShapeSpec& shape, int stroke_crossings) {
  if (!shape.closed) return 0.0;  // an open mark is judged by its bent fit (open_fit.hpp)
  // (most strokes: as near the outlines' none as the slack allows, the styles need no counting)
  if (stroke_crossings <= kCrossingSlack) return 0.0;
  double nearest = stroke_crossings;  // to the outlines' none
  for (const DrawnStyle& style : shape.drawn)
    if (style.strokes.size() == 1) nearest = std::min<double>(nearest, std::abs(stroke_crossings - self_crossings(style.strokes[0])));
  return kCrossingWeight * std::max(0.0, nearest - kCrossingSlack);
}

double pose_prior(const ShapeSpec& shape, int outline, double turn_deg, const CanonicalLoop& loop, double closure_gap) {
  return turn_prior(shape, turn_deg) + closure_prior(shape, closure_gap) + aspect_prior(shape, outline, loop.aspect) +
         shape.prior;
}

bool polygon_target(const Polyline& target) { return features_of(target).corners >= kPolygonCornerShare; }

StrokePoser::StrokePoser(const Polyline& line, bool y_down)
    : closed_(line, y_down),
      open_(line, y_down),
      crossings_(self_crossings(open_step_means(line, kCrossingSteps))),
      corners_(corner_turnings(line, 5)),
      extra_corners_(extra_of(corners_)) {
  // Only a stroke that pays for its gap (nearly every closed one does not) is looked at.
  if (closed_.closure_gap() > kOpenGap) {
    const Polyline trimmed = trim_overshoot(line);
    if (missing_side_of(trimmed).is_side) missing_side_ = {trimmed.back(), trimmed.front()};
  }
}

double StrokePoser::closure_gap_for(const ShapeSpec& shape, const Polyline& target, const CanonicalLoop& loop) const {
  return shape.closed && !missing_side_.empty() && polygon_target(target) ? 0.0 : loop.closure_gap;
}

double StrokePoser::corner_turning(int k) const {
  return k >= 1 && k <= static_cast<int>(corners_.size()) ? corners_[k - 1] : 0.0;
}

double StrokePoser::outline_cost(const ShapeSpec& shape, const Polyline& target) const {
  return crossing_prior(shape, crossings_) + (shape.closed ? extra_corner_prior(extra_corners_, target) : 0.0);
}

CanonicalLoop StrokePoser::frame(const ShapeSpec& shape, double turn_deg, int M) const {
  return shape.closed ? closed_.at(turn_deg, M) : open_.at(turn_deg, M);
}

double snap_period_of(const ShapeSpec& shape, int outline) {
  // The outline's own order when the shape's symmetry divides it (a hexagon's 6 over its 2);
  // else the shape's (a circle's 4, a taught shape's).
  const int order = shape.closed && outline >= 0 && outline < static_cast<int>(shape.outlines.size())
                        ? outline_turn_order(shape.outlines[outline]) : 0;
  return order > 0 && order % shape.symmetry == 0 ? 360.0 / order : period_of(shape);
}

// The turn beside turn_deg that looks like a multiple of snap_deg, exactly (a multiple plus a
// multiple of the period, not turn_deg plus a rounded step: an upright square's turn is 0, not
// 1e-14); not the multiple itself: the frame stretches per axis, so a drawn star framed at 0
// instead of -72 is another fit (tried: turned real stars closer than the stroke 95.7 -> 60.9%
// of Quick, Draw!'s).
double snap_turn_deg(const ShapeSpec& shape, int outline, double turn_deg) {
  const double period = snap_period_of(shape, outline);
  double best = turn_deg, gap = INFINITY;
  for (double axis = 0; axis < 360 - 1e-9; axis += shape.snap_deg) {
    const double looks_so = axis + period * std::round((turn_deg - axis) / period);
    if (std::fabs(looks_so - turn_deg) < gap) gap = std::fabs(looks_so - turn_deg), best = looks_so;
  }
  return gap <= kSnapTolerance ? best : turn_deg;
}

double snap_step_deg(const ShapeSpec& shape, int outline, double turn_deg) {
  return snap_turn_deg(shape, outline, turn_deg) - turn_deg;
}

Pose StrokePoser::snapped(const Pose& pose, const ShapeSpec& shape, const Polyline& target) const {
  const int M = static_cast<int>(target.size());
  double turn = snap_turn_deg(shape, pose.outline, pose.turn_deg);
  // Report the turn nearest upright among the equivalent ones that frame the stroke alike (a
  // square at 100 degrees is at 10; a star at 100 stays there, search_period_of).
  if (shape.closed) turn = wrap(turn, search_period_of(shape));
  Pose p = pose;
  p.turn_deg = turn;
  // Unmoved and framed finely already (fit()'s refined poses, open marks): that loop is the
  // very framing frame() would make again.
  if (turn != pose.turn_deg || pose.coarse || static_cast<int>(pose.loop.points.size()) != M) p.loop = frame(shape, turn, M);
  p.coarse = false;
  p.distance = mean_pointwise(p.loop.points, target);
  p.score = p.distance + pose_prior(shape, pose.outline, turn, p.loop, closure_gap_for(shape, target, p.loop)) +
            outline_cost(shape, target);
  return p;
}

namespace {
// Both sorts of poses in fit() order them through this one type, so that the page's module
// holds std::sort's code for poses once (5.9 KB less), not once for each lambda.
using PoseOrder = bool (*)(const Pose&, const Pose&);
}  // namespace

std::vector<Pose> StrokePoser::fit(const Vocabulary& vocabulary, const Targets& targets, int M, PoseScope scope) const {
  const std::size_t stride = coarse_stride(M);
  const int coarse_M = static_cast<int>((M - 1) / stride) + 1;
  // Framings are shared by every shape tried at the same turn: the coarse grid's by all closed
  // shapes, the refining steps' and the fine ones' by the shapes refined from the same turn (two
  // outlines of a triangle, a circle and a square). A framing depends on nothing but the kind
  // (closed or open), the turn and whether it is coarse, so a shared one is the very loop that
  // framing again would give; turns are told apart by their bits, not rounded.
  struct Framed {
    bool closed, coarse;
    std::uint64_t turn_bits;
    CanonicalLoop loop;
  };
  std::deque<Framed> framed;  // (a deque: the references handed out stay valid)
  auto framed_at = [&](const ShapeSpec& shape, double turn, bool coarse) -> const CanonicalLoop& {
    std::uint64_t bits;
    std::memcpy(&bits, &turn, sizeof bits);
    coarse = coarse && shape.closed;  // an open mark has one framing (open_.at)
    for (const Framed& f : framed)
      if (f.closed == shape.closed && f.coarse == coarse && f.turn_bits == bits) return f.loop;
    framed.push_back({shape.closed, coarse, bits,
                      !shape.closed ? open_.at(turn, M) : coarse ? closed_.at(turn, coarse_M, true) : closed_.at(turn, M)});
    return framed.back().loop;
  };
  // A pose on the coarse framings (a closed shape's at every stride-th timestep).
  auto coarse_pose = [&](int s, int k, double turn, double shape_cost) {
    const ShapeSpec& shape = vocabulary.shapes[s];
    const CanonicalLoop& loop = framed_at(shape, turn, true);
    Pose p;
    p.shape = s, p.outline = k, p.turn_deg = turn, p.coarse = shape.closed;
    p.distance = mean_pointwise(loop.points, targets[s][k], shape.closed ? stride : 1);
    p.score = p.distance + pose_prior(shape, k, turn, loop, closure_gap_for(shape, targets[s][k], loop)) + shape_cost;
    return std::make_pair(p, &loop);
  };
  // Per outline, the coarse pose of the lowest score; for a shape that turns, also the one
  // nearest the stroke (lowest distance) when that is at another turn. The turn prior says
  // which shape a stroke more likely is (people draw upright), not which of a shape's turns
  // they meant: an ellipse drawn tilted is the tilted ellipse, a triangle drawn pointing down
  // is that triangle, though an upright one of its turns scores a little lower.
  struct Candidate {
    Pose pose;
    std::vector<Pose> nearest;  // the turns nearest the stroke, other than pose's
  };
  std::vector<Candidate> best;
  std::size_t outlines = 0;
  for (const ShapeSpec& shape : vocabulary.shapes) outlines += shape.outlines.size();
  best.reserve(outlines);
  // (kept from shape to shape and outline to outline: allocating them anew, and growing
  // at_turn a pose at a time, was half of fit()'s allocations)
  std::vector<double> turns;
  std::vector<Pose> at_turn;
  at_turn.reserve(static_cast<std::size_t>(360 / kCoarseStep));
  for (int s = 0; s < static_cast<int>(vocabulary.shapes.size()); ++s) {
    const ShapeSpec& shape = vocabulary.shapes[s];
    turns.clear();
    if (!shape.closed) {
      turns = {open_.axis_deg()};
      if (shape.symmetry == 1) turns.push_back(open_.axis_deg() + 180);  // the head at either end
    } else if (!shape.turns) {
      turns = {-kUprightTolerance, -kUprightTolerance / 2, 0, kUprightTolerance / 2, kUprightTolerance};
    } else {
      const double from = grid_anchor_deg(open_.axis_deg());
      for (double t = from; t < from + search_period_of(shape) - 1e-9; t += kCoarseStep) turns.push_back(t);
    }
    for (int k = 0; k < static_cast<int>(shape.outlines.size()); ++k) {
      const double cost = outline_cost(shape, targets[s][k]);  // whatever the turn: its crossings and corners
      Pose b;
      b.score = INFINITY;
      const CanonicalLoop* b_loop = nullptr;
      at_turn.clear();
      for (double t : turns) {
        const auto [p, loop] = coarse_pose(s, k, t, cost);
        if (p.score < b.score) b = p, b_loop = loop;
        at_turn.push_back(p);
      }
      b.loop = *b_loop;  // (coarse; fit() refines the best ones, snapped() reframes)
      Candidate c{std::move(b), {}};
      // The nearest turns are the grid's two lowest local minima of the distance: a triangle
      // framed a third of the grid's step off its turn can be nearer another turn's triangle
      // (the frame's stretch makes another of it) than its own, which refining then finds.
      // (no loops: the nearest are only ever refined, and refining frames them anew)
      if (shape.closed && shape.turns) {
        const std::size_t n = at_turn.size();
        auto local_minimum = [&](std::size_t j) {
          const double d = at_turn[j].distance;
          return d <= at_turn[(j + n - 1) % n].distance && d < at_turn[(j + 1) % n].distance &&
                 at_turn[j].turn_deg != c.pose.turn_deg;
        };
        std::size_t minima = 0;
        for (std::size_t j = 0; j < n; ++j) minima += local_minimum(j);
        c.nearest.reserve(minima);  // (grown a pose at a time, a tenth of fit()'s allocations)
        for (std::size_t j = 0; j < n; ++j)
          if (local_minimum(j)) c.nearest.push_back(at_turn[j]);
        std::sort(c.nearest.begin(), c.nearest.end(), PoseOrder{[](const Pose& x, const Pose& y) { return x.distance < y.distance; }});
        if (c.nearest.size() > kNearestTurns) c.nearest.resize(kNearestTurns);
      }
      best.push_back(std::move(c));
    }
  }
  auto by_score = [](const Candidate& a, const Candidate& b) { return a.pose.score < b.pose.score; };
  std::sort(best.begin(), best.end(), by_score);

  // Refine the best few: step the turn either way while that helps, then judge them by a
  // distance that lets each point match the outline a few steps either way (both ways round):
  // a sloppy star's points are never exactly where a clean star's are, and a point-by-point
  // distance would prefer any blob to it.
  auto refine = [&](Pose b) {
    const ShapeSpec& shape = vocabulary.shapes[b.shape];
    const Polyline& target = targets[b.shape][b.outline];
    const double cost = outline_cost(shape, target);  // whatever the turn
    for (double step : kRefineSteps)
      for (double dir : {-1.0, 1.0}) {
        double turn = b.turn_deg + dir * step;
        if (shape.closed && !shape.turns && std::fabs(wrap(turn, period_of(shape))) > kUprightTolerance) continue;
        const Pose p = coarse_pose(b.shape, b.outline, turn, cost).first;
        // A shape that turns steps to the turn that fits best: the turn prior weighs which shape
        // (the score, kept), not how far it is turned (stepping by score pulled turned strokes'
        // results towards upright: closer than the stroke 84.0 -> 85.1% by distance). One that
        // does not turn pays its tilt.
        if (shape.turns ? p.distance < b.distance : p.score < b.score) b = p;  // (its loop: the fine framing below)
      }
    const CanonicalLoop& fine = framed_at(shape, b.turn_deg, false);
    const double d = 0.5 * (windowed_curve_distance(fine.points, target, kMatchWindow) +
                            windowed_curve_distance(target, fine.points, kMatchWindow));
    b.score += d - b.distance +
               (shape.closed ? dent_prior(fine.points, target) + corner_prior(fine.points, target) : 0.0);
    b.distance = d;
    b.loop = fine;
    b.coarse = false;
    return b;
  };
  // The least score a closed shape's coarse pose could reach refined (kRefinedShare). Open
  // marks are always refined: their poses are where the bent fit starts (best_open), whichever
  // shape is decided.
  auto could_reach = [&](const Pose& coarse) {
    const ShapeSpec& shape = vocabulary.shapes[coarse.shape];
    return coarse.score - turn_prior(shape, coarse.turn_deg) - (1 - kRefinedShare) * coarse.distance;
  };
  double best_refined = INFINITY;
  std::vector<Pose> out;
  out.reserve(best.size());
  for (int i = 0; i < static_cast<int>(best.size()); ++i) {
    const bool cannot_win = scope == PoseScope::best_shape && vocabulary.shapes[best[i].pose.shape].closed &&
                            could_reach(best[i].pose) > best_refined;
    if (i >= kRefined || cannot_win) {
      out.push_back(std::move(best[i].pose));  // (best is not read again)
      continue;
    }
    Pose b = refine(std::move(best[i].pose));
    if (i < kRefinedNearest)
      for (const Pose& nearest : best[i].nearest) {
        // The turn that fits better is the result; the shape keeps the better of the two scores.
        Pose n = refine(nearest);
        if (n.distance < b.distance) {
          const double score = std::min(b.score, n.score);
          b = std::move(n);
          b.score = score;
        }
      }
    best_refined = std::min(best_refined, b.score);
    out.push_back(std::move(b));
  }
  std::sort(out.begin(), out.end(), PoseOrder{[](const Pose& a, const Pose& b) { return a.score < b.score; }});
  return out;
}

}  // namespace gancnmp
