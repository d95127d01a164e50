// gancnmp bench: training steps/s (GAN-CNMP and CNMP, batch 32, one thread) and auto-correct
// latency, optionally with the PyTorch reference measured in the same run for a ratio.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "gancnmp.hpp"

namespace gancnmp::cli {

namespace {

const char* kHelp =
    "usage: gancnmp bench [--steps N] [--runs N] [--torch PATH/torch_gancnmp.py]\n"
    "  prints GAN-CNMP and CNMP training steps/s at batch 32 on one thread (median of 5 trials),\n"
    "  auto-correct latency of a 100-point stroke (median of --runs), and the compute rate of this\n"
    "  machine for the layer sizes involved; with --torch, runs the PyTorch reference's bench\n"
    "  (/usr/bin/python3 PATH bench --bench-threads 1) in the same run and prints the ratios\n";

using clock_type = std::chrono::steady_clock;
double seconds_since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }

double train_rate(const std::string& mode, int steps) {
  TrainingInfo info;
  info.mode = mode;
  info.steps = 1000000;
  info.pool_per_class = 64;
  Trainer trainer(ModelConfig{}, info);
  for (int i = 0; i < 30; ++i) trainer.step();
  std::vector<double> rates;
  for (int trial = 0; trial < 5; ++trial) {
    const auto t0 = clock_type::now();
    for (int i = 0; i < steps; ++i) trainer.step();
    rates.push_back(steps / seconds_since(t0));
  }
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

double gemm_gflops() {
  // The arithmetic of one auto-correct, as plain matrix products: the yardstick for latency.
  Mat<float> X = Mat<float>::Random(100, 128), W = Mat<float>::Random(128, 128), Y(100, 128);
  const int reps = 2000;
  const auto t0 = clock_type::now();
  for (int i = 0; i < reps; ++i) {
    Y.noalias() = X * W;
    X(0, 0) = Y(1, 1) * 1e-9f;
  }
  return 2.0 * 100 * 128 * 128 * reps / seconds_since(t0) / 1e9;
}

}  // namespace

int cmd_bench(const Argv& argv) {
  const Args a(argv, {"--steps", "--runs", "--torch"}, {});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const int steps = static_cast<int>(a.integer("--steps", 200, 10, 1000000));
  const int runs = static_cast<int>(a.integer("--runs", 3000, 10, 10000000));

  const double gan = train_rate("gan", steps), cnmp = train_rate("cnmp", steps);
  std::printf("training steps/s (batch 32, 1 thread): gan-cnmp %.1f  cnmp %.1f\n", gan, cnmp);

  const Model model = untrained_model();
  Rng rng(5);
  const Stroke stroke = [&] {
    Stroke s = human_like_drawing(builtin_vocabulary(), builtin_vocabulary().find("square"), rng).joined();
    const Polyline p = resample_open(positions(s), 100);
    Stroke out;
    for (const Point2& q : p) out.push_back({q.x, q.y, NAN});
    return out;
  }();
  for (int i = 0; i < 200; ++i) correct(model, stroke);
  std::vector<double> us;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = clock_type::now();
    const ShapeResult r = correct(model, stroke);
    us.push_back(seconds_since(t0) * 1e6);
    if (!std::isfinite(r.points[0].x)) return 1;
  }
  std::sort(us.begin(), us.end());
  const double lat = us[us.size() / 2];
  // Multiply-adds of one auto-correct: encoder 100 x (3x128 + 128x128), the 128x128 third layer
  // once, decoder 100 x (128 + 2 x 128x128 + 128x4) plus its shared 128x128 part once.
  const double flops = 2.0 * (100 * (3 * 128 + 128 * 128) + 2 * 128 * 128 + 100 * (128 + 2 * 128 * 128 + 128 * 4));
  const double gf = gemm_gflops();
  std::printf("auto-correct latency (100-point stroke, 1 thread): median %.1f us, p90 %.1f us\n", lat,
              us[us.size() * 9 / 10]);
  std::printf("  network arithmetic %.2f MFLOP per stroke; this machine's 100x128x128 GEMM rate %.1f GFLOP/s "
              "-> floor %.1f us\n",
              flops / 1e6, gf, flops / (gf * 1e9) * 1e6);

  if (a.has("--torch")) {
    const std::string cmd = "env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 '" + a.str("--torch") +
                            "' bench --bench-threads 1 2>/dev/null";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    if (!pipe) throw std::runtime_error("cannot run " + cmd);
    std::string out;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe.get())) out += buf;
    const auto first_line = out.substr(0, out.find('\n'));
    const auto j = nlohmann::json::parse(first_line, nullptr, false);
    if (j.is_discarded() || !j.contains("1")) throw std::runtime_error("could not read the PyTorch bench output: " + out);
    const double tg = j["1"]["train_steps_per_s_gancnmp"]["median"], tc = j["1"]["train_steps_per_s_cnmp"]["median"];
    const double tl = j["1"]["autocorrect_latency"]["eager_us"]["median"];
    std::printf("pytorch reference (same run): gan-cnmp %.1f steps/s, cnmp %.1f steps/s, auto-correct %.1f us\n", tg, tc, tl);
    std::printf("ratios: training gan-cnmp %.2fx, cnmp %.2fx; auto-correct latency %.2fx faster\n", gan / tg, cnmp / tc,
                tl / lat);
  }
  return 0;
}

}  // namespace gancnmp::cli
