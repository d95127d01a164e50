// Thin adapters between the GAN-CNMP core and JavaScript (embind). bindings.cpp only
// registers these; wasm/gancnmp.js is the public JS API built on top of them.
//
// Conventions at the boundary:
//  * A stroke crosses as ONE Float64Array [x0, y0, t0, x1, y1, t1, ...] (t is NaN when
//    unknown), copied into C++ in bulk (emscripten::convertJSArrayToNumberVector, i.e. one
//    TypedArray.set). A group is one such array for all its strokes plus an Int32Array of
//    point counts per stroke.
//  * Outputs go back as typed-array views on buffers owned by the WasmModel
//    (typed_memory_view); they stay valid only until the next call on that model, so the JS
//    wrapper copies them at once with .slice().
//  * No C++ exception ever crosses into JS: every entry point catches, and returns
//    {error: message} instead (message = e.what(), the same text as the native CLI), which
//    gancnmp.js throws as Error(message).
#pragma once

#include <emscripten/val.h>

#include <string>
#include <vector>

#include "gancnmp.hpp"

namespace gancnmp::wasm {

// Stroke from a flat [x, y, t, ...] array. Throws InputError if the length is not a
// multiple of 3 (the JS wrapper always sends triples).
Stroke stroke_from_flat(const double* data, std::size_t n_values);
// Strokes from a flat array of all points and the number of points of each stroke.
std::vector<Stroke> strokes_from_flat(const std::vector<double>& flat, const std::vector<int>& counts);

class WasmModel {
 public:
  // Parses a model file: its JSON text as UTF-8 bytes (a Uint8Array). Returns null on success,
  // or the error message.
  emscripten::val load(const emscripten::val& utf8);
  bool loaded() const { return loaded_; }

  // Each returns a result object, or {error: message}.
  //   {points: Float64Array view [x0,y0,...], sigma: Float64Array view, confidence, shape,
  //    angleDeg, fraction, closed, fitError}
  // closed: the shape's kind. Closed shapes: M points, the last repeating the first; open
  // marks (line, arrow): the clean path (a line's two ends, an arrow's tail, tip, barb, tip,
  // barb). angleDeg: the turn from the shape's reference pose, counter-clockwise as seen, in
  // (-180, 180] (a line's or arrow's direction from east).
  emscripten::val correct(const emscripten::val& flat, bool y_down);
  emscripten::val complete(const emscripten::val& flat, bool y_down);
  emscripten::val correct_group(const emscripten::val& flat, const emscripten::val& counts, bool y_down);
  emscripten::val complete_group(const emscripten::val& flat, const emscripten::val& counts, bool y_down);
  // {latent: Float32Array view} or {error}.
  emscripten::val latent(const emscripten::val& flat, bool y_down);
  // The shapes the loaded model knows, in its order (a version 1 file: the paper's four):
  // [{name, closed, outline: [[x, y], ...] (its first clean outline, y up, reference pose),
  //   symmetry, turns, taught}, ...] or {error}.
  emscripten::val vocabulary() const;

  // Diagnostics for benchmarks and cross-checks (web/bench/): the two halves of correct().
  //   observations: the stroke's canonical observations, {obs: Float64Array view
  //                 [t0, u0, v0, t1, ...]} (M rows, t_j = j / (M - 1)), what correct() feeds
  //                 the network: the stroke in the frame of its best pose (the shape and turn
  //                 that fit it best, snapped as correct() snaps it), and that pose's
  //                 {shape, turnDeg};
  //   decode:       the CNMP on given (t, u, v) observations, all M query times:
  //                 {mu: Float64Array view [x0, y0, ...], sigma: ...} in the model frame.
  emscripten::val observations(const emscripten::val& flat, bool y_down);
  emscripten::val decode(const emscripten::val& obs_flat);

  // Teaching (core/teach.hpp): the loaded model learns the shape `name` from drawings, all
  // their points in one flat array, `counts` points per stroke and `strokes_per_drawing`
  // strokes per drawing, and becomes the taught model. `progress`: a JS function (step, steps,
  // rec) called every 50 fine-tuning steps and after the last, returning true to go on (false
  // cancels), or undefined. Returns {name, closed, symmetry, drawings} or {error} (and the
  // model is unchanged).
  emscripten::val teach(const std::string& name, const emscripten::val& flat, const emscripten::val& counts,
                        const emscripten::val& strokes_per_drawing, double seed, double steps,
                        const emscripten::val& progress, bool y_down);
  // The model without its taught shape `name`: null or {error}.
  emscripten::val forget(const std::string& name);
  // The loaded model as a model file (JSON text, taught shapes and all): {json} or {error}.
  emscripten::val to_json() const;

 private:
  const Model& model() const;  // throws Error if no model is loaded
  emscripten::val to_js(const ShapeResult& r);

  Model model_;
  bool loaded_ = false;
  // Output buffers behind the typed_memory_views handed to JS (valid until the next call).
  std::vector<double> points_, sigma_;
  std::vector<float> latent_;
  std::vector<double> obs_;
};

// Model-free grouping rules: {value: bool} or {error: message}.
emscripten::val continues_group(const emscripten::val& group_flat, const emscripten::val& group_counts,
                                const emscripten::val& next_flat);
emscripten::val group_is_closed(const emscripten::val& group_flat, const emscripten::val& group_counts);
// Which of some lines (each given as a stroke of its two ends) cross another in their middles,
// or join two others there (an H's bar and stems): writing in strokes, to be left as drawn
// (core/grouping.hpp leave_crossed_lines).
// {value: [bool, ...]}, one per line.
emscripten::val crossed_lines(const emscripten::val& lines_flat, const emscripten::val& lines_counts);
// Whether a line (its stroke as drawn, and its path: its two ends) has an end on the ink of one
// of the strokes left as drawn just before it (an F's bar on its stem): part of that writing,
// to be left as drawn (core/grouping.hpp leave_lines_on_drawings; every stroke given counts as
// drawn soon after). {value: bool}.
emscripten::val line_on_drawings(const emscripten::val& line_flat, const emscripten::val& ends_flat,
                                 const emscripten::val& drawn_flat, const emscripten::val& drawn_counts);

// Diagnostics (web/bench/): where loadModel's time goes, by in-WASM timers (ms):
// {entry (performance.now() on entry, after the string crossed), jsonParseMs (nlohmann
// parse alone), jsonFreeMs, modelFromJsonMs (the whole core reader, prepare() included),
// prepareMs (prepare() alone, run again)} or {error}.
emscripten::val load_profile(const emscripten::val& utf8);

// Build information for the page and the tests: SIMD, exceptions, versions.
emscripten::val build_info();

}  // namespace gancnmp::wasm
