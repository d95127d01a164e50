#include "adapters.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include <emscripten/emscripten.h>

#include <Eigen/Core>
#include "json_tree.hpp"

namespace gancnmp::wasm {

using emscripten::val;

namespace {

val error_object(const std::string& message) {
  val r = val::object();
  r.set("error", message);
  return r;
}

// Runs f() and turns any C++ exception into {error: message}. Messages are passed on
// unchanged: gancnmp::Error texts are written for users (the CLI prints the same ones).
template <class F> val guarded(F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const std::bad_alloc&) {
    return error_object("out of memory");
  } catch (const std::exception& e) {
    return error_object(e.what());
  } catch (...) {
    return error_object("unknown error");
  }
}

std::vector<double> doubles_from_js(const val& v) { return emscripten::convertJSArrayToNumberVector<double>(v); }

Stroke stroke_from_js(const val& v) {
  const std::vector<double> flat = doubles_from_js(v);
  return stroke_from_flat(flat.data(), flat.size());
}

std::vector<Stroke> strokes_from_js(const val& flat, const val& counts) {
  return strokes_from_flat(doubles_from_js(flat), emscripten::convertJSArrayToNumberVector<int>(counts));
}

// The model file's UTF-8 bytes (a Uint8Array) into a std::string by one TypedArray.set: embind's
// own std::string conversion copies a 1 MB JS string char by char in JS (50-110 ms of a cold
// page load, on code not yet optimised), TextEncoder and this copy take a few ms.
std::string bytes_from_js(const val& bytes) {
  const std::size_t n = bytes["length"].as<std::size_t>();
  if (n > kMaxModelFileBytes)
    throw ModelFileError("model file: too large (" + std::to_string(n) + " bytes; the limit is " +
                         std::to_string(kMaxModelFileBytes) + ")");
  std::string text(n, '\0');
  val(emscripten::typed_memory_view(n, reinterpret_cast<unsigned char*>(text.data()))).call<void>("set", bytes);
  return text;
}

}  // namespace

Stroke stroke_from_flat(const double* data, std::size_t n_values) {
  if (n_values % 3 != 0) throw InputError("stroke data must be (x, y, t) triples");
  const std::size_t n = n_values / 3;
  // Refuse absurd sizes before allocating (validate_stroke names the limit precisely).
  if (n > kMaxStrokePoints)
    throw InputError("stroke has " + std::to_string(n) + " points; the limit is " + std::to_string(kMaxStrokePoints));
  Stroke s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = {data[3 * i], data[3 * i + 1], data[3 * i + 2]};
  return s;
}

std::vector<Stroke> strokes_from_flat(const std::vector<double>& flat, const std::vector<int>& counts) {
  if (counts.size() > kMaxGroupStrokes)
    throw InputError("group has " + std::to_string(counts.size()) + " strokes; the limit is " +
                     std::to_string(kMaxGroupStrokes));
  std::size_t total = 0;
  for (int c : counts) {
    if (c < 0) throw InputError("group stroke sizes must not be negative");
    total += static_cast<std::size_t>(c);
  }
  if (total * 3 != flat.size()) throw InputError("group stroke data does not match the stroke sizes");
  std::vector<Stroke> strokes;
  strokes.reserve(counts.size());
  std::size_t offset = 0;
  for (int c : counts) {
    strokes.push_back(stroke_from_flat(flat.data() + offset, std::size_t(c) * 3));
    offset += std::size_t(c) * 3;
  }
  return strokes;
}

val WasmModel::load(const val& utf8) {
  try {
    LoadedModel lm = model_from_json(bytes_from_js(utf8));
    model_ = std::move(lm.model);  // a training checkpoint's optimiser state is not needed here
    loaded_ = true;
    return val::null();
  } catch (const std::bad_alloc&) {
    return val("out of memory");
  } catch (const std::exception& e) {
    return val(std::string(e.what()));
  } catch (...) {
    return val("unknown error");
  }
}

const Model& WasmModel::model() const {
  if (!loaded_) throw Error("no model is loaded");
  return model_;
}

