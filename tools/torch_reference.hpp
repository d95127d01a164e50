// The PyTorch reference (shared/peers/torch_gancnmp.py) run for `gancnmp bench --torch`, and
// the judgement whether it is configured to be compared with: the same threads as the native
// side, no OpenBLAS overrides, an optimised BLAS, and a step rate its own matrix products
// account for. A reference that fails any of these gets no ratio, and the reasons are printed.
#pragma once

#include <string>
#include <vector>

namespace gancnmp::cli {

struct ReferenceRun {
  std::string description;  // torch version, threads and BLAS, several lines for the terminal
  double gan_steps_per_s = 0, cnmp_steps_per_s = 0;          // whole runs, start-up included
  double gan_cpu_steps_per_s = 0, cnmp_cpu_steps_per_s = 0;  // the same over CPU time
  double gan_startup_s = 0, import_s = 0;
  double autocorrect_us = 0;
  double gemm_limit_steps_per_s = 0;  // what its matrix products alone allow for a GAN-CNMP step
  std::vector<std::string> problems;  // why it is not fit to compare with (empty: it is)
};

struct ReferenceOptions {
  std::string script;      // torch_gancnmp.py
  int threads = 1;         // the native side's thread count
  int steps = 2000, batch = 32, latency_runs = 3000;
  bool clean_env = true;   // run it with OPENBLAS_CORETYPE/L2_SIZE unset and threads pinned
};

// Runs /usr/bin/python3 on the bench script this binary carries; throws std::runtime_error
// when it cannot run or its output cannot be read.
ReferenceRun run_reference(const ReferenceOptions& o);

}  // namespace gancnmp::cli
