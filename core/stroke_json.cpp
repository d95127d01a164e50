#include "stroke_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "errors.hpp"

namespace gancnmp {

using nlohmann::json;

namespace {

Stroke parse_points(const json& pts, const std::string& where) {
  if (!pts.is_array()) throw InputError(where + " must be an array of [x, y] or [x, y, t] points");
  if (pts.size() > kMaxStrokePoints)
    throw InputError(where + " has " + std::to_string(pts.size()) + " points; the limit is " +
                     std::to_string(kMaxStrokePoints));
  Stroke s;
  s.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const json& p = pts[i];
    if (!p.is_array() || p.size() < 2 || p.size() > 3)
      throw InputError(where + " point " + std::to_string(i) + " must be [x, y] or [x, y, t]");
    double v[3] = {0, 0, NAN};
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (p[k].is_null() && k == 2) continue;
      if (!p[k].is_number()) throw InputError(where + " point " + std::to_string(i) + " has a value that is not a number");
      v[k] = p[k].get<double>();
    }
    s.push_back({v[0], v[1], v[2]});
  }
  return s;
}

json pairs(const Polyline& line) {
  json a = json::array();
  for (const Point2& p : line) a.push_back({p.x, p.y});
  return a;
}

}  // namespace

StrokeRequest parse_stroke_request(const std::string& line) {
  if (line.size() > kMaxLineBytes)
    throw InputError("input line is " + std::to_string(line.size()) + " bytes; the limit is " +
                     std::to_string(kMaxLineBytes));
  const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError("input line is not valid JSON");
  if (!j.is_object()) throw InputError("input line must be a JSON object with \"points\" or \"strokes\"");
  StrokeRequest r;
  if (j.contains("points")) {
    r.strokes.push_back(parse_points(j["points"], "\"points\""));
  } else if (j.contains("strokes")) {
    const json& ss = j["strokes"];
    if (!ss.is_array()) throw InputError("\"strokes\" must be an array of strokes");
    // A whole drawing (for `gancnmp group`); one shape is limited to kMaxGroupStrokes later.
    if (ss.size() > 4 * kMaxGroupStrokes)
      throw InputError("\"strokes\" has " + std::to_string(ss.size()) + " strokes; the limit is " +
                       std::to_string(4 * kMaxGroupStrokes));
    for (std::size_t i = 0; i < ss.size(); ++i) r.strokes.push_back(parse_points(ss[i], "stroke " + std::to_string(i)));
    r.is_group = true;
  } else {
    throw InputError("input line needs \"points\" (one stroke) or \"strokes\" (a group)");
  }
  return r;
}

std::string result_to_json(const ShapeResult& r) {
  json j = {{"points", pairs(r.points)}, {"sigma", pairs(r.sigma)}, {"confidence", r.confidence},
            {"shape", r.shape},          {"angle_deg", r.angle_deg}, {"fraction", r.fraction}, {"fit_error", r.fit_error},
            {"closed", r.closed}};
  return j.dump();
}

std::string error_to_json(const std::string& message) { return json{{"error", message}}.dump(); }

}  // namespace gancnmp
