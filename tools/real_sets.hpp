// The real drawings the product is measured on, by label, with what it should do with each:
// Quick, Draw! files and the unistroke gestures of six people. Read in place for evaluation
// only: the shipped models never see them, and they are never copied into the repository.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quickdraw.hpp"

namespace gancnmp::cli {

enum class Expect {
  shape,        // should become the shape `RealSet::shape`
  leave_alone,  // not a shape of the product: should stay as drawn (low confidence)
  outside,      // a shape outside the vocabulary: reported on its own, in neither total
};

struct RealSet {
  std::string collection;  // "quickdraw" or "unistroke"
  std::string label;       // as in the data
  Expect expect = Expect::shape;
  std::string shape;  // Expect::shape: the name the result should have
  std::vector<Drawing> drawings;
  std::vector<std::string> subjects;  // unistroke: who drew each drawing ("user01"...); Quick, Draw!: none
};

namespace real_sets_detail {

struct Spec {
  const char* label;
  Expect expect;
  const char* shape;
};
constexpr Expect S = Expect::shape, L = Expect::leave_alone, O = Expect::outside;

// Every label of each collection: a label in the data that is not listed is an error, not a
// silent skip.
const std::vector<Spec> kQuickdraw = {{"circle", S, "circle"},   {"square", S, "square"},   {"triangle", S, "triangle"},
                                      {"diamond", S, "diamond"}, {"hexagon", S, "hexagon"}, {"star", S, "star"},
                                      {"line", S, "line"},       {"zigzag", L, ""},         {"octagon", O, ""}};
const std::vector<Spec> kUnistroke = {{"arrow", S, "arrow"},
                                      {"circle", S, "circle"},
                                      {"rectangle", S, "square"},
                                      {"star", S, "star"},
                                      {"triangle", S, "triangle"},
                                      {"caret", L, ""},
                                      {"check", L, ""},
                                      {"delete_mark", L, ""},
                                      {"left_curly_brace", L, ""},
                                      {"right_curly_brace", L, ""},
                                      {"left_sq_bracket", L, ""},
                                      {"right_sq_bracket", L, ""},
                                      {"pigtail", L, ""},
                                      {"v", L, ""},
                                      {"x", L, ""},
                                      {"zigzag", L, ""}};

inline RealSet make_set(const char* collection, const Spec& s) { return {collection, s.label, s.expect, s.shape, {}, {}}; }

}  // namespace real_sets_detail

// Quick, Draw! DIR/<label>.ndjson for each label; the unistroke file holds one stroke a line,
// {"label", "subject", "points": [[x, y, t_ms], ...]} (y down). Throws std::runtime_error for
// a missing or empty file, a line that is not a stroke, or an unknown label (or file).
inline std::vector<RealSet> read_real_sets(const std::string& quickdraw_dir, const std::string& unistroke_file) {
  using namespace real_sets_detail;
  std::vector<RealSet> sets;
  std::error_code ec;
  for (const auto& f : std::filesystem::directory_iterator(quickdraw_dir, ec)) {
    const std::string label = f.path().stem().string();
    if (f.path().extension() == ".ndjson" &&
        std::none_of(kQuickdraw.begin(), kQuickdraw.end(), [&](const Spec& s) { return label == s.label; }))
      throw std::runtime_error(f.path().string() + ": unknown label '" + label + "'");
  }
  for (const Spec& s : kQuickdraw) {
    const std::string path = quickdraw_dir + "/" + s.label + ".ndjson";
    sets.push_back(make_set("quickdraw", s));
    sets.back().drawings = read_quickdraw(path);
    if (sets.back().drawings.empty()) throw std::runtime_error("no Quick, Draw! drawings in " + path);
  }
  const std::size_t first = sets.size();
  for (const Spec& s : kUnistroke) sets.push_back(make_set("unistroke", s));
  std::ifstream in(unistroke_file);
  if (!in) throw std::runtime_error("cannot read " + unistroke_file);
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = unistroke_file + ":" + std::to_string(no);
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("label") || !j["label"].is_string() ||
        !j.contains("points") || !j["points"].is_array())
      throw std::runtime_error(where + ": not a {\"label\", \"points\"} stroke");
    Stroke st;
    for (const auto& p : j["points"]) {
      if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
        throw std::runtime_error(where + ": a point is not [x, y, t]");
      st.push_back(
          {p[0].get<double>(), p[1].get<double>(), p.size() > 2 && p[2].is_number() ? p[2].get<double>() : NAN});
    }
    const std::string label = j["label"];
    auto it = sets.begin() + static_cast<long>(first);
    while (it != sets.end() && it->label != label) ++it;
    if (it == sets.end()) throw std::runtime_error(where + ": unknown label '" + label + "'");
    it->drawings.push_back({st});
    it->subjects.push_back(j.contains("subject") && j["subject"].is_string() ? j["subject"].get<std::string>() : "");
  }
  for (auto it = sets.begin() + static_cast<long>(first); it != sets.end(); ++it)
    if (it->drawings.empty()) throw std::runtime_error("no '" + it->label + "' gestures in " + unistroke_file);
  return sets;
}

}  // namespace gancnmp::cli
