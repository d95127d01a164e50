// gancnmp report: the measure files of `gancnmp measure` (one per model) and the training logs
// -> Markdown tables and SVG figures for docs/results. Seeds of one variant (label) are pooled
// as mean +- sample standard deviation. Shapes are the models' vocabularies, by name (from the
// measure files): a shape a model does not know shows as "–" in its columns.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "atomic_file.hpp"
#include "commands.hpp"
#include "measures.hpp"

namespace gancnmp::cli {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const char* kHelp =
    "usage: gancnmp report --dir DIR --out DIR\n"
    "  reads DIR/*.measure.json (from gancnmp measure) and DIR/*.csv (training logs) and writes\n"
    "  Markdown tables into the output directory:\n"
    "    gan_vs_cnmp.md     every measure, GAN-CNMP against CNMP over seeds, and per shape\n"
    "    real_drawings.md   the product's bars on real drawings (as gancnmp realeval): per shape named\n"
    "                       rightly on Quick, Draw! and on the unistroke gestures, left alone per gesture,\n"
    "                       shapes turned by a random angle\n"
    "    real_classes.md    real drawings per shape: model-free class, closer than the stroke, confusion\n"
    "                       matrices, rejection thresholds\n"
    "    ablations.md       observations at inference, no canonical start point, training variants\n"
    "  and SVG figures: loss_curves, gan_vs_cnmp, observations, complete, latent_pca, and before_after\n"
    "  (examples of every shape of the vocabulary, real where a collection has the shape, else generated:\n"
    "  the shipped models when measured, else seed 1 of gan and cnmp)\n"
    "  report --browser FILE.json: summary of the wasm/ browser benchmark, Markdown on stdout\n";

const char* kGan = "#1f5fd1";
const char* kCnmp = "#e08a1e";
// One colour per shape of the vocabulary, in its order (repeating after ten).
const char* kShapeColour[10] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b",
                                "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#ff7f0e"};

struct Variant {
  std::vector<json> runs;  // one per seed
};

// Values of one measure over the seeds of a variant (NaN/missing skipped).
std::vector<double> values(const Variant& v, const std::string& pointer) {
  std::vector<double> out;
  for (const json& j : v.runs) {
    const json::json_pointer p(pointer);
    if (j.contains(p) && j.at(p).is_number()) out.push_back(j.at(p).get<double>());
  }
  return out;
}

std::string pm(const std::vector<double>& v, double scale, int decimals) {
  if (v.empty()) return "–";
  char buf[64];
  if (v.size() == 1) std::snprintf(buf, sizeof buf, "%.*f", decimals, mean(v) * scale);
  else std::snprintf(buf, sizeof buf, "%.*f ± %.*f", decimals, mean(v) * scale, decimals, stddev(v) * scale);
  return buf;
}
// A count that is the same for every seed (the data's size): its value, else "–".
std::string count_of(const Variant& v, const std::string& pointer) {
  const auto n = values(v, pointer);
  return n.empty() ? "–" : fmt(n[0], 6);
}

struct MeasureRow {
  std::string section, name, pointer;
  bool higher_better;
  double scale;
  int decimals;
};

// The data sets measured like one another: name, JSON pointer, short name for figures.
struct DataSet {
  std::string name, pointer, figure;
};
const std::vector<DataSet>& data_sets() {
  static const std::vector<DataSet> sets = {
      {"clean outlines of the vocabulary, 10 sizes", "/sets/outlines_clean", "outlines|clean"},
      {"clean outlines with 4% noise", "/sets/outlines_noisy", "outlines|noisy"},
      {"human-like, roughness 0.5", "/sets/human_r0.5", "human|r=0.5"},
      {"human-like, roughness 1", "/sets/human_r1", "human|r=1"},
      {"human-like, roughness 2", "/sets/human_r2", "human|r=2"},
      {"Quick, Draw! single strokes", "/quickdraw/single", "Q,D!|single"},
      {"Quick, Draw! multi-stroke drawings", "/quickdraw/grouped", "Q,D!|groups"},
      {"unistroke gestures", "/unistroke/single", "unistroke|single"}};
  return sets;
}

std::vector<MeasureRow> comparison_rows() {
  std::vector<MeasureRow> rows;
  for (const DataSet& d : data_sets()) {
    const std::string& p = d.pointer;
    rows.push_back({d.name, "class accuracy: model-free class of the output (%)", p + "/accuracy", true, 100, 1});
    rows.push_back({d.name, "named rightly: the result's name (%)", p + "/named", true, 100, 1});
    rows.push_back({d.name, "shape error, median (% of size)", p + "/err_out_median", false, 100, 2});
    rows.push_back({d.name, "closer to the ideal than the raw stroke (%)", p + "/improved", true, 100, 1});
    rows.push_back({d.name, "extra turning, median (deg)", p + "/extra_turn_out_median", false, 1, 0});
    rows.push_back({d.name, "closure gap of closed shapes, median (% of size)", p + "/gap_out_median", false, 100, 2});
  }
  for (const char* k : {"5", "10", "25"})
    rows.push_back({"consistency (human-like, roughness 1)", std::string("spread over random ") + k + "-point subsets (% of size)",
                    std::string("/consistency/subset_spread/") + k, false, 100, 2});
  rows.push_back({"consistency (human-like, roughness 1)", "spread over 4 start points x 2 directions, closed shapes (% of size)",
                  "/consistency/start_dir_mean", false, 100, 3});
  for (const char* set : {"human_r1", "quickdraw"})
    for (const char* f : {"0.3", "0.5", "0.7"}) {
      const std::string sec = std::string("auto-complete of closed shapes, ") +
                              (std::string(set) == "quickdraw" ? "Quick, Draw!" : "human-like r=1");
      const std::string from = std::to_string(int(std::stod(f) * 100 + 0.5));
      rows.push_back({sec, "class accuracy from first " + from + "% (%)", std::string("/complete/") + set + "/" + f + "/accuracy",
                      true, 100, 1});
      rows.push_back({sec, "named rightly from first " + from + "% (%)", std::string("/complete/") + set + "/" + f + "/named",
                      true, 100, 1});
      rows.push_back({sec, "shape error from first " + from + "% (% of size)",
                      std::string("/complete/") + set + "/" + f + "/err_median", false, 100, 2});
    }
  rows.push_back({"latent space", "nearest-centroid accuracy, held-out human-like (%)", "/latent/nearest_centroid_human", true, 100, 1});
  rows.push_back({"latent space", "nearest-centroid accuracy, Quick, Draw! (%)", "/latent/nearest_centroid_quickdraw", true, 100, 1});
  rows.push_back({"latent space", "nearest-centroid accuracy, unistroke (%)", "/latent/nearest_centroid_unistroke", true, 100, 1});
  rows.push_back({"latent space", "silhouette, held-out human-like", "/latent/silhouette_human", true, 1, 3});
  rows.push_back({"latent space", "silhouette, Quick, Draw!", "/latent/silhouette_quickdraw", true, 1, 3});
  rows.push_back({"latent space", "silhouette, unistroke", "/latent/silhouette_unistroke", true, 1, 3});
  const std::string bars = "real drawings: the product's bars (as gancnmp realeval)";
  rows.push_back({bars, "Quick, Draw! shapes named rightly (%)", "/real/totals/quickdraw/shapes/all/rate", true, 100, 1});
  rows.push_back({bars, "unistroke shapes named rightly (%)", "/real/totals/unistroke/shapes/all/rate", true, 100, 1});
  rows.push_back({bars, "Quick, Draw! drawings left alone (%)", "/real/totals/quickdraw/leave_alone/all/rate", true, 100, 1});
  rows.push_back({bars, "unistroke gestures left alone (%)", "/real/totals/unistroke/leave_alone/all/rate", true, 100, 1});
  rows.push_back({bars, "turned shapes: right name (%)", "/real/overall/shapes/turned/right_class", true, 100, 1});
  rows.push_back({bars, "turned shapes: closer to the true shape than the stroke (%)", "/real/overall/shapes/turned/closer", true,
                  100, 1});
  const std::string rej = "rejection (real drawings to leave alone)";
  rows.push_back({rej, "left alone, threshold keeping 95% of the shapes' single strokes (%)",
                  "/rejection/nonshapes_rejected_keep95", true, 100, 1});
  rows.push_back({rej, "left alone at confidence 0.5 (%)", "/rejection/nonshapes_rejected_at_0.5", true, 100, 1});
  rows.push_back({rej, "shapes' single strokes kept at confidence 0.5 (%)", "/rejection/shapes_kept_at_0.5", true, 100, 1});
  return rows;
}

