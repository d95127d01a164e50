#include "torch_reference.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "torch_reference_bench.hpp"

namespace gancnmp::cli {

namespace {

// A healthy reference (OpenBLAS, one thread) spends about a third of a GAN-CNMP step in its
// matrix products, the rest in eager PyTorch's per-operation overhead. Far less than this
// share means the steps are slowed by something the products are not (threads fighting over
// cores, a BLAS slower inside the step than alone), and the comparison would be of that.
constexpr double kMinGemmShare = 0.1;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void judge(const nlohmann::json& j, const ReferenceOptions& o, ReferenceRun& r) {
  const auto& th = j["threads"];
  const std::string want = std::to_string(o.threads);
  if (th["torch"].get<int>() != o.threads)
    r.problems.push_back("torch.get_num_threads() is " + std::to_string(th["torch"].get<int>()) +
                         ", the native side uses " + want);
  if (!th["openmp"].is_null() && th["openmp"].get<int>() != o.threads)
    r.problems.push_back("OpenMP runs " + std::to_string(th["openmp"].get<int>()) + " threads, the native side " + want);
  const auto& blas = j["blas"];
  if (!blas["threads"].is_null() && blas["threads"].get<int>() != o.threads)
    r.problems.push_back(blas["vendor"].get<std::string>() + " runs " + std::to_string(blas["threads"].get<int>()) +
                         " threads of its own, the native side " + want +
                         " (set OPENBLAS_NUM_THREADS, or leave --torch-env clean)");
  for (const char* v : {"OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"})
    if (j["env"].contains(v))
      r.problems.push_back(std::string(v) + "=" + j["env"][v].get<std::string>() +
                           " is set for the reference: it overrides OpenBLAS's own choice of kernel or cache size");
  const std::string vendor = blas["vendor"];
  if (vendor.rfind("Netlib", 0) == 0)
    r.problems.push_back("it uses " + vendor +
                         ", plain loops ~50x slower than an optimised BLAS: install one (apt-get install libopenblas0)");
  // Over CPU time: the machine's other work then slows the run and the products alike.
  const double limit = j["gemm"]["steps_per_s_limit"], gan = j["train_gancnmp"]["cpu_steps_per_s"];
  if (gan < kMinGemmShare * limit)
    r.problems.push_back("its GAN-CNMP rate, " + fmt("%.1f", gan) + " steps/s of CPU time, is " +
                         fmt("%.0f%%", 100 * gan / limit) + " of the " + fmt("%.0f", limit) +
                         " steps/s its own matrix products allow (a healthy run: " + fmt("%.0f%%", 100 * kMinGemmShare) +
                         " or more): something else slows its steps");
}

std::string describe(const nlohmann::json& j) {
  const auto& th = j["threads"];
  const auto& blas = j["blas"];
  std::string s = "  torch " + j["torch"].get<std::string>() + " (" + j["python"].get<std::string>() +
                  "), torch.get_num_threads() " + std::to_string(th["torch"].get<int>()) + ", interop " +
                  std::to_string(th["interop"].get<int>()) + ", OpenMP " +
                  (th["openmp"].is_null() ? std::string("?") : std::to_string(th["openmp"].get<int>())) + ", backend " +
                  j["parallel_backend"].get<std::string>() + ", built with BLAS_INFO=" +
                  j["blas_info_built"].get<std::string>() + ", CPU capability " + j["cpu_capability"].get<std::string>() +
                  "\n  BLAS in use: " + blas["vendor"].get<std::string>();
  if (!blas["version"].get<std::string>().empty()) s += " (" + blas["version"].get<std::string>() + ")";
  if (!blas["core"].get<std::string>().empty()) s += ", kernel " + blas["core"].get<std::string>();
  if (!blas["threads"].is_null()) s += ", " + std::to_string(blas["threads"].get<int>()) + " thread(s)";
  s += "; loaded:";
  for (const auto& p : blas["libraries"]) s += " " + p.get<std::string>();
  s += "\n  environment:";
  if (j["env"].empty()) s += " (none of the thread or OpenBLAS variables set)";
  for (const auto& [k, v] : j["env"].items()) s += " " + k + "=" + v.get<std::string>();
  const auto& g = j["gemm"];
  s += "\n  its matrix products for one GAN-CNMP step: " + fmt("%.0f", g["flop_per_step"].get<double>() / 1e6) +
       " MFLOP at " + fmt("%.1f", g["gflops"].get<double>()) + " GFLOP/s -> at most " +
       fmt("%.0f", g["steps_per_s_limit"].get<double>()) + " steps/s";
  return s;
}

}  // namespace

ReferenceRun run_reference(const ReferenceOptions& o) {
  TempFile script("gancnmp_torch_bench_"), out("gancnmp_torch_out_");
  {
    std::ofstream f(script.path());
    f << kTorchReferenceBenchPy;
    if (!f) throw std::runtime_error("cannot write " + script.path());
  }
  const std::string n = std::to_string(o.threads);
  const std::vector<std::string> env =
      o.clean_env ? environment_with({"OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"},
                                     {"OMP_NUM_THREADS=" + n, "OPENBLAS_NUM_THREADS=" + n, "MKL_NUM_THREADS=" + n})
                  : environment_with({}, {});
  const ChildRun run = run_child({"/usr/bin/python3", script.path(), "--reference", o.script, "--threads", n, "--steps",
                                  std::to_string(o.steps), "--batch", std::to_string(o.batch), "--latency-runs",
                                  std::to_string(o.latency_runs)},
                                 env, "", out.path());
  const std::string text = slurp(out.path());
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (run.status != 0 || j.is_discarded() || !j.is_object() || !j.contains("train_gancnmp"))
    throw std::runtime_error("the PyTorch reference did not run (/usr/bin/python3 with python3-torch, and " + o.script +
                             "; exit status " + std::to_string(run.status) + "): " + text.substr(0, 2000));
  ReferenceRun r;
  r.description = describe(j);
  r.gan_steps_per_s = j["train_gancnmp"]["steps_per_s"];
  r.cnmp_steps_per_s = j["train_cnmp"]["steps_per_s"];
  r.gan_cpu_steps_per_s = j["train_gancnmp"]["cpu_steps_per_s"];
  r.cnmp_cpu_steps_per_s = j["train_cnmp"]["cpu_steps_per_s"];
  r.gan_startup_s = j["train_gancnmp"]["startup_s"];
  r.import_s = j["import_s"];
  r.autocorrect_us = j["autocorrect_us"]["median"];
  r.gemm_limit_steps_per_s = j["gemm"]["steps_per_s_limit"];
  judge(j, o, r);
  return r;
}

}  // namespace gancnmp::cli
