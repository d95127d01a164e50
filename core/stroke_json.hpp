// The JSON Lines stroke format of the command-line tools (one request per line):
//   {"points": [[x, y, t_ms], ...]}          one stroke (t optional)
//   {"strokes": [[[x, y, t_ms], ...], ...]}  a group of strokes (t from the group's first point)
// and the answer line  {"points": [[x, y], ...], "sigma": [[sx, sy], ...], "confidence": c, ...}.
#pragma once

#include <string>
#include <vector>

#include "geometry.hpp"
#include "shape_ops.hpp"

namespace gancnmp {

constexpr std::size_t kMaxLineBytes = 16u << 20;  // longest accepted input line

struct StrokeRequest {
  std::vector<Stroke> strokes;  // one stroke for {"points": ...}
  bool is_group = false;        // it came as {"strokes": ...}
};

// Throws InputError naming what is wrong with the line.
StrokeRequest parse_stroke_request(const std::string& line);

std::string result_to_json(const ShapeResult& r);
std::string error_to_json(const std::string& message);

}  // namespace gancnmp
