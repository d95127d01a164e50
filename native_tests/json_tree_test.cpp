// JsonTree (the model file's parser): every kind of value read as nlohmann-json reads it (which
// read model files before), integers exactly to 64 bits, syntax errors with the caller's
// prefix, and no recursion however deep the nesting.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "json_tree.hpp"

namespace gancnmp {
namespace {

using nlohmann::json;

// The same value, kind by kind, member by member (numbers: the same double; integers: the
// same 64 bits).
void expect_same(const JsonTree::Value& v, const json& j, const std::string& where) {
  SCOPED_TRACE(where);
  if (j.is_object()) {
    ASSERT_TRUE(v.is_object());
    ASSERT_EQ(v.size(), j.size());
    for (const auto& [key, member] : j.items()) {
      const auto found = v.find(key);
      ASSERT_TRUE(found.has_value()) << key;
      expect_same(*found, member, where + "." + key);
    }
  } else if (j.is_array()) {
    ASSERT_TRUE(v.is_array());
    ASSERT_EQ(v.size(), j.size());
    std::size_t i = 0;
    for (const JsonTree::Value x : v) {
      expect_same(x, j[i], where + "[" + std::to_string(i) + "]");
      ++i;
    }
  } else if (j.is_string()) {
    ASSERT_TRUE(v.is_string());
    EXPECT_EQ(v.as_string(), j.get<std::string>());
  } else if (j.is_number()) {
    ASSERT_TRUE(v.is_number());
    EXPECT_EQ(v.is_integer(), j.is_number_integer());
    if (j.is_number_unsigned()) EXPECT_EQ(v.as_uint64(), j.get<std::uint64_t>());
    else if (j.is_number_integer()) EXPECT_EQ(v.as_int64(), j.get<std::int64_t>());
    EXPECT_EQ(v.as_double(), j.get<double>());
  } else if (j.is_boolean()) {
    ASSERT_TRUE(v.is_boolean());
    EXPECT_EQ(v.as_bool(), j.get<bool>());
  } else {
    EXPECT_TRUE(v.is_null());
  }
}

TEST(JsonTree, ReadsEveryKindOfValueAsNlohmannDoes) {
  for (const char* text : {
           R"({"a": [1, -2, 3.5, -0.0, 1e-3, 2E+2, 0], "b": {"c": "x\"y\\\u00e9\ud83d\ude00", "d": [], "e": {}},
               "t": true, "f": false, "n": null, "big": 18446744073709551615, "low": -9223372036854775808,
               "past": 18446744073709551616, "minus0": -0, "nested": [[[], [[1]]], {"k": [{"l": null}]}]})",
           "[]", "{}", "0", "\"s\"", "null", "  [1,2 ,\n3]  ",
       }) {
    const JsonTree tree(text, "test: ");
    expect_same(tree.root(), json::parse(text), "root");
  }
}

TEST(JsonTree, IntegersAreExactPastDoublePrecision) {
  const JsonTree tree("[18446744073709551615, 9007199254740993, -9223372036854775807, -0, 5.0, 1e2]", "test: ");
  const JsonTree::Value a = tree.root();
  EXPECT_EQ(a[0].as_uint64(), 18446744073709551615ull);
  EXPECT_EQ(a[1].as_int64(), 9007199254740993ll);  // a double would round it to ...992
  EXPECT_EQ(a[2].as_int64(), -9223372036854775807ll);
  EXPECT_TRUE(a[2].is_negative_integer());
  EXPECT_TRUE(a[3].is_integer());
  EXPECT_FALSE(a[3].is_negative_integer());  // -0 is 0, a non-negative integer
  EXPECT_FALSE(a[4].is_integer());
  EXPECT_FALSE(a[5].is_integer());
}

TEST(JsonTree, RepeatedKeysGiveTheLastAsNlohmannDoes) {
  const std::string text = R"({"k": 1, "other": 2, "k": 3})";
  const JsonTree tree(text, "test: ");
  EXPECT_EQ(tree.root().find("k")->as_int64(), json::parse(text)["k"].get<int>());
  EXPECT_FALSE(tree.root().find("missing").has_value());
  EXPECT_FALSE(tree.root()[0].find("k").has_value());  // a number has no members
}

TEST(JsonTree, SyntaxErrorsCarryThePrefixAndThePlace) {
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {"", "model file: not valid JSON: expected a value, found the end at byte 0"},
           {"{\"a\": [1, 2}", "model file: not valid JSON: expected ',' or ']', found '}' at byte 11"},
           {"[1] 2", "model file: not valid JSON: unexpected '2' after the value at byte 4"},
           {"[tru]", "model file: not valid JSON: expected true at byte 1"},
           {"{\"a\" 1}", "model file: not valid JSON: expected ':' after a key, found '1' at byte 5"},
       }) {
    try {
      JsonTree(text, "model file: not valid JSON: ");
      ADD_FAILURE() << text << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
}

TEST(JsonTree, DeepNestingNeedsNoStack) {
  const int depth = 100000;
  const std::string text = std::string(depth, '[') + std::string(depth, ']');
  const JsonTree tree(text, "test: ");
  JsonTree::Value v = tree.root();
  for (int i = 0; i + 1 < depth; ++i) v = v[0];
  EXPECT_TRUE(v.is_array());
  EXPECT_EQ(v.size(), 0u);
}

}  // namespace
}  // namespace gancnmp
