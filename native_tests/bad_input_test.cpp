// Bad strokes get a clear error naming the problem, never a crash, a hang or NaN output.
#include <gtest/gtest.h>

#include <cmath>

#include "errors.hpp"
#include "grouping.hpp"
#include "stroke_json.hpp"
#include "test_support.hpp"
#include "training.hpp"

namespace gancnmp {
namespace {

using testing_support::expect_sane;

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

std::vector<Stroke> odd_but_valid_strokes() {
  std::vector<Stroke> odd = {
      {{0, 0, NAN}, {1, 0, NAN}},                                // two points: a line
      {{0, 0, NAN}, {0, 0, NAN}, {0, -50, NAN}, {0, -50, NAN}},  // two distinct points, each twice
      {{0, 0, NAN}, {1e-6, 0, NAN}, {0, 1e-6, NAN}},             // tiny
      {{-9e6, -9e6, NAN}, {9e6, -9e6, NAN}, {0, 9e6, NAN}},      // huge coordinates
      {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}},       // all at the same time
      {{0, 0, NAN}, {100, 0, NAN}, {0, 0, NAN}},                 // along a line and back: no area
      {{0, 0, NAN}, {100, 1e-9, NAN}, {200, 0, NAN}},            // three points on a line
      {{0, 0, NAN}, {9e6, 1, NAN}},                              // a long thin line
  };
  Stroke many;  // 100k points: slow input, still fine
  for (int i = 0; i < 100000; ++i) many.push_back({std::cos(i * 6.3e-5) * 50, std::sin(i * 6.3e-5) * 50, double(i)});
  odd.push_back(many);
  return odd;
}

TEST(BadStrokes, OddButValidStrokesGiveFiniteResults) {
  const Model& m = cached_untrained_model();
  for (const Stroke& s : odd_but_valid_strokes()) {
    SCOPED_TRACE(std::to_string(s.size()) + " points from (" + std::to_string(s[0].x) + ", " + std::to_string(s[0].y) + ")");
    for (auto op : {&correct, &complete}) {
      ShapeResult r;
      try {
        r = op(m, s, {});
      } catch (const InputError&) {
        continue;  // a clear refusal is fine too
      }
      expect_sane(r, m);
    }
    for (bool y_down : {true, false}) {
      ShapeOptions network_output;
      network_output.decisive = false;
      network_output.y_down = y_down;
      try {
        expect_sane(correct(m, s, network_output), m);
      } catch (const InputError&) {
      }
    }
  }
}

TEST(BadStrokes, OpenStrokesGiveFiniteResultsWithTheTrainedModelToo) {
  const Model& m = testing_support::shipped_model("gan-cnmp.json");
  for (const Stroke& s : odd_but_valid_strokes()) {
    if (s.size() > 1000) continue;  // (the 100k-point stroke: slow, and tested above)
    for (auto op : {&correct, &complete}) {
      try {
        expect_sane(op(m, s, {}), m);
      } catch (const InputError&) {
      }
    }
  }
}

TEST(BadStrokes, TheLatentOfOddButValidStrokesIsFinite) {
  // latent() must not read a pose after the vector holding it is gone (a use-after-free in
  // core/shape_ops.cpp: `const Pose& best = poser.fit(...).front();`).
  const Model& m = cached_untrained_model();
  for (const Stroke& s : odd_but_valid_strokes()) {
    try {
      const std::vector<float> r = latent(m, s);
      ASSERT_EQ(r.size(), static_cast<std::size_t>(m.config.cnmp.hidden));
      for (float x : r) ASSERT_TRUE(std::isfinite(x));
    } catch (const InputError&) {
    }
  }
}

TEST(BadStrokes, ATwoPointStrokeIsALineFromWhereThePenStarted) {
  const Stroke s = {{10, 20, 0}, {110, 20, 50}};
  const ShapeResult r = correct(testing_support::shipped_model("gan-cnmp.json"), s);
  EXPECT_EQ(r.shape, "line");
  EXPECT_FALSE(r.closed);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_NEAR(r.points[0].x, 10, 1e-6);
  EXPECT_NEAR(r.points[0].y, 20, 1e-6);
  EXPECT_NEAR(r.points[1].x, 110, 1e-6);
  EXPECT_NEAR(r.points[1].y, 20, 1e-6);
  EXPECT_EQ(r.angle_deg, 0);
  // Drawn the other way, it points the other way.
  const ShapeResult back = correct(testing_support::shipped_model("gan-cnmp.json"), {{110, 20, 0}, {10, 20, 50}});
  EXPECT_EQ(back.shape, "line");
  EXPECT_NEAR(std::fabs(back.angle_deg), 180, 1e-9);
  EXPECT_NEAR(back.points[0].x, 110, 1e-6);
}

TEST(BadStrokes, AZeroLengthLineIsRefusedClearly) {
  expect_error({{5, 5, 0}, {5, 5, 10}}, "zero size");
  expect_error({{5, 5, NAN}, {5, 5, NAN}, {5, 5, NAN}, {5, 5, NAN}}, "zero size");
  // ... also in a group of open strokes (a shaft and a barb, both dots).
  try {
    correct_group(cached_untrained_model(), {{{1, 1, 0}, {1, 1, 5}}, {{1, 1, 9}, {1, 1, 12}}});
    ADD_FAILURE() << "a group of two dots was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero size"), std::string::npos) << e.what();
  }
}

// Replaces "lines are not forced into shapes" (confidence 0): lines are a shape now, so a
// straight stroke is an open mark, never a closed shape, even for an untrained model.
TEST(BadStrokes, AStraightStrokeIsAnOpenMarkNotAClosedShape) {
  Stroke line;
  for (int i = 0; i < 50; ++i) line.push_back({10.0 + 4 * i, 20.0 + 0.1 * (i % 3), NAN});
  for (const Model* m : {&cached_untrained_model(), &testing_support::shipped_model("gan-cnmp.json")}) {
    const ShapeResult r = correct(*m, line);
    EXPECT_FALSE(r.closed) << r.shape;
    EXPECT_EQ(r.shape, "line");
  }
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