// "GAN-CNMP" / "CNMP" when the means differ by more than the two spreads together, else "tie".
std::string verdict(const std::vector<double>& g, const std::vector<double>& c, bool higher_better) {
  if (g.empty() || c.empty()) return "–";
  const double d = mean(g) - mean(c), noise = stddev(g) + stddev(c);
  if (std::fabs(d) <= std::max(noise, 1e-12 * std::fabs(mean(c)))) return "no clear difference";
  return (d > 0) == higher_better ? "**GAN-CNMP**" : "**CNMP**";
}

struct Csv {
  std::vector<double> step, rec, d, g;
};
Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f;
    std::vector<double> v;
    while (std::getline(ss, f, ',')) v.push_back(std::atof(f.c_str()));
    if (v.size() < 4) continue;
    c.step.push_back(v[0]), c.rec.push_back(v[1]), c.d.push_back(v[2]), c.g.push_back(v[3]);
  }
  return c;
}

void range_of(const std::vector<double>& v, double& lo, double& hi) {
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
}

// The shapes of a run's vocabulary, in order.
std::vector<std::string> vocabulary_of(const json& run) {
  std::vector<std::string> names;
  if (run.contains("vocabulary"))
    for (const json& s : run["vocabulary"]) names.push_back(s["name"].get<std::string>());
  return names;
}

// A variant shown in the tables of the product on real drawings, with its name there.
struct Shown {
  std::string title;
  const Variant* v;
};

// One label of a real collection, as measured (from any run that has it).
struct RealLabel {
  std::string label, expect, shape;
  std::string title() const { return shape.empty() || shape == label ? label : label + " (" + shape + ")"; }
};
// The labels of a collection, shapes in the order of `shapes` (then by name), the others by name.
std::vector<RealLabel> real_labels(const std::map<std::string, Variant>& variants, const std::string& collection,
                                   const std::vector<std::string>& shapes) {
  std::map<std::string, RealLabel> seen;
  for (const auto& [name, v] : variants)
    for (const json& run : v.runs) {
      const json::json_pointer p("/real/collections/" + collection);
      if (!run.contains(p)) continue;
      for (const auto& [label, j] : run.at(p).items())
        seen[label] = {label, j.value("expect", ""), j.value("shape", "")};
    }
  std::vector<RealLabel> out;
  for (const auto& [k, l] : seen) out.push_back(l);
  auto rank = [&](const RealLabel& l) {
    const auto it = std::find(shapes.begin(), shapes.end(), l.shape);
    return it == shapes.end() ? shapes.size() : static_cast<std::size_t>(it - shapes.begin());
  };
  std::stable_sort(out.begin(), out.end(), [&](const RealLabel& a, const RealLabel& b) { return rank(a) < rank(b); });
  return out;
}

std::string collection_title(const std::string& c) {
  return c == "quickdraw" ? "Quick, Draw!" : c == "unistroke" ? "unistroke gestures" : c;
}

// The counts of a {"name": count} object (a name left out counts 0) per run: their mean over
// the runs of a variant that have the object; empty when none has it.
std::map<std::string, double> counts_per_run(const Variant& v, const std::string& pointer) {
  std::map<std::string, double> sum;
  int runs = 0;
  for (const json& run : v.runs) {
    const json::json_pointer p(pointer);
    if (!run.contains(p)) continue;
    ++runs;
    for (const auto& [k, n] : run.at(p).items()) sum[k] += n.get<double>();
  }
  for (auto& [k, n] : sum) n /= runs;
  return sum;
}
// "line 3, triangle 1", or "–".
std::string counts_text(const std::map<std::string, double>& counts) {
  std::string s;
  for (const auto& [k, n] : counts) s += (s.empty() ? "" : ", ") + k + " " + fmt(n, 3);
  return s.empty() ? "–" : s;
}

}  // namespace

