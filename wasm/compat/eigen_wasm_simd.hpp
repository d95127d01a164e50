// Force-included (-include) before every translation unit that uses Eigen in the
// WebAssembly build (wasm/CMakeLists.txt adds it to the `eigen_headers` interface target,
// together with -msimd128 -msse2 and wasm/compat/mmx_shim). Never used natively.
//
// Why it exists: Eigen 3.4 has no WebAssembly backend. Built with -msimd128 alone it runs
// its scalar code and leaves vectorisation to LLVM, which only helps the big GEMMs; with
// -msse2 (Emscripten translates SSE intrinsics to WASM SIMD) Eigen uses its SSE packet
// math and blocked GEMM kernels. Measured in node 20 (wasm/bench/run_simd_bench.sh):
//
//                                    -O3   -msimd128   -msimd128 -msse2 (this header)
//   (100x3)*(3x128)      GFLOP/s     4.4      5.9          16.6
//   (100x128)*(128x128)  GFLOP/s     6.4     20.2          31.4
//   (1x128)*(128x128)    GFLOP/s     7.5      7.9          18.5
//   (100x128)*(128x4)    GFLOP/s     5.0     10.2          21.0
//
// But Eigen's SSE path does not compile for WASM as is, because of x86 inline assembly
// selected from the __GNUC__ version clang reports (4.2):
//   * arch/SSE/PacketMath.h pmin/pmax use `asm("minps ...")` when EIGEN_COMP_GNUC < 63;
//   * products/GeneralBlockPanelKernel.h adds `asm("" : "+x,m"(A0))` register-spilling
//     workarounds when EIGEN_GNUC_AT_LEAST(6,0).
// No __GNUC__ value avoids both (-fgnuc-version=6.3 trips the second), and
// -fgnuc-version=0 breaks libc's <stdarg.h>. So this header hides __GNUC__ only while
// <Eigen/Core> itself is parsed: Eigen then takes its generic-compiler paths
// (EIGEN_COMP_GNUC == 0: plain intrinsics, alignas, no inline asm). Everything else -
// libc, libc++, the intrinsic headers, the rest of the TU - is parsed with the normal
// __GNUC__. The standard headers Eigen/Core pulls in are included first, so that they are
// already configured (and include-guarded) before __GNUC__ disappears.
//
// Side effect, accepted and measured above: with EIGEN_COMP_GNUC == 0 Eigen's
// EIGEN_ALWAYS_INLINE degrades to `inline`; clang -O3 inlines the kernels anyway.
#pragma once

#if !defined(__EMSCRIPTEN__)
#error "wasm/compat/eigen_wasm_simd.hpp is for the Emscripten build only"
#endif

#if defined(EIGEN_CORE_H)
#error "eigen_wasm_simd.hpp must be included before any Eigen header (use -include)"
#endif

// Every standard header <Eigen/Core> (and Eigen/src/Core/util/*) includes.
#include <algorithm>
#include <array>
#include <cassert>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iosfwd>
#include <limits>
#include <new>
#include <sstream>
#include <stdint.h>
#include <string>
#include <type_traits>

// Emscripten's SSE-on-WASM-SIMD headers, for the levels enabled on the command line.
#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif
#if defined(__SSE3__)
#include <pmmintrin.h>
#endif
#if defined(__SSSE3__)
#include <tmmintrin.h>
#endif
#if defined(__SSE4_1__)
#include <smmintrin.h>
#endif
#if defined(__SSE4_2__)
#include <nmmintrin.h>
#endif

#pragma push_macro("__GNUC__")
#pragma push_macro("__GNUC_MINOR__")
#pragma push_macro("__GNUC_PATCHLEVEL__")
#undef __GNUC__
#undef __GNUC_MINOR__
#undef __GNUC_PATCHLEVEL__
#include <Eigen/Core>
#pragma pop_macro("__GNUC_PATCHLEVEL__")
#pragma pop_macro("__GNUC_MINOR__")
#pragma pop_macro("__GNUC__")

#if defined(__SSE2__) && !defined(EIGEN_VECTORIZE_SSE2)
#error "Eigen did not enable its SSE2 path in the WASM build"
#endif
