#include "stroke_json.hpp"

#include <cmath>

#include "errors.hpp"
#include "json_reader.hpp"
#include "json_writer.hpp"

namespace gancnmp {

namespace {

using Kind = JsonReader::Kind;

// A problem with the content of a line is returned (not thrown) and the rest of the value read
// as plain JSON: a line that is not JSON at all is reported as such, wherever the first
// problem of its content lies. Messages are only built for a problem, never per point.

std::string point_problem(const std::string& where, std::size_t i, const char* what) {
  return where + " point " + std::to_string(i) + what;
}

std::string read_point(JsonReader& in, const std::string& where, std::size_t i, Stroke& s) {
  if (in.peek() != Kind::array) {
    in.skip_value();
    return point_problem(where, i, " must be [x, y] or [x, y, t]");
  }
  in.begin_array();
  double v[3] = {0, 0, NAN};  // a missing or null t is unknown
  int n = 0;
  bool not_number = false;
  while (in.next_in_array()) {
    const int k = n++;
    const Kind kind = k < 3 ? in.peek() : Kind::null;
    if (k < 3 && kind == Kind::number) {
      v[k] = in.read_number();
    } else {
      if (k < 3 && !(k == 2 && kind == Kind::null)) not_number = true;
      in.skip_value();
    }
  }
  if (n < 2 || n > 3) return point_problem(where, i, " must be [x, y] or [x, y, t]");
  if (not_number) return point_problem(where, i, " has a value that is not a number");
  s.push_back({v[0], v[1], v[2]});
  return {};
}

std::string read_points(JsonReader& in, const std::string& where, Stroke& s) {
  s.clear();
  if (in.peek() != Kind::array) {
    in.skip_value();
    return where + " must be an array of [x, y] or [x, y, t] points";
  }
  in.begin_array();
  std::string problem;
  std::size_t count = 0;
  while (in.next_in_array()) {
    const std::size_t i = count++;
    if (!problem.empty() || count > kMaxStrokePoints) in.skip_value();  // counted, not kept
    else problem = read_point(in, where, i, s);
  }
  if (count > kMaxStrokePoints)
    return where + " has " + std::to_string(count) + " points; the limit is " + std::to_string(kMaxStrokePoints);
  return problem;
}

// A whole drawing (for `gancnmp group`); one shape is limited to kMaxGroupStrokes later.
constexpr std::size_t kMaxRequestStrokes = 4 * kMaxGroupStrokes;

std::string read_strokes(JsonReader& in, std::vector<Stroke>& strokes) {
  strokes.clear();
  if (in.peek() != Kind::array) {
    in.skip_value();
    return "\"strokes\" must be an array of strokes";
  }
  in.begin_array();
  std::string problem;
  std::size_t count = 0;
  while (in.next_in_array()) {
    const std::size_t i = count++;
    if (!problem.empty() || count > kMaxRequestStrokes) {
      in.skip_value();
      continue;
    }
    strokes.emplace_back();
    problem = read_points(in, "stroke " + std::to_string(i), strokes.back());
  }
  if (count > kMaxRequestStrokes)
    return "\"strokes\" has " + std::to_string(count) + " strokes; the limit is " + std::to_string(kMaxRequestStrokes);
  return problem;
}

void append_pairs(std::string& out, const Polyline& line) {
  out += '[';
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i) out += ',';
    out += '[';
    append_json_number(out, line[i].x);
    out += ',';
    append_json_number(out, line[i].y);
    out += ']';
  }
  out += ']';
}

}  // namespace

StrokeRequest parse_stroke_request(const std::string& line) {
  if (line.size() > kMaxLineBytes)
    throw InputError("input line is " + std::to_string(line.size()) + " bytes; the limit is " +
                     std::to_string(kMaxLineBytes));
  JsonReader in(line);
  if (in.peek() != Kind::object) {
    in.skip_value();
    in.expect_end();
    throw InputError("input line must be a JSON object with \"points\" or \"strokes\"");
  }
  StrokeRequest r;
  Stroke points;
  bool has_points = false, has_strokes = false;
  std::string key, points_problem, strokes_problem;
  in.begin_object();
  while (in.next_in_object(key)) {  // a repeated key: the last one counts, as in nlohmann-json
    if (key == "points") {
      has_points = true;
      points_problem = read_points(in, "\"points\"", points);
    } else if (key == "strokes") {
      has_strokes = true;
      strokes_problem = read_strokes(in, r.strokes);
    } else {
      in.skip_value();
    }
  }
  in.expect_end();
  if (has_points) {  // "points" wins over "strokes"
    if (!points_problem.empty()) throw InputError(points_problem);
    r.strokes.assign(1, std::move(points));
  } else if (has_strokes) {
    if (!strokes_problem.empty()) throw InputError(strokes_problem);
    r.is_group = true;
  } else {
    throw InputError("input line needs \"points\" (one stroke) or \"strokes\" (a group)");
  }
  return r;
}

std::string result_to_json(const ShapeResult& r) {
  // Keys in the order nlohmann-json wrote them (sorted), so the lines read as before.
  std::string out;
  out.reserve(64 + 40 * (r.points.size() + r.sigma.size()));
  const auto number = [&](const char* key, double v) {
    out += key;
    append_json_number(out, v);
  };
  number("{\"angle_deg\":", r.angle_deg);
  out += ",\"closed\":";
  out += r.closed ? "true" : "false";
  number(",\"confidence\":", r.confidence);
  number(",\"fit_error\":", r.fit_error);
  number(",\"fraction\":", r.fraction);
  out += ",\"points\":";
  append_pairs(out, r.points);
  out += ",\"shape\":";
  append_json_string(out, r.shape);
  out += ",\"sigma\":";
  append_pairs(out, r.sigma);
  if (!r.strokes.empty()) {  // a group's result for some of its strokes only (grouping.hpp)
    out += ",\"strokes\":[";
    for (std::size_t i = 0; i < r.strokes.size(); ++i) out += (i ? "," : "") + std::to_string(r.strokes[i]);
    out += ']';
  }
  out += '}';
  return out;
}

std::string error_to_json(const std::string& message) {
  std::string out = "{\"error\":";
  append_json_string(out, message);
  out += '}';
  return out;
}

}  // namespace gancnmp
