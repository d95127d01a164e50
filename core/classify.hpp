// Model-free measures for evaluation and tests: which ideal shape an outline is closest to,
// and how far an output is from the true shape.
#pragma once

#include <string>

#include "geometry.hpp"
#include "vocabulary.hpp"

namespace gancnmp {

struct OutlineFit {
  int shape = -1;        // index in the vocabulary
  std::string name;
  double distance = 0;   // symmetric mean distance to that clean outline in its frame (model units)
  double second = 0;     // the same for the runner-up shape (a margin)
  double turn_deg = 0;   // the turn it fits best at
};
// Puts the outline into each shape's canonical frame at its best turn (pose.hpp) and compares
// it with each clean outline.
OutlineFit classify_outline(const Vocabulary& vocabulary, const Polyline& outline, bool y_down);

// Symmetric mean curve distance between output and truth, divided by the truth's extent.
double shape_error(const Polyline& output, const Polyline& truth);

}  // namespace gancnmp
