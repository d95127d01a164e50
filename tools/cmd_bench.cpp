// gancnmp bench: native training steps/s (GAN-CNMP and CNMP, whole runs, one thread),
// auto-correct latency, optionally the `correct` command's cost per stroke end to end beside
// the core's on the same strokes, and optionally the PyTorch reference measured in the same
// run for ratios (refused, with the reasons, when the reference is not configured like for like).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

#include <Eigen/Core>

#include "answer_lines.hpp"
#include "args.hpp"
#include "child_process.hpp"
#include "cnmp_exact_inference.hpp"
#include "commands.hpp"
#include "gancnmp.hpp"
#include "model_loader.hpp"
#include "torch_reference.hpp"

namespace gancnmp::cli {

namespace {

const char* kHelp =
    "usage: gancnmp bench [--steps N] [--runs N] [--pool N] [--no-train]\n"
    "                     [--model FILE [--strokes N] [--strokes-out FILE]]\n"
    "                     [--torch PATH/torch_gancnmp.py [--torch-env clean|inherit]]\n"
    "  training: one whole run of --steps (default 2000) GAN-CNMP and CNMP steps at batch 32 on\n"
    "    one thread, timed from building the trainer (its pool of --pool drawings per class,\n"
    "    default 64) to the last step: start-up included; steps/s over wall and CPU time\n"
    "  auto-correct latency of a 100-point stroke (median of --runs, default 3000) and the\n"
    "    compute rate of this machine for the layer sizes involved\n"
    "  --model: `gancnmp correct --model FILE` over --strokes (default 2000) human-like strokes of\n"
    "    about 60 points, end to end (process start and model load included), per stroke, beside\n"
    "    the core's correct() on the same strokes, and the ratios; --strokes-out keeps the input\n"
    "  --torch: the PyTorch reference (/usr/bin/python3) the same way in the same run: its threads\n"
    "    and BLAS are printed, and no ratio is given if it is misconfigured (threads unlike the\n"
    "    native side's, OPENBLAS_CORETYPE/OPENBLAS_L2_SIZE set, Netlib's reference BLAS, or steps\n"
    "    far slower than its own matrix products allow); --torch-env clean (default) runs it with\n"
    "    those variables unset and its threads pinned to the native side's, inherit as it is\n";

using clock_type = std::chrono::steady_clock;
double seconds_since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct TrainRun {
  double steps_per_s = 0, cpu_steps_per_s = 0, startup_s = 0;
};

TrainRun train_run(const std::string& mode, int steps, int pool) {
  TrainingInfo info;
  info.mode = mode;
  info.steps = steps;
  info.pool_per_class = pool;
  const auto t0 = clock_type::now();
  const double c0 = cpu_seconds();
  Trainer trainer(ModelConfig{}, info);
  TrainRun r;
  r.startup_s = seconds_since(t0);
  for (int i = 0; i < steps; ++i) trainer.step();
  r.steps_per_s = steps / seconds_since(t0);
  r.cpu_steps_per_s = steps / (cpu_seconds() - c0);
  return r;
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

// The network alone, as the reference's auto-correct times it: 100 observations encoded,
// 100 query times decoded, batch 1 (no pose search, no outline placing). `as_correct`: the
// forward pass correct() runs (cnmp_exact_inference.hpp on AVX-512), else Eigen's cnmp_forward.
double network_forward_us(const Model& model, int runs, bool as_correct) {
  CnmpBatch<float> batch;
  batch.obs.resize(100, 3);
  const Polyline& loop = model.targets[0][0];
  for (int i = 0; i < 100; ++i) {
    const Point2 p = loop[static_cast<std::size_t>(i) % loop.size()];
    batch.obs.row(i) << static_cast<float>(i) / 99, static_cast<float>(p.x), static_cast<float>(p.y);
  }
  batch.obs_count = {100};
  batch.queries_per_drawing = 100;
  batch.query_t.resize(100, 1);
  for (int j = 0; j < 100; ++j) batch.query_t(j, 0) = static_cast<float>(j) / 99;
  CnmpCache<float> cache;
  std::vector<double> us;
  for (int i = 0; i < runs + runs / 10; ++i) {
    const auto t0 = clock_type::now();
    if (as_correct && kExactInference) cnmp_forward_exact(model.cnmp, model.cnmp_rows, batch, cache);
    else cnmp_forward(model.cnmp, batch, cache);
    if (i >= runs / 10) us.push_back(seconds_since(t0) * 1e6);
  }
  std::sort(us.begin(), us.end());
  return us[us.size() / 2];
}

struct Latency {
  double correct_us = 0, network_us = 0;
};

Latency autocorrect_latency_us(int runs) {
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
    if (!std::isfinite(r.points[0].x)) throw std::runtime_error("auto-correct gave a non-finite result");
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
              "-> dense floor %.1f us\n",
              flops / 1e6, gf, flops / (gf * 1e9) * 1e6);
  const double net = network_forward_us(model, runs, /*as_correct=*/true);
  std::printf("  of which the network forward alone (100 observations, 100 targets): median %.1f us", net);
  if (kExactInference)
    std::printf(" (skipping zero inputs; Eigen's dense cnmp_forward: %.1f us)", network_forward_us(model, runs, false));
  std::printf("\n");
  return {lat, net};
}

// Human-like strokes of every shape of the vocabulary, in turn, each resampled to 50-70 points
// with a pen time every 10 ms: what a drawing page hands the tool.
std::vector<Stroke> cli_strokes(int n) {
  const Vocabulary& v = builtin_vocabulary();
  Rng rng(17);
  std::vector<Stroke> out;
  for (int i = 0; i < n; ++i) {
    const HumanDrawing h = human_like_drawing(v, i % static_cast<int>(v.shapes.size()), rng);
    const Polyline p = resample_open(positions(h.joined()), rng.integer(50, 70));
    Stroke s;
    for (std::size_t k = 0; k < p.size(); ++k) s.push_back({p[k].x, p[k].y, 10.0 * static_cast<double>(k)});
    out.push_back(std::move(s));
  }
  return out;
}

std::string request_line(const Stroke& s) {
  std::string line = "{\"points\": [";
  char buf[96];
  for (std::size_t k = 0; k < s.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s[%.2f, %.2f, %.0f]", k ? ", " : "", s[k].x, s[k].y, s[k].t);
    line += buf;
  }
  return line + "]}";
}

void cli_bench(const std::string& model_path, int n, const std::string& strokes_out, double latency_us) {
  const std::vector<Stroke> strokes = cli_strokes(n);
  TempFile in_tmp("gancnmp_bench_in_"), out_tmp("gancnmp_bench_out_");
  const std::string in_path = strokes_out.empty() ? in_tmp.path() : strokes_out;
  std::vector<std::string> lines;
  std::size_t points = 0;
  {
    std::ofstream f(in_path);
    for (const Stroke& s : strokes) {
      lines.push_back(request_line(s));
      f << lines.back() << '\n';
      points += s.size();
    }
    if (!f) throw std::runtime_error("cannot write " + in_path);
  }

  // The core on the same strokes, after loading the model; and its parts, each timed alone.
  auto t0 = clock_type::now();
  const Model model = load_model_file(model_path);
  const double load_s = seconds_since(t0);
  std::vector<StrokeRequest> reqs;
  t0 = clock_type::now();
  for (const std::string& l : lines) reqs.push_back(parse_stroke_request(l));
  const double parse_us = seconds_since(t0) / n * 1e6;
  std::vector<ShapeResult> results;
  t0 = clock_type::now();
  for (const StrokeRequest& r : reqs) results.push_back(correct(model, r.strokes[0]));
  const double core_us = seconds_since(t0) / n * 1e6;
  std::size_t bytes = 0;
  t0 = clock_type::now();
  for (const ShapeResult& r : results) bytes += result_to_json(r).size();
  const double print_us = seconds_since(t0) / n * 1e6;

  // The command end to end on one thread and on the default --jobs (which must answer the same
  // bytes), and its start-up alone (no input).
  const std::string self = self_executable();
  const std::vector<std::string> env = environment_with({}, {});
  const ChildRun empty = run_child({self, "correct", "--model", model_path}, env, "", "");
  const int jobs = default_jobs();
  TempFile out_jobs_tmp("gancnmp_bench_out_jobs_");
  const ChildRun one = run_child({self, "correct", "--jobs", "1", "--model", model_path}, env, in_path, out_tmp.path());
  const ChildRun many =
      run_child({self, "correct", "--jobs", std::to_string(jobs), "--model", model_path}, env, in_path, out_jobs_tmp.path());
  const std::string answers = read_file(out_tmp.path(), std::size_t{1} << 30);
  int answered = 0;
  std::istringstream answer_lines(answers);
  for (std::string l; std::getline(answer_lines, l);) answered += l.rfind("{\"error\"", 0) != 0;
  if (empty.status != 0 || one.status != 0 || answered != n)
    throw std::runtime_error("gancnmp correct answered " + std::to_string(answered) + " of " + std::to_string(n) +
                             " strokes (exit status " + std::to_string(one.status) + ")");
  if (many.status != 0 || read_file(out_jobs_tmp.path(), std::size_t{1} << 30) != answers)
    throw std::runtime_error("gancnmp correct --jobs " + std::to_string(jobs) + " did not answer as --jobs 1 did");
  const double cli_us = one.seconds / n * 1e6;
  std::printf("cli: gancnmp correct over %d strokes of %.0f points on average (%s), end to end:\n", n,
              static_cast<double>(points) / n, model_path.c_str());
  std::printf("  one thread (--jobs 1): %.1f us per stroke (%.2f s; %.1f us CPU per stroke)\n", cli_us, one.seconds,
              one.cpu_seconds / n * 1e6);
  std::printf("  the default, --jobs %d (this machine's threads): %.1f us per stroke (%.2f s; %.1f us CPU per "
              "stroke), the same answers\n",
              jobs, many.seconds / n * 1e6, many.seconds, many.cpu_seconds / n * 1e6);
  std::printf("  its start-up alone %.0f ms (model load in process %.0f ms)\n", empty.seconds * 1e3, load_s * 1e3);
  std::printf("  core on the same strokes, per stroke: correct() %.1f us, parse %.1f us, answer %.1f us (%.0f bytes)\n",
              core_us, parse_us, print_us, static_cast<double>(bytes) / n);
  std::printf("  ratios: cli (one thread) / core correct() %.2fx; cli (one thread) / auto-correct latency figure %.2fx\n",
              cli_us / core_us, cli_us / latency_us);
}

}  // namespace

int cmd_bench(const Argv& argv) {
  const Args a(argv, {"--steps", "--runs", "--pool", "--torch", "--torch-env", "--model", "--strokes", "--strokes-out"},
               {"--no-train"});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const int steps = static_cast<int>(a.integer("--steps", 2000, 10, 1000000));
  const int runs = static_cast<int>(a.integer("--runs", 3000, 10, 10000000));
  const int pool = static_cast<int>(a.integer("--pool", 64, 1, 100000));
  const std::string torch_env = a.str("--torch-env", "clean");
  if (torch_env != "clean" && torch_env != "inherit")
    throw UsageError("--torch-env must be clean or inherit, got '" + torch_env + "'");
  const bool train = !a.has("--no-train");
  if (!train && a.has("--torch")) throw UsageError("--torch compares training too: drop --no-train");
  const int threads = Eigen::nbThreads();

  TrainRun gan, cnmp;
  if (train) {
    gan = train_run("gan", steps, pool);
    cnmp = train_run("cnmp", steps, pool);
    std::printf("training, one run of %d steps (batch 32, %d thread, pool %d per class), start-up included:\n", steps,
                threads, pool);
    std::printf("  gan-cnmp %.1f steps/s (CPU time: %.1f), start-up %.2f s; cnmp %.1f steps/s (CPU time: %.1f)\n",
                gan.steps_per_s, gan.cpu_steps_per_s, gan.startup_s, cnmp.steps_per_s, cnmp.cpu_steps_per_s);
  }
  const Latency lat = autocorrect_latency_us(runs);
  if (a.has("--model"))
    cli_bench(a.str("--model"), static_cast<int>(a.integer("--strokes", 2000, 10, 1000000)), a.str("--strokes-out"),
              lat.correct_us);

  if (a.has("--torch")) {
    ReferenceOptions o;
    o.script = a.str("--torch");
    o.threads = threads;
    o.steps = steps;
    o.latency_runs = std::min(runs, 3000);
    o.clean_env = torch_env == "clean";
    const ReferenceRun t = run_reference(o);
    std::printf("pytorch reference (same run, same batch, threads and steps; --torch-env %s):\n%s\n", torch_env.c_str(),
                t.description.c_str());
    std::printf("  gan-cnmp %.1f steps/s (CPU time: %.1f), cnmp %.1f steps/s (CPU time: %.1f), start-up %.2f s "
                "(+ %.1f s importing torch), auto-correct (the network alone) %.1f us\n",
                t.gan_steps_per_s, t.gan_cpu_steps_per_s, t.cnmp_steps_per_s, t.cnmp_cpu_steps_per_s, t.gan_startup_s,
                t.import_s, t.autocorrect_us);
    if (!t.problems.empty()) {
      std::printf("no ratio: the reference is not configured like the native side:\n");
      for (const std::string& p : t.problems) std::printf("  - %s\n", p.c_str());
      return 1;
    }
    // The reference's auto-correct is the network alone: compared with the native network.
    std::printf("ratios (native / reference): training gan-cnmp %.2fx (CPU time %.2fx), cnmp %.2fx (CPU time %.2fx); "
                "network forward %.2fx as fast\n",
                gan.steps_per_s / t.gan_steps_per_s, gan.cpu_steps_per_s / t.gan_cpu_steps_per_s,
                cnmp.steps_per_s / t.cnmp_steps_per_s, cnmp.cpu_steps_per_s / t.cnmp_cpu_steps_per_s,
                t.autocorrect_us / lat.network_us);
  }
  return 0;
}

}  // namespace gancnmp::cli
