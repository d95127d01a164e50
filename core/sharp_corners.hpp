// The decisive result's corners drawn exactly. The clean outline a closed result is made of is
// the vocabulary's outline sampled at the model's M clock times (canonical_target), and no
// sample falls on a corner: these put the corners back. Model-free geometry, after every
// judgement of the result (its class and confidence are decided on the outline as sampled).
#pragma once

#include <cstddef>
#include <vector>

#include "canonical.hpp"
#include "geometry.hpp"

namespace gancnmp {

// A closed outline's vertices (the reference pose's, ShapeSpec::outlines; the last repeating
// the first left out) in the target's frame (in_target_frame, pose.hpp: the outline's bounding
// box onto [-0.5, 0.5]^2), and which of them are corners: they turn
// kSharpCornerDeg or more between the segments either side (a polygon's every vertex, a
// heart's point and notch, none of a circle's). Empty for fewer than three points or no area.
constexpr double kSharpCornerDeg = 25;
struct OutlineVertices {
  Polyline points;
  std::vector<std::size_t> corners;  // indices into points
  bool polygon() const { return !corners.empty() && corners.size() == points.size(); }
};
OutlineVertices outline_vertices(const Polyline& reference);
// How many times a polygon outline (every vertex a corner), in its reference pose, looks the
// same in one round: its vertices turned about their centroid by a round over that land on its
// vertices. A regular hexagon 6, a star 5, a square 4, an isosceles triangle 1; 0 for an outline
// that is no polygon (a circle sampled at 96 points would be 96). (The snap's period, pose.hpp.)
int outline_turn_order(const Polyline& reference);

// A closed result's `points` (the target sampled, shifted to where the pen started, placed by
// `frame`: each falls beside a corner, not on it, and the one between the two samples either
// side of it lies on their chord, the samples themselves on a chord of the densely resampled
// outline there) with the corners of its outline `reference` drawn exactly. A square's corners
// came out cut by a chord about 4% of its side long, a diamond's points and a heart's tip blunt.
// Each corner, framed as the points are, gets the point nearest it, and the points either side
// of that one go onto the nearer of the corner's two sides; a polygon's every point goes onto
// its nearest side first. The same points, in the same order (the sigma at each stays right);
// a loop's last point repeating its first still does.
void sharpen_corners(const Polyline& reference, const Frame& frame, Polyline& points);

}  // namespace gancnmp
