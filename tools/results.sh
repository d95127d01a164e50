#!/usr/bin/env bash
# Regenerates every number and figure of docs/RESULTS.md with the project's own tools:
#   bash tools/results.sh            full budget (30000 steps per model), writes docs/results/
#   bash tools/results.sh --quick    small budget (3000 steps, fewer strokes) to check the
#                                    pipeline; writes build/results/quick/report/ (not docs/)
# Options: --out DIR (where the tables and figures go), --force (retrain and re-measure),
#          --jobs N (trainings / measurements at once, default 2), --no-bench.
# Models are trained into build/results/{full,quick}/ and reused when already there (the same
# seed gives the same model on the same machine, so reuse changes nothing).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

QUICK=0 FORCE=0 JOBS=2 BENCH=1 OUT=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) QUICK=1 ;;
    --force) FORCE=1 ;;
    --no-bench) BENCH=0 ;;
    --jobs) JOBS="$2"; shift ;;
    --out) OUT="$2"; shift ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "results.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

# N: human-like drawings per shape and roughness (9 shapes x 20 is about the 4 x 40 of the
# paper's four shapes, so measuring takes about as long as it did).
if [ $QUICK = 1 ]; then
  STEPS=3000 N=8 DIR=build/results/quick OUT=${OUT:-build/results/quick/report}
else
  STEPS=30000 N=20 DIR=build/results/full OUT=${OUT:-docs/results}
fi
QD=${QUICKDRAW:-$ROOT/../shared/data/quickdraw}
[ -d "$QD" ] || QD=/work/shared/data/quickdraw
UNI=${UNISTROKE:-$ROOT/../shared/data/unistroke/gestures.jsonl}
[ -f "$UNI" ] || UNI=/work/shared/data/unistroke/gestures.jsonl
TORCH=${TORCH_REF:-$ROOT/../shared/peers/torch_gancnmp.py}
[ -f "$TORCH" ] || TORCH=/work/shared/peers/torch_gancnmp.py
T0=$(date +%s)
log() { printf '[results %4ds] %s\n' $(( $(date +%s) - T0 )) "$*" >&2; }

# --- build (a no-op when up to date)
if [ ! -f build/native/build.ninja ] && [ ! -f build/native/Makefile ]; then cmake --preset native >/dev/null; fi
log "building the native tool"
cmake --build build/native --target gancnmp -j2 >/dev/null
mkdir -p "$DIR" "$OUT"
# Our own copy: others may rebuild build/native while we run.
cp -p build/native/tools/gancnmp "$DIR/gancnmp"  # -p: its time says when the tool was built
COMMIT="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet -- core tools 2>/dev/null || echo ' + uncommitted changes in core/ or tools/')"
G=$ROOT/$DIR/gancnmp

# --- a tiny job pool: at most $JOBS commands at once
pids=()
run_bg() {
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || { echo "results.sh: a job failed" >&2; exit 1; }; done
  ( "$@" ) &
}
wait_all() { for p in $(jobs -rp); do wait "$p" || { echo "results.sh: a job failed" >&2; exit 1; }; done; }

# --- train: name, then train flags
MODELS=(
  "gan-s1|--mode gan --seed 1"   "cnmp-s1|--mode cnmp --seed 1"
  "gan-s2|--mode gan --seed 2"   "cnmp-s2|--mode cnmp --seed 2"
  "gan-s3|--mode gan --seed 3"   "cnmp-s3|--mode cnmp --seed 3"
  "gan-obs5-s1|--mode gan --seed 1 --max-obs 5"
  "gan-obs10-s1|--mode gan --seed 1 --max-obs 10"
  "gan-rough0-s1|--mode gan --seed 1 --roughness 0"
  "cnmp-rough0-s1|--mode cnmp --seed 1 --roughness 0"
)
train_one() {
  local name=$1 flags=$2
  if [ $FORCE = 0 ] && [ -f "$DIR/$name.json" ]; then return 0; fi
  log "training $name ($STEPS steps)"
  # shellcheck disable=SC2086
  nice "$G" train $flags --steps "$STEPS" --out "$DIR/$name.json" --log "$DIR/$name.csv" --quiet 2>"$DIR/$name.train.log"
  rm -f "$DIR/$name.json.ckpt.json"
}
for m in "${MODELS[@]}"; do run_bg train_one "${m%%|*}" "${m#*|}"; done
wait_all
log "all models trained"

# --- measure every model (label = name without the seed)
measure_one() {
  local model=$1 label=$2 out=$3; shift 3
  # Measured already, after the model was trained and the tool built (a rebuilt tool may measure differently).
  if [ $FORCE = 0 ] && [ -f "$out" ] && [ "$out" -nt "$model" ] && [ "$out" -nt "$G" ]; then return 0; fi
  log "measuring $model $*"
  nice "$G" measure --model "$model" --label "$label" --n "$N" --quickdraw "$QD" --unistroke "$UNI" --out "$out" "$@" 2>/dev/null
}
for m in "${MODELS[@]}"; do
  name=${m%%|*}
  run_bg measure_one "$DIR/$name.json" "${name%-s*}" "$DIR/$name.measure.json"
