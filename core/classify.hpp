// Model-free measures for evaluation and tests: which ideal shape an outline is closest to,
// and how far an output is from the true shape.
#pragma once

#include "geometry.hpp"
#include "shapes.hpp"

namespace gancnmp {

struct OutlineFit {
  ShapeClass shape = ShapeClass::circle;
  double distance = 0;  // symmetric mean distance to that ideal shape, in units of the size
  double second = 0;    // the same for the runner-up class (a margin for confidence)
};
// Puts the closed outline into the canonical frame (tilted by up to +-12 degrees) and compares
// it with each ideal shape.
OutlineFit classify_outline(const Polyline& outline, bool y_down);

// Symmetric mean curve distance between output and truth, divided by the truth's extent.
double shape_error(const Polyline& output, const Polyline& truth);

}  // namespace gancnmp
