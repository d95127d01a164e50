// Device-like perturbations of a real drawing: what another sampler, a shaky hand, a mouse on
// integer pixels, a squashed window, a drawing made the other way round or coordinates far from
// the usual would have given the product instead. The real drawings of the repo are clean pen
// and stylus strokes; the people who use the product draw with fingers and mice. The results
// pipeline judges every real drawing under each (perturbed_eval.hpp, `gancnmp realeval
// --perturb`). Only the positions and times of the points change; never the shape meant.
#pragma once

#include <vector>

#include "geometry.hpp"
#include "quickdraw.hpp"
#include "rng.hpp"

namespace gancnmp::cli {

// One row of the table: a name, what it models, and the perturbation. `apply` draws its random
// numbers (if any) from `rng` only, so a seed gives the same drawings everywhere (rng.hpp).
struct Perturbation {
  const char* name;
  const char* what;
  Drawing (*apply)(const Drawing& drawing, Rng& rng);
};

// Every perturbation, "none" first, in the order realeval prints them.
const std::vector<Perturbation>& perturbations();

// The building blocks of the table, each checked on its own by the tests.

// The first point of each stroke, every n-th after it and the last (a slower sampler).
Drawing every_nth_point(const Drawing& drawing, int n);
// Each segment cut into `pieces` equal parts, the original points kept (a faster sampler);
// times are interpolated alike (unknown ones stay unknown).
Drawing subdivided(const Drawing& drawing, int pieces);
// Every point moved by an independent Gaussian of standard deviation `share` of the drawing's
// extent in x and in y (sensor noise).
Drawing jittered(const Drawing& drawing, double share, Rng& rng);
// Every point moved by a tremor: the same deviation as jittered, but correlated along each
// stroke (each step keeps 0.8 of the last offset: over about 5 points), as a shaking hand.
Drawing with_tremor(const Drawing& drawing, double share, Rng& rng);
// The drawing scaled to `size` pixels (its extent) and drawn as a mouse reports it: a point on
// every integer pixel the pen crosses (each segment cut into steps of at most a pixel, rounded,
// repeats dropped), so consecutive points are 8-neighbours.
Drawing on_integer_pixels(const Drawing& drawing, double size);
// Scaled by fx and fy about the centre of its bounding box (0.6: a squashed window).
Drawing squashed(const Drawing& drawing, double fx, double fy);
// Drawn the other way round: the strokes in reverse order, each from its end to its start, at
// the same pace (times mirrored, so that they still increase).
Drawing reversed(const Drawing& drawing);
// Mirrored left to right about the centre of its bounding box.
Drawing mirrored(const Drawing& drawing);
// Mirrored top to bottom about the centre of its bounding box: a collection that stores y
// upwards, shown as the product sees it (a triangle drawn pointing up now points down).
Drawing upside_down(const Drawing& drawing);
// Every point p taken to factor * p + offset (tiny and huge coordinates).
Drawing scaled_and_moved(const Drawing& drawing, double factor, Point2 offset);

// Largest side of the bounding box of all the drawing's points.
double drawing_extent(const Drawing& drawing);

}  // namespace gancnmp::cli
