// A whole JSON text parsed once (by JsonReader) into one flat array of nodes, for reading
// files whose keys come in any order: the model file.
//
// Why not nlohmann-json: its tree holds every number as its own value in its own vectors, and
// its number parsing goes through strtod; for a 1 MB model file of ~100k weights that was most
// of the command-line tools' start-up. Here a value is one 32-byte node in document order (a
// container's members follow it, and it knows where they end), strings and keys sit in one
// buffer, and numbers go through from_chars. Integers keep their exact value (a checkpoint's
// 64-bit random state does not fit in a double). Read-only once built.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "json_reader.hpp"

namespace gancnmp {

class JsonTree {
  struct Node {
    JsonReader::Kind kind;
    bool integral = false;  // a number written without '.' or exponent that fits 64 bits
    bool negative = false;  // (integral) its sign; the magnitude is in `magnitude`
    bool truth = false;     // a boolean's value
    std::uint32_t end = 0;  // one past this value's last node (its members, if a container)
    std::uint32_t count = 0;  // a container's members
    std::uint32_t key_at = 0, key_len = 0;  // an object member's key in `strings_`
    union {
      double number;            // a number that is not integral
      std::uint64_t magnitude;  // an integral number's magnitude; a string's place in `strings_` (offset, length)
    };
    Node() : magnitude(0) {}
  };

 public:
  // Throws InputError(error_prefix + "<what is wrong> at byte N") on a syntax error.
  JsonTree(std::string_view text, std::string_view error_prefix);

  class Value {
   public:
    JsonReader::Kind kind() const { return node().kind; }
    bool is_object() const { return kind() == JsonReader::Kind::object; }
    bool is_array() const { return kind() == JsonReader::Kind::array; }
    bool is_string() const { return kind() == JsonReader::Kind::string; }
    bool is_number() const { return kind() == JsonReader::Kind::number; }
    bool is_boolean() const { return kind() == JsonReader::Kind::boolean; }
    bool is_null() const { return kind() == JsonReader::Kind::null; }
    // A number without fraction or exponent, within 64 bits (signed or unsigned).
    bool is_integer() const { return is_number() && node().integral; }
    bool is_negative_integer() const { return is_integer() && node().negative; }

    // Members of an array or object (0 for other values).
    std::size_t size() const { return node().count; }
    // The object's member named `key` (the last one, if repeated, as nlohmann-json keeps it);
    // none if there is none or this is no object.
    std::optional<Value> find(std::string_view key) const;
    bool contains(std::string_view key) const { return find(key).has_value(); }
    // The i-th member of an array or object, walking from the first (use the iteration below
    // for long arrays); throws std::logic_error past the end.
    Value operator[](std::size_t i) const;

    double as_double() const;
    // The exact value of an integer (is_integer()); a magnitude past the type's range wraps as
    // nlohmann-json's get<>() does.
    std::int64_t as_int64() const;
    std::uint64_t as_uint64() const;
    std::string_view as_string() const;
    bool as_bool() const { return node().truth; }
    // Its key, for a member of an object.
    std::string_view key() const;

    // Iteration over an array's (or object's) members in order.
    class Iterator {
     public:
      Value operator*() const { return {tree_, at_}; }
      Iterator& operator++() {
        at_ = tree_->nodes_[at_].end;
        return *this;
      }
      bool operator!=(const Iterator& o) const { return at_ != o.at_; }

     private:
      friend class Value;
      Iterator(const JsonTree* t, std::uint32_t at) : tree_(t), at_(at) {}
      const JsonTree* tree_;
      std::uint32_t at_;
    };
    Iterator begin() const { return {tree_, at_ + 1}; }
    Iterator end() const { return {tree_, node().end}; }

   private:
    friend class JsonTree;
    Value(const JsonTree* t, std::uint32_t at) : tree_(t), at_(at) {}
    const Node& node() const { return tree_->nodes_[at_]; }
    const JsonTree* tree_;
    std::uint32_t at_;
  };

  Value root() const { return {this, 0}; }

 private:
  std::vector<Node> nodes_;
  std::string strings_;
};

}  // namespace gancnmp