done
# The main models once more with the network's own outputs (not the decisive results).
for s in 1 2 3; do
  for mode in gan cnmp; do
    run_bg measure_one "$DIR/$mode-s$s.json" "$mode-network-output" "$DIR/$mode-s$s.network.measure.json" --network-output
  done
done
# The shipped models, when present, are measured too (label shipped-gan / shipped-cnmp).
for s in gan-cnmp:shipped-gan cnmp:shipped-cnmp; do
  f=web/models/${s%%:*}.json
  if [ -f "$f" ]; then run_bg measure_one "$ROOT/$f" "${s#*:}" "$DIR/${s#*:}.measure.json"; fi
done
wait_all

# --- tables and figures (report also draws before_after.svg: every shape of the vocabulary,
# from the shipped models' measure files when there are any)
log "writing tables and figures to $OUT"
"$G" report --dir "$DIR" --out "$OUT"
rm -f "$OUT/quickdraw.md"  # now real_drawings.md and real_classes.md
# The figures of the shipped model when there is one (as report's before_after.svg).
if [ -f web/models/gan-cnmp.json ]; then
  HEAD_GAN=web/models/gan-cnmp.json HEAD_NOTE="the shipped models in web/models/"
else
  HEAD_GAN=$DIR/gan-s1.json HEAD_NOTE="seed 1 of this run ($DIR; web/models/ holds no models)"
fi
"$G" figure --model "$HEAD_GAN" --network-output --quickdraw "$QD" --per-class 8 --out "$OUT/decisive.svg"
"$G" figure --model "$DIR/gan-s1.json" --quickdraw "$QD" --per-class 8 --complete --out "$OUT/complete_examples.svg"
# The real drawings under device-like perturbations (jitter, tremor, integer pixels, squashed,
# mirrored...; tools/perturbations.hpp): one row each, the table of RESULTS.md #10.
"$G" realeval --model "$HEAD_GAN" --quickdraw "$QD" --unistroke "$UNI" --perturb --json "$OUT/perturbed.json" >"$OUT/perturbed.txt"
# Letters, digits and signs written by formula (tools/written_marks.hpp): how many are left as
# drawn, the table of RESULTS.md #10 (session 18).
"$G" realeval --model "$HEAD_GAN" --written --json "$OUT/written.json" >"$OUT/written.txt"

# --- benchmarks (after the trainings, so that they do not compete with them)
if [ $BENCH = 1 ]; then
  log "benchmarks"
  {
    echo "# Benchmarks"
    echo
    echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); load average at start: $(cut -d' ' -f1-3 /proc/loadavg)."
    echo "All numbers on one thread. Other work on the machine makes them noisy; rerun for a quiet-machine figure"
    echo "(the CPU-time figures beside the wall-clock ones are steadier)."
    echo
    echo "## Native vs the PyTorch reference (\`gancnmp bench --torch\`, same run)"
    echo
    echo '```'
    if [ -f "$TORCH" ] && /usr/bin/python3 -c 'import torch' 2>/dev/null; then
      nice "$G" bench --torch "$TORCH" --model "$HEAD_GAN" $([ $QUICK = 1 ] && echo "--steps 50 --runs 300 --strokes 200") 2>&1 || echo "(bench failed or refused a ratio)"
    else
      nice "$G" bench --model "$HEAD_GAN" $([ $QUICK = 1 ] && echo "--steps 50 --runs 300 --strokes 200") 2>&1
      echo "(PyTorch reference not run: needs /usr/bin/python3 with torch (apt-get install -y python3-torch) and $TORCH)"
    fi
    echo '```'
    echo
    echo "## How the cost grows (\`gancnmp scaling\`)"
    echo
    nice "$G" scaling $([ $QUICK = 1 ] && echo "--quick")
    echo
    echo "## Browser (WASM)"
    echo
    if [ -f build/results/browser_bench.json ]; then
      echo "Summary of \`build/results/browser_bench.json\` (written by the wasm/ browser benchmark, not by this script):"
      echo
      "$G" report --browser build/results/browser_bench.json
    else
      echo "Not measured in this run. The WASM latency benchmark lives in \`wasm/\` (owned by the WASM engineer);"
      echo "save its JSON output as \`build/results/browser_bench.json\` and rerun this script to include it here."
    fi
  } > "$OUT/bench.md.tmp"
  mv "$OUT/bench.md.tmp" "$OUT/bench.md"
fi

{
  echo "# Run"
  echo
  echo "- command: \`bash tools/results.sh$([ $QUICK = 1 ] && echo ' --quick')$([ $BENCH = 0 ] && echo ' --no-bench')\`"
  echo "- commit the tool was built from: $COMMIT"
  echo "- date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "- budget: $STEPS training steps per model, batch 32; $N human-like drawings per shape and roughness"
  echo "- models: $DIR (reused when present); headline figure from $HEAD_NOTE"
  echo "- wall time of this run: $(( $(date +%s) - T0 )) s on $(nproc) cores"
} > "$OUT/run.md"
log "done in $(( $(date +%s) - T0 )) s: $OUT"
