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
