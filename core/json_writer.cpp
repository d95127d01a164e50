#include "json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace gancnmp {

void append_json_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
#if defined(__cpp_lib_to_chars)
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round trip
  out.append(buf, res.ptr);
#else
  // Emscripten's libc++ 13 has no to_chars for double: 17 significant digits round-trip too.
  const int n = std::snprintf(buf, sizeof buf, "%.17g", v);
  out.append(buf, static_cast<std::size_t>(n));
#endif
}

void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace gancnmp
