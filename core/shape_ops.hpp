// What the product does with a trained model: auto-correct, auto-complete, latent, and
// multi-stroke shapes. Everything takes strokes in the user's own coordinates and returns
// results in the same coordinates.
#pragma once

#include <string>
#include <vector>

#include "geometry.hpp"
#include "model.hpp"

namespace gancnmp {

struct ShapeOptions {
  bool y_down = true;  // input y axis points down (screen, Quick, Draw!); false for maths y-up
  // correct(): true gives the model's clean shape of the class its output is nearest to (its
  // own output for that class's ideal shape) on the stroke's frame; false gives the network's
  // output for the stroke itself, which blends classes when the stroke is between them.
  bool decisive = true;
  // The network's own output (correct() with decisive false, complete()'s ghost) cleaned by
  // this, when set: clean_outline (clean_outline.hpp) gives straight sides, sharp corners,
  // smooth curves, the same points. Its confidence, fit error and class are the raw output's.
  // (A function to call rather than a switch, so that a build that never cleans does not link
  // the cleaning; the page's WASM module sets it for its ghost, wasm/adapters.cpp.)
  Polyline (*clean_network_output)(const Polyline& points, bool closed) = nullptr;
};

// A result is applied (the drawing changed) at and above this confidence; below, the stroke is
// left as drawn.
constexpr double kConfident = 0.5;

struct ShapeResult {
  // Closed shapes: M points from the user's first point, the user's way round, the last
  // repeating the first. Open marks: the clean path (a line's two ends from where the pen
  // started; an arrow's tail, tip, one barb, the tip again, the other barb).
  Polyline points;
  Polyline sigma;         // the model's sigma (x, y) at each point, in input units
  double confidence = 0;  // 0..1: how sure the model is that this is one of its shapes
  std::string shape;      // the name of the vocabulary's shape it is nearest to
  double angle_deg = 0;   // the result's turn from its reference pose, counter-clockwise as
                          // seen, in (-180, 180]; a line's or arrow's direction from east
  double fraction = 1;    // auto-complete: the part of the shape already drawn
  bool closed = true;     // the shape's kind: a closed outline or an open mark
  double fit_error = 0;   // mean distance of the stroke to the result, in units of the shape size
  // A group's result that stands for some of its strokes only (correct_group: the outline of
  // a shape drawn with marks inside it): their indices in the group. Empty: all of them.
  std::vector<int> strokes;
};

// All points observed, all timesteps generated. Throws InputError for a bad stroke.
ShapeResult correct(const Model& model, const Stroke& stroke, const ShapeOptions& o = {});
// correct() of a stroke joined from `parts` (join_strokes, grouping.hpp): a taught mark is
// matched against the parts in every order and direction (ordered_match.hpp) as well.
ShapeResult correct_joined(const Model& model, const Stroke& joined, const std::vector<Stroke>& parts,
                           const ShapeOptions& o = {});
// A partial stroke observed, the rest generated; the drawn fraction is inferred.
ShapeResult complete(const Model& model, const Stroke& stroke, const ShapeOptions& o = {});
// The CNMP latent (mean encoder output) of a stroke in the canonical frame.
std::vector<float> latent(const Model& model, const Stroke& stroke, const ShapeOptions& o = {});

// The confidence of a fit: 1 for a stroke on the shape, falling towards 0 as the stroke's
// mean distance to the result (fit_error, in units of its size) grows, or when the stroke is
// open and the shape closed (its ends are closure_gap of its size apart), or the other way.
double confidence_from_fit(double fit_error, double closure_gap, bool closed_shape = true);

// The model's M timesteps, t_j = j / (M - 1): where correct() observes and queries a loop.
std::vector<float> model_times(int M);
// The CNMP alone at all M timesteps from canonical-frame observations (t, u, v): mean and
// sigma per timestep. Throws if the network gives a value that is not finite.
void decode_network(const Model& model, const std::vector<float>& t, const Polyline& uv, Polyline& mu,
                    Polyline& sigma);
// decode_network, then the loop's two ends (timesteps 0 and M-1, the same point of a closed
// shape) eased to meet half way. Used by correct, complete and the tools.
void decode(const Model& model, const std::vector<float>& t, const Polyline& uv, Polyline& mu, Polyline& sigma);
}  // namespace gancnmp
