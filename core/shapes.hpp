// Training and test data: the paper's formula-made shapes, and human-like strokes made from
// them (any start point, either direction, any place, size and aspect, uneven speed, wobble,
// rounded corners, overshoot or a gap at the closing point).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry.hpp"
#include "rng.hpp"

namespace gancnmp {

enum class ShapeClass { circle = 0, square = 1, triangle = 2, diamond = 3 };
constexpr int kShapeClasses = 4;
constexpr std::array<ShapeClass, kShapeClasses> kAllShapes = {ShapeClass::circle, ShapeClass::square,
                                                               ShapeClass::triangle, ShapeClass::diamond};
const char* shape_name(ShapeClass c);
// Throws InputError for an unknown name.
ShapeClass shape_from_name(const std::string& name);

// The paper's shape of half-size (or radius) s: centred at the origin, y up, starting at the
// top, clockwise, n points uniform in arc length, last point == first.
//   circle radius s; square half-size s from (0, s); equilateral triangle of circumradius s
//   with its apex up; diamond with vertices (0, s), (s, 0), (0, -s), (-s, 0).
Polyline ideal_shape(ShapeClass c, double s, int n);

struct PaperShape {
  ShapeClass shape;
  double size;
  Polyline points;  // M points
};
// The paper's training set: 4 classes x 10 sizes linspace(0.1, 0.5, 10), M timesteps.
std::vector<PaperShape> paper_shapes(int M = 100);

struct HumanStrokeOptions {
  double roughness = 1.0;  // 0 = a perfect shape, 1 = a typical quick human stroke, 2 = sloppy
  bool y_down = true;      // produce screen coordinates (y grows downwards)
};
struct HumanStroke {
  ShapeClass shape;
  Stroke stroke;   // what the "person" drew, with times in ms
  Polyline truth;  // the intended shape: ideal, upright, at the stroke's place, size and aspect
};
HumanStroke human_like_stroke(ShapeClass c, Rng& rng, const HumanStrokeOptions& options = {});

}  // namespace gancnmp
