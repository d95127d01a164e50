// How clean an outline looks: its turning, its sharpest turn and the straightness of a
// rectangle's sides, each measured at a fixed scale (the outline resampled at 100 equal
// arc-length steps, 1% of its length), so that only facets, wiggles and bows at least that long
// count, not how densely the outline happens to be sampled. A smooth circle turns 3.6 degrees
// at every step; a clean polygon turns only at its corners, by their exterior angle.
#pragma once

#include <vector>

#include "geometry.hpp"

namespace gancnmp {

// The steps of these measures: 100 of 1% of the outline's length.
constexpr int kSmoothnessSteps = 100;

// Total absolute turning of a polyline as given, in degrees (repeated points skipped): 360 for
// any convex loop, more for wiggles, kinks and loops. closed = false: an open polyline, without
// the turn from its end back to its start (0 for a straight line).
double total_turning_deg(const Polyline& line, bool closed = true);

// The turn, in degrees (unsigned), at each point of the line resampled at 1% steps: 100 for a
// closed outline, 99 (the inner points) for an open one.
std::vector<double> step_turns_deg(const Polyline& line, bool closed = true);

// Total turning at 1% steps (the sum of step_turns_deg).
double outline_turning_deg(const Polyline& line);  // closed
double open_turning_deg(const Polyline& line);     // open

// The sharpest turn between neighbouring 1% steps: a faceted circle's facet angle, a
// polygon's sharpest corner (all of it when the corner falls on a step, else shared by two).
double sharpest_step_turn_deg(const Polyline& line, bool closed = true);

// How far a four-cornered outline's sides are from straight, as a fraction of its size (the
// longer side of its box turned with its sides, so that the measure does not change with the turn):
// the largest distance of a side from its chord. Its corners are the points farthest out
// along the diagonals of its bounding box turned as its sides are (exact for a rectangle of
// any aspect and turn, and for one with bowed sides); a side runs from a corner to the next, and the
// tenth of it next to each corner is left out (a corner cut round or chamfered, as a few
// timesteps must cut it, is a corner, not a bowed side). 0 for a rectangle.
double rectangle_side_bow(const Polyline& outline);

// Whether a closed outline is a rectangle (four distinct corners at right angles, any aspect
// and turn): the outlines whose sides rectangle_side_bow measures.
bool is_rectangle(const Polyline& outline);

// The longest straight side of a loop (last point == first): the largest share of its length,
// in `steps` equal arc-length steps, whose points all lie within `reach` of the chord joining
// its ends (reach in the loop's units; a side of a square 1/4, a circle's arcs within 2.5% of
// its size 0.1). At most half the loop.
double longest_straight_share(const Polyline& loop, int steps, double reach);

// A smooth outline, whose longest straight side (longest_straight_share at kStraightSteps
// steps, straight within kStraightReach of its box) is under kSmoothSide of it: a circle's
// 0.09, a star's 0.11, a hexagon's 0.18 (a heart's is 0.22, a square's 0.25, a triangle's 0.34).
// A stroke with a straight side longer than its smooth outline's by more than
// kMaxExtraStraight of its length is some other closed figure, not that outline straightening
// a long side: straight_side_factor (`stroke_share`, the stroke's longest straight side as a
// share of its length: of its loop framed as its result is, where the outline's box is 1 wide,
// or of its own straight pieces (shape_ops.cpp); `outline_share`, the outline's own
// longest_straight_share, which the caller keeps per outline) is what its confidence is
// multiplied by,
// exp(-(excess / kExtraStraightScale)^2), 0.37 at 0.02 beyond (1 for an outline that is not
// smooth). Over the real drawings'
// results of the right class a stroke's longest side exceeds its outline's by at most 0.15 (a
// circle drawn with a flat side; stars 0.10, hexagons 0.05); a D's stem by 0.20-0.22 (it was a
// circle at 0.83-0.86), a P's big bowl drawn on from its stem by 0.20-0.21 (a circle), a d's
// stem by 0.21-0.22 (a star, 0.57-0.60). A polygon's own sides are long: a D is no straighter
// than a sloppy square, and is left to the fit.
constexpr int kStraightSteps = 96;
constexpr double kStraightReach = 0.025, kSmoothSide = 0.2, kMaxExtraStraight = 0.18, kExtraStraightScale = 0.02;
double straight_side_factor(double stroke_share, double outline_share);

}  // namespace gancnmp
