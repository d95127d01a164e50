// Training and test data: human-like drawings of any shape of a vocabulary, made from its
// drawn styles (vocabulary.hpp): any start point, either direction, one or several strokes,
// any place, size, aspect and turn, uneven speed, wobble, rounded corners, hooks, overshoot or
// a gap at the closing point. The one stroke generator of the project: training, tests,
// benchmarks and tools all draw from here.
#pragma once

#include <vector>

#include "geometry.hpp"
#include "rng.hpp"
#include "vocabulary.hpp"

namespace gancnmp {

struct HumanStrokeOptions {
  double roughness = 1.0;  // 0 = a perfect shape, 1 = a typical quick human stroke, 2 = sloppy
  bool y_down = true;      // produce screen coordinates (y grows downwards)
  // For shapes that may be turned: the chance that the drawing is turned by a random angle
  // (otherwise it is upright, up to the hand's tilt). -1: the turn is `turn_deg` exactly.
  double turn_probability = 0.5;
  double turn_deg = 0;
};

struct HumanDrawing {
  int shape = 0;     // index in the vocabulary
  int outline = 0;   // which clean outline of the shape was meant
  std::vector<Stroke> strokes;  // what the "person" drew, in order, with times in ms
  Polyline truth;    // the clean outline at the drawing's place, size, aspect and turn
  double turn_deg = 0;  // the intended turn, counter-clockwise as seen

  // The strokes as one (joined in drawing order as grouping.hpp joins them), or the stroke.
  Stroke joined() const;
};

HumanDrawing human_like_drawing(const Vocabulary& vocabulary, int shape, Rng& rng, const HumanStrokeOptions& options = {});

// The clean outline k of a shape, densely resampled (n points uniform in arc length; closed
// ones end where they start), y up, in its reference pose.
Polyline clean_outline(const ShapeSpec& shape, int k, int n);

}  // namespace gancnmp
