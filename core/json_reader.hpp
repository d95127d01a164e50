// A small pull reader over one JSON text, for the stroke lines of the command-line tools (and,
// through JsonTree, the model file).
//
// Why not nlohmann-json: it builds a tree of every value first (one allocation per number),
// which was most of the CLI's parsing cost per stroke. This reads the text in one pass and
// hands numbers straight to the caller. It accepts exactly RFC 8259 JSON (strings checked
// for escapes and UTF-8) and never recurses, so no nesting can exhaust the stack.
// Every syntax error throws InputError("input line is not valid JSON: <what> at byte N") (the
// prefix can be another).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gancnmp {

class JsonReader {
 public:
  enum class Kind { object, array, string, number, boolean, null };

  // error_prefix must outlive the reader.
  explicit JsonReader(std::string_view text, std::string_view error_prefix = "input line is not valid JSON: ")
      : text_(text), error_prefix_(error_prefix) {}

  // The kind of the next value (after white space); fails at the end of the text or on a
  // character that starts no value.
  Kind peek();
  // Containers: begin_* consumes the opening bracket; next_* reports whether another element
  // follows (consuming the ',' between elements, or the closing bracket at the end).
  void begin_array();
  bool next_in_array();
  void begin_object();
  bool next_in_object(std::string& name);  // reads the key into name, and its ':'
  // Scalars.
  std::string read_string();
  // Out of double's range gives +-infinity (the caller judges it); `token`, if given, receives
  // the number as written.
  double read_number(std::string_view* token = nullptr);
  bool read_boolean();
  void read_null();
  // Any one value, however nested, without looking at it.
  void skip_value();
  // Only white space may follow.
  void expect_end();

  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void skip_space();
  bool at(char c);  // after white space: is the next character c? (does not consume)
  void expect(char c, const char* what);
  std::string found() const;  // "found 'x'" or "found the end", for messages
  void key(std::string* out);  // a key and its ':'; out may be null (skip)
  bool next_element(char close);  // next_in_array / next_in_object without the key
  void literal(std::string_view word);
  std::string_view number_token();
  void string_body(std::string* out);  // after the opening quote; out may be null (skip)
  unsigned hex4();

  std::string_view text_;
  std::string_view error_prefix_;
  std::size_t pos_ = 0;
  // True right after begin_*: the next element needs no ',' before it. Every complete value
  // leaves it false, so it serves every level of nesting.
  bool first_in_container_ = false;
};

}  // namespace gancnmp
