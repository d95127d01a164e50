#!/usr/bin/python3
"""The PyTorch reference measured for `gancnmp bench --torch` (the binary carries this file).

Loads the reference implementation (shared/peers/torch_gancnmp.py, read-only: it is imported,
not edited) and measures it the way the native side is measured in the same run:
  * a whole training run of --steps steps at --batch on --threads threads, timed from before the
    trainer is built (its data and weights: start-up included) to after the last step, GAN-CNMP
    and plain CNMP;
  * auto-correct latency (100 observations, 100 targets, batch 1), median of --latency-runs;
  * how it is configured, so that a slow reference is explained rather than taken as a ratio:
    torch's thread counts and parallel backend, the BLAS library it loaded (and, for OpenBLAS,
    its kernel and thread count), the environment variables that change them;
  * the rate of its own matrix products for the shapes of one GAN-CNMP step, and from it the
    step rate that the products alone would allow.
Prints one JSON object on stdout. The caller decides whether the reference is fit to compare.
"""
import argparse
import ctypes
import importlib.util
import json
import os
import re
import statistics
import sys
import time

T_START = time.perf_counter()
import torch  # noqa: E402  (timed: importing torch is part of the reference's start-up)

IMPORT_S = time.perf_counter() - T_START

ENV_VARS = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS",
            "GOTO_NUM_THREADS", "BLIS_NUM_THREADS")


def load_reference(path):
    spec = importlib.util.spec_from_file_location("torch_gancnmp_reference", path)
    if spec is None or spec.loader is None:
        raise SystemExit(f"cannot load the reference from {path}")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def blas_info():
    """The BLAS shared library this process has mapped (torch links it), and what it says of itself."""
    torch.mm(torch.ones(8, 8), torch.ones(8, 8))  # make sure any lazily loaded BLAS is in
    with open("/proc/self/maps") as f:
        paths = sorted({line.split()[-1] for line in f if re.search(r"(blas|blis|mkl_rt|mkl_core|atlas)[^/]*\.so", line)})
    info = {"libraries": paths, "vendor": "unknown", "version": "", "core": "", "threads": None}
    for p in paths:
        try:
            lib = ctypes.CDLL(p)
        except OSError:
            continue
        if hasattr(lib, "openblas_get_config"):
            lib.openblas_get_config.restype = ctypes.c_char_p
            lib.openblas_get_corename.restype = ctypes.c_char_p
            info.update(vendor="OpenBLAS", version=lib.openblas_get_config().decode(),
                        core=lib.openblas_get_corename().decode(), threads=int(lib.openblas_get_num_threads()))
            return info
        if hasattr(lib, "bli_info_get_version_str"):
            lib.bli_info_get_version_str.restype = ctypes.c_char_p
            info.update(vendor="BLIS", version=lib.bli_info_get_version_str().decode())
            return info
        if hasattr(lib, "MKL_Get_Max_Threads"):
            info.update(vendor="MKL", threads=int(lib.MKL_Get_Max_Threads()))
            return info
        if hasattr(lib, "ATL_xerbla"):
            info.update(vendor="ATLAS")
            return info
    # Debian's libblas3 (Netlib's reference Fortran code): no vendor functions at all.
    if any(re.search(r"/blas/libblas\.so", os.path.realpath(p)) for p in paths):
        info["vendor"] = "Netlib reference BLAS (libblas3)"
    return info


def step_gemms(batch, obs, targets, hidden=128):
    """(n, k, m) of every matrix product of one reference GAN-CNMP step, forward and backward.

    The reference encodes all `obs` observations of every drawing (a mask picks the first n_b),
    decodes `targets` query times per drawing, and runs the small discriminator three times.
    For Y[n,m] = X[n,k] W[k,m] the backward pass has dW = X^T dY and (but for the first layer of
    a network whose input needs no gradient) dX = dY W^T.
    """
    out = []

    def layer(n, k, m, need_dx=True):
        out.append((n, k, m))       # forward
        out.append((k, n, m))       # dW = X^T dY
        if need_dx:
            out.append((n, m, k))   # dX = dY W^T

    e, d = batch * obs, batch * targets
    layer(e, 3, hidden, need_dx=False)
    layer(e, hidden, hidden)
    layer(e, hidden, hidden)
    layer(d, hidden + 1, hidden)
    layer(d, hidden, hidden)
    layer(d, hidden, hidden)
    layer(d, hidden, 4)
    for _ in range(3):  # D on fake, on real (its own step), on fake again (the generator's)
        for k, m in ((2 * targets, 16), (16, 16), (16, 4), (4, 1)):
            layer(batch, k, m)
    return out


