// Bad strokes get a clear error naming the problem, never a crash, a hang or NaN output.
#include <gtest/gtest.h>

#include <cmath>

#include "errors.hpp"
#include "grouping.hpp"
#include "stroke_json.hpp"
#include "training.hpp"

namespace gancnmp {
namespace {

const Model& cached_untrained_model() {
  static const Model m = untrained_model(1);
  return m;
}

void expect_error(const Stroke& s, const char* part) {
  for (auto op : {&correct, &complete}) {
    try {
      op(cached_untrained_model(), s, {});
      ADD_FAILURE() << "accepted a stroke that should fail with '" << part << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
}

TEST(BadStrokes, AreRefusedWithMessagesNamingTheProblem) {
  expect_error({}, "empty");
  expect_error({{1, 2, 0}}, "only one point");
  expect_error({{1, 2, 0}, {1, 2, 5}, {1, 2, 9}}, "zero size");
  expect_error({{0, 0, 0}, {NAN, 1, 1}, {2, 2, 2}}, "not a finite number");
  expect_error({{0, 0, 0}, {INFINITY, 1, 1}, {2, 2, 2}}, "not a finite number");
  expect_error({{0, 0, 0}, {1e9, 1, 1}, {2, 2, 2}}, "out of range");
  expect_error({{0, 0, 10}, {1, 1, 5}, {2, 0, 20}}, "earlier than the point before");
  Stroke huge(kMaxStrokePoints + 1, StrokePoint{0, 0, NAN});
  for (std::size_t i = 0; i < huge.size(); ++i) huge[i].x = std::cos(i * 0.001), huge[i].y = std::sin(i * 0.001);
  expect_error(huge, "the limit is");
}

TEST(BadStrokes, OddButValidStrokesGiveFiniteResults) {
  std::vector<Stroke> odd = {
      {{0, 0, NAN}, {1, 0, NAN}},                                // two points: a line
      {{0, 0, NAN}, {1e-6, 0, NAN}, {0, 1e-6, NAN}},             // tiny
      {{-9e6, -9e6, NAN}, {9e6, -9e6, NAN}, {0, 9e6, NAN}},      // huge coordinates
      {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}},       // all at the same time
  };
  Stroke many;  // 100k points: slow input, still fine
  for (int i = 0; i < 100000; ++i) many.push_back({std::cos(i * 6.3e-5) * 50, std::sin(i * 6.3e-5) * 50, double(i)});
  odd.push_back(many);
  for (const Stroke& s : odd) {
    for (auto op : {&correct, &complete}) {
      ShapeResult r;
      try {
        r = op(cached_untrained_model(), s, {});
      } catch (const InputError&) {
        continue;  // a clear refusal is fine too
      }
      ASSERT_FALSE(r.points.empty());
      for (const Point2& p : r.points) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
      for (const Point2& p : r.sigma) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
      ASSERT_TRUE(std::isfinite(r.confidence));
      EXPECT_GE(r.confidence, 0.0);
      EXPECT_LE(r.confidence, 1.0);
    }
  }
}

TEST(BadStrokes, LinesAndDotsAreNotForcedIntoShapes) {
  Stroke line;
  for (int i = 0; i < 50; ++i) line.push_back({10.0 + 4 * i, 20.0 + 0.1 * (i % 3), NAN});
  EXPECT_EQ(correct(cached_untrained_model(), line).confidence, 0.0);
}

TEST(StrokeJson, ParsesBothFormsAndNamesWhatIsWrong) {
  const StrokeRequest one = parse_stroke_request(R"({"points": [[1, 2, 0], [3, 4], [5, 6, 7]]})");
  ASSERT_EQ(one.strokes.size(), 1u);
  EXPECT_FALSE(one.is_group);
  EXPECT_TRUE(std::isnan(one.strokes[0][1].t));
  EXPECT_EQ(one.strokes[0][2].t, 7);
  const StrokeRequest group = parse_stroke_request(R"({"strokes": [[[0, 0], [1, 1]], [[1, 1], [2, 0]]]})");
  EXPECT_TRUE(group.is_group);
  EXPECT_EQ(group.strokes.size(), 2u);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "not valid JSON"},
      {"[1, 2]", "JSON object"},
      {R"({"dots": []})", "needs \"points\""},
      {R"({"points": 5})", "must be an array"},
      {R"({"points": [[1]]})", "must be [x, y]"},
      {R"({"points": [[1, "a"]]})", "not a number"},
      {R"({"strokes": [[[0, 0]], 3]})", "stroke 1"},
  };
  for (const auto& [line, part] : bad) {
    try {
      parse_stroke_request(line);
      ADD_FAILURE() << "accepted " << line;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << line << " -> " << e.what();
    }
  }
}

}  // namespace
}  // namespace gancnmp
