// Force-included into gancnmp_core in the WebAssembly build only (wasm/CMakeLists.txt).
//
// Why: core/model_file.cpp writes weights with std::to_chars(char*, char*, float) (the
// shortest decimal that reads back as the same float). Emscripten 3.1.6 ships libc++ 13,
// which has only the integer overloads of std::to_chars (floating point arrived in libc++
// 14), so the call hits the deleted `to_chars(char*, char*, bool)` and fails to compile.
// The WASM module never writes model files, but model_file.cpp is one translation unit.
//
// This supplies that one overload with the same result: the shortest "%.<p>g" (p = 1..9)
// that round-trips. For each p, printf gives the correctly rounded, i.e. closest, p-digit
// decimal, so the first one that round-trips is what a shortest-round-trip to_chars yields.
// Checked against libstdc++'s to_chars on 300,000 floats (random bit patterns and typical
// weights): the same double after strtod for every |v| < 1e7; above that, where to_chars
// prints all integer digits in fixed notation, the text differs but reads back as the same
// float. It is compiled only when libc++ lacks the overload, so a newer toolchain drops it.
#pragma once

#include <charconv>  // also defines _LIBCPP_VERSION

#if defined(__EMSCRIPTEN__) && defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 14000

#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace std {
inline to_chars_result to_chars(char* first, char* last, float value) {
  char buf[32];
  int len = 0;
  for (int p = 1; p <= 9; ++p) {
    len = std::snprintf(buf, sizeof buf, "%.*g", p, static_cast<double>(value));
    if (std::strtof(buf, nullptr) == value || value != value) break;
  }
  if (len < 0 || len > last - first) return {last, errc::value_too_large};
  for (int i = 0; i < len; ++i) first[i] = buf[i];
  return {first + len, errc{}};
}
}  // namespace std

#endif
