// strtod / strtof for the WASM build, through fast_float (Debian: libfast-float-dev, header
// only), linked with -Wl,--wrap=strtod -Wl,--wrap=strtof (option GANCNMP_WASM_FAST_STRTOD).
//
// Why: loading a model reads every decimal number of the file with std::strtod (the JSON
// reader, core/json_reader.cpp: Emscripten's libc++ 13 has no from_chars for double). Emscripten's
// libc (musl) strtod costs ~2.6 us per number in WASM (~220 ms for a file of 84k decimal
// weights); fast_float gives the same correctly rounded value (round to nearest even, as musl)
// in ~0.1 us; measured bit-identical on all 84483 numbers of such a file (web/bench/README.md).
//
// Every decimal number goes through fast_float, zero, subnormal and out-of-range ones too
// (fast_float rounds them correctly: 0 below the smallest subnormal, infinity above DBL_MAX;
// errno is set to ERANGE then, as libc does), and so do inf and nan. musl's strtod is not linked
// at all: with the 128-bit float arithmetic it needs (printf, which needs it too, is not linked
// either), 14.9 KB of the page's module, which is kept under its 400 KB budget. What libc reads and this does not: hexadecimal floats ("0x1p3"),
// which no JSON number is (the only caller's input: JsonReader checks a number's syntax first):
// "0x1p3" reads as the 0 it starts with. Text that is no number gives 0 with *end = s, as libc's.
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fast_float/fast_float.h>

namespace {

bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

// End of the longest prefix made of number characters (fast_float stops at the true end).
const char* number_end(const char* s) {
  const char* p = s;
  for (;; ++p) {
    const char c = *p;
    if (!((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+' ||
          (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')))  // (letters: inf, nan)
      return p;
  }
}

// True when the mantissa of the decimal number at s (up to its exponent) has a digit other than 0.
bool nonzero_mantissa(const char* s, const char* end) {
  for (; s < end && *s != 'e' && *s != 'E'; ++s)
    if (*s >= '1' && *s <= '9') return true;
  return false;
}

template <class T> T parse(const char* s, char** end) {
  const char* p = s;
  while (is_space(*p)) ++p;
  // fast_float takes a leading '-' but not '+': read a '+' here (never before a '-').
  const bool plus = *p == '+' && p[1] != '-';
  const char* q = p + plus;
  T v = 0;
  const auto r = fast_float::from_chars(q, number_end(q), v, fast_float::chars_format::general);
  if (r.ec != std::errc()) {
    if (end) *end = const_cast<char*>(s);  // no conversion
    return 0;
  }
  if (end) *end = const_cast<char*>(r.ptr);
  const char first = *q == '-' ? q[1] : *q;
  const bool decimal = first == '.' || (first >= '0' && first <= '9');  // (not inf or nan)
  if (decimal && (std::isinf(v) || (v == 0 && nonzero_mantissa(q, r.ptr)))) errno = ERANGE;
  return v;
}

}  // namespace

extern "C" double __wrap_strtod(const char* s, char** end) { return parse<double>(s, end); }
extern "C" float __wrap_strtof(const char* s, char** end) { return parse<float>(s, end); }