int cmd_report(const Argv& argv) {
  const Args a(argv, {"--dir", "--out", "--browser"}, {});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (a.has("--browser")) {  // summary of the wasm/ browser benchmark's JSON, Markdown on stdout
    const json b = json::parse(read_file(a.str("--browser"), 1 << 26));
    auto num = [&](const std::string& p, double scale = 1, int dec = 2) {
      const json::json_pointer ptr(p);
      if (!b.contains(ptr) || !b.at(ptr).is_number()) return std::string("–");
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*f", dec, b.at(ptr).get<double>() * scale);
      return std::string(buf);
    };
    auto str = [&](const std::string& p) {
      const json::json_pointer ptr(p);
      return b.contains(ptr) ? (b.at(ptr).is_string() ? b.at(ptr).get<std::string>() : b.at(ptr).dump()) : std::string("–");
    };
    std::string md = "Measured " + str("/when") + " in " + str("/browser/userAgent") + " (load average " + str("/machine/loadavg") +
                     ").\n\n| what | median | p90 |\n|---|---:|---:|\n";
    md += "| auto-correct, WASM, 100-point stroke, JS in/out (ms) | " + num("/correct/median", 1, 3) + " | " + num("/correct/p90", 1, 3) + " |\n";
    md += "| the same network in TF.js " + str("/tfjs/backend/version") + " (" + str("/tfjs/backend/backend") + " backend) (ms) | " +
          num("/tfjs/median", 1, 3) + " | " + num("/tfjs/p90", 1, 3) + " |\n";
    md += "| pen-up to corrected shape on the page (ms) | " + num("/penUp/latencyMs/median", 1, 1) + " | " + num("/penUp/latencyMs/p90", 1, 1) + " |\n";
    md += "| page ready, cold (ms) | " + num("/load/app/cold/readyMs/median", 1, 0) + " | " + num("/load/app/cold/readyMs/p90", 1, 0) + " |\n";
    md += "| page ready, warm (ms) | " + num("/load/app/warm/readyMs/median", 1, 0) + " | " + num("/load/app/warm/readyMs/p90", 1, 0) + " |\n";
    md += "\nTF.js / WASM time ratio: " + num("/ratios/tfjsOverWasmCorrect", 1, 2) + "x (whole auto-correct), " +
          num("/ratios/tfjsOverWasmNetwork", 1, 2) + "x (network only). Sizes: WASM module " + num("/wasm/wasmBytes", 1e-3, 0) +
          " kB, JS wrapper " + num("/wasm/jsBytes", 1e-3, 0) + " kB, model " + num("/load/modelBytes", 1e-3, 0) + " kB (JSON).\n";
    std::fputs(md.c_str(), stdout);
    return 0;
  }
  for (const char* k : {"--dir", "--out"})
    if (!a.has(k)) throw UsageError(std::string(k) + " is required");
  const std::string dir = a.str("--dir"), out = a.str("--out");
  fs::create_directories(out);

  std::map<std::string, Variant> variants;
  std::vector<std::string> csvs;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string p = e.path().string(), name = e.path().filename().string();
    if (name.size() > 13 && name.substr(name.size() - 13) == ".measure.json") {
      const json j = json::parse(read_file(p, 1 << 28));
      variants[j["model"]["label"].get<std::string>()].runs.push_back(j);
    } else if (e.path().extension() == ".csv") {
      csvs.push_back(p);
    }
  }
  for (auto& [k, v] : variants)
    std::sort(v.runs.begin(), v.runs.end(), [](const json& x, const json& y) { return x["model"]["seed"] < y["model"]["seed"]; });
  std::sort(csvs.begin(), csvs.end());
  const Variant none;
  const Variant& G = variants.count("gan") ? variants["gan"] : none;
  const Variant& C = variants.count("cnmp") ? variants["cnmp"] : none;
  auto seeds_of = [](const Variant& v) {
    std::string s;
    for (const json& j : v.runs) s += (s.empty() ? "" : ", ") + std::to_string(j["model"]["seed"].get<long long>());
    return s;
  };
  const long long steps = G.runs.empty() ? 0 : G.runs[0]["model"]["steps"].get<long long>();
  const int n_per = G.runs.empty() ? 0 : G.runs[0]["model"]["n_per_class"].get<int>();

  // The shapes: every measured vocabulary's, in order (GAN-CNMP's first), by name.
  std::vector<std::string> shapes;
  {
    std::vector<const Variant*> order = {&G, &C};
    for (const auto& [k, v] : variants) order.push_back(&v);
    for (const Variant* v : order)
      for (const json& run : v->runs)
        for (const std::string& s : vocabulary_of(run))
          if (std::find(shapes.begin(), shapes.end(), s) == shapes.end()) shapes.push_back(s);
  }
  // A shape's name as a part of a JSON pointer.
  auto key = [](const std::string& name) {
    std::string k;
    for (char ch : name) k += ch == '~' ? "~0" : ch == '/' ? "~1" : std::string(1, ch);
    return k;
  };
  // The main models, then the shipped ones, as far as measured.
  std::vector<Shown> shown;
  for (const auto& [label, title] : std::vector<std::pair<std::string, std::string>>{
           {"gan", "GAN-CNMP"}, {"cnmp", "CNMP"}, {"shipped-gan", "shipped GAN-CNMP"}, {"shipped-cnmp", "shipped CNMP"}})
    if (variants.count(label)) shown.push_back({title, &variants.at(label)});
  const std::vector<Shown> main_pair = {{"GAN-CNMP", &G}, {"CNMP", &C}};

  // ---------------------------------------------------------------- GAN-CNMP vs CNMP table
  {
    std::string md = "# GAN-CNMP vs CNMP\n\nSame training budget (" + std::to_string(steps) + " steps, batch 32); GAN-CNMP seeds " +
                     seeds_of(G) + ", CNMP seeds " + seeds_of(C) + "; mean ± sample sd over the seeds; " +
                     std::to_string(n_per) + " human-like drawings per shape and roughness, of every shape of the vocabulary (" +
                     std::to_string(shapes.size()) + ": ";
    for (std::size_t i = 0; i < shapes.size(); ++i) md += (i ? ", " : "") + shapes[i];
    md += ").";
    if (!G.runs.empty() && !C.runs.empty() && vocabulary_of(G.runs[0]) != vocabulary_of(C.runs[0]))
      md += " **The two models know different shapes** (GAN-CNMP: " + std::to_string(vocabulary_of(G.runs[0]).size()) +
            ", CNMP: " + std::to_string(vocabulary_of(C.runs[0]).size()) + "): each set's numbers are over the shapes of each "
            "model's own vocabulary, so they do not compare like for like.";
    md += " The clean outlines are each outline of each shape at 10 sizes (they replace the paper's 40 formula shapes, "
          "which had four). The verdict names a model only when the means differ by more than the two spreads together.\n\n";
    std::string section;
    int gan_wins = 0, cnmp_wins = 0, ties = 0;
    for (const MeasureRow& r : comparison_rows()) {
      if (r.section != section) {
        section = r.section;
        md += "\n| " + section + " | GAN-CNMP | CNMP | better |\n|---|---:|---:|---|\n";
      }
      const auto g = values(G, r.pointer), c = values(C, r.pointer);
      const std::string v = verdict(g, c, r.higher_better);
      gan_wins += v == "**GAN-CNMP**", cnmp_wins += v == "**CNMP**", ties += v == "no clear difference";
      md += "| " + r.name + (r.higher_better ? " ↑" : " ↓") + " | " + pm(g, r.scale, r.decimals) + " | " + pm(c, r.scale, r.decimals) +
            " | " + v + " |\n";
    }
    md += "\n↑ higher is better, ↓ lower is better. Tally: GAN-CNMP better on " + std::to_string(gan_wins) + ", CNMP better on " +
          std::to_string(cnmp_wins) + ", no clear difference on " + std::to_string(ties) + " measures.\n";
    md += "\n## Per shape\n\nEach cell: named rightly (the result's name) / class accuracy (the model-free class of the output), "
          "in %, mean over seeds.\n\n| shape | model | clean outlines | noisy outlines | human r=0.5 | human r=1 | human r=2 | "
          "human r=1 shape error (% of size) | Quick, Draw! single | unistroke |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const std::string& shape : shapes)
      for (const Shown& m : main_pair) {
        auto cell = [&](const std::string& set) {
          const std::string p = set + "/per_shape/" + key(shape);
          const auto named = values(*m.v, p + "/named"), acc = values(*m.v, p + "/accuracy");
          if (named.empty()) return std::string("–");
          return fmt(100 * mean(named), 3) + " / " + fmt(100 * mean(acc), 3);
        };
        md += "| " + shape + " | " + m.title + " | " + cell("/sets/outlines_clean") + " | " + cell("/sets/outlines_noisy") + " | " +
              cell("/sets/human_r0.5") + " | " + cell("/sets/human_r1") + " | " + cell("/sets/human_r2") + " | " +
              pm(values(*m.v, "/sets/human_r1/per_shape/" + key(shape) + "/err_out_median"), 100, 2) + " | " +
              cell("/quickdraw/single") + " | " + cell("/unistroke/single") + " |\n";
      }
    write_file_atomic(out + "/gan_vs_cnmp.md", md);
  }

  // ---------------------------------------------------------------- the product's bars on real drawings
  const json* bars = nullptr;
  for (const Shown& m : shown)
    for (const json& run : m.v->runs)
      if (!bars && run.contains(json::json_pointer("/real/bars"))) bars = &run["real"]["bars"];
  {
    std::string md = "# Real drawings: the product's bars\n\nReal human drawings, test only: Quick, Draw! and the unistroke gestures "
                     "of six people, measured as `gancnmp realeval --seed S` measures them (S: the measure's seed). ";
    if (bars)
      md += "A shape is named rightly when the result has the right name, confidence ≥ " + fmt((*bars)["min_confidence"], 3) +
            ", lies on the drawing (symmetric mean distance ≤ " + fmt((*bars)["max_off_drawing"], 3) +
            " of its extent) and turns at most " + fmt((*bars)["max_extra_turning_deg"], 3) +
            "° more than the drawing; everything else should be left as drawn (confidence below " + fmt((*bars)["min_confidence"], 3) +
            "). ";
    md += "One stroke is corrected on its own, several as one shape (`correct_group`). Mean ± sd over seeds; misses: the mean number "
          "of drawings per run failing each bar.\n";
    std::set<std::string> with_real;
    for (const char* collection : {"quickdraw", "unistroke"}) {
      const std::string col = collection, title = collection_title(col);
      const std::vector<RealLabel> labels = real_labels(variants, col, shapes);
      if (labels.empty()) continue;
      md += "\n## " + title + ": shapes named rightly\n\n| shape (named as) | model | single strokes | named rightly (%) | "
            "multi-stroke drawings | named rightly (%) | all (%) | misses: name / confidence / off / wiggly / failed |\n"
            "|---|---|---:|---:|---:|---:|---:|---|\n";
      auto shape_rows = [&](const std::string& row_title, const std::string& p) {
        for (const Shown& m : shown) {
          const std::map<std::string, double> counts = counts_per_run(*m.v, p + "/missed");
          std::string missed;
          for (const char* k : {"name", "confidence", "off", "wiggly", "failed"})
            missed += (missed.empty() ? "" : " / ") + (counts.count(k) ? fmt(counts.at(k), 3) : "0");
          if (values(*m.v, p + "/all/n").empty()) missed = "–";
          md += "| " + row_title + " | " + m.title + " | " + count_of(*m.v, p + "/single/n") + " | " +
                pm(values(*m.v, p + "/single/rate"), 100, 1) + " | " + count_of(*m.v, p + "/grouped/n") + " | " +
                pm(values(*m.v, p + "/grouped/rate"), 100, 1) + " | " + pm(values(*m.v, p + "/all/rate"), 100, 1) + " | " + missed +
                " |\n";
        }
      };
      for (const RealLabel& l : labels)
        if (l.expect == "shape") shape_rows(l.title(), "/real/collections/" + col + "/" + l.label), with_real.insert(l.shape);
      shape_rows("**all shapes**", "/real/totals/" + col + "/shapes");

      md += "\n## " + title + ": drawings to leave alone\n\n| gesture | drawings |";
      for (const Shown& m : shown) md += " " + m.title + ": left as drawn (%) |";
      md += " corrected as (" + (shown.empty() ? std::string("–") : shown[0].title) + ", per run) |\n|---|---:|";
      for (std::size_t i = 0; i < shown.size(); ++i) md += "---:|";
      md += "---|\n";
      auto left_row = [&](const std::string& row_title, const std::string& p) {
        md += "| " + row_title + " | " + (shown.empty() ? "–" : count_of(*shown[0].v, p + "/all/n")) + " |";
        for (const Shown& m : shown) md += " " + pm(values(*m.v, p + "/all/rate"), 100, 1) + " |";
        md += " " + (shown.empty() ? "–" : counts_text(counts_per_run(*shown[0].v, p + "/corrected_as"))) + " |\n";
      };
      for (const RealLabel& l : labels)
        if (l.expect == "leave alone") left_row(l.label, "/real/collections/" + col + "/" + l.label);
      left_row("**all to leave alone**", "/real/totals/" + col + "/leave_alone");
      for (const RealLabel& l : labels)
        if (l.expect == "outside") left_row(l.label + " (not in the vocabulary; in neither total)", "/real/collections/" + col + "/" + l.label);
    }
    std::string without;
    for (const std::string& s : shapes)
      if (!with_real.count(s)) without += (without.empty() ? "" : ", ") + s;
    if (!without.empty()) md += "\nShapes of the vocabulary without real drawings (measured on human-like drawings only): " + without + ".\n";

    md += "\n## Shapes turned by a random angle\n\nEach single-stroke shape turned by a random angle about its box centre, corrected "
          "and turned back: named rightly (name only), closer to the true shape (the clean shape at the unturned stroke's best "
          "place, size and turn) than the stroke, and the median shape error.\n\n| shape (named as) | collection | model | strokes | "
          "right name (%) | closer than the stroke (%) | median shape error (% of size) |\n|---|---|---|---:|---:|---:|---:|\n";
    auto turned_rows = [&](const std::string& row_title, const std::string& col, const std::string& p) {
      for (const Shown& m : shown)
        md += "| " + row_title + " | " + col + " | " + m.title + " | " + count_of(*m.v, p + "/turned/n") + " | " +
              pm(values(*m.v, p + "/turned/right_class"), 100, 1) + " | " + pm(values(*m.v, p + "/turned/closer"), 100, 1) + " | " +
              pm(values(*m.v, p + "/turned/median_error"), 100, 2) + " |\n";
    };
    for (const char* collection : {"quickdraw", "unistroke"})
      for (const RealLabel& l : real_labels(variants, collection, shapes))
        if (l.expect == "shape")
          turned_rows(l.title(), collection_title(collection), std::string("/real/collections/") + collection + "/" + l.label);
    turned_rows("**all shapes**", "both", "/real/overall/shapes");
    write_file_atomic(out + "/real_drawings.md", md);
  }

  // ---------------------------------------------------------------- real drawings per shape, confusion
  {
    std::string md = "# Real drawings per shape: class, shape error, confusion (test only)\n\n"
                     "The same results as [real_drawings.md](real_drawings.md), judged like the human-like drawings: class accuracy is "
                     "the model-free class of the output (`classify_outline`), named rightly the result's name, closer: the "
                     "output's shape error is smaller than the stroke's (true shape: the clean shape at the drawing's best place, "
                     "size and turn). Only shapes the model knows; mean ± sd over seeds.\n";
    for (const char* collection : {"quickdraw", "unistroke"}) {
      const std::string col = collection;
      md += "\n## " + collection_title(col) + "\n\n| shape | model | single strokes | class accuracy (%) | named rightly (%) | "
            "closer than raw (%) | multi-stroke drawings | class accuracy (%) | named rightly (%) | closer than raw (%) |\n"
            "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
      for (const std::string& shape : shapes)
        for (const Shown& m : shown) {
          const std::string s = "/" + col + "/single/per_shape/" + key(shape), g = "/" + col + "/grouped/per_shape/" + key(shape);
          if (values(*m.v, s + "/n").empty() && values(*m.v, g + "/n").empty()) continue;
          md += "| " + shape + " | " + m.title + " | " + count_of(*m.v, s + "/n") + " | " + pm(values(*m.v, s + "/accuracy"), 100, 1) +
                " | " + pm(values(*m.v, s + "/named"), 100, 1) + " | " + pm(values(*m.v, s + "/improved"), 100, 1) + " | " +
                count_of(*m.v, g + "/n") + " | " + pm(values(*m.v, g + "/accuracy"), 100, 1) + " | " +
                pm(values(*m.v, g + "/named"), 100, 1) + " | " + pm(values(*m.v, g + "/improved"), 100, 1) + " |\n";
        }
    }
    // Summed over the runs of a variant (all of one vocabulary); rows: the true shape.
    auto confusion = [&](const Shown& m, const std::string& col, const std::string& kind) {
      if (m.v->runs.empty()) return;
      const std::vector<std::string> names = vocabulary_of(m.v->runs[0]);
      const std::size_t K = names.size();
      std::vector<std::vector<int>> cm(K, std::vector<int>(K)), raw = cm;
      for (const json& run : m.v->runs) {
        const json::json_pointer p("/" + col + "/" + kind);
        if (vocabulary_of(run) != names || !run.contains(p)) return;
        for (std::size_t x = 0; x < K; ++x)
          for (std::size_t y = 0; y < K; ++y)
            cm[x][y] += run.at(p)["confusion"][x][y].get<int>(), raw[x][y] += run.at(p)["raw_confusion"][x][y].get<int>();
      }
      md += "\n### " + m.title + ", " + collection_title(col) + ", " +
            (kind == "single" ? "single strokes" : "multi-stroke drawings corrected as one group") + " (summed over " +
            std::to_string(m.v->runs.size()) + " runs)\n\n| true \\ output |";
      for (const std::string& n : names) md += " " + n + " |";
      md += "\n|---|";
      for (std::size_t y = 0; y < K; ++y) md += "---:|";
      md += "\n";
      for (std::size_t x = 0; x < K; ++x) {
        int total = 0;
        for (int v : cm[x]) total += v;
        if (!total) continue;
        md += "| " + names[x];
        for (std::size_t y = 0; y < K; ++y) md += " | " + (cm[x][y] || raw[x][y] ? std::to_string(cm[x][y]) + " (" + std::to_string(raw[x][y]) + ")" : std::string("·"));
        md += " |\n";
      }
    };
    md += "\n## Confusion matrices\n\nRows: the true shape; columns: the model-free class of the output; in brackets: of the raw "
          "drawing; ·: none.\n";
    for (const Shown& m : shown)
      for (const char* collection : {"quickdraw", "unistroke"})
        for (const char* kind : {"single", "grouped"})
          if (!values(*m.v, std::string("/") + collection + "/" + kind + "/n").empty() &&
              values(*m.v, std::string("/") + collection + "/" + kind + "/n")[0] > 0)
            confusion(m, collection, kind);

    md += "\n## Rejection of the drawings to leave alone\n\nThreshold \"keep 95%\": the confidence below which 5% of the single "
          "strokes of the shapes the model knows fall (per model); left alone: the drawing's confidence is below it, or below "
          "0.5, the product's.\n\n| collection | label | drawings | model | left alone, keep-95% threshold (%) | left alone at 0.5 (%) |\n"
          "|---|---|---:|---|---:|---:|\n";
    for (const char* collection : {"quickdraw", "unistroke"})
      for (const RealLabel& l : real_labels(variants, collection, shapes)) {
        if (l.expect == "shape") continue;
        const std::string p = std::string(l.expect == "outside" ? "/rejection/outside/" : "/rejection/per_label/") + collection + "/" + l.label;
        for (const Shown& m : shown)
          md += "| " + collection_title(collection) + " | " + l.label + (l.expect == "outside" ? " (not in the vocabulary)" : "") + " | " +
                count_of(*m.v, p + "/drawings") + " | " + m.title + " | " + pm(values(*m.v, p + "/rejected_keep95"), 100, 1) + " | " +
                pm(values(*m.v, p + "/rejected_at_0.5"), 100, 1) + " |\n";
      }
    md += "\n| model | keep-95% threshold | shape strokes kept at 0.5 (%) | left alone, keep-95% (%) | left alone at 0.5 (%) |\n"
          "|---|---:|---:|---:|---:|\n";
    for (const Shown& m : shown)
      md += "| " + m.title + " | " + pm(values(*m.v, "/rejection/threshold_keep95"), 1, 3) + " | " +
            pm(values(*m.v, "/rejection/shapes_kept_at_0.5"), 100, 1) + " | " +
            pm(values(*m.v, "/rejection/nonshapes_rejected_keep95"), 100, 1) + " | " +
            pm(values(*m.v, "/rejection/nonshapes_rejected_at_0.5"), 100, 1) + " |\n";
    write_file_atomic(out + "/real_classes.md", md);
  }

  // ---------------------------------------------------------------- ablations
  {
    std::string md = "# Ablations\n\n## Observations at inference (human-like drawings of the closed shapes, roughness 1)\n\n"
                     "k random points of the canonical stroke observed, all 100 timesteps decoded (no refit of the frame).\n\n"
                     "| k | GAN-CNMP shape error (% of size) | CNMP shape error (% of size) | GAN-CNMP accuracy (%) | CNMP accuracy (%) |\n"
                     "|---:|---:|---:|---:|---:|\n";
    for (const char* k : {"1", "2", "3", "5", "10", "25", "50", "99"})
      md += std::string("| ") + k + " | " + pm(values(G, std::string("/obs_ablation/") + k + "/err_median"), 100, 2) + " | " +
            pm(values(C, std::string("/obs_ablation/") + k + "/err_median"), 100, 2) + " | " +
            pm(values(G, std::string("/obs_ablation/") + k + "/accuracy"), 100, 1) + " | " +
            pm(values(C, std::string("/obs_ablation/") + k + "/accuracy"), 100, 1) + " |\n";
    md += "\n## Without the canonical start point and direction (at inference)\n\n"
          "The same networks given the stroke resampled by arc length from the person's own first point, in their own\n"
          "direction (only the box normalised), instead of the canonical frame's clockwise, angle-timed loop from the top;\n"
          "model-free class of the network's output. Closed shapes only.\n\n"
          "| set | GAN-CNMP accuracy (%) | CNMP accuracy (%) | with the canonical frame: GAN-CNMP / CNMP (%) |\n|---|---:|---:|---:|\n";
    for (const auto& [name, ablation, with] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"human-like, roughness 1", "/no_start_direction/human_r1_accuracy", "/sets/human_r1/accuracy"},
             {"Quick, Draw! single strokes", "/no_start_direction/quickdraw_single_accuracy", "/quickdraw/single/accuracy"},
             {"unistroke gestures", "/no_start_direction/unistroke_single_accuracy", "/unistroke/single/accuracy"}})
      md += "| " + name + " | " + pm(values(G, ablation), 100, 1) + " | " + pm(values(C, ablation), 100, 1) + " | " +
            pm(values(G, with), 100, 1) + " / " + pm(values(C, with), 100, 1) + " |\n";
    md += "\n## Training variants (one seed each unless noted; main models: all seeds)\n\n"
          "Rows \"the network's own output\" measure only what depends on it (no auto-complete, latent or observation ablations).\n\n"
          "| variant | seeds | human r=1 error (%) | human r=2 error (%) | human r=2 accuracy (%) | Q,D! single accuracy (%) | "
          "Q,D! closer than raw (%) | Q,D! grouped accuracy (%) | unistroke accuracy (%) | Q,D! named rightly, product (%) | "
          "unistroke named rightly, product (%) | left alone, product (%) | extra turning r=1 (deg) | error with 5 obs (%) |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    const std::map<std::string, std::string> describe = {
        {"gan", "GAN-CNMP (max-obs 25, roughness U(0,2))"},
        {"cnmp", "CNMP (max-obs 25, roughness U(0,2))"},
        {"gan-obs5", "GAN-CNMP, max-obs 5"},
        {"gan-obs10", "GAN-CNMP, max-obs 10"},
        {"gan-rough0", "GAN-CNMP, roughness 0 (no stroke augmentation)"},
        {"cnmp-rough0", "CNMP, roughness 0 (no stroke augmentation)"},
        {"gan-network-output", "GAN-CNMP, the network's own output (not decisive)"},
        {"cnmp-network-output", "CNMP, the network's own output (not decisive)"},
        {"shipped-gan", "shipped web/models/gan-cnmp.json"},
        {"shipped-cnmp", "shipped web/models/cnmp.json"}};
    for (const auto& [label, V] : variants) {
      const std::string d = describe.count(label) ? describe.at(label) : label;
      md += "| " + d + " | " + seeds_of(V) + " | " + pm(values(V, "/sets/human_r1/err_out_median"), 100, 2) + " | " +
            pm(values(V, "/sets/human_r2/err_out_median"), 100, 2) + " | " + pm(values(V, "/sets/human_r2/accuracy"), 100, 1) +
            " | " + pm(values(V, "/quickdraw/single/accuracy"), 100, 1) + " | " + pm(values(V, "/quickdraw/single/improved"), 100, 1) +
            " | " + pm(values(V, "/quickdraw/grouped/accuracy"), 100, 1) + " | " + pm(values(V, "/unistroke/single/accuracy"), 100, 1) +
            " | " + pm(values(V, "/real/totals/quickdraw/shapes/all/rate"), 100, 1) + " | " +
            pm(values(V, "/real/totals/unistroke/shapes/all/rate"), 100, 1) + " | " +
            pm(values(V, "/real/overall/leave_alone/all/rate"), 100, 1) + " | " +
            pm(values(V, "/sets/human_r1/extra_turn_out_median"), 1, 0) + " | " + pm(values(V, "/obs_ablation/5/err_median"), 100, 2) +
            " |\n";
    }
    write_file_atomic(out + "/ablations.md", md);
  }

  // ---------------------------------------------------------------- loss curves
  {
    Svg svg(980, 400);
    Axes rec{70, 50, 380, 270, 0, 1, 0, 1}, adv{560, 50, 380, 270, 0, 1, 0, 1};
    double r_lo = INFINITY, r_hi = -INFINITY, a_lo = INFINITY, a_hi = -INFINITY, s_hi = 1;
    std::vector<std::pair<std::string, Csv>> logs;
    for (const std::string& p : csvs) {
      const std::string name = fs::path(p).stem().string();
      if (name.rfind("gan-s", 0) != 0 && name.rfind("cnmp-s", 0) != 0) continue;
      logs.push_back({name, read_csv(p)});
      const Csv& c = logs.back().second;
      range_of(c.rec, r_lo, r_hi);
      if (name[0] == 'g') range_of(c.d, a_lo, a_hi), range_of(c.g, a_lo, a_hi);
      if (!c.step.empty()) s_hi = std::max(s_hi, c.step.back());
    }
    if (!logs.empty()) {
      rec.xmax = adv.xmax = s_hi;
      rec.ymin = std::floor(r_lo), rec.ymax = std::ceil(std::min(r_hi, 2.0));
      adv.ymin = 0, adv.ymax = std::ceil(std::max(a_hi, 1.0) * 2) / 2;
      draw_axes(svg, rec, "training step", "L_rec: Gaussian NLL per target point (nats)", "reconstruction loss (both models)");
      draw_axes(svg, adv, "training step", "binary cross-entropy (nats)", "GAN-CNMP adversarial losses");
      const char* dash[3] = {"", "6,3", "2,2"};
      for (const auto& [name, c] : logs) {
        const bool gan = name[0] == 'g';
        const int seed = std::max(0, std::min(2, std::atoi(name.substr(name.find("-s") + 2).c_str()) - 1));
        Polyline pr, pd, pg;
        for (std::size_t i = 0; i < c.step.size(); ++i) {
          pr.push_back(rec.map(c.step[i], std::clamp(c.rec[i], rec.ymin, rec.ymax)));
          pd.push_back(adv.map(c.step[i], c.d[i])), pg.push_back(adv.map(c.step[i], c.g[i]));
        }
        svg.polyline(pr, gan ? kGan : kCnmp, 1.3, 0.85, dash[seed]);
        if (gan) svg.polyline(pd, "#6a3d9a", 1.3, 0.85, dash[seed]), svg.polyline(pg, "#33a02c", 1.3, 0.85, dash[seed]);
      }
      draw_legend(svg, {rec.x0 + rec.w - 150, rec.y0 + 16}, {{"GAN-CNMP", kGan}, {"CNMP", kCnmp}, {"seed 1", "#555"},
                                                               {"seed 2", "#555", "6,3"}, {"seed 3", "#555", "2,2"}});
      draw_legend(svg, {adv.x0 + adv.w - 170, adv.y0 + 16}, {{"L_D (discriminator)", "#6a3d9a"}, {"L_G (generator)", "#33a02c"}});
      svg.text({20, 390}, "Mean over each 100 steps, from the training CSV logs. Grey line: ln 2 = 0.693. L_G = ln 2 and L_D = 2 ln 2 = 1.386 "
                          "(real + generated terms) mean the discriminator is at chance.", 11);
      svg.line({adv.x0, adv.py(std::log(2.0))}, {adv.x0 + adv.w, adv.py(std::log(2.0))}, "#999", 0.8);
      write_file_atomic(out + "/loss_curves.svg", svg.str());
    }
  }

  // ---------------------------------------------------------------- GAN vs CNMP figure
  {
    const std::vector<DataSet>& sets = data_sets();
    const std::vector<std::tuple<std::string, std::string, double>> panels = {
        {"/err_out_median", "shape error, median (% of size)", 100},
        {"/extra_turn_out_median", "extra turning, median (degrees)", 1},
        {"/gap_out_median", "closure gap before closing, median (% of size)", 100}};
    Svg svg(1310, 420);
    for (std::size_t pi = 0; pi < panels.size(); ++pi) {
      const auto& [field, label, scale] = panels[pi];
      double hi = 0;
      for (const DataSet& s : sets)
        for (const Variant* V : {&G, &C}) {
          const auto v = values(*V, s.pointer + field);
          if (!v.empty()) hi = std::max(hi, (mean(v) + stddev(v)) * scale);
        }
      Axes ax{60 + 430.0 * pi, 70, 380, 250, -0.5, sets.size() - 0.5, 0, std::max(hi * 1.1, 1e-6)};
      draw_axes(svg, ax, "", label, "", {-100.0}, 5);
      for (std::size_t i = 0; i < sets.size(); ++i) {
        const std::string& nm = sets[i].figure;
        svg.text({ax.px(i), ax.y0 + ax.h + 15}, nm.substr(0, nm.find('|')), 10, "middle");
        svg.text({ax.px(i), ax.y0 + ax.h + 27}, nm.substr(nm.find('|') + 1), 10, "middle");
        int m = 0;
        for (const Variant* V : {&G, &C}) {
          const auto v = values(*V, sets[i].pointer + field);
          const double dx = m ? 7 : -7;
          const std::string col = m++ ? kCnmp : kGan;
          if (v.empty()) continue;
          svg.rect(ax.px(i) + dx - 6, ax.py(mean(v) * scale), 12, ax.py(0) - ax.py(mean(v) * scale), col);
          error_bar(svg, ax, i, mean(v) * scale, stddev(v) * scale, "#222", dx);
        }
      }
    }
    draw_legend(svg, {60, 30}, {{"GAN-CNMP", kGan}});
    draw_legend(svg, {180, 30}, {{"CNMP", kCnmp}});
    svg.text({20, 375}, "Data sets: the vocabulary's clean outlines at 10 sizes (clean, with 4% noise), human-like drawings at roughness "
                        "0.5 / 1 / 2, Quick, Draw! single strokes and multi-stroke drawings corrected as groups, unistroke gestures.", 11);
    svg.text({20, 395}, "Bars: mean over seeds; whiskers: ± one sample sd over seeds. Extra turning: total absolute turning of the "
                        "output (resampled at 1% of its length) minus the true shape's. Closure gap: closed shapes only.", 11);
    write_file_atomic(out + "/gan_vs_cnmp.svg", svg.str());
  }

  // ---------------------------------------------------------------- observations at inference
  {
    Svg svg(560, 390);
    Axes ax{75, 55, 430, 260, 1, 99, 0, 1};
    ax.logx = true;
    const std::vector<int> ks = {1, 2, 3, 5, 10, 25, 50, 99};
    double hi = 0;
    for (const auto& [label, V] : variants)
      for (int k : ks) {
        const auto v = values(V, "/obs_ablation/" + std::to_string(k) + "/err_median");
        if (!v.empty()) hi = std::max(hi, (mean(v) + stddev(v)) * 100);
      }
    ax.ymax = std::ceil(hi * 1.1 + 0.01);
    draw_axes(svg, ax, "observed points k (of the 100 canonical points; log scale)", "shape error, median (% of size)",
              "Shape error vs observations at inference (human-like, r = 1)", {1, 2, 3, 5, 10, 25, 50, 99});
    const std::vector<std::tuple<std::string, std::string, std::string>> lines = {
        {"gan", kGan, ""}, {"cnmp", kCnmp, ""}, {"gan-obs5", "#6a3d9a", "6,3"}, {"gan-obs10", "#33a02c", "6,3"}, {"gan-rough0", "#888", "2,2"}};
    std::vector<LegendEntry> legend;
    for (const auto& [label, col, dash] : lines) {
      if (!variants.count(label)) continue;
      Polyline pl;
      for (int k : ks) {
        const auto v = values(variants[label], "/obs_ablation/" + std::to_string(k) + "/err_median");
        if (v.empty()) continue;
        pl.push_back(ax.map(k, mean(v) * 100));
        if (v.size() > 1) error_bar(svg, ax, k, mean(v) * 100, stddev(v) * 100, col);
      }
      svg.polyline(pl, col, 2, 1, dash);
      const std::map<std::string, std::string> nm = {{"gan", "GAN-CNMP (trained with 1..25 obs)"}, {"cnmp", "CNMP (1..25 obs)"},
                                                     {"gan-obs5", "GAN-CNMP trained with 1..5 obs"}, {"gan-obs10", "GAN-CNMP trained with 1..10 obs"},
                                                     {"gan-rough0", "GAN-CNMP, no stroke augmentation"}};
      legend.push_back({nm.at(label), col, dash});
    }
    draw_legend(svg, {ax.x0 + ax.w - 230, ax.y0 + 16}, legend);
    svg.text({20, 380}, "Mean over seeds with ± sd whiskers where there are several seeds.", 11);
    write_file_atomic(out + "/observations.svg", svg.str());
  }

  // ---------------------------------------------------------------- auto-complete
  {
    Svg svg(560, 380);
    Axes ax{75, 45, 430, 260, 0.25, 0.75, 0, 100};
    draw_axes(svg, ax, "share of the stroke drawn (arc length)", "class accuracy of the completion (%)", "Auto-complete",
              {0.3, 0.5, 0.7});
    std::vector<LegendEntry> legend;
    for (const auto& [label, V, col] : {std::tuple<std::string, const Variant*, std::string>{"GAN-CNMP", &G, kGan}, {"CNMP", &C, kCnmp}})
      for (const auto& [set, dash] : {std::pair<std::string, std::string>{"human_r1", ""}, {"quickdraw", "6,3"}}) {
        Polyline pl;
        for (const char* f : {"0.3", "0.5", "0.7"}) {
          const auto v = values(*V, "/complete/" + set + "/" + f + "/accuracy");
          if (v.empty()) continue;
          pl.push_back(ax.map(std::stod(f), mean(v) * 100));
          error_bar(svg, ax, std::stod(f), mean(v) * 100, stddev(v) * 100, col);
        }
        svg.polyline(pl, col, 2, 1, dash);
        legend.push_back({label + (set == "quickdraw" ? ", Quick, Draw!" : ", human-like r=1"), col, dash});
      }
    draw_legend(svg, {ax.x0 + ax.w - 200, ax.y0 + ax.h - 70}, legend);
    write_file_atomic(out + "/complete.svg", svg.str());
  }

  // ---------------------------------------------------------------- latent PCA
  auto colour_of = [&](const std::string& shape) {
    const auto it = std::find(shapes.begin(), shapes.end(), shape);
    return kShapeColour[(it == shapes.end() ? shapes.size() : static_cast<std::size_t>(it - shapes.begin())) % 10];
  };
  {
    Svg svg(1000, 500);
    int panel = 0;
    for (const Shown& m : main_pair) {
      if (m.v->runs.empty() || !m.v->runs[0].contains("latent")) continue;
      const json& j = m.v->runs[0];
      const json& pts = j["latent"]["pca_points"];
      double xl = INFINITY, xh = -INFINITY, yl = INFINITY, yh = -INFINITY;
      for (const json& p : pts) range_of({p[2].get<double>()}, xl, xh), range_of({p[3].get<double>()}, yl, yh);
      const double px = 0.05 * (xh - xl), py = 0.05 * (yh - yl);
      Axes ax{70 + 490.0 * panel++, 50, 400, 330, xl - px, xh + px, yl - py, yh + py};
      char title[200];
      std::snprintf(title, sizeof title, "%s latent, PCA (seed %lld): PC1 %.0f%%, PC2 %.0f%% of variance", m.title.c_str(),
                    j["model"]["seed"].get<long long>(), 100 * j["latent"]["pca_explained"][0].get<double>(),
                    100 * j["latent"]["pca_explained"][1].get<double>());
      draw_axes(svg, ax, "PC1 (latent units)", "PC2 (latent units)", title);
      for (const char* set : {"human", "outlines", "quickdraw", "unistroke"})
        for (const json& p : pts) {
          if (p[0] != set) continue;
          const std::string colour = colour_of(p[1].get<std::string>());
          const Point2 q = ax.map(p[2].get<double>(), p[3].get<double>());
          if (std::string(set) == "human") svg.marker(q, "o", 2.2, colour, 0.35);
          else if (std::string(set) == "outlines") svg.marker(q, "^", 5, colour);
          else svg.marker(q, "x", 3.5, colour, 0.9);
        }
      std::string nc = "nearest-centroid accuracy: human-like " + pm(values(*m.v, "/latent/nearest_centroid_human"), 100, 0) + "%";
      for (const char* col : {"quickdraw", "unistroke"})
        if (!values(*m.v, std::string("/latent/nearest_centroid_") + col).empty())
          nc += ", " + collection_title(col) + " " + pm({values(*m.v, std::string("/latent/nearest_centroid_") + col)[0]}, 100, 0) + "%";
      svg.text({ax.x0, ax.y0 + ax.h + 50}, nc, 11);
    }
    double x = 70;
    for (const std::string& s : shapes) {
      svg.marker({x, 446}, "o", 4, colour_of(s));
      svg.text({x + 8, 450}, s, 11);
      x += 16 + 7.0 * s.size();
    }
    x = 70;
    svg.marker({x + 10, 476}, "o", 2.5, "#555", 0.5), svg.text({x + 18, 480}, "human-like drawings (PCA fit)", 11), x += 200;
    svg.marker({x + 10, 476}, "^", 5, "#555"), svg.text({x + 18, 480}, "clean outlines (PCA fit; sizes coincide)", 11), x += 250;
    svg.marker({x + 10, 476}, "x", 3.5, "#555"), svg.text({x + 18, 480}, "real single strokes (projected)", 11);
    write_file_atomic(out + "/latent_pca.svg", svg.str());
  }

  // ---------------------------------------------------------------- before / after
  // Every shape of the vocabulary: the shipped models when measured, else seed 1 of the main
  // ones; the examples are those of the first model, the second's results where it was given
  // the same drawing.
  {
    const Variant* first = variants.count("shipped-gan") ? &variants.at("shipped-gan") : &G;
    const Variant* second = variants.count("shipped-gan") ? (variants.count("shipped-cnmp") ? &variants.at("shipped-cnmp") : nullptr) : &C;
    const std::string first_name = first == &G ? "GAN-CNMP (seed 1)" : "shipped GAN-CNMP";
    const std::string second_name = second == &C ? "CNMP (seed 1)" : "shipped CNMP";
    if (!first->runs.empty() && first->runs[0].contains("examples")) {
      const json& examples = first->runs[0]["examples"];
      std::map<std::string, const json*> theirs;  // drawing -> the second model's result
      if (second && !second->runs.empty() && second->runs[0].contains("examples"))
        for (const json& e : second->runs[0]["examples"]) theirs[e["source"].dump() + e["strokes"].dump()] = &e["result"];
      std::vector<std::string> rows;  // shapes in the order of the examples
      std::map<std::string, std::vector<const json*>> by_shape;
      for (const json& e : examples) {
        const std::string s = e["shape"];
        if (!by_shape.count(s)) rows.push_back(s);
        by_shape[s].push_back(&e);
      }
      std::size_t per = 1;
      for (const auto& [s, v] : by_shape) per = std::max(per, v.size());
      const double cell = 110, caption = 14, label = 120, top = 46;
      Svg svg(label + per * cell, top + rows.size() * (cell + caption) + 10);
      svg.text({8, 18}, "grey: drawn by a person (Quick, Draw!, unistroke gestures) or, where marked, a generated human-like drawing", 13);
      svg.text({8, 36}, "blue: " + first_name + (second ? "   orange: " + second_name : "") +
                            "   dashed: left as drawn (confidence below 0.5)   caption: the blue result's name and confidence", 13);
      auto to_polyline = [](const json& pts) {
        Polyline p;
        for (const json& q : pts) p.push_back({q[0].get<double>(), q[1].get<double>()});
        return p;
      };
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const double y0 = top + r * (cell + caption);
        const std::vector<const json*>& row = by_shape[rows[r]];
        bool generated = false;
        for (const json* e : row) generated |= (*e)["source"] == "generated";
        svg.text({6, y0 + cell / 2}, rows[r], 13);
        if (generated) svg.text({6, y0 + cell / 2 + 15}, "(generated)", 11, "start", "#a33");
        for (std::size_t k = 0; k < row.size(); ++k) {
          const json& e = *row[k];
          std::vector<Polyline> strokes;
          Polyline all;
          for (const json& s : e["strokes"]) strokes.push_back(to_polyline(s)), all.insert(all.end(), strokes.back().begin(), strokes.back().end());
          if (all.empty()) continue;
          const CellMap map = fit_cell(all, label + k * cell, y0, cell, 12);
          for (const Polyline& s : strokes) svg.polyline(map(s), "#9a9a9a", 2.2);
          auto draw = [&](const json& result, const std::string& colour, double width) {
            if (!result.is_object()) return;
            const Polyline pts = map(to_polyline(result["points"]));
            if (result["confidence"].get<double>() >= 0.5) svg.polyline(pts, colour, width);
            else svg.polyline(pts, "#bbbbbb", 1, 1.0, "3,3");
          };
          const auto it = theirs.find(e["source"].dump() + e["strokes"].dump());
          if (it != theirs.end()) draw(*it->second, kCnmp, 1.4);
          draw(e["result"], kGan, 1.8);
          const bool right = e["result"].is_object() && e["result"]["shape"] == e["shape"] && e["result"]["confidence"].get<double>() >= 0.5;
          char conf[16] = "";
          if (e["result"].is_object()) std::snprintf(conf, sizeof conf, " %.2f", e["result"]["confidence"].get<double>());
          const std::string what = e["result"].is_object() ? e["result"]["shape"].get<std::string>() + conf : "refused";
          svg.text({label + k * cell + cell / 2, y0 + cell + 8}, what, 10, "middle", right ? "#555" : "#a33");
        }
      }
      write_file_atomic(out + "/before_after.svg", svg.str());
    }
  }
  std::fprintf(stderr, "report: %zu variants -> %s\n", variants.size(), out.c_str());
  return 0;
}

}  // namespace gancnmp::cli
