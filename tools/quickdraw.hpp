// Reads Quick, Draw! raw NDJSON files (one drawing per line: "drawing": [[xs, ys, ts], ...]).
// Used for evaluation and figures only: the shipped models never see these drawings.
#pragma once

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry.hpp"

namespace gancnmp::cli {

using Drawing = std::vector<Stroke>;

// Lines that are not drawings are skipped; a missing file gives no drawings.
inline std::vector<Drawing> read_quickdraw(const std::string& path) {
  std::ifstream in(path);
  std::vector<Drawing> drawings;
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("drawing") || !j["drawing"].is_array()) continue;
    Drawing d;
    bool ok = true;
    for (const auto& s : j["drawing"]) {
      if (!s.is_array() || s.size() < 2 || !s[0].is_array() || !s[1].is_array() || s[0].size() != s[1].size()) {
        ok = false;
        break;
      }
      Stroke st;
      for (std::size_t i = 0; i < s[0].size(); ++i) {
        const bool has_t = s.size() > 2 && s[2].is_array() && i < s[2].size() && s[2][i].is_number();
        st.push_back({s[0][i].get<double>(), s[1][i].get<double>(), has_t ? s[2][i].get<double>() : NAN});
      }
      d.push_back(st);
    }
    if (ok && !d.empty()) drawings.push_back(d);
  }
  return drawings;
}

}  // namespace gancnmp::cli
