// Teaching a trained model a shape of one's own from a few drawings, and forgetting it.
//
// The new shape joins the model's vocabulary (vocabulary.hpp) as data, like a built-in one,
// so that the pose search, auto-correct and the confidence treat it as they treat the others:
//   1. One frame for all drawings: each drawing is joined into one trajectory (its strokes in
//      the order that connects them, grouping.hpp), resampled uniformly in arc length, y up,
//      centred on its mean and scaled to a mean square radius of 1; a closed one has its
//      overshoot trimmed and goes clockwise. Each is aligned to a reference over its start
//      point (closed: every point of the loop), its direction (open: either way) and its turn
//      (the least-squares turn, Procrustes); the reference is first the drawing nearest all the
//      others, then the mean of the aligned drawings, three times (generalised Procrustes).
//   2. The clean shape is that mean, lightly smoothed and simplified (Douglas-Peucker at 1% of
//      its size; straight runs become straight, corners stay where the drawings put them), in
//      the reference pose: a closed outline at the drawings' average turn, an open mark along
//      its main axis from its tail to its head, as every open outline is.
//   3. Symmetry: a closed mean outline turned by 360 / k degrees onto itself (k from 12 down
//      to 2, within kSymmetryTolerance) has symmetry k. An open mark drawn the same way every
//      time gets symmetry 2, so that the pose search frames it only the way the pen went: a
//      taught mark is known by the way it is drawn (a caret drawn left to right is no v, a
//      right bracket from the top no left one), as the $1 recogniser knows gestures; drawn
//      either way, it is tried either way round (symmetry 1).
//   4. The drawings, aligned, become the shape's drawn styles, so the human-like generator
//      (shapes.hpp) draws the new shape as the person did, with its own start points, wobble,
//      places, sizes and turns. The GAN-CNMP networks are fine-tuned on such drawings and on the
//      person's own, with replay of every other shape of the vocabulary so that nothing else
//      is forgotten (training.hpp, Trainer's fine-tuning constructor).
// Teaching a shape that was taught before adds the new drawings to the ones it was taught
// with (its drawn styles) and makes it anew from all of them. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry.hpp"
#include "model.hpp"
#include "training.hpp"

namespace gancnmp {

// A taught shape keeps at most this many drawings (over all the times it was taught).
constexpr int kMaxTeachDrawings = 32;
// Strokes in one drawing.
constexpr int kMaxTeachStrokes = 16;
// Fine-tuning steps by default: about 6 s natively on one core with the vocabulary of the
// shipped models plus one (measured in docs/RESULTS.md, "Teaching a shape"), within the 20 s
// a person should wait.
constexpr long long kTeachSteps = 3000;
// Mean distance (in units of the mean outline's root mean square radius) within which a turned
// outline lies on itself.
constexpr double kSymmetryTolerance = 0.1;

struct TeachProgress {
  long long step = 0, steps = 0;
  StepLosses losses;  // averaged over the steps since the last report
};

struct TeachOptions {
  std::uint64_t seed = 1;
  long long steps = kTeachSteps;  // fine-tuning steps; 0: the vocabulary only, weights unchanged
  bool y_down = true;             // the drawings' y axis points down (screens)
  // Called every progress_every steps and after the last; returning false cancels teaching
  // (teach() then throws Error and nothing is changed).
  std::function<bool(const TeachProgress&)> progress;
  int progress_every = 50;
};

// One drawing: one or several strokes, in drawing order.
using Drawing = std::vector<Stroke>;

// The vocabulary entry of a shape made from drawings (steps 1-3 and the drawn styles of 4),
// without any training. Throws InputError naming the problem: no name, no drawings, too many,
// a bad stroke (one point, NaN, ...) with the drawing it is in, drawings too unlike each other.
ShapeSpec shape_from_drawings(const std::string& name, const std::vector<Drawing>& drawings, bool y_down = true);

// The model with the shape `name` taught from `drawings` (added, or, for a shape taught
// before, taught more), its networks fine-tuned. Throws InputError for bad drawings or a name
// that is built in (a built-in shape cannot be taught over), Error when cancelled.
Model teach(const Model& model, const std::string& name, const std::vector<Drawing>& drawings,
            const TeachOptions& options = {});

// The model without the taught shape `name`. Throws InputError for a built-in shape or a
// name the model does not know.
Model forget(const Model& model, const std::string& name);

}  // namespace gancnmp