def gemm_seconds(shapes, reps):
    """Time of the given products, each timed on its own as torch.mm (best of three blocks)."""
    total = 0.0
    for n, k, m in shapes:
        a, b = torch.randn(n, k), torch.randn(k, m)
        for _ in range(20):
            torch.mm(a, b)
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            for _ in range(reps):
                torch.mm(a, b)
            best = min(best, (time.perf_counter() - t0) / reps)
        total += best
    return total


def train_run(ref, gan, batch, steps, seed):
    # CPU time beside wall time: on a machine that other work shares, the former is steadier.
    t0, c0 = time.perf_counter(), time.process_time()
    tr = ref.Trainer(gan, batch, seed)
    t_built = time.perf_counter()
    for _ in range(steps):
        tr.step()
    t1, c1 = time.perf_counter(), time.process_time()
    return {"steps_per_s": steps / (t1 - t0), "cpu_steps_per_s": steps / (c1 - c0), "startup_s": t_built - t0,
            "seconds": t1 - t0}


def latency_us(ref, runs):
    t, Y = ref.make_shapes()
    tq = torch.from_numpy(t).unsqueeze(1)
    obs = torch.from_numpy(__import__("numpy").concatenate([t[:, None], Y[0]], 1))  # 100 observations
    model = ref.CNMP().eval()
    us = []
    with torch.inference_mode():
        for _ in range(max(10, runs // 10)):
            model.autocorrect(obs, tq)
        for _ in range(runs):
            t0 = time.perf_counter()
            model.autocorrect(obs, tq)
            us.append((time.perf_counter() - t0) * 1e6)
    us.sort()
    return {"median": statistics.median(us), "p90": us[len(us) * 9 // 10]}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--reference", required=True, help="path of torch_gancnmp.py")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--batch", type=int, default=32)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--latency-runs", type=int, default=3000)
    a = p.parse_args()

    ref = load_reference(a.reference)
    torch.set_num_threads(a.threads)
    config = torch.__config__.show()
    parallel = torch.__config__.parallel_info()
    omp = re.search(r"omp_get_max_threads\(\) : (\d+)", parallel)
    res = {
        "torch": torch.__version__,
        "python": sys.executable,
        "import_s": IMPORT_S,
        "threads": {
            "requested": a.threads,
            "torch": torch.get_num_threads(),
            "interop": torch.get_num_interop_threads(),
            "openmp": int(omp.group(1)) if omp else None,
        },
        "parallel_backend": (re.search(r"ATen parallel backend: (.*)", parallel) or [None, ""])[1].strip(),
        "blas_info_built": (re.search(r"BLAS_INFO=([^,\s]+)", config) or [None, ""])[1],
        "cpu_capability": (re.search(r"CPU capability usage: (\S+)", config) or [None, ""])[1],
        "parallel_info": parallel,
        "env": {k: os.environ[k] for k in ENV_VARS if k in os.environ},
        "blas": blas_info(),
        "batch": a.batch,
        "steps": a.steps,
    }
    shapes = step_gemms(a.batch, ref.MAX_OBS, 2 * ref.WIN + 1, ref.HID)
    flops = sum(2.0 * n * k * m for n, k, m in shapes)
    g = gemm_seconds(shapes, reps=200)
    res["gemm"] = {"flop_per_step": flops, "seconds_per_step": g, "gflops": flops / g / 1e9,
                   "steps_per_s_limit": 1.0 / g}
    res["train_gancnmp"] = train_run(ref, True, a.batch, a.steps, a.seed)
    res["train_cnmp"] = train_run(ref, False, a.batch, a.steps, a.seed)
    res["autocorrect_us"] = latency_us(ref, a.latency_runs)
    print(json.dumps(res), flush=True)


if __name__ == "__main__":
    main()
