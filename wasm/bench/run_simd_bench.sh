#!/usr/bin/env bash
# Builds wasm/bench/eigen_gemm_bench.cpp with each candidate SIMD configuration and runs it
# in node (plus a native -march=native build for reference). Usage: wasm/bench/run_simd_bench.sh
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
wasm_dir="$(dirname "$here")"
out="${TMPDIR:-/tmp}/gancnmp_simd_bench"
mkdir -p "$out"
export NODE_PATH="${NODE_PATH:-/usr/share/nodejs}"   # emcc 3.1.6 needs acorn from here
src="$here/eigen_gemm_bench.cpp"
sparse=(-std=c++17 -I"$wasm_dir/../core" "$wasm_dir/../core/sparse_product.cpp")
eigen=(-I/usr/include/eigen3)
sse_compat=(-I"$wasm_dir/compat/mmx_shim" -include "$wasm_dir/compat/eigen_wasm_simd.hpp")

configs=(plain simd128 sse2 sse41 sse42)
declare -A flags=(
  [plain]="-O3"
  [simd128]="-O3 -msimd128"
  [sse2]="-O3 -msimd128 -msse2"
  [sse41]="-O3 -msimd128 -msse4.1"
  [sse42]="-O3 -msimd128 -msse4.2"
)
for c in "${configs[@]}"; do
  extra=()
  [[ $c == sse* ]] && extra=("${sse_compat[@]}")
  # shellcheck disable=SC2086
  emcc ${flags[$c]} "${extra[@]}" "${eigen[@]}" "${sparse[@]}" "$src" -o "$out/$c.js"
done
have_native=0
if command -v g++ >/dev/null; then
  g++ -O3 -march=native "${eigen[@]}" "${sparse[@]}" "$src" -o "$out/native" && have_native=1
fi

# The machine may be shared: run the configurations round-robin and keep the best of
# ${ROUNDS:-3} rounds per number.
rounds="${ROUNDS:-3}"
: >"$out/results.txt"
for ((r = 0; r < rounds; ++r)); do
  [[ $have_native == 1 ]] && "$out/native" native >>"$out/results.txt"
  for c in "${configs[@]}"; do
    node --no-experimental-fetch "$out/$c.js" "$c" >>"$out/results.txt"
  done
done
python3 - "$out/results.txt" <<'PY'
import re, sys
best, order, metrics = {}, [], []
cfg = None
for line in open(sys.argv[1]):
    m = re.match(r"config=(\S+)", line)
    if m:
        cfg = m.group(1)
        if cfg not in order: order.append(cfg)
        continue
    m = re.match(r"\s+(.*?)\s*:\s*([\d.]+) (\S+)", line)
    if m:
        key = (m.group(1), m.group(3))
        if key not in metrics: metrics.append(key)
        best[cfg, key] = max(best.get((cfg, key), 0.0), float(m.group(2)))
print("best of rounds".ljust(34) + "".join(c.rjust(9) for c in order))
for key in metrics:
    print(f"{key[0]} [{key[1]}]"[:34].ljust(34) + "".join(f"{best.get((c, key), 0):9.2f}" for c in order))
PY
