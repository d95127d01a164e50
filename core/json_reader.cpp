#include "json_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "errors.hpp"

namespace gancnmp {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A character for an error message: itself when printable, else its byte in hex ("0x0a"; not
// through snprintf, which would link printf into the page's WASM module for this alone).
std::string shown(char c) {
  if (c >= 0x20 && c < 0x7f) return std::string("'") + c + "'";
  const char* hex = "0123456789abcdef";
  const unsigned char b = static_cast<unsigned char>(c);
  return std::string("0x") + hex[b >> 4] + hex[b & 15];
}

void append_utf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xc0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xe0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  } else {
    out += static_cast<char>(0xf0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  }
}

// Length of the well-formed UTF-8 sequence starting at s[0] (a byte >= 0x80), or 0 if it is
// not one (overlong forms, surrogates and code points past U+10FFFF are not).
std::size_t utf8_length(std::string_view s) {
  const auto b = [&](std::size_t i) { return i < s.size() ? static_cast<unsigned char>(s[i]) : 0u; };
  const auto cont = [&](std::size_t i) { return (b(i) & 0xc0) == 0x80; };
  const unsigned c = b(0);
  if (c >= 0xc2 && c <= 0xdf) return cont(1) ? 2 : 0;
  if (c >= 0xe0 && c <= 0xef) {
    const unsigned lo = c == 0xe0 ? 0xa0 : 0x80, hi = c == 0xed ? 0x9f : 0xbf;
    return b(1) >= lo && b(1) <= hi && cont(2) ? 3 : 0;
  }
  if (c >= 0xf0 && c <= 0xf4) {
    const unsigned lo = c == 0xf0 ? 0x90 : 0x80, hi = c == 0xf4 ? 0x8f : 0xbf;
    return b(1) >= lo && b(1) <= hi && cont(2) && cont(3) ? 4 : 0;
  }
  return 0;
}

}  // namespace

void JsonReader::fail(const std::string& what) const {
  throw InputError(std::string(error_prefix_) + what + " at byte " + std::to_string(pos_));
}

void JsonReader::skip_space() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return;
    ++pos_;
  }
}

bool JsonReader::at(char c) {
  skip_space();
  return pos_ < text_.size() && text_[pos_] == c;
}

std::string JsonReader::found() const {
  return pos_ < text_.size() ? "found " + shown(text_[pos_]) : "found the end";
}

void JsonReader::expect(char c, const char* what) {
  if (!at(c)) fail(std::string("expected ") + what + ", " + found());
  ++pos_;
}

void JsonReader::key(std::string* out) {
  if (!at('"')) fail("expected a string key, " + found());
  ++pos_;
  string_body(out);
  expect(':', "':' after a key");
}

JsonReader::Kind JsonReader::peek() {
  skip_space();
  if (pos_ >= text_.size()) fail("expected a value, " + found());
  const char c = text_[pos_];
  switch (c) {
    case '{': return Kind::object;
    case '[': return Kind::array;
    case '"': return Kind::string;
    case 't':
    case 'f': return Kind::boolean;
    case 'n': return Kind::null;
    default:
      if (c == '-' || is_digit(c)) return Kind::number;
      fail("expected a value, " + found());
  }
}

void JsonReader::begin_array() {
  expect('[', "'['");
  first_in_container_ = true;
}

bool JsonReader::next_element(char close) {
  const bool first = first_in_container_;
  first_in_container_ = false;
  if (at(close)) {
    ++pos_;
    return false;
  }
  if (!first) expect(',', close == ']' ? "',' or ']'" : "',' or '}'");
  return true;
}

bool JsonReader::next_in_array() { return next_element(']'); }

void JsonReader::begin_object() {
  expect('{', "'{'");
  first_in_container_ = true;
}

bool JsonReader::next_in_object(std::string& name) {
  if (!next_element('}')) return false;
  name.clear();
  key(&name);
  return true;
}

unsigned JsonReader::hex4() {
  unsigned v = 0;
  for (int i = 0; i < 4; ++i, ++pos_) {
    if (pos_ >= text_.size()) fail("unfinished \\u escape");
    const char c = text_[pos_];
    v <<= 4;
    if (is_digit(c)) v |= static_cast<unsigned>(c - '0');
    else if (c >= 'a' && c <= 'f') v |= static_cast<unsigned>(c - 'a' + 10);
    else if (c >= 'A' && c <= 'F') v |= static_cast<unsigned>(c - 'A' + 10);
    else fail("\\u must be followed by four hex digits");
  }
  return v;
}

