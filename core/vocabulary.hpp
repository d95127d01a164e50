// The shapes a model knows, as data. The vocabulary is stored in the model file; the core,
// the tools, the WASM module and the page read it from there, so adding a shape means adding
// data and training, not code.
//
// Every shape is one of two kinds, which decides the frame the model sees it in
// (canonical.hpp):
//   closed  an outline (circle, square, star...): sampled by angle around its centre, its
//           bounding box mapped to [-0.5, 0.5]^2 per axis;
//   open    a mark with two ends (line, arrow): turned along its main axis, scaled uniformly
//           by its length, and sampled as its upper then lower envelope along that axis.
// A shape's outlines are its clean forms (a triangle: isosceles or right-angled), in a
// reference pose, y up; the result of a correction is one of them, turned and stretched onto
// the drawing. Its drawn styles say how people draw it (a star as a pentagram, an arrow in
// three strokes), for the human-like training strokes (shapes.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry.hpp"

namespace gancnmp {

// One way people draw a shape: the strokes, in drawing order, in the outline's pose and size.
struct DrawnStyle {
  int outline = 0;               // which of the shape's clean outlines this is a drawing of
  std::vector<Polyline> strokes;
  // A clean way to draw the outline (a star as a pentagram): a one-stroke closed shape drawn
  // nearer this path than the outline itself is given back as this path, cleaned.
  bool clean = false;
  // A taught shape's drawing: the turn (degrees, counter-clockwise) that takes it from the
  // shape's reference pose back to how the person drew it, so that a mark is known by the way
  // it was drawn (ordered_match.hpp). Absent for built-in styles and in files written before.
  std::optional<double> turn_deg = std::nullopt;  // initialised, so brace lists may leave it out
};

struct ShapeSpec {
  std::string name;
  bool closed = true;
  // Clean forms, y up, in their reference pose. Closed: a loop around the origin (the last
  // point may repeat the first). Open: a path whose main axis is +x, from its tail to its head.
  std::vector<Polyline> outlines;
  // Turned by 360 / symmetry degrees (and stretched per axis) the shape is itself: a square 4,
  // a hexagon 2, a triangle 1. Decides the range of turns tried and the one reported.
  int symmetry = 1;
  // Whether it may be drawn at any turn; false: upright within kUprightTolerance degrees
  // (a diamond is a square turned 45 degrees only when drawn so).
  bool turns = true;
  // A result turned within kSnapTolerance degrees of a multiple of this is turned onto it
  // (90: upright or sideways; 45 for lines and arrows, as diagram tools do; 180 for a star,
  // point up or down), or of a turn that looks like one (snap_turn_deg, pose.hpp: a polygon
  // outline turned by its own period, a regular hexagon's 60 degrees, looks the same).
  double snap_deg = 90;
  // How readily a stroke is taken for this shape: added to its pose score (pose.hpp; the units
  // of a model-frame distance, where a good fit is 0.01-0.03). Negative for shapes people draw
  // farther from their clean outline than others: a rectangle's corners cut round reads as
  // a circle, a star's points drawn short as a pentagon-like blob.
  double prior = 0;
  // An open mark whose outline bends onto the drawing (open_fit.hpp: each vertex where the
  // stroke puts it, the result made symmetric): a line's ends, an arrow's head. Otherwise the
  // outline is placed whole and judged by its envelope (taught marks: a bendable few-vertex
  // path would fit any stroke of as many turns).
  bool bends = false;
  std::vector<DrawnStyle> drawn;  // empty: each outline drawn in one stroke
  // Per outline (empty: none; else one per outline), the most nearly square a drawing of it
  // may be: the short side over the long one of its box framed at the pose's turn
  // (CanonicalLoop::aspect), in (0, 1]; beyond it the drawing is some other shape. A rhombus's
  // aspect is its short diagonal over its long one, and one of equal diagonals is a square
  // turned 45 degrees (README, "Square or diamond?"). A kite's or a gem's box is square too,
  // so they allow any aspect (1).
  std::vector<double> max_aspect;
  // Taught by a person from a few drawings (teach.hpp; its drawn styles are those drawings):
  // it may be taught more or forgotten. Built-in shapes are not.
  bool taught = false;
};

constexpr double kUprightTolerance = 10;
constexpr double kSnapTolerance = 8;
constexpr double kMaxShapePrior = 0.1;  // |prior| in a model file
constexpr std::size_t kMaxVocabulary = 64;
constexpr std::size_t kMaxOutlinePoints = 4096;

struct Vocabulary {
  std::vector<ShapeSpec> shapes;

  // Index of the shape called `name`, or -1.
  int find(const std::string& name) const;
  // "circle, square, ..." for messages.
  std::string names() const;
};

// Throws ModelFileError naming the problem: no shapes, a duplicate or empty name, a shape
// without an outline, an outline of fewer than 2 (open) or 3 (closed) distinct points or of
// zero size, a non-finite point, a bad symmetry, a drawn style pointing at no outline.
void validate_vocabulary(const Vocabulary& v);

// The vocabulary the shipped models are trained on: circle, square, triangle, diamond,
// hexagon, star, heart, line, arrow.
Vocabulary builtin_vocabulary();
// The paper's four shapes (circle, square, triangle, diamond), upright: the vocabulary of
// version 1 model files, which did not store one.
Vocabulary paper_vocabulary();

}  // namespace gancnmp
