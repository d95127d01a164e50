// The hand-written JSON reader and writer of the stroke lines (core/json_reader.hpp,
// json_writer.hpp, stroke_json.hpp): exact round trips, RFC 8259 acceptance judged against
// nlohmann-json on the same texts, and messages that name the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "json_reader.hpp"
#include "json_writer.hpp"
#include "stroke_json.hpp"

namespace gancnmp {
namespace {

// Whether the reader takes `text` as one whole JSON value.
bool reader_accepts(const std::string& text) {
  try {
    JsonReader in(text);
    in.skip_value();
    in.expect_end();
    return true;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("input line is not valid JSON: "), std::string::npos) << e.what();
    return false;
  }
}

std::string message_of(const std::string& line) {
  try {
    parse_stroke_request(line);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(JsonLines, NumbersRoundTripExactly) {
  std::mt19937_64 gen(3);
  std::vector<double> values = {0.0, -0.0, 1.0, -1.5, 0.1, 1e-300, 5e-324, 1.7976931348623157e308, 123456789.125,
                                -2.5e-7, 3.0000000000000004};
  std::uniform_real_distribution<double> u(-1e7, 1e7);
  for (int i = 0; i < 2000; ++i) values.push_back(u(gen));
  for (int i = 0; i < 2000; ++i) {  // any bit pattern that is a finite double
    std::uint64_t bits = gen();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  for (const double v : values) {
    std::string text;
    append_json_number(text, v);
    JsonReader in(text);
    const double back = in.read_number();
    in.expect_end();
    EXPECT_EQ(std::memcmp(&back, &v, sizeof v), 0) << text;  // the same bits, -0 included
    EXPECT_EQ(nlohmann::json::parse(text).get<double>(), v) << text;
  }
  std::string text;
  append_json_number(text, NAN);
  append_json_number(text, INFINITY);
  EXPECT_EQ(text, "nullnull");
}

TEST(JsonLines, NumbersBeyondDoubleAreInfiniteOrZero) {
  EXPECT_EQ(JsonReader("1e400").read_number(), INFINITY);
  EXPECT_EQ(JsonReader("-1e400").read_number(), -INFINITY);
  EXPECT_EQ(JsonReader("1e-400").read_number(), 0.0);
  // ... and the stroke check names it.
  const StrokeRequest r = parse_stroke_request(R"({"points": [[1e400, 0], [1, 1]]})");
  EXPECT_TRUE(std::isinf(r.strokes[0][0].x));
  EXPECT_THROW(validate_stroke(r.strokes[0]), InputError);
}

TEST(JsonLines, StringsRoundTripThroughTheWriterAndNlohmann) {
  const std::vector<std::string> strings = {"", "circle", "a \"quoted\" name", "back\\slash", "tab\tnew\nline\r",
                                            std::string("nul\0byte", 8), "\x01\x1f", "caf\xc3\xa9 \xe2\x9c\x93 \xf0\x9f\x99\x82"};
  for (const std::string& s : strings) {
    std::string text;
    append_json_string(text, s);
    EXPECT_EQ(nlohmann::json::parse(text).get<std::string>(), s) << text;
    EXPECT_EQ(JsonReader(text).read_string(), s) << text;
  }
  EXPECT_EQ(JsonReader(R"("\u0041\u00e9\u2713\ud83d\ude42\/")").read_string(), "A\xc3\xa9\xe2\x9c\x93\xf0\x9f\x99\x82/");
}

TEST(JsonLines, AcceptsExactlyWhatNlohmannAccepts) {
  const std::vector<std::string> texts = {
      // valid
      "0", "-0", "1.5e+3", "-12.5E-3", "true", "false", "null", "\"\"", "[]", "{}", " [ 1 , [ ] , { } ] ",
      R"({"a": {"b": [1, {"c": null}]}, "d": "x\\y"})", "\"\\u00e9\"", "\"\xc3\xa9\"", "[[[[[[[[[[1]]]]]]]]]]",
      "\t\r\n1\n",
      // invalid
      "", " ", "01", "1.", ".5", "-", "+1", "1e", "1e+", "0x10", "NaN", "Infinity", "tru", "nul", "[1,]", "[,1]",
      "[1 2]", "{\"a\" 1}", "{\"a\":}", "{a:1}", "{\"a\":1,}", "{'a':1}", "[1]]", "[[1]", "{\"a\":1}}", "\"abc",
      "\"\\x\"", "\"\\u12\"", "\"\\ud800\"", "\"\\udc00\"", "\"\\ud800\\u0041\"", "\"\x01\"", "\"\xff\"",
      "\"\xc0\x80\"", "\"\xed\xa0\x80\"", "\"\xf4\x90\x80\x80\"", "1 2", "[1] x", "{} {}",
  };
  for (const std::string& t : texts) EXPECT_EQ(reader_accepts(t), nlohmann::json::accept(t)) << "'" << t << "'";
}

TEST(JsonLines, DeepNestingIsReadWithoutRecursion) {
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  EXPECT_TRUE(reader_accepts(deep));
  EXPECT_FALSE(reader_accepts(std::string(200000, '[')));
  const std::string in_request = "{\"x\": " + deep + ", \"points\": [[0, 0], [1, 1]]}";
  EXPECT_EQ(parse_stroke_request(in_request).strokes[0].size(), 2u);
}

TEST(JsonLines, StrokeRequestsRoundTrip) {
  const StrokeRequest r = parse_stroke_request(
      "{\"\\u0070oints\": [[1.25, -2e3, 16], [3, 4, null], [5, 6]], \"other\": {\"points\": 5}, \"note\": \"[\"}");
  ASSERT_EQ(r.strokes.size(), 1u);
  EXPECT_FALSE(r.is_group);
  EXPECT_EQ(r.strokes[0][0].x, 1.25);
  EXPECT_EQ(r.strokes[0][0].y, -2000);
  EXPECT_EQ(r.strokes[0][0].t, 16);
  EXPECT_TRUE(std::isnan(r.strokes[0][1].t));
  EXPECT_TRUE(std::isnan(r.strokes[0][2].t));
  // "points" wins over "strokes"; a repeated key counts the last time (as nlohmann-json).
  EXPECT_FALSE(parse_stroke_request(R"({"strokes": 5, "points": [[0, 0], [1, 1]]})").is_group);
  EXPECT_EQ(parse_stroke_request(R"({"points": [[0, 0]], "points": [[0, 0], [1, 1], [2, 2]]})").strokes[0].size(), 3u);
  const StrokeRequest g = parse_stroke_request(R"({"strokes": [[[0, 0], [1, 1]], [], [[2, 2, 5]]]})");
  EXPECT_TRUE(g.is_group);
  ASSERT_EQ(g.strokes.size(), 3u);
  EXPECT_TRUE(g.strokes[1].empty());
  EXPECT_EQ(g.strokes[2][0].t, 5);
}

TEST(JsonLines, ResultLinesReadBackAsTheyWere) {
  ShapeResult r;
  r.points = {{1.5, -2.25}, {1e-9, 12345.678}};
  r.sigma = {{0.01, 0.02}, {NAN, 3}};
  r.confidence = 0.875;
  r.shape = "my \"shape\"";
  r.angle_deg = -30.5;
  r.fraction = 1;
  r.fit_error = 0.0123;
  r.closed = true;
  const nlohmann::json j = nlohmann::json::parse(result_to_json(r));
  EXPECT_EQ(j["points"][1][0].get<double>(), 1e-9);
  EXPECT_EQ(j["points"][1][1].get<double>(), 12345.678);
  EXPECT_TRUE(j["sigma"][1][0].is_null());
  EXPECT_EQ(j["confidence"].get<double>(), 0.875);
  EXPECT_EQ(j["shape"].get<std::string>(), "my \"shape\"");
  EXPECT_EQ(j["angle_deg"].get<double>(), -30.5);
  EXPECT_EQ(j["fraction"].get<double>(), 1);
  EXPECT_EQ(j["fit_error"].get<double>(), 0.0123);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_EQ(nlohmann::json::parse(error_to_json("bad \"x\"\n"))["error"].get<std::string>(), "bad \"x\"\n");
}

TEST(JsonLines, BadLinesNameTheProblem) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "not valid JSON: expected a value, found the end at byte 0"},
      {"{\"points\": [[1, 2], [3, 4]]", "not valid JSON: expected ',' or '}', found the end at byte 27"},
      {"{\"points\": [[1, 2] [3, 4]]}", "expected ',' or ']', found '[' at byte 19"},
      {"{\"points\": [[01, 2]]}", "expected ',' or ']', found '1' at byte 14"},
      {"{\"points\": [[1, 2]]} x", "unexpected 'x' after the value at byte 21"},
      {"{points: []}", "expected a string key, found 'p' at byte 1"},
      {"{\"po\x01ints\": []}", "a control character inside a string"},
      {"{\"\\q\": 1}", "an unknown escape \\q"},
      {"[1, 2]", "must be a JSON object"},
      {"{\"points\": [[1, true]]}", "\"points\" point 0 has a value that is not a number"},
      {"{\"points\": [[1, 2], [1, 2, 3, 4]]}", "\"points\" point 1 must be [x, y] or [x, y, t]"},
      {"{\"points\": [[1, 2], 7]}", "\"points\" point 1 must be [x, y] or [x, y, t]"},
      {"{\"points\": [[null, 2]]}", "point 0 has a value that is not a number"},
      {"{\"strokes\": [[[0, 0]], {}]}", "stroke 1 must be an array"},
      {"{\"strokes\": \"no\"}", "\"strokes\" must be an array of strokes"},
      // A line that is not JSON is reported as such even after a problem with its content.
      {"{\"points\": [[1, \"a\"]], ", "not valid JSON"},
  };
  for (const auto& [line, part] : bad) {
    const std::string m = message_of(line);
    EXPECT_NE(m.find(part), std::string::npos) << line << " -> " << m;
  }
}

}  // namespace
}  // namespace gancnmp
