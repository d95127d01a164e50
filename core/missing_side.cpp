#include "missing_side.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gancnmp {

namespace {
// The stroke is looked at in kSideSteps equal steps along its length; a corner is a stretch of
// three steps turning at least kSideCornerDeg (a hexagon's corner turns 60 degrees, a
// pentagon's 72, an octagon's 45; a C's or a U's arc, spread over its length, 6-35 degrees in
// three steps), not within kHookSteps of an end (a hook where the pen landed or lifted).
constexpr int kSideSteps = 48, kHookSteps = 2;
constexpr double kSideCornerDeg = 45;
// At least kMinDrawnCorners corners, four sides drawn: with three sides (two corners) the
// polygon is a bracket or a U (a square with a side missing is a "[" by its geometry, as real
// brackets drawn with serifs 0.8-0.9 of their height are), with two sides a caret, a V or a
// check mark: those are marks people write, and stay as drawn.
constexpr int kMinDrawnCorners = 3;
// And its turning is at its corners, its sides straight: at least kMinAtCorners of it (half-drawn
// real Quick, Draw! hexagons 0.55-0.73; human-like sloppy circles with a gap, roughness 1.5,
// 0.35-0.49, their wobble passing for three to five corners).
constexpr double kMinAtCorners = 0.5;
// The chord is about one side long: at most kMaxMissingShare of the loop it closes (a
// pentagon's side is 0.2 of it, a hexagon's 0.17; two sides of a hexagon 0.33), and the drawn
// sides meeting it are each kMinAdjacent to kMaxAdjacent times as long as it.
constexpr double kMaxMissingShare = 0.22, kMinAdjacent = 0.5, kMaxAdjacent = 2.0;
// The corners all turn one way, as a convex polygon's do (a zigzag's and a brace's turn both
// ways), and none more than kMaxCornerDeg: a polygon of four sides drawn or more turns 90 degrees
// at a corner (a square's) or less, an arrow drawn on from its tip round a closed head 150-190.
constexpr double kMaxCornerDeg = 120;

}  // namespace

MissingSide missing_side_of(const Polyline& trimmed) {
  MissingSide m;
  const double length = path_length(trimmed);
  const double chord = trimmed.empty() ? 0.0 : distance(trimmed.front(), trimmed.back());
  if (!(chord > 0) || !(length > 0)) return m;
  m.share = chord / (length + chord);
  const Polyline r = resample_open(trimmed, kSideSteps + 1);
  std::vector<double> turn(kSideSteps + 1, 0.0), signed_turn(kSideSteps + 1, 0.0);
  double total = 0, cornered = 0;
  for (int i = 1; i < kSideSteps; ++i) {
    signed_turn[i] = signed_turn_deg(r[i - 1], r[i], r[i + 1]);
    turn[i] = std::fabs(signed_turn[i]);
    total += turn[i];
  }
  // The sharpest three-step stretches, greedily, each taken once.
  std::vector<char> taken(kSideSteps + 1, 0);
  int first = kSideSteps, last = 0, left = 0, right = 0;
  for (;;) {
    double best = -1;
    int at = -1;
    for (int i = kHookSteps + 1; i < kSideSteps - kHookSteps; ++i) {
      if (taken[i - 1] || taken[i] || taken[i + 1]) continue;
      const double sum = turn[i - 1] + turn[i] + turn[i + 1];
      if (sum > best) best = sum, at = i;
    }
    if (at < 0 || best < kSideCornerDeg) break;
    taken[at - 1] = taken[at] = taken[at + 1] = 1;
    ++m.corners;
    m.sharpest = std::max(m.sharpest, best);
    cornered += best;
    (signed_turn[at - 1] + signed_turn[at] + signed_turn[at + 1] > 0 ? left : right) += 1;
    first = std::min(first, at), last = std::max(last, at);
  }
  m.one_way = left == 0 || right == 0;
  m.at_corners = total > 0 ? cornered / total : 0.0;
  if (m.corners >= 2) {
    m.adjacent[0] = distance(r.front(), r[first]) / chord;
    m.adjacent[1] = distance(r.back(), r[last]) / chord;
  }
  // Closed by the chord, the loop must not cross itself (the chord meets the first and the last
  // segment only at its ends, which self_crossings does not count).
  Polyline loop = r;
  loop.push_back(r.front());
  m.crosses = self_crossings(loop) > 0;
  m.is_side = m.corners >= kMinDrawnCorners && m.at_corners >= kMinAtCorners && m.share <= kMaxMissingShare &&
              !m.crosses && m.one_way && m.sharpest <= kMaxCornerDeg &&
              std::min(m.adjacent[0], m.adjacent[1]) >= kMinAdjacent &&
              std::max(m.adjacent[0], m.adjacent[1]) <= kMaxAdjacent;
  return m;
}

}  // namespace gancnmp
