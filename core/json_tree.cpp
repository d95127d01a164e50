#include "json_tree.hpp"

#include <charconv>
#include <limits>
#include <stdexcept>

namespace gancnmp {

JsonTree::JsonTree(std::string_view text, std::string_view error_prefix) {
  JsonReader r(text, error_prefix);
  if (text.size() >= std::numeric_limits<std::uint32_t>::max()) r.fail("too large");
  // Iterative, as the reader is: `open` holds the containers not yet closed, so no nesting can
  // exhaust the stack.
  // Every value but the first follows a ',', '[' or '{': room for them all at once, so the
  // nodes of a 1 MB file are never copied as the array grows (that and its page faults were a
  // third of the parse).
  std::size_t values = 1;
  for (const char c : text) values += c == ',' || c == '[' || c == '{';
  nodes_.reserve(values);
  std::vector<std::uint32_t> open;
  std::string key;
  bool keyed = false;  // the next value is an object's member, named by `key`
  for (;;) {
    const auto at = static_cast<std::uint32_t>(nodes_.size());
    Node& n = nodes_.emplace_back();
    n.kind = r.peek();
    if (keyed) {
      n.key_at = static_cast<std::uint32_t>(strings_.size()), n.key_len = static_cast<std::uint32_t>(key.size());
      strings_ += key;
    }
    n.end = at + 1;
    switch (n.kind) {
      case JsonReader::Kind::object:
        r.begin_object();
        open.push_back(at);
        break;
      case JsonReader::Kind::array:
        r.begin_array();
        open.push_back(at);
        break;
      case JsonReader::Kind::string: {
        const std::string s = r.read_string();
        n.magnitude = (static_cast<std::uint64_t>(strings_.size()) << 32) | s.size();
        strings_ += s;
        break;
      }
      case JsonReader::Kind::number: {
        std::string_view token;
        const double number = r.read_number(&token);
        // An integer as nlohmann-json reads one: no fraction, no exponent, within 64 bits.
        if (token.find_first_of(".eE") == std::string_view::npos) {
          const bool negative = token[0] == '-';
          std::uint64_t magnitude = 0;
          const auto res = std::from_chars(token.data() + (negative ? 1 : 0), token.data() + token.size(), magnitude);
          if (res.ec == std::errc() &&
              (!negative || magnitude <= std::uint64_t(std::numeric_limits<std::int64_t>::max()) + 1)) {
            n.integral = true;
            n.negative = negative && magnitude > 0;  // -0 is 0
            n.magnitude = magnitude;
            break;
          }
        }
        n.number = number;
        break;
      }
      case JsonReader::Kind::boolean:
        n.truth = r.read_boolean();
        break;
      case JsonReader::Kind::null:
        r.read_null();
        break;
    }
    // On to the next value: the next member of the innermost open container, closing the
    // containers that end here.
    for (;;) {
      if (open.empty()) {
        r.expect_end();
        return;
      }
      Node& parent = nodes_[open.back()];
      const bool more = parent.kind == JsonReader::Kind::object ? r.next_in_object(key) : r.next_in_array();
      if (more) {
        ++parent.count;
        keyed = parent.kind == JsonReader::Kind::object;
        break;
      }
      parent.end = static_cast<std::uint32_t>(nodes_.size());
      open.pop_back();
    }
  }
}

std::optional<JsonTree::Value> JsonTree::Value::find(std::string_view name) const {
  std::optional<Value> last;
  if (is_object())
    for (Value v : *this)
      if (v.key() == name) last = v;
  return last;
}

JsonTree::Value JsonTree::Value::operator[](std::size_t i) const {
  if ((!is_array() && !is_object()) || i >= size()) throw std::logic_error("JsonTree: index out of range");
  Iterator it = begin();
  for (std::size_t k = 0; k < i; ++k) ++it;
  return *it;
}

double JsonTree::Value::as_double() const {
  const Node& n = node();
  if (!n.integral) return n.number;
  // Rounded to nearest, as parsing the digits as a double rounds them.
  const double m = static_cast<double>(n.magnitude);
  return n.negative ? -m : m;
}

std::int64_t JsonTree::Value::as_int64() const { return static_cast<std::int64_t>(as_uint64()); }

std::uint64_t JsonTree::Value::as_uint64() const {
  const Node& n = node();
  return n.negative ? std::uint64_t(0) - n.magnitude : n.magnitude;
}

std::string_view JsonTree::Value::as_string() const {
  const Node& n = node();
  return std::string_view(tree_->strings_).substr(n.magnitude >> 32, n.magnitude & 0xffffffffu);
}

std::string_view JsonTree::Value::key() const {
  const Node& n = node();
  return std::string_view(tree_->strings_).substr(n.key_at, n.key_len);
}

}  // namespace gancnmp