val WasmModel::to_js(const ShapeResult& r) {
  points_.resize(2 * r.points.size());
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    points_[2 * i] = r.points[i].x;
    points_[2 * i + 1] = r.points[i].y;
  }
  sigma_.resize(2 * r.sigma.size());
  for (std::size_t i = 0; i < r.sigma.size(); ++i) {
    sigma_[2 * i] = r.sigma[i].x;
    sigma_[2 * i + 1] = r.sigma[i].y;
  }
  val o = val::object();
  o.set("confidence", r.confidence);
  o.set("shape", r.shape);
  o.set("angleDeg", r.angle_deg);
  o.set("fraction", r.fraction);
  o.set("closed", r.closed);
  o.set("fitError", r.fit_error);
  if (!r.strokes.empty()) {  // a group's result for some of its strokes only (grouping.hpp)
    val strokes = val::array();
    for (int i : r.strokes) strokes.call<void>("push", i);
    o.set("strokes", strokes);
  }
  // Views last: nothing may allocate on the wasm heap (and grow memory, detaching the
  // views) between their creation and the wrapper's .slice().
  o.set("points", val(emscripten::typed_memory_view(points_.size(), points_.data())));
  o.set("sigma", val(emscripten::typed_memory_view(sigma_.size(), sigma_.data())));
  return o;
}

val WasmModel::correct(const val& flat, bool y_down) {
  return guarded([&] { return to_js(gancnmp::correct(model(), stroke_from_js(flat), ShapeOptions{y_down})); });
}

// The auto-complete ghost is the network's own output: the page shows it cleaned (straight
// sides, sharp corners, smooth curves; clean_outline.hpp), as `gancnmp complete
// --clean-network-output` gives it. correct()'s decisive results are clean already.
namespace {
ShapeOptions ghost_options(bool y_down) {
  ShapeOptions o{y_down};
  o.clean_network_output = clean_outline;
  return o;
}
}  // namespace

val WasmModel::complete(const val& flat, bool y_down) {
  return guarded([&] { return to_js(gancnmp::complete(model(), stroke_from_js(flat), ghost_options(y_down))); });
}

val WasmModel::correct_group(const val& flat, const val& counts, bool y_down) {
  return guarded(
      [&] { return to_js(gancnmp::correct_group(model(), strokes_from_js(flat, counts), ShapeOptions{y_down})); });
}

val WasmModel::complete_group(const val& flat, const val& counts, bool y_down) {
  return guarded(
      [&] { return to_js(gancnmp::complete_group(model(), strokes_from_js(flat, counts), ghost_options(y_down))); });
}

val WasmModel::latent(const val& flat, bool y_down) {
  return guarded([&] {
    latent_ = gancnmp::latent(model(), stroke_from_js(flat), ShapeOptions{y_down});
    val o = val::object();
    o.set("latent", val(emscripten::typed_memory_view(latent_.size(), latent_.data())));
    return o;
  });
}

val WasmModel::vocabulary() const {
  return guarded([&] {
    const Vocabulary& v = model().vocabulary;
    val shapes = val::array();
    for (std::size_t i = 0; i < v.shapes.size(); ++i) {
      const ShapeSpec& s = v.shapes[i];
      val outline = val::array();
      const Polyline& first = s.outlines.front();  // validated: every shape has one
      for (std::size_t k = 0; k < first.size(); ++k) {
        val p = val::array();
        p.set(0, first[k].x);
        p.set(1, first[k].y);
        outline.set(k, p);
      }
      val o = val::object();
      o.set("name", s.name);
      o.set("closed", s.closed);
      o.set("outline", outline);
      o.set("symmetry", s.symmetry);
      o.set("turns", s.turns);
      o.set("taught", s.taught);
      shapes.set(i, o);
    }
    return shapes;
  });
}

// What correct() feeds the network: the stroke framed in its best pose, snapped (as
// correct() does before decoding; core/shape_ops.cpp, tools/measures.hpp decode_all).
val WasmModel::observations(const val& flat, bool y_down) {
  return guarded([&] {
    const Stroke stroke = stroke_from_js(flat);
    validate_stroke(stroke);
    const Model& m = model();
    const int M = m.config.timesteps;
    const StrokePoser poser(positions(stroke), y_down);
    const Pose best = poser.fit(m.vocabulary, m.targets, M).front();
    const Pose p = poser.snapped(best, m.vocabulary.shapes[best.shape], m.targets[best.shape][best.outline]);
    const std::vector<float> t = model_times(M);
    obs_.resize(3 * std::size_t(M));
    for (int j = 0; j < M; ++j) {
      obs_[3 * j] = t[j];  // the float times correct() uses
      obs_[3 * j + 1] = p.loop.points[j].x;
      obs_[3 * j + 2] = p.loop.points[j].y;
    }
    val o = val::object();
    o.set("shape", m.vocabulary.shapes[p.shape].name);
    o.set("turnDeg", p.turn_deg);
    o.set("obs", val(emscripten::typed_memory_view(obs_.size(), obs_.data())));
    return o;
  });
}

