// gancnmp report: the measure files of `gancnmp measure` (one per model) and the training logs
// -> Markdown tables and SVG figures for docs/results. Seeds of one variant (label) are pooled
// as mean +- sample standard deviation.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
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
    "  Markdown tables (gan_vs_cnmp.md, quickdraw.md, ablations.md) and SVG figures (loss_curves,\n"
    "  gan_vs_cnmp, observations, complete, latent_pca) into the output directory\n";

const char* kGan = "#1f5fd1";
const char* kCnmp = "#e08a1e";
const char* kClassColour[4] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};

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

struct MeasureRow {
  std::string section, name, pointer;
  bool higher_better;
  double scale;
  int decimals;
};

std::vector<MeasureRow> comparison_rows() {
  std::vector<MeasureRow> rows;
  const std::vector<std::pair<std::string, std::string>> sets = {
      {"paper shapes, clean", "/sets/paper_clean"},         {"paper shapes, noisy", "/sets/paper_noisy"},
      {"human-like, roughness 0.5", "/sets/human_r0.5"},    {"human-like, roughness 1", "/sets/human_r1"},
      {"human-like, roughness 2", "/sets/human_r2"},        {"Quick, Draw! single strokes", "/quickdraw/single"},
      {"Quick, Draw! multi-stroke groups", "/quickdraw/grouped"}};
  for (const auto& [name, p] : sets) {
    rows.push_back({name, "class accuracy (%)", p + "/accuracy", true, 100, 1});
    rows.push_back({name, "shape error, median (% of size)", p + "/err_out_median", false, 100, 2});
    rows.push_back({name, "closer to the ideal than the raw stroke (%)", p + "/improved", true, 100, 1});
    rows.push_back({name, "extra turning, median (deg)", p + "/extra_turn_out_median", false, 1, 0});
    if (p != "/quickdraw/grouped") rows.push_back({name, "closure gap, median (% of size)", p + "/gap_out_median", false, 100, 2});
  }
  for (const char* k : {"5", "10", "25"})
    rows.push_back({"consistency (human-like, roughness 1)", std::string("spread over random ") + k + "-point subsets (% of size)",
                    std::string("/consistency/subset_spread/") + k, false, 100, 2});
  rows.push_back({"consistency (human-like, roughness 1)", "spread over 4 start points x 2 directions (% of size)",
                  "/consistency/start_dir_mean", false, 100, 3});
  for (const char* set : {"human_r1", "quickdraw"})
    for (const char* f : {"0.3", "0.5", "0.7"}) {
      const std::string sec = std::string("auto-complete, ") + (std::string(set) == "quickdraw" ? "Quick, Draw!" : "human-like r=1");
      rows.push_back({sec, std::string("class accuracy from first ") + std::to_string(int(std::stod(f) * 100 + 0.5)) + "% (%)",
                      std::string("/complete/") + set + "/" + f + "/accuracy", true, 100, 1});
      rows.push_back({sec, std::string("shape error from first ") + std::to_string(int(std::stod(f) * 100 + 0.5)) + "% (% of size)",
                      std::string("/complete/") + set + "/" + f + "/err_median", false, 100, 2});
    }
  rows.push_back({"latent space", "nearest-centroid accuracy, held-out human-like (%)", "/latent/nearest_centroid_human", true, 100, 1});
  rows.push_back({"latent space", "nearest-centroid accuracy, Quick, Draw! (%)", "/latent/nearest_centroid_quickdraw", true, 100, 1});
  rows.push_back({"latent space", "silhouette, held-out human-like", "/latent/silhouette_human", true, 1, 3});
  rows.push_back({"latent space", "silhouette, Quick, Draw!", "/latent/silhouette_quickdraw", true, 1, 3});
  rows.push_back({"rejection (Quick, Draw!)", "line/zigzag/star strokes rejected, threshold keeping 95% of shapes (%)",
                  "/rejection/nonshapes_rejected_keep95", true, 100, 1});
  rows.push_back({"rejection (Quick, Draw!)", "line/zigzag/star strokes rejected at confidence 0.5 (%)",
                  "/rejection/nonshapes_rejected_at_0.5", true, 100, 1});
  rows.push_back({"rejection (Quick, Draw!)", "shape strokes kept at confidence 0.5 (%)", "/rejection/shapes_kept_at_0.5", true, 100, 1});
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

  // ---------------------------------------------------------------- GAN-CNMP vs CNMP table
  {
    std::string md = "# GAN-CNMP vs CNMP\n\nSame training budget (" + std::to_string(steps) + " steps, batch 32); GAN-CNMP seeds " +
                     seeds_of(G) + ", CNMP seeds " + seeds_of(C) + "; mean ± sample sd over the seeds; " +
                     std::to_string(n_per) + " human-like strokes per class and roughness. The verdict names a model only when "
                     "the means differ by more than the two spreads together.\n\n";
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
    write_file_atomic(out + "/gan_vs_cnmp.md", md);
  }

  // ---------------------------------------------------------------- Quick, Draw! tables
  {
    const char* names[4] = {"circle", "square", "triangle", "diamond"};
    std::string md = "# Quick, Draw! (real human drawings, test only)\n\n";
    md += "## Per class (mean ± sd over seeds)\n\n| class | model | single strokes | accuracy (%) | closer than raw (%) | "
          "multi-stroke drawings | grouped accuracy (%) | grouped closer than raw (%) |\n|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const char* c : names)
      for (const auto& [label, V] : {std::pair<std::string, const Variant*>{"GAN-CNMP", &G}, {"CNMP", &C}}) {
        const std::string p = std::string("/quickdraw/per_class/") + c;
        const auto ns = values(*V, p + "/single/n"), ng = values(*V, p + "/grouped/n");
        md += std::string("| ") + c + " | " + label + " | " + (ns.empty() ? "–" : fmt(ns[0], 4)) + " | " +
              pm(values(*V, p + "/single/accuracy"), 100, 1) + " | " + pm(values(*V, p + "/single/improved"), 100, 1) + " | " +
              (ng.empty() ? "–" : fmt(ng[0], 4)) + " | " + pm(values(*V, p + "/grouped/accuracy"), 100, 1) + " | " +
              pm(values(*V, p + "/grouped/improved"), 100, 1) + " |\n";
      }
    auto confusion = [&](const Variant& V, const std::string& key, const std::string& title) {
      if (V.runs.empty()) return;
      int m[4][4] = {}, raw[4][4] = {};
      for (const json& j : V.runs)
        for (int x = 0; x < 4; ++x)
          for (int y = 0; y < 4; ++y) m[x][y] += j["quickdraw"][key]["confusion"][x][y].get<int>(),
                                     raw[x][y] += j["quickdraw"][key]["raw_confusion"][x][y].get<int>();
      md += "\n### " + title + " (summed over " + std::to_string(V.runs.size()) +
            " seeds; rows: true class, columns: model-free class of the output; in brackets: of the raw stroke)\n\n"
            "| true \\ output | circle | square | triangle | diamond |\n|---|---:|---:|---:|---:|\n";
      for (int x = 0; x < 4; ++x) {
        md += std::string("| ") + names[x];
        for (int y = 0; y < 4; ++y) md += " | " + std::to_string(m[x][y]) + " (" + std::to_string(raw[x][y] * 0 + raw[x][y]) + ")";
        md += " |\n";
      }
    };
    md += "\n## Confusion matrices\n";
    confusion(G, "single", "GAN-CNMP, single strokes");
    confusion(C, "single", "CNMP, single strokes");
    confusion(G, "grouped", "GAN-CNMP, multi-stroke drawings corrected as one group");
    confusion(C, "grouped", "CNMP, multi-stroke drawings corrected as one group");
    md += "\n## Rejection of strokes that are not one of the four shapes (stroke by stroke)\n\n"
          "Threshold \"keep 95%\": the confidence below which 5% of the four classes' single strokes fall (per model).\n\n"
          "| class | strokes | model | rejected, keep-95% threshold (%) | rejected at confidence 0.5 (%) |\n|---|---:|---|---:|---:|\n";
    for (const char* c : {"line", "zigzag", "star", "hexagon", "octagon"})
      for (const auto& [label, V] : {std::pair<std::string, const Variant*>{"GAN-CNMP", &G}, {"CNMP", &C}}) {
        const std::string p = std::string("/rejection/per_class/") + c;
        const auto n = values(*V, p + "/strokes");
        md += std::string("| ") + c + " | " + (n.empty() ? "–" : fmt(n[0], 5)) + " | " + label + " | " +
              pm(values(*V, p + "/rejected_keep95"), 100, 1) + " | " + pm(values(*V, p + "/rejected_at_0.5"), 100, 1) + " |\n";
      }
    md += "\n| model | keep-95% threshold | shape strokes kept at 0.5 (%) |\n|---|---:|---:|\n";
    for (const auto& [label, V] : {std::pair<std::string, const Variant*>{"GAN-CNMP", &G}, {"CNMP", &C}})
      md += "| " + label + " | " + pm(values(*V, "/rejection/threshold_keep95"), 1, 3) + " | " +
            pm(values(*V, "/rejection/shapes_kept_at_0.5"), 100, 1) + " |\n";
    write_file_atomic(out + "/quickdraw.md", md);
  }

  // ---------------------------------------------------------------- ablations
  {
    std::string md = "# Ablations\n\n## Observations at inference (human-like strokes, roughness 1)\n\n"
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
          "class of the network's output.\n\n"
          "| set | GAN-CNMP accuracy (%) | CNMP accuracy (%) | with the canonical frame: GAN-CNMP / CNMP (%) |\n|---|---:|---:|---:|\n";
    md += "| human-like, roughness 1 | " + pm(values(G, "/no_start_direction/human_r1_accuracy"), 100, 1) + " | " +
          pm(values(C, "/no_start_direction/human_r1_accuracy"), 100, 1) + " | " + pm(values(G, "/sets/human_r1/accuracy"), 100, 1) +
          " / " + pm(values(C, "/sets/human_r1/accuracy"), 100, 1) + " |\n";
    md += "| Quick, Draw! single strokes | " + pm(values(G, "/no_start_direction/quickdraw_single_accuracy"), 100, 1) + " | " +
          pm(values(C, "/no_start_direction/quickdraw_single_accuracy"), 100, 1) + " | " +
          pm(values(G, "/quickdraw/single/accuracy"), 100, 1) + " / " + pm(values(C, "/quickdraw/single/accuracy"), 100, 1) + " |\n";
    md += "\n## Training variants (one seed each unless noted; main models: all seeds)\n\n"
          "| variant | seeds | human r=1 error (%) | human r=2 error (%) | human r=2 accuracy (%) | Q,D! single accuracy (%) | "
          "Q,D! closer than raw (%) | Q,D! grouped accuracy (%) | extra turning r=1 (deg) | error with 5 obs (%) | rejected non-shapes, keep-95 (%) |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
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
            " | " + pm(values(V, "/quickdraw/grouped/accuracy"), 100, 1) + " | " +
            pm(values(V, "/sets/human_r1/extra_turn_out_median"), 1, 0) + " | " + pm(values(V, "/obs_ablation/5/err_median"), 100, 2) +
            " | " + pm(values(V, "/rejection/nonshapes_rejected_keep95"), 100, 1) + " |\n";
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
    const std::vector<std::pair<std::string, std::string>> sets = {
        {"paper|clean", "/sets/paper_clean"}, {"paper|noisy", "/sets/paper_noisy"}, {"human|r=0.5", "/sets/human_r0.5"},
        {"human|r=1", "/sets/human_r1"},       {"human|r=2", "/sets/human_r2"},       {"Q,D!|single", "/quickdraw/single"},
        {"Q,D!|groups", "/quickdraw/grouped"}};
    const std::vector<std::tuple<std::string, std::string, double>> panels = {
        {"/err_out_median", "shape error, median (% of size)", 100},
        {"/extra_turn_out_median", "extra turning, median (degrees)", 1},
        {"/gap_out_median", "closure gap before closing, median (% of size)", 100}};
    Svg svg(1250, 420);
    for (std::size_t pi = 0; pi < panels.size(); ++pi) {
      const auto& [key, label, scale] = panels[pi];
      double hi = 0;
      for (const auto& s : sets)
        for (const Variant* V : {&G, &C}) {
          const auto v = values(*V, s.second + key);
          if (!v.empty()) hi = std::max(hi, (mean(v) + stddev(v)) * scale);
        }
      Axes ax{60 + 410.0 * pi, 70, 360, 250, -0.5, sets.size() - 0.5, 0, std::max(hi * 1.1, 1e-6)};
      draw_axes(svg, ax, "", label, "", {-100.0}, 5);
      for (std::size_t i = 0; i < sets.size(); ++i) {
        const std::string& nm = sets[i].first;
        svg.text({ax.px(i), ax.y0 + ax.h + 15}, nm.substr(0, nm.find('|')), 10, "middle");
        svg.text({ax.px(i), ax.y0 + ax.h + 27}, nm.substr(nm.find('|') + 1), 10, "middle");
        int m = 0;
        for (const Variant* V : {&G, &C}) {
          const auto v = values(*V, sets[i].second + key);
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
    svg.text({20, 375}, "Data sets: the paper's 40 shapes (clean, with 4% noise), human-like strokes at roughness 0.5 / 1 / 2, "
                        "Quick, Draw! single strokes and multi-stroke drawings corrected as groups.", 11);
    svg.text({20, 395}, "Bars: mean over seeds; whiskers: ± one sample sd over seeds. Extra turning: total absolute turning of the "
                        "output (resampled at 1% of its perimeter) minus the ideal shape's 360 degrees.", 11);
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
  {
    Svg svg(1000, 470);
    int panel = 0;
    for (const auto& [label, V] : {std::pair<std::string, const Variant*>{"GAN-CNMP", &G}, {"CNMP", &C}}) {
      if (V->runs.empty()) continue;
      const json& j = V->runs[0];
      const json& pts = j["latent"]["pca_points"];
      double xl = INFINITY, xh = -INFINITY, yl = INFINITY, yh = -INFINITY;
      for (const json& p : pts) range_of({p[2].get<double>()}, xl, xh), range_of({p[3].get<double>()}, yl, yh);
      const double px = 0.05 * (xh - xl), py = 0.05 * (yh - yl);
      Axes ax{70 + 490.0 * panel++, 50, 400, 330, xl - px, xh + px, yl - py, yh + py};
      char title[200];
      std::snprintf(title, sizeof title, "%s latent, PCA (seed %lld): PC1 %.0f%%, PC2 %.0f%% of variance", label.c_str(),
                    j["model"]["seed"].get<long long>(), 100 * j["latent"]["pca_explained"][0].get<double>(),
                    100 * j["latent"]["pca_explained"][1].get<double>());
      draw_axes(svg, ax, "PC1 (latent units)", "PC2 (latent units)", title);
      for (const char* set : {"human", "paper", "quickdraw"})
        for (const json& p : pts) {
          if (p[0] != set) continue;
          const int c = static_cast<int>(shape_from_name(p[1].get<std::string>()));
          const Point2 q = ax.map(p[2].get<double>(), p[3].get<double>());
          if (std::string(set) == "human") svg.marker(q, "o", 2.2, kClassColour[c], 0.35);
          else if (std::string(set) == "paper") svg.marker(q, "^", 5, kClassColour[c]);
          else svg.marker(q, "x", 3.5, kClassColour[c], 0.9);
        }
      char nc[200];
      std::snprintf(nc, sizeof nc, "nearest-centroid accuracy: human-like %.0f%%, Quick, Draw! %.0f%%",
                    100 * j["latent"]["nearest_centroid_human"].get<double>(), 100 * j["latent"]["nearest_centroid_quickdraw"].get<double>());
      svg.text({ax.x0, ax.y0 + ax.h + 50}, nc, 11);
    }
    double y = 445;
    double x = 70;
    for (int c = 0; c < 4; ++c) {
      svg.marker({x, y - 4}, "o", 4, kClassColour[c]);
      svg.text({x + 8, y}, shape_name(static_cast<ShapeClass>(c)), 11);
      x += 80;
    }
    svg.marker({x + 10, y - 4}, "o", 2.5, "#555", 0.5), svg.text({x + 18, y}, "human-like strokes (PCA fit)", 11), x += 190;
    svg.marker({x + 10, y - 4}, "^", 5, "#555"), svg.text({x + 18, y}, "paper's 40 shapes (sizes coincide)", 11), x += 200;
    svg.marker({x + 10, y - 4}, "x", 3.5, "#555"), svg.text({x + 18, y}, "Quick, Draw! strokes (projected)", 11);
    write_file_atomic(out + "/latent_pca.svg", svg.str());
  }
  std::fprintf(stderr, "report: %zu variants -> %s\n", variants.size(), out.c_str());
  return 0;
}

}  // namespace gancnmp::cli
