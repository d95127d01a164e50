// gancnmp eval: measures a model on human-like strokes of the four classes (auto-correct and
// auto-complete), and optionally on Quick, Draw! files (real people, never used in training).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "measures.hpp"
#include "model_loader.hpp"

namespace gancnmp::cli {

namespace {

const char* kHelp =
    "usage: gancnmp eval --model FILE [--n N] [--seed S] [--roughness R] [--json FILE]\n"
    "  human-like drawings of every shape of the model's vocabulary (any start, either direction, any\n"
    "  place/size/aspect/turn, one or several strokes, uneven speed, wobble):\n"
    "    correct: the shape named, median shape error\n"
    "             (output vs true shape, fraction of its size) against the raw stroke's error\n"
    "    complete: class accuracy from the first 50-80% of each closed shape drawn in one stroke\n"
    "              ('-' for shapes never so drawn: lines, arrows)\n"
    "  (real drawings: gancnmp realeval)\n";

}  // namespace

int cmd_eval(const Argv& argv) {
  const Args a(argv, {"--model", "--n", "--seed", "--roughness", "--json"}, {});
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

  const Vocabulary& vocab = model.vocabulary;
  const int shapes = static_cast<int>(vocab.shapes.size());
  std::printf("human-like drawings, roughness %.2f, %d per shape (any turn half the time)\n", ho.roughness, n);
  std::printf("%-9s %8s %10s %10s %10s %8s %9s\n", "shape", "correct", "err_out", "err_raw", "complete", "conf_med",
              "turn_err");
  int total_ok = 0, total_cok = 0, total_completed = 0;
  for (int c = 0; c < shapes; ++c) {
    const ShapeSpec& spec = vocab.shapes[c];
    int ok = 0, cok = 0, completed = 0;  // completed: single-stroke closed drawings, the ones completed
    std::vector<double> err_out, err_raw, conf, turn_err;
    for (int i = 0; i < n; ++i) {
      const HumanDrawing h = human_like_drawing(vocab, c, rng, ho);
      const Stroke stroke = h.joined();
      const ShapeResult r = correct(model, stroke);
      ok += r.shape == spec.name;
      err_out.push_back(shape_error(r.points, h.truth));
      err_raw.push_back(shape_error(positions(stroke), h.truth));
      conf.push_back(r.confidence);
      // The turn against the intended one, up to the shape's symmetry.
      const double period = 360.0 / spec.symmetry, d = r.angle_deg - h.turn_deg;
      turn_err.push_back(std::fabs(d - period * std::round(d / period)));
      if (spec.closed && h.strokes.size() == 1) {
        const Stroke head = head_of_stroke(stroke, rng.uniform(0.5, 0.8));
        try {
          cok += complete(model, head).shape == spec.name;
        } catch (const InputError&) {
          // (a head the product refuses, too short or too small to complete: a miss, not the end of the run)
        }
        ++completed;
      }
    }
    total_ok += ok, total_cok += cok, total_completed += completed;
    // Of the drawings completed (a heart in two strokes, a line or an arrow is not: "-").
    char complete_cell[16] = "-";
    if (completed > 0) std::snprintf(complete_cell, sizeof complete_cell, "%.1f%%", 100.0 * cok / completed);
    std::printf("%-9s %7.1f%% %10.4f %10.4f %10s %8.3f %9.1f\n", spec.name.c_str(), 100.0 * ok / n, median(err_out),
                median(err_raw), complete_cell, median(conf), median(turn_err));
    report["synthetic"][spec.name] = {{"correct_accuracy", double(ok) / n}, {"median_error_out", median(err_out)},
                                      {"median_error_raw", median(err_raw)},
                                      {"complete_accuracy", completed > 0 ? nlohmann::json(double(cok) / completed) : nlohmann::json()},
                                      {"median_confidence", median(conf)}, {"median_turn_error_deg", median(turn_err)}};
  }
  std::printf("%-9s %7.1f%% %21s %9.1f%%\n", "all", 100.0 * total_ok / (shapes * n), "",
              100.0 * total_cok / std::max(1, total_completed));
  report["synthetic"]["all"] = {{"correct_accuracy", total_ok / double(shapes * n)},
                                {"complete_accuracy", total_cok / double(std::max(1, total_completed))}};
  if (a.has("--json")) write_file_atomic(a.str("--json"), report.dump(1));
  return 0;
}

}  // namespace gancnmp::cli
