#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`: clang, ASan + UBSan) and runs each one for a
# bounded time, starting from the seed corpus in native_tests/fuzz/corpus/<target>/ and the
# saved crash inputs in native_tests/fuzz/regressions/<target>/.
#
#   bash native_tests/fuzz/run_fuzzers.sh            10 s per fuzzer (what `tools/dev.sh test` runs)
#   bash native_tests/fuzz/run_fuzzers.sh 600        the longer run: 10 minutes per fuzzer
#   bash native_tests/fuzz/run_fuzzers.sh 60 model_file    one fuzzer only
#
# New inputs found during a run go to build/fuzz/corpus/<target>/ (not to the repository).
# A crash stops the run with exit status 1 and leaves build/fuzz/artifacts/<target>/crash-*:
# fix the bug, then copy the input into native_tests/fuzz/regressions/<target>/ so that the
# GoogleTest FuzzRegressions.* replays it from then on.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-10}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(stroke_json stroke_floats model_file)

log() { printf '\033[1m[fuzz] %s\033[0m\n' "$*" >&2; }

[ -f build/fuzz/build.ninja ] || cmake --preset fuzz >/dev/null
cmake --build build/fuzz --target fuzzers

# Tiny valid model files for the model_file corpus, made by the code under test.
mkdir -p build/fuzz/seeds/model_file
build/fuzz/native_tests/fuzz/make_model_seeds build/fuzz/seeds/model_file

status=0
for t in "${targets[@]}"; do
  work=build/fuzz/corpus/$t
  artifacts=build/fuzz/artifacts/$t
  mkdir -p "$work" "$artifacts"
  dirs=("$work" native_tests/fuzz/corpus/"$t")
  # A target with no saved crash yet has no regressions folder (git keeps no empty folders).
  [ -d native_tests/fuzz/regressions/"$t" ] && dirs+=(native_tests/fuzz/regressions/"$t")
  [ "$t" = model_file ] && dirs+=(build/fuzz/seeds/model_file)
  opts=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 -malloc_limit_mb=512
        -print_final_stats=1 -artifact_prefix="$artifacts/")
  case "$t" in
    stroke_json) opts+=(-dict=native_tests/fuzz/json.dict -max_len=4096) ;;
    model_file) opts+=(-dict=native_tests/fuzz/json.dict -max_len=65536) ;;
    stroke_floats) opts+=(-max_len=8192) ;;
  esac
  log "$t: ${seconds} s"
  if ! build/fuzz/native_tests/fuzz/fuzz_"$t" "${opts[@]}" "${dirs[@]}" 2> "build/fuzz/$t.log"; then
    tail -n 60 "build/fuzz/$t.log" >&2
    log "$t FAILED: see build/fuzz/$t.log and $artifacts/"
    status=1
  else
    grep -E '^stat::(number_of_executed_units|new_units_added)' "build/fuzz/$t.log" | tr '\n' ' ' >&2 || true
    echo >&2
  fi
done
exit $status
