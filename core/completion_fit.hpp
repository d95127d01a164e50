// Where a partial stroke lies on the model's closed outlines: auto-complete's search, over
// every closed template, start, direction and drawn fraction, each with the least-squares map
// that best puts the template onto the stroke. complete() (shape_ops.cpp) observes the stroke
// in the frame found. (In a file of its own, complete() is 22% faster in the page's WASM module
// and 8% natively, with the same answers: docs/RESULTS.md, "A corner-aware cleaning".)
#pragma once

#include <limits>

#include "geometry.hpp"
#include "model.hpp"

namespace gancnmp {

// A map from the model frame into the drawing (y up): p = A q + c. Fitting a partial stroke
// to a template this way finds its place, size, aspect and turn at once.
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;
  Point2 operator()(Point2 q) const { return {a * q.x + b * q.y + tx, c * q.x + d * q.y + ty}; }
  Point2 inverse(Point2 p) const {
    const double det = a * d - b * c, x = p.x - tx, y = p.y - ty;
    return {(d * x - b * y) / det, (-c * x + a * y) / det};
  }
};

// One hypothesis for a partial stroke: which template, where on it the stroke began (phase,
// in time), which way it goes and how much of it is drawn; and the map that best puts the
// template onto the stroke.
struct CompletionFit {
  int shape = 0, outline = 0;
  double phase = 0, fraction = 1;
  bool reversed = false;
  Affine map;
  double error = std::numeric_limits<double>::infinity();  // rms distance / stroke size
};

// The best of every hypothesis for `partial` (the stroke in its own coordinates; y_sign -1
// when its y axis points down), by rms distance; its error is infinite when no map is
// plausible (a stroke too straight to say which shape it starts).
CompletionFit best_completion_fit(const Model& model, const Polyline& partial, double y_sign);

}  // namespace gancnmp
