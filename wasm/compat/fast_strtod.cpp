// strtod / strtof for the WASM build, through fast_float (Debian: libfast-float-dev, header
// only), linked with -Wl,--wrap=strtod,--wrap=strtof (option GANCNMP_WASM_FAST_STRTOD).
//
// Why: loading a model parses ~84k weights with nlohmann-json, which calls std::strtod for
// every one. Emscripten's libc (musl) strtod costs ~2.6 us per number in WASM: ~220 ms of the
// ~250 ms parse of web/models/gan-cnmp.json. fast_float gives the same correctly rounded
// value (round to nearest even, as musl) in ~0.1 us: ~8 ms for all of them; measured
// bit-identical on all 84483 numbers of the model file (web/bench/README.md).
//
// Only the plain decimal case goes through fast_float: [-]digits[.digits][(e|E)[+-]digits]
// with a normal result. Everything else (leading spaces or '+', hex, inf/nan, zero,
// subnormal or out-of-range results, which need errno = ERANGE) is passed to the real libc
// function, so the behaviour is libc's in every case but speed.
#include <cmath>
#include <cstdlib>

#include <fast_float/fast_float.h>

extern "C" double __real_strtod(const char* s, char** end);
extern "C" float __real_strtof(const char* s, char** end);

namespace {

// End of the longest prefix made of number characters (fast_float stops at the true end).
const char* number_end(const char* s) {
  const char* p = s;
  for (;; ++p) {
    const char c = *p;
    if (!((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+')) return p;
  }
}

template <class T, class Real> T parse(const char* s, char** end, Real real) {
  const char* q = s + (*s == '-');
  if (*q < '0' || *q > '9') return real(s, end);
  T v;
  const auto r = fast_float::from_chars(s, number_end(s), v, fast_float::chars_format::general);
  if (r.ec != std::errc() || !std::isnormal(v)) return real(s, end);
  if (end) *end = const_cast<char*>(r.ptr);
  return v;
}

}  // namespace

extern "C" double __wrap_strtod(const char* s, char** end) { return parse<double>(s, end, __real_strtod); }
extern "C" float __wrap_strtof(const char* s, char** end) { return parse<float>(s, end, __real_strtof); }
