#!/usr/bin/env bash
# The project's two commands (see README):
#   bash tools/dev.sh serve   install what is missing, build, serve the app on http://127.0.0.1:8080
#   bash tools/dev.sh test    install what is missing, build native + asan + wasm, run every test
#                             (and each libFuzzer target for FUZZ_SECONDS, default 10)
# Both are idempotent: packages and builds that are already there are left alone.
set -euo pipefail
cd "$(dirname "$0")/.."
export NODE_PATH=/usr/share/nodejs   # emcc 3.1.6 needs acorn from here

log() { printf '\033[1m[dev] %s\033[0m\n' "$*" >&2; }

# Debian packages: a file they provide -> package name. Only missing ones are installed.
need_packages() {
  local missing=()
  while [ $# -gt 0 ]; do
    [ -e "$1" ] || missing+=("$2")
    shift 2
  done
  if [ ${#missing[@]} -gt 0 ]; then
    log "installing: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" = 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
  fi
}

setup_build_tools() {
  need_packages \
    /usr/bin/cmake cmake \
    /usr/bin/ninja ninja-build \
    /usr/bin/g++ g++ \
    /usr/include/eigen3/Eigen/Core libeigen3-dev \
    /usr/include/nlohmann/json.hpp nlohmann-json3-dev \
    /usr/include/fast_float/fast_float.h libfast-float-dev \
    /usr/bin/emcc emscripten \
    /usr/bin/node nodejs
}

setup_test_tools() {
  setup_build_tools
  need_packages \
    /usr/lib/x86_64-linux-gnu/cmake/GTest/GTestConfig.cmake googletest \
    /usr/include/gtest/gtest.h libgtest-dev \
    /usr/bin/clang++-14 clang-14 \
    /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a libclang-rt-14-dev \
    /usr/bin/chromium chromium
  if [ ! -d web/node_modules/playwright-core ]; then
    log "npm install (playwright-core, driving Debian's chromium)"
    (cd web && npm install --no-audit --no-fund --silent)
  fi
}

build_native() {
  [ -f build/native/build.ninja ] || cmake --preset native >/dev/null
  cmake --build build/native
}

build_asan() {
  [ -f build/asan/build.ninja ] || cmake --preset asan >/dev/null
  cmake --build build/asan
}

build_wasm() {
  [ -f build/wasm/build.ninja ] || cmake --preset wasm >/dev/null
  cmake --build build/wasm
}

case "${1:-}" in
  serve)
    setup_build_tools
    build_wasm
    log "serving the drawing app on http://127.0.0.1:${PORT:-8080} (Ctrl-C to stop)"
    exec node web/serve.mjs --host 127.0.0.1 --port "${PORT:-8080}"
    ;;
  test)
    setup_test_tools
    build_native
    build_wasm
    build_asan
    log "unit tests (GoogleTest via ctest)"
    ctest --test-dir build/native --output-on-failure -j2
    log "unit tests under AddressSanitizer + UndefinedBehaviorSanitizer"
    ctest --test-dir build/asan --output-on-failure -j2
    log "fuzzers, ${FUZZ_SECONDS:-10} s each (longer: bash native_tests/fuzz/run_fuzzers.sh 600)"
    bash native_tests/fuzz/run_fuzzers.sh "${FUZZ_SECONDS:-10}"
    log "WASM module tests (node)"
    node --test wasm/tests/
    log "real-browser tests (playwright-core + Debian chromium)"
    node --test web/tests/
    ;;
  *)
    echo "usage: bash tools/dev.sh serve|test" >&2
    exit 2
    ;;
esac
