// A corner-aware cleaning of a decoded trajectory: the network's own output (a ReLU decoder's
// piecewise-linear polygon, its sides bowed) made clean where it is meant to be, without
// changing what shape it is. Deterministic and model-free: it finds the trajectory's corners
// (where it turns sharply over a short arc and its sides do not: a square's 90 degrees, rounded
// as the network rounds it, not a ReLU facet's 25 nor an ellipse's end),
// makes each piece between two corners a least-squares straight segment when it is straight
// within a tolerance and a smooth low-order curve otherwise (a closed loop without corners: a
// low-order Fourier series), meets neighbouring straight pieces at their lines' intersection,
// and gives back as many points as it was given, each at its own place along the trajectory.
#pragma once

#include <vector>

#include "geometry.hpp"

namespace gancnmp {

// The corners of a trajectory, as arc-length fractions in [0, 1) of it from its first point
// (closed: around the loop back to the first point; open: from the first point to the last,
// the ends themselves never corners), in order along it. A corner turns at least
// kCleanCornerDeg more between the chords 5% of the length before and after it than the same
// chords do 9% along either way (the smaller of the two), and the most within kCleanCornerReach
// of the length; it is placed where the chords kCleanCornerReach either side turn most.
std::vector<double> trajectory_corners(const Polyline& line, bool closed);

// The trajectory cleaned (see above): the same number of points, point i at the arc-length
// fraction of point i in `line` (the point nearest each corner moved onto it), so a closed
// loop whose last point repeats its first still does. An open one's ends stay where they are
// when the piece at that end is curved, and move onto its line when it is straight. Fewer
// than three points, all of them at one place, or a point that is not finite (a bug upstream:
// decode() refuses such network outputs) come back unchanged, never cleaned into NaN; the page's
// WASM module has no room for an exception's code here. About 20 us for 100 points.
Polyline clean_outline(const Polyline& line, bool closed);

// The scales it works at (clean_outline.cpp says why these values).
constexpr double kCleanCornerDeg = 45;       // a corner turns at least this much...
constexpr double kCleanCornerReach = 0.03;   // ...the most within this share of the length either side
constexpr double kCleanStraightness = 0.05;  // a piece is straight within this share of its chord

}  // namespace gancnmp
