// The real drawings under device-like perturbations (perturbations.hpp), judged as realeval
// judges them as drawn (real_measures.hpp judge_drawing): for each perturbation, each
// collection's shapes named rightly and its drawings left as drawn. `gancnmp realeval
// --perturb` prints the table; its "none" row is realeval's own figures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "perturbations.hpp"
#include "real_measures.hpp"

namespace gancnmp::cli {

struct PerturbedRow {
  Perturbation perturbation;  // a copy: three pointers to static data
  RealTotals totals;  // named rightly and left as drawn only: no turned or clean measures
};

// Every drawing of every set (but those outside the vocabulary, which count in no total) under
// each perturbation, corrected with `options`. Each perturbation draws from Rng(seed) afresh:
// a row does not depend on which rows come before it, and jitter 2% is jitter 1%'s noise doubled.
std::vector<PerturbedRow> perturbed_eval(const Model& model, const std::vector<RealSet>& sets,
                                         const std::vector<Perturbation>& table, std::uint64_t seed,
                                         const ShapeOptions& options = {});

// One line a perturbation: named rightly and left as drawn per collection and over all.
std::string perturbed_table(const std::vector<PerturbedRow>& rows);
// The same numbers: [{"perturbation", "what", "named_rightly": {collection: {n, rate}, "all"},
// "left_as_drawn": {...}}, ...].
nlohmann::json perturbed_json(const std::vector<PerturbedRow>& rows);

}  // namespace gancnmp::cli
