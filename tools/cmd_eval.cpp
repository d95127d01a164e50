// gancnmp eval: measures a model on human-like strokes of the four classes (auto-correct and
// auto-complete), and optionally on Quick, Draw! files (real people, never used in training).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "measures.hpp"
#include "model_loader.hpp"
#include "quickdraw.hpp"

namespace gancnmp::cli {

namespace {

const char* kHelp =
    "usage: gancnmp eval --model FILE [--n N] [--seed S] [--roughness R] [--quickdraw DIR] [--json FILE]\n"
    "  human-like strokes (any start, either direction, any place/size/aspect, uneven speed, wobble):\n"
    "    correct: class accuracy (model-free nearest ideal shape of the output), median shape error\n"
    "             (output vs true shape, fraction of its size) against the raw stroke's error\n"
    "    complete: class accuracy from the first 50-80% of each stroke\n"
    "  --quickdraw DIR: the same on real single-stroke drawings (*.ndjson), grouped multi-stroke\n"
    "    ones, and how well the confidence rejects lines, zigzags and stars\n";

}  // namespace

int cmd_eval(const Argv& argv) {
  const Args a(argv, {"--model", "--n", "--seed", "--roughness", "--quickdraw", "--json"}, {});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!a.has("--model")) throw UsageError("--model FILE is required");
  const Model model = load_model_file(a.str("--model"));
  const int n = static_cast<int>(a.integer("--n", 200, 1, 1000000));
  Rng rng(static_cast<std::uint64_t>(a.integer("--seed", 12345, 0, 1LL << 62)));
  HumanStrokeOptions ho;
  ho.roughness = a.number("--roughness", 1.0, 0.0, 5.0);
  nlohmann::json report;

  std::printf("human-like strokes, roughness %.2f, %d per class\n", ho.roughness, n);
  std::printf("%-9s %8s %10s %10s %10s %8s %8s\n", "class", "correct", "err_out", "err_raw", "complete", "conf_med",
              "raw_fit");
  int total_ok = 0, total_cok = 0;
  for (ShapeClass c : kAllShapes) {
    int ok = 0, cok = 0;
    std::vector<double> err_out, err_raw, conf, raw_fit;
    for (int i = 0; i < n; ++i) {
      const HumanStroke h = human_like_stroke(c, rng, ho);
      const ShapeResult r = correct(model, h.stroke);
      ok += classify_outline(r.points, true).shape == c;
      err_out.push_back(shape_error(r.points, h.truth));
      err_raw.push_back(shape_error(positions(h.stroke), h.truth));
      raw_fit.push_back(classify_outline(positions(h.stroke), true).distance);
      conf.push_back(r.confidence);
      const ShapeResult cr = complete(model, head_of_stroke(h.stroke, rng.uniform(0.5, 0.8)));
      cok += classify_outline(cr.points, true).shape == c;
    }
    total_ok += ok, total_cok += cok;
    std::printf("%-9s %7.1f%% %10.4f %10.4f %9.1f%% %8.3f %8.4f\n", shape_name(c), 100.0 * ok / n, median(err_out),
                median(err_raw), 100.0 * cok / n, median(conf), median(raw_fit));
    report["synthetic"][shape_name(c)] = {{"correct_accuracy", double(ok) / n},   {"median_error_out", median(err_out)},
                                         {"median_error_raw", median(err_raw)},   {"complete_accuracy", double(cok) / n},
                                         {"median_confidence", median(conf)}};
  }
  std::printf("%-9s %7.1f%% %21s %9.1f%%\n", "all", 100.0 * total_ok / (4 * n), "", 100.0 * total_cok / (4 * n));
  report["synthetic"]["all"] = {{"correct_accuracy", total_ok / (4.0 * n)}, {"complete_accuracy", total_cok / (4.0 * n)}};

  if (a.has("--quickdraw")) {
    const std::string dir = a.str("--quickdraw");
    std::printf("\nQuick, Draw! (%s)\n%-9s %6s %8s %8s %8s %10s %8s\n", dir.c_str(), "class", "single", "correct", "multi",
                "grouped", "conf_med", "raw_fit");
    std::vector<double> shape_conf;
    std::map<std::string, std::vector<double>> other_conf;
    for (const char* name : {"circle", "square", "triangle", "diamond", "line", "zigzag", "star", "hexagon", "octagon"}) {
      const auto drawings = read_quickdraw(dir + "/" + name + ".ndjson");
      const bool known = std::string(name) == "circle" || std::string(name) == "square" ||
                         std::string(name) == "triangle" || std::string(name) == "diamond";
      int single = 0, single_ok = 0, multi = 0, multi_ok = 0;
      std::vector<double> conf, raw_fit;
      for (const auto& d : drawings) {
        try {
          if (d.size() == 1) {
            const ShapeResult r = correct(model, d[0]);
            ++single;
            raw_fit.push_back(classify_outline(positions(d[0]), true).distance);
            conf.push_back(r.confidence);
            if (known) single_ok += classify_outline(r.points, true).shape == shape_from_name(name);
          } else if (known) {
            const ShapeResult r = correct_group(model, d);
            ++multi;
            multi_ok += classify_outline(r.points, true).shape == shape_from_name(name);
          } else {
            for (const Stroke& s : d) conf.push_back(correct(model, s).confidence);  // stroke by stroke
          }
        } catch (const InputError&) {
          conf.push_back(0.0);  // unusable strokes are never forced into a shape
        }
      }
      (known ? shape_conf : other_conf[name]).insert((known ? shape_conf : other_conf[name]).end(), conf.begin(),
                                                      conf.end());
      std::printf("%-9s %6d %7.1f%% %8d %7.1f%% %10.3f %8.4f\n", name, single, single ? 100.0 * single_ok / single : NAN,
                  multi, multi ? 100.0 * multi_ok / multi : NAN, median(conf), median(raw_fit));
      report["quickdraw"][name] = {{"single", single},
                                   {"single_accuracy", single ? double(single_ok) / single : 0.0},
                                   {"multi", multi},
                                   {"grouped_accuracy", multi ? double(multi_ok) / multi : 0.0},
                                   {"median_confidence", median(conf)}};
    }
    const double threshold = quantile(shape_conf, 0.05);  // keeps 95% of the four shapes' strokes
    int rejected = 0, others = 0;
    for (const char* name : {"line", "zigzag", "star"})
      for (double c : other_conf[name]) rejected += c < threshold, ++others;
    std::printf("confidence threshold keeping 95%% of shape strokes: %.3f; rejects %.1f%% of line/zigzag/star strokes\n",
                threshold, others ? 100.0 * rejected / others : NAN);
    report["quickdraw"]["threshold_keep95"] = threshold;
    report["quickdraw"]["rejected_nonshapes"] = others ? double(rejected) / others : 0.0;
  }
  if (a.has("--json")) write_file_atomic(a.str("--json"), report.dump(1));
  return 0;
}

}  // namespace gancnmp::cli
