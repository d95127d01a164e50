/* Stand-in for <mmintrin.h> in the WebAssembly build only (on the include path via
 * wasm/CMakeLists.txt, never in native builds).
 *
 * Why: Eigen 3.4 includes <mmintrin.h> unconditionally whenever __SSE2__ is defined.
 * Emscripten emulates SSE..SSE4.2 on top of WASM SIMD (its compat <xmmintrin.h>,
 * <emmintrin.h>, ...), but ships no <mmintrin.h>, so clang's x86-only header is found
 * and fails ("only meant to be used on x86"). Eigen uses no MMX type or intrinsic, so
 * an empty header is all it needs. See wasm/compat/eigen_wasm_simd.hpp. */
#ifndef GANCNMP_WASM_MMINTRIN_SHIM_H
#define GANCNMP_WASM_MMINTRIN_SHIM_H
#if !defined(__EMSCRIPTEN__)
#error "wasm/compat/mmx_shim is for the Emscripten build only"
#endif
#endif
