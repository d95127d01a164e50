// An open mark's clean outline bent onto a stroke. A line or an arrow is a few straight
// segments between vertices (an arrow: tail, tip, barb, tip, barb), and people draw those
// vertices anywhere near where the outline puts them: a real arrow's barbs are often lopsided
// (one long and low, one short and steep), its head large or small. Placing the outline by the
// stroke's main axis alone leaves such a head far from the drawn one, so every open mark would
// look like a poor fit. Instead each vertex is moved to where the stroke puts it (least
// squares, both ways: the stroke onto the path and the path onto the stroke), and the fit is
// judged by how well the bent path explains the stroke; the clean result is the bent path made
// as symmetric as the outline is (an arrow's head: the mean barb, mirrored about the shaft).
#pragma once

#include "geometry.hpp"

namespace gancnmp {

struct OpenFit {
  Polyline bent;   // the outline's vertices moved onto the stroke, in the outline's order
  Polyline clean;  // `bent` made as symmetric as the outline (mirror pairs averaged about its axis)
  double error = 0;  // the worst stretch of distance between stroke and bent path, both ways
                     // (in the frame's units: an open mark's frame makes its length 1); a
                     // vertex the outline passes twice may be bent as two for it (open_fit.cpp)
  double asymmetry = 0;  // the farthest a vertex of `bent` is from its place in `clean`
  // How far apart each mirror pair of `bent` stays: the smaller distance of the two from the
  // axis over their mean, 0 when a pair lies on one side (a barb folded onto the other or laid
  // along the shaft), 1 for an outline without mirror pairs.
  double spread = 1;
  // The stroke's length (at the fit's kSamples steps along it: a pen's jitter, a point a pixel,
  // would lengthen it) over `bent`'s: how much ink was drawn for the path.
  double ink = 1;
  Point2 axis_from, axis_to;  // `clean`'s axis (an arrow: tail to tip; a line: its ends)
  // The most a segment of `clean` points away from the same segment of the outline, each
  // measured from its own axis (degrees, 0-180): bending moves vertices, and a barb swung out
  // square to the shaft (a T's bar) is no longer the outline's shape however well it fits.
  double turn_from_outline_deg = 0;
};

// `outline` and `stroke` in the same frame (the model frame of the stroke's pose, where the
// outline is placed as the pose puts it); `outline` must be the shape's vertices, as many as
// kMaxBentVertices distinct ones (more: the outline is kept as placed, error measured only).
// `bend` false: the outline is kept as placed (a shape whose vocabulary entry does not bend),
// and `error` is left 0 (such a mark is judged by its envelope, shape_ops.cpp).
OpenFit fit_open_outline(const Polyline& outline, const Polyline& stroke, bool bend = true);
constexpr int kMaxBentVertices = 32;

// The symmetric vertex pairs of an outline mirrored about the x axis (its reference pose):
// mirror[k] is the vertex that k maps onto, or -1 when the outline is not mirror symmetric.
std::vector<int> mirror_pairs(const Polyline& vertices);

}  // namespace gancnmp