val WasmModel::teach(const std::string& name, const val& flat, const val& counts, const val& strokes_per_drawing,
                     double seed, double steps, const val& progress, bool y_down) {
  return guarded([&] {
    const Model& current = model();
    const std::vector<Stroke> strokes = strokes_from_js(flat, counts);
    const std::vector<int> per = emscripten::convertJSArrayToNumberVector<int>(strokes_per_drawing);
    std::vector<Drawing> drawings;
    std::size_t next = 0;
    for (int n : per) {
      if (n < 0 || next + static_cast<std::size_t>(n) > strokes.size())
        throw InputError("the drawings' stroke counts do not match the strokes");
      drawings.emplace_back(strokes.begin() + static_cast<long>(next), strokes.begin() + static_cast<long>(next + n));
      next += static_cast<std::size_t>(n);
    }
    if (next != strokes.size()) throw InputError("the drawings' stroke counts do not match the strokes");
    if (!(seed >= 0 && seed <= 9007199254740991.0) || seed != std::floor(seed))
      throw InputError("seed must be a whole number from 0 to 2^53 - 1");
    if (!(steps >= 0 && steps <= 1e6) || steps != std::floor(steps))
      throw InputError("steps must be a whole number from 0 to 1000000");
    TeachOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    o.steps = static_cast<long long>(steps);
    o.y_down = y_down;
    if (progress.typeOf().as<std::string>() == "function")
      o.progress = [&](const TeachProgress& p) {
        return progress(static_cast<double>(p.step), static_cast<double>(p.steps), p.losses.rec).as<bool>();
      };
    Model taught = gancnmp::teach(current, name, drawings, o);
    model_ = std::move(taught);
    const ShapeSpec& s = model_.vocabulary.shapes[model_.vocabulary.find(name)];
    val r = val::object();
    r.set("name", s.name);
    r.set("closed", s.closed);
    r.set("symmetry", s.symmetry);
    r.set("drawings", static_cast<int>(s.drawn.size()));
    return r;
  });
}

val WasmModel::forget(const std::string& name) {
  return guarded([&] {
    model_ = gancnmp::forget(model(), name);
    return val::null();
  });
}

val WasmModel::to_json() const {
  return guarded([&] {
    val r = val::object();
    r.set("json", model_to_json(model()));
    return r;
  });
}

val WasmModel::decode(const val& obs_flat) {
  return guarded([&] {
    const std::vector<double> v = doubles_from_js(obs_flat);
    if (v.empty() || v.size() % 3 != 0) throw InputError("observations must be (t, u, v) triples");
    const std::size_t n = v.size() / 3;
    if (n > kMaxStrokePoints) throw InputError("too many observations");
    std::vector<float> t(n);
    Polyline uv(n);
    for (std::size_t i = 0; i < n; ++i) {
      t[i] = static_cast<float>(v[3 * i]);
      uv[i] = {v[3 * i + 1], v[3 * i + 2]};
    }
    Polyline mu, sigma;
    gancnmp::decode_network(model(), t, uv, mu, sigma);
    points_.resize(2 * mu.size());
    sigma_.resize(2 * sigma.size());
    for (std::size_t j = 0; j < mu.size(); ++j) {
      points_[2 * j] = mu[j].x, points_[2 * j + 1] = mu[j].y;
      sigma_[2 * j] = sigma[j].x, sigma_[2 * j + 1] = sigma[j].y;
    }
    val o = val::object();
    o.set("mu", val(emscripten::typed_memory_view(points_.size(), points_.data())));
    o.set("sigma", val(emscripten::typed_memory_view(sigma_.size(), sigma_.data())));
    return o;
  });
}

val continues_group(const val& group_flat, const val& group_counts, const val& next_flat) {
  return guarded([&] {
    const bool v = gancnmp::continues_group(strokes_from_js(group_flat, group_counts), stroke_from_js(next_flat));
    val o = val::object();
    o.set("value", v);
    return o;
  });
}

val group_is_closed(const val& group_flat, const val& group_counts) {
  return guarded([&] {
    const bool v = gancnmp::group_is_closed(strokes_from_js(group_flat, group_counts));
    val o = val::object();
    o.set("value", v);
    return o;
  });
}

