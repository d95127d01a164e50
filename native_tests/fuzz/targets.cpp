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

// What every result handed to a user must satisfy. Closed shapes: M points (or the path of a
// clean drawn style, a star as a pentagram), the last one the first; open marks (lines,
// arrows): their clean path, at least two points.
void check_result(const ShapeResult& r, const Model& m, const char* op) {
  const std::string w(op);
  const int shape = m.vocabulary.find(r.shape);
  require(shape >= 0, w + ": a shape name the vocabulary does not hold");
  require(r.closed == m.vocabulary.shapes[shape].closed, w + ": closed does not match the shape's kind");
  if (r.closed) {
    // (complete() hands a stroke that looks like the start of an open mark to correct().)
    require(r.points.size() >= 4, w + ": fewer than 4 points");
    require(r.points.front().x == r.points.back().x && r.points.front().y == r.points.back().y, w + ": not closed");
  } else {
    require(r.points.size() >= 2, w + ": an open mark of fewer than 2 points");
  }
  require(r.sigma.size() == r.points.size(), w + ": sigma and points differ in size");
  for (const Point2& p : r.points) require(finite(p), w + ": non-finite point");
  for (const Point2& s : r.sigma) require(finite(s) && s.x >= 0 && s.y >= 0, w + ": non-finite or negative sigma");
  require(std::isfinite(r.confidence) && r.confidence >= 0 && r.confidence <= 1, w + ": confidence not in [0, 1]");
  require(std::isfinite(r.angle_deg) && r.angle_deg > -180 && r.angle_deg <= 180, w + ": angle_deg not in (-180, 180]");
  require(std::isfinite(r.fraction) && r.fraction >= 0 && r.fraction <= 1, w + ": fraction not in [0, 1]");
  require(!std::isnan(r.fit_error) && r.fit_error >= 0, w + ": fit_error NaN or negative");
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
  // What loads is a valid vocabulary with a template per outline.
  try {
    validate_vocabulary(m.vocabulary);
  } catch (const Error& e) {
    require(false, std::string("a model loaded with an invalid vocabulary: ") + e.what());
  }
  require(m.templates.size() == m.vocabulary.shapes.size(), "a template list per shape");
  for (std::size_t s = 0; s < m.templates.size(); ++s) {
    require(m.templates[s].size() == m.vocabulary.shapes[s].outlines.size(), "a template per outline");
    for (const Polyline& tpl : m.templates[s]) {
      require(tpl.size() == static_cast<std::size_t>(m.config.timesteps), "templates of M points");
      for (const Point2& p : tpl) require(finite(p), "a non-finite template");
    }
  }
  // A model that loads must be usable: a circle and a line give a result or a clear error.
  Stroke circle, line;
  for (int i = 0; i <= 40; ++i) circle.push_back({50 + 40 * std::sin(i * 0.157), 50 - 40 * std::cos(i * 0.157), NAN});
  for (int i = 0; i <= 20; ++i) line.push_back({10.0 + 5 * i, 20.0 - 2 * i, NAN});
  refusal_ok([&] { check_result(correct(m, circle), m, "correct (loaded model)"); });
  refusal_ok([&] { check_result(correct(m, line), m, "correct a line (loaded model)"); });
  circle.resize(28);
  refusal_ok([&] { check_result(complete(m, circle), m, "complete (loaded model)"); });
  // And it writes back to a file that loads again, the same.
  refusal_ok([&] {
    const std::string text = model_to_json(m, loaded.checkpoint ? &*loaded.checkpoint : nullptr);
    const LoadedModel again = model_from_json(text);
    require(again.model.cnmp.params == m.cnmp.params, "round trip changed the weights");
    require(again.model.vocabulary.names() == m.vocabulary.names(), "round trip changed the vocabulary");
    require(model_to_json(again.model, again.checkpoint ? &*again.checkpoint : nullptr) == text,
            "a second round trip changed the file");
  });
}

Target target_by_name(const std::string& name) {
  if (name == "stroke_json") return &stroke_json;
  if (name == "stroke_floats") return &stroke_floats;
  if (name == "model_file") return &model_file;
  return nullptr;
}

}  // namespace gancnmp::fuzz
