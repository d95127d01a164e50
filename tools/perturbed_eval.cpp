#include "perturbed_eval.hpp"

#include <cstdio>

namespace gancnmp::cli {

namespace {

constexpr int kCell = 14;  // "quickdraw 387"

std::string rate(const Tally& t) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100 * t.rate());
  return t.n ? buf : "-";
}

// Column i of a row: collection i's drawings, or (past the last) all of them; shapes named
// rightly or the others left as drawn.
Tally column(const RealTotals& t, std::size_t i, bool named) {
  const Stats& s = i < t.collections.size() ? (named ? t.collections[i].shapes : t.collections[i].left)
                                            : (named ? t.shapes : t.left);
  return s.all();
}

}  // namespace

std::vector<PerturbedRow> perturbed_eval(const Model& model, const std::vector<RealSet>& sets,
                                         const std::vector<Perturbation>& table, std::uint64_t seed,
                                         const ShapeOptions& options) {
  std::vector<PerturbedRow> rows;
  for (const Perturbation& p : table) {
    Rng rng(seed);
    std::vector<Stats> stats;
    for (const RealSet& set : sets) {
      Stats st;
      if (set.expect != Expect::outside)
        for (const Drawing& drawn : set.drawings) {
          const Drawing d = p.apply(drawn, rng);
          judge_drawing(set, d, product_result(model, d, options), st);
        }
      stats.push_back(st);
    }
    rows.push_back({p, real_totals(sets, stats)});
  }
  return rows;
}

std::string perturbed_table(const std::vector<PerturbedRow>& rows) {
  if (rows.empty()) return "";
  // The collections of the first row; every row has the same (the same sets).
  std::vector<std::string> names;
  for (const CollectionTotals& c : rows[0].totals.collections) names.push_back(c.collection);
  names.push_back("all");
  std::string out;
  char buf[160];  // the longest piece: the header's first line
  std::snprintf(buf, sizeof buf, "%-22s", "perturbation");
  out += buf;
  std::snprintf(buf, sizeof buf, " | %-*s | left as drawn\n", static_cast<int>((kCell + 1) * names.size() - 1),
                "named rightly");
  out += buf;
  std::snprintf(buf, sizeof buf, "%-22s", "");
  out += buf;
  for (bool named : {true, false}) {
    out += " |";
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string title = names[i] + " " + std::to_string(column(rows[0].totals, i, named).n);
      std::snprintf(buf, sizeof buf, " %*s", kCell, title.c_str());
      out += buf;
    }
  }
  out += "\n";
  for (const PerturbedRow& r : rows) {
    std::snprintf(buf, sizeof buf, "%-22s", r.perturbation.name);
    out += buf;
    for (bool named : {true, false}) {
      out += " |";
      for (std::size_t i = 0; i < names.size(); ++i) {
        std::snprintf(buf, sizeof buf, " %*s", kCell, rate(column(r.totals, i, named)).c_str());
        out += buf;
      }
    }
    out += "\n";
  }
  return out;
}

nlohmann::json perturbed_json(const std::vector<PerturbedRow>& rows) {
  nlohmann::json j = nlohmann::json::array();
  for (const PerturbedRow& r : rows) {
    nlohmann::json row{{"perturbation", r.perturbation.name}, {"what", r.perturbation.what}};
    for (const CollectionTotals& c : r.totals.collections) {
      row["named_rightly"][c.collection] = tally_json(c.shapes.all());
      row["left_as_drawn"][c.collection] = tally_json(c.left.all());
    }
    row["named_rightly"]["all"] = tally_json(r.totals.shapes.all());
    row["left_as_drawn"]["all"] = tally_json(r.totals.left.all());
    j.push_back(row);
  }
  return j;
}

}  // namespace gancnmp::cli
