#include "targets.hpp"

#include <cmath>
#include <cstring>
#include <vector>

#include "gancnmp.hpp"

namespace gancnmp::fuzz {

namespace {

// The model of the entry-point fuzzers: untrained (one snapshot of a tiny Trainer), built
// once. Its weights are random, which is fine: the fuzzers look for crashes, not shapes.
const Model& model() {
  static const Model m = untrained_model();
  return m;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw FuzzFailure("fuzz invariant broken: " + what);
}

bool finite(Point2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// What every result handed to a user must satisfy.
void check_result(const ShapeResult& r, const Model& m, const char* op) {
  const std::string w(op);
  require(r.points.size() == static_cast<std::size_t>(m.config.timesteps), w + ": wrong number of points");
  require(r.sigma.size() == r.points.size(), w + ": sigma and points differ in size");
  for (const Point2& p : r.points) require(finite(p), w + ": non-finite point");
  for (const Point2& s : r.sigma) require(finite(s) && s.x >= 0 && s.y >= 0, w + ": non-finite or negative sigma");
  require(std::isfinite(r.confidence) && r.confidence >= 0 && r.confidence <= 1, w + ": confidence not in [0, 1]");
  require(std::isfinite(r.fraction) && r.fraction >= 0 && r.fraction <= 1, w + ": fraction not in [0, 1]");
  require(!std::isnan(r.fit_error) && r.fit_error >= 0, w + ": fit_error NaN or negative");
  require(!r.shape.empty(), w + ": no shape name");
  (void)result_to_json(r);
}

// Runs op; a gancnmp::Error is a clear refusal and fine.
template <class F> void refusal_ok(F&& op) {
  try {
    op();
  } catch (const Error&) {
  }
}

void use_stroke(const Stroke& s, bool y_down) {
  const Model& m = model();
  const ShapeOptions o{y_down};
  refusal_ok([&] { check_result(correct(m, s, o), m, "correct"); });
  refusal_ok([&] { check_result(complete(m, s, o), m, "complete"); });
  refusal_ok([&] {
    const std::vector<float> r = latent(m, s, o);
    require(r.size() == static_cast<std::size_t>(m.config.cnmp.hidden), "latent: wrong size");
    for (float x : r) require(std::isfinite(x), "latent: non-finite value");
  });
}

void use_group(const std::vector<Stroke>& strokes, bool y_down) {
  const Model& m = model();
  const ShapeOptions o{y_down};
  refusal_ok([&] { check_result(correct_group(m, strokes, o), m, "correct_group"); });
  refusal_ok([&] { check_result(complete_group(m, strokes, o), m, "complete_group"); });
  refusal_ok([&] {
    const std::vector<std::vector<int>> groups = group_strokes(strokes);
    std::vector<bool> seen(strokes.size(), false);
    for (const auto& g : groups) {
      require(!g.empty(), "group_strokes: an empty group");
      for (int i : g) {
        require(i >= 0 && static_cast<std::size_t>(i) < strokes.size() && !seen[i], "group_strokes: bad index");
        seen[i] = true;
      }
    }
    for (bool b : seen) require(b, "group_strokes: a stroke in no group");
  });
  if (strokes.size() >= 2) {
    const std::vector<Stroke> head(strokes.begin(), strokes.end() - 1);
    refusal_ok([&] { (void)continues_group(head, strokes.back()); });
    refusal_ok([&] { (void)group_is_closed(head); });
  }
}

}  // namespace

void stroke_json(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  StrokeRequest req;
  try {
    req = parse_stroke_request(line);
  } catch (const Error&) {
    return;
  }
  require(!req.strokes.empty() || req.is_group, "parse: a single-stroke request without a stroke");
  if (req.is_group) use_group(req.strokes, true);
  else use_stroke(req.strokes.at(0), true);
}

void stroke_floats(const std::uint8_t* data, std::size_t size) {
  // byte 0: bit 0 y_down, bit 1 integer coordinates (else raw doubles), bits 2-4 strokes - 1
  // byte 1: integer mode: values are int16 * 10^(byte % 24 - 16); int16 -32768 as t is NaN
  if (size < 2) return;
  const bool y_down = data[0] & 1, ints = data[0] & 2;
  const int n_strokes = 1 + ((data[0] >> 2) & 7);
  const double scale = std::pow(10.0, data[1] % 24 - 16);
  data += 2, size -= 2;
  Stroke s;
  if (ints) {
    for (std::size_t i = 0; i + 6 <= size; i += 6) {
      std::int16_t v[3];
      std::memcpy(v, data + i, sizeof v);
      s.push_back({v[0] * scale, v[1] * scale, v[2] == INT16_MIN ? NAN : double(v[2])});
    }
  } else {
    for (std::size_t i = 0; i + 24 <= size; i += 24) {
      double v[3];
      std::memcpy(v, data + i, sizeof v);
      s.push_back({v[0], v[1], v[2]});
    }
  }
  use_stroke(s, y_down);
  if (n_strokes > 1) {  // the same points cut into n_strokes strokes (some may be empty)
    std::vector<Stroke> group(n_strokes);
    for (std::size_t i = 0; i < s.size(); ++i) group[i * n_strokes / s.size()].push_back(s[i]);
    use_group(group, y_down);
  }
}

void model_file(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  LoadedModel loaded;
  try {
    loaded = model_from_json(text);
  } catch (const Error&) {
    return;
  }
  const Model& m = loaded.model;
  for (const auto& tpl : m.templates) require(tpl.size() == static_cast<std::size_t>(m.config.timesteps), "templates");
  // A model that loads must be usable: a circle gives a result or a clear error.
  Stroke circle;
  for (int i = 0; i <= 40; ++i) circle.push_back({50 + 40 * std::sin(i * 0.157), 50 - 40 * std::cos(i * 0.157), NAN});
  refusal_ok([&] { check_result(correct(m, circle), m, "correct (loaded model)"); });
  circle.resize(28);
  refusal_ok([&] { check_result(complete(m, circle), m, "complete (loaded model)"); });
  // And it writes back to a file that loads again.
  refusal_ok([&] {
    const LoadedModel again = model_from_json(model_to_json(m, loaded.checkpoint ? &*loaded.checkpoint : nullptr));
    require(again.model.cnmp.params == m.cnmp.params, "round trip changed the weights");
  });
}

Target target_by_name(const std::string& name) {
  if (name == "stroke_json") return &stroke_json;
  if (name == "stroke_floats") return &stroke_floats;
  if (name == "model_file") return &model_file;
  return nullptr;
}

}  // namespace gancnmp::fuzz
