// gancnmp scaling: how the cost of the network grows with the number of observations, of
// target timesteps and with the training batch, next to this machine's GEMM rate for the same
// matrix sizes (the compute limit these numbers should be read against). Markdown out.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "args.hpp"
#include "atomic_file.hpp"
#include "commands.hpp"
#include "gancnmp.hpp"

namespace gancnmp::cli {

namespace {

const char* kHelp =
    "usage: gancnmp scaling [--out FILE.md] [--quick]\n"
    "  one thread; prints (and writes) Markdown tables: CNMP forward time vs observations n and\n"
    "  targets T, training steps/s vs batch (GAN-CNMP and CNMP), and the GEMM rate [N,128]x[128,128]\n";

using clock_type = std::chrono::steady_clock;
double since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }

// Median seconds of f over `reps` calls (after a warm-up).
template <class F> double time_median(F&& f, int reps) {
  for (int i = 0; i < std::max(3, reps / 10); ++i) f();
  std::vector<double> v;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = clock_type::now();
    f();
    v.push_back(since(t0));
  }
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double gemm_rate(int N, int reps) {
  Mat<float> X = Mat<float>::Random(N, 128), W = Mat<float>::Random(128, 128), Y(N, 128);
  const double s = time_median([&] {
    Y.noalias() = X * W;
    X(0, 0) = Y(0, 1) * 1e-9f;
  }, reps);
  return 2.0 * N * 128 * 128 / s / 1e9;
}

double forward_flops(int n, int T, int H = 128) {
  return 2.0 * (n * (3.0 * H + H * H) + H * H + H * H + T * (H + 2.0 * H * H + 4.0 * H));
}

}  // namespace

int cmd_scaling(const Argv& argv) {
  const Args a(argv, {"--out"}, {"--quick"});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const bool quick = a.has("--quick");
  const int reps = quick ? 100 : 400;
  std::string md;
  char buf[512];

  TrainingInfo info;
  info.steps = 1;
  info.pool_per_class = 1;
  const Model model = Trainer(ModelConfig{}, info).snapshot();
  auto forward = [&](int n, int T) {
    CnmpBatch<float> b;
    b.obs = Mat<float>::Random(n, 3);
    b.obs_count = {n};
    b.queries_per_drawing = T;
    b.query_t = Mat<float>::Random(T, 1);
    CnmpCache<float> cache;
    return time_median([&] { cnmp_forward(model.cnmp, b, cache); }, reps);
  };

  md += "### GEMM rate of this machine (one thread, float, [N,128] x [128,128])\n\n| N | GFLOP/s |\n|---:|---:|\n";
  double peak = 0;
  for (int N : {11, 100, 352, 1000}) {
    const double g = gemm_rate(N, reps);
    peak = std::max(peak, g);
    std::snprintf(buf, sizeof buf, "| %d | %.1f |\n", N, g);
    md += buf;
  }
  md += "\n### One CNMP forward pass (one drawing, one thread)\n\n"
        "| observations n | targets T | time (us) | MFLOP | GFLOP/s | share of best GEMM rate |\n"
        "|---:|---:|---:|---:|---:|---:|\n";
  auto row = [&](int n, int T) {
    const double s = forward(n, T), f = forward_flops(n, T);
    std::snprintf(buf, sizeof buf, "| %d | %d | %.1f | %.2f | %.1f | %.0f%% |\n", n, T, s * 1e6, f / 1e6, f / s / 1e9,
                  100 * f / s / 1e9 / peak);
    md += buf;
  };
  for (int n : {1, 10, 25, 100, 400}) row(n, 100);
  for (int T : {11, 400, 1000}) row(100, T);

  md += "\n### Training step (M = 100, 11-step target windows, 1..25 observations, one thread)\n\n"
        "| batch | GAN-CNMP steps/s | CNMP steps/s | GAN-CNMP drawings/s | CNMP drawings/s |\n|---:|---:|---:|---:|---:|\n";
  for (int B : {8, 32, 128}) {
    double rate[2];
    for (int m = 0; m < 2; ++m) {
      TrainingInfo ti;
      ti.mode = m ? "cnmp" : "gan";
      ti.steps = 1000000;
      ti.batch = B;
      ti.pool_per_class = 64;
      Trainer trainer(ModelConfig{}, ti);
      const int steps = std::max(20, (quick ? 1600 : 6400) / B);
      rate[m] = 1.0 / time_median([&] { trainer.step(); }, steps);
    }
    std::snprintf(buf, sizeof buf, "| %d | %.0f | %.0f | %.0f | %.0f |\n", B, rate[0], rate[1], rate[0] * B, rate[1] * B);
    md += buf;
  }
  std::fputs(md.c_str(), stdout);
  if (a.has("--out")) write_file_atomic(a.str("--out"), md);
  return 0;
}

}  // namespace gancnmp::cli
