// For a loop the compiler is to vectorise: a function of its own, not inlined (inlined, the
// __restrict of its arrays is lost, and with many arrays the compiler's run-time checks for
// overlap exceed its limit), and, in GCC, free to compute a comparison or a sum that a branch
// would skip (-fno-trapping-math for that function alone: nothing here reads the floating-point
// exception flags, and it changes no value; set for the whole build it changed answers in
// their last digits, where is not known). (A square root still keeps
// such a loop scalar: errno, which the attribute's -fno-math-errno does not lift in GCC 12.)
// Inside such a function std::min, std::clamp and the like are not inlined (their options
// differ): it spells them out.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#define GANCNMP_VECTORISED __attribute__((noinline, optimize("no-trapping-math")))
#else
#define GANCNMP_VECTORISED __attribute__((noinline))
#endif

#include <cmath>
#include <cstddef>

#if defined(__AVX512F__) || defined(__AVX__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace gancnmp {
// The square roots of n values in place, as std::sqrt gives them (correctly rounded), several
// to an instruction: the compiler takes them one at a time (errno). The processor's own
// square root, not Eigen's (whose AVX-512 double one is an approximation under
// EIGEN_FAST_MATH, the default).
inline void square_roots(double* values, std::size_t n) {
  std::size_t i = 0;
#if defined(__AVX512F__)
  for (; i + 8 <= n; i += 8) _mm512_storeu_pd(values + i, _mm512_sqrt_pd(_mm512_loadu_pd(values + i)));
#elif defined(__AVX__)
  for (; i + 4 <= n; i += 4) _mm256_storeu_pd(values + i, _mm256_sqrt_pd(_mm256_loadu_pd(values + i)));
#elif defined(__SSE2__)
  for (; i + 2 <= n; i += 2) _mm_storeu_pd(values + i, _mm_sqrt_pd(_mm_loadu_pd(values + i)));
#endif
  for (; i < n; ++i) values[i] = std::sqrt(values[i]);
}
}  // namespace gancnmp
