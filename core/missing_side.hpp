// A polygon drawn with every side but one: the chord from where the pen stopped back to where
// it started is the side never drawn. The closed frame closes every stroke with that chord
// (canonical.hpp), so such a stroke frames as the whole polygon; only the gap between its ends
// cost it the shape (pose.hpp's closure prior, the confidence's gap allowance, the uncovered
// stretch of its result). This says, from the stroke's geometry alone, when that gap is a
// missing side rather than an open mark (a bracket, a caret, a V, a check mark, a C).
#pragma once

#include "geometry.hpp"

namespace gancnmp {

// The stroke's drawn corners (sharp turns, away from its ends) and whether its ends, joined,
// close it as one more side of the polygon it draws. `trimmed`: the stroke with its overshoot
// cut (trim_overshoot), as the closed frame closes it.
struct MissingSide {
  int corners = 0;           // turns of at least kSideCornerDeg within kSideSteps steps
  double sharpest = 0;       // the sharpest corner's turn, degrees
  double at_corners = 0;     // the share of the stroke's turning at its corners
  double share = 0;          // the chord's part of the loop it closes (chord over stroke + chord)
  double adjacent[2] = {0, 0};  // the drawn sides meeting the chord (end to nearest corner), over the chord
  bool one_way = false;      // every corner turns the same way, as a convex polygon's do
  bool crosses = false;      // the stroke crosses itself, or the chord crosses it
  bool is_side = false;      // all of the rule holds (missing_side.cpp)
};
MissingSide missing_side_of(const Polyline& trimmed);

}  // namespace gancnmp