namespace {
// A line's path as the page gives it: two points, each a finite (x, y).
bool two_finite_ends(const Stroke& ends) {
  return ends.size() == 2 &&
         std::all_of(ends.begin(), ends.end(), [](const StrokePoint& p) { return std::isfinite(p.x) && std::isfinite(p.y); });
}
}  // namespace

val crossed_lines(const val& lines_flat, const val& lines_counts) {
  return guarded([&] {
    std::vector<DrawingShape> lines;
    const std::vector<Stroke> strokes = strokes_from_js(lines_flat, lines_counts);
    for (const Stroke& ends : strokes) {
      if (!two_finite_ends(ends))
        throw InputError("line " + std::to_string(lines.size()) + " must be its two ends, each a finite [x, y]");
      DrawingShape d;
      d.result = ShapeResult{};
      d.result->closed = false, d.result->confidence = 1, d.result->points = positions(ends);
      d.strokes = {static_cast<int>(lines.size())};
      lines.push_back(std::move(d));
    }
    leave_crossed_lines(lines, strokes, strokes.size());  // (the page's lines are its last ones)
    val crossed = val::array();
    for (const DrawingShape& d : lines) crossed.call<void>("push", d.result->confidence == 0);
    val o = val::object();
    o.set("value", crossed);
    return o;
  });
}

val line_on_drawings(const val& line_flat, const val& ends_flat, const val& drawn_flat, const val& drawn_counts) {
  return guarded([&] {
    const Stroke ends = stroke_from_js(ends_flat);
    if (!two_finite_ends(ends)) throw InputError("the line's path must be its two ends, each a finite [x, y]");
    std::vector<Stroke> strokes = {stroke_from_js(line_flat)};
    validate_stroke(strokes[0], "the line's stroke");
    for (Stroke& s : strokes_from_js(drawn_flat, drawn_counts)) {
      validate_stroke(s, ("drawn stroke " + std::to_string(strokes.size() - 1)).c_str());
      strokes.push_back(std::move(s));
    }
    // (the page's order says "soon": its points' times are each from its own stroke's start)
    for (Stroke& s : strokes)
      for (StrokePoint& p : s) p.t = NAN;
    std::vector<DrawingShape> shapes(strokes.size());  // the line, then the strokes left as drawn
    for (std::size_t i = 0; i < shapes.size(); ++i) shapes[i].strokes = {static_cast<int>(i)};
    shapes[0].result = ShapeResult{};
    shapes[0].result->closed = false, shapes[0].result->confidence = 1, shapes[0].result->points = positions(ends);
    leave_lines_on_drawings(shapes, strokes, strokes.size());
    val o = val::object();
    o.set("value", shapes[0].result->confidence == 0);
    return o;
  });
}

val load_profile(const val& utf8) {
  return guarded([&] {
    const std::string json_text = bytes_from_js(utf8);
    const double t0 = emscripten_get_now();
    // The JSON tree alone (model_from_json's first step), then freed: the rest of
    // modelFromJsonMs is reading the model out of it.
    auto tree = std::make_unique<JsonTree>(json_text, "model file");
    const double t1 = emscripten_get_now();
    tree.reset();
    const double t2 = emscripten_get_now();
    LoadedModel lm = model_from_json(json_text);
    const double t3 = emscripten_get_now();
    prepare(lm.model);
    const double t4 = emscripten_get_now();
    val o = val::object();
    o.set("entry", t0);
    o.set("jsonParseMs", t1 - t0);
    o.set("jsonFreeMs", t2 - t1);
    o.set("modelFromJsonMs", t3 - t2);
    o.set("prepareMs", t4 - t3);
    return o;
  });
}

val build_info() {
  val o = val::object();
  o.set("eigenSimd", std::string(Eigen::SimdInstructionSetsInUse()));
  o.set("eigenVersion", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                            std::to_string(EIGEN_MINOR_VERSION));
#if defined(__wasm_simd128__)
  o.set("wasmSimd", true);
#else
  o.set("wasmSimd", false);
#endif
#if defined(__cpp_exceptions)
  o.set("exceptions", true);
#else
  o.set("exceptions", false);
#endif
  o.set("emscripten", std::to_string(__EMSCRIPTEN_major__) + "." + std::to_string(__EMSCRIPTEN_minor__) + "." +
                          std::to_string(__EMSCRIPTEN_tiny__));
  o.set("modelFormatVersion", kModelFormatVersion);
  return o;
}

}  // namespace gancnmp::wasm