void JsonReader::string_body(std::string* out) {
  for (;;) {
    if (pos_ >= text_.size()) fail("unterminated string");
    const char c = text_[pos_];
    if (c == '"') {
      ++pos_;
      return;
    }
    if (static_cast<unsigned char>(c) < 0x20) fail("a control character inside a string");
    if (c == '\\') {
      ++pos_;
      if (pos_ >= text_.size()) fail("unterminated string");
      const char e = text_[pos_++];
      unsigned cp = 0;
      switch (e) {
        case '"': cp = '"'; break;
        case '\\': cp = '\\'; break;
        case '/': cp = '/'; break;
        case 'b': cp = '\b'; break;
        case 'f': cp = '\f'; break;
        case 'n': cp = '\n'; break;
        case 'r': cp = '\r'; break;
        case 't': cp = '\t'; break;
        case 'u':
          cp = hex4();
          if (cp >= 0xdc00 && cp <= 0xdfff) fail("a lone low surrogate in a \\u escape");
          if (cp >= 0xd800 && cp <= 0xdbff) {
            if (text_.substr(pos_, 2) != "\\u") fail("a high surrogate not followed by a low one");
            pos_ += 2;
            const unsigned lo = hex4();
            if (lo < 0xdc00 || lo > 0xdfff) fail("a high surrogate not followed by a low one");
            cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
          }
          break;
        default:
          --pos_;
          fail("an unknown escape \\" + std::string(1, e));
      }
      if (out) append_utf8(*out, cp);
      continue;
    }
    if (static_cast<unsigned char>(c) >= 0x80) {
      const std::size_t n = utf8_length(text_.substr(pos_));
      if (n == 0) fail("a string that is not UTF-8");
      if (out) out->append(text_.data() + pos_, n);
      pos_ += n;
      continue;
    }
    // A run of plain ASCII is taken whole (a model file's weights are one string of ~100 KB:
    // a character at a time, its copy was most of the file's parse).
    std::size_t end = pos_ + 1;
    while (end < text_.size()) {
      const unsigned char d = static_cast<unsigned char>(text_[end]);
      if (d == '"' || d == '\\' || d < 0x20 || d >= 0x80) break;
      ++end;
    }
    if (out) out->append(text_.data() + pos_, end - pos_);
    pos_ = end;
  }
}

std::string JsonReader::read_string() {
  expect('"', "a string");
  std::string s;
  string_body(&s);
  return s;
}

std::string_view JsonReader::number_token() {
  skip_space();
  const std::size_t start = pos_;
  const auto digits = [&] {
    const std::size_t from = pos_;
    while (pos_ < text_.size() && is_digit(text_[pos_])) ++pos_;
    return pos_ > from;
  };
  if (pos_ < text_.size() && text_[pos_] == '-') ++pos_;
  if (pos_ < text_.size() && text_[pos_] == '0') {
    ++pos_;
  } else if (!digits()) {
    fail("expected a number");
  }
  if (pos_ < text_.size() && text_[pos_] == '.') {
    ++pos_;
    if (!digits()) fail("expected a digit after '.'");
  }
  if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    ++pos_;
    if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
    if (!digits()) fail("expected a digit in the exponent");
  }
  return text_.substr(start, pos_ - start);
}

double JsonReader::read_number(std::string_view* token) {
  const std::string_view tok = number_token();
  first_in_container_ = false;
  if (token) *token = tok;
// libstdc++ (GCC 11+) has from_chars for double; Emscripten's libc++ 13 has not.
#if defined(__cpp_lib_to_chars)
  double v = 0;
  const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (res.ec == std::errc::result_out_of_range) {
    // Too small is zero; too large is infinite (from_chars leaves v alone for both).
    const std::size_t e = tok.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && tok[e + 1] == '-';
    return tiny ? (tok[0] == '-' ? -0.0 : 0.0) : (tok[0] == '-' ? -INFINITY : INFINITY);
  }
  return v;
#else
  // strtod needs a terminated copy: the text after a number may be more digits of another.
  return std::strtod(std::string(tok).c_str(), nullptr);
#endif
}

void JsonReader::literal(std::string_view word) {
  skip_space();
  if (text_.substr(pos_, word.size()) != word) fail("expected " + std::string(word));
  pos_ += word.size();
  first_in_container_ = false;
}

void JsonReader::read_null() { literal("null"); }

bool JsonReader::read_boolean() {
  skip_space();
  const bool value = pos_ < text_.size() && text_[pos_] == 't';
  literal(value ? "true" : "false");
  return value;
}

void JsonReader::skip_value() {
  // Iterative: `open` holds the brackets still open ('[' or '{').
  std::vector<char> open;
  for (;;) {
    const Kind kind = peek();
    if (kind == Kind::object || kind == Kind::array) {
      const char c = text_[pos_++];
      if (!at(c == '[' ? ']' : '}')) {
        open.push_back(c);
        if (c == '{') key(nullptr);
        continue;  // on to its first element
      }
      ++pos_;  // an empty container is a whole value
    } else if (kind == Kind::string) {
      ++pos_;
      string_body(nullptr);
    } else if (kind == Kind::number) {
      number_token();
    } else {
      literal(kind == Kind::null ? "null" : text_[pos_] == 't' ? "true" : "false");
    }
    // A value is complete: close the containers it completes, or go on to the next element.
    for (;;) {
      if (open.empty()) {
        first_in_container_ = false;
        return;
      }
      if (at(open.back() == '[' ? ']' : '}')) {
        ++pos_;
        open.pop_back();
        continue;
      }
      expect(',', open.back() == '[' ? "',' or ']'" : "',' or '}'");
      if (open.back() == '{') key(nullptr);
      break;
    }
  }
}

void JsonReader::expect_end() {
  skip_space();
  if (pos_ < text_.size()) fail("unexpected " + shown(text_[pos_]) + " after the value");
}

}  // namespace gancnmp
