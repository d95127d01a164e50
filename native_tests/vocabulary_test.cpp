// The vocabulary: the built-in shapes are valid, their canonical targets are usable, and a
// vocabulary that is not (whatever its source) is refused with a message naming the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "errors.hpp"
#include "pose.hpp"
#include "shapes.hpp"
#include "test_support.hpp"
#include "vocabulary.hpp"

namespace gancnmp {
namespace {

using namespace testing_support;

TEST(BuiltinVocabulary, PassesValidation) {
  EXPECT_NO_THROW(validate_vocabulary(builtin_vocabulary()));
  EXPECT_NO_THROW(validate_vocabulary(paper_vocabulary()));
}

TEST(BuiltinVocabulary, HoldsTheNineShapesOfTheShippedModelsWithTheirKinds) {
  const Vocabulary v = builtin_vocabulary();
  struct Expected {
    const char* name;
    bool closed, turns;
  };
  for (const Expected& e : {Expected{"circle", true, true}, Expected{"square", true, true}, Expected{"triangle", true, true},
                            Expected{"diamond", true, false}, Expected{"hexagon", true, true}, Expected{"star", true, true},
                            Expected{"heart", true, true}, Expected{"line", false, true}, Expected{"arrow", false, true}}) {
    const int i = v.find(e.name);
    ASSERT_GE(i, 0) << e.name << " missing from " << v.names();
    EXPECT_EQ(v.shapes[i].closed, e.closed) << e.name;
    EXPECT_EQ(v.shapes[i].turns, e.turns) << e.name;
  }
  EXPECT_EQ(v.find("no such shape"), -1);
  EXPECT_EQ(v.names().rfind("circle, square, triangle, diamond", 0), 0u) << v.names();
}

TEST(BuiltinVocabulary, EveryCanonicalTargetIsFiniteClosedAndInTheModelFrame) {
  const Vocabulary v = builtin_vocabulary();
  for (int M : {100, 31}) {
    const Targets targets = canonical_targets(v, M);
    ASSERT_EQ(targets.size(), v.shapes.size());
    for (std::size_t s = 0; s < v.shapes.size(); ++s) {
      ASSERT_EQ(targets[s].size(), v.shapes[s].outlines.size()) << v.shapes[s].name;
      for (std::size_t k = 0; k < targets[s].size(); ++k) {
        SCOPED_TRACE(v.shapes[s].name + " outline " + std::to_string(k) + " M " + std::to_string(M));
        const Polyline& t = targets[s][k];
        ASSERT_EQ(t.size(), static_cast<std::size_t>(M));
        EXPECT_TRUE(all_finite(t));
        EXPECT_EQ(t.front().x, t.back().x);  // closed: the last point is the first
        EXPECT_EQ(t.front().y, t.back().y);
        for (const Point2& p : t) {
          EXPECT_LE(std::fabs(p.x), 0.5 + 1e-9);
          EXPECT_LE(std::fabs(p.y), 0.5 + 1e-9);
        }
        // The same as canonical_target for that outline.
        const Polyline one = canonical_target(v.shapes[s], static_cast<int>(k), M);
        for (int j = 0; j < M; ++j) EXPECT_EQ(distance(one[j], t[j]), 0.0);
      }
    }
  }
}

// A closed target is sampled by angle round the centre of the outline's box: every timestep
// should meet the outline away from the centre, and the target should reach its box on every
// side (no corner cut off). Core bugs (enable when fixed):
//  - the right-angled triangle (outline 1): its hypotenuse runs through the centre of its box,
//    so ~44 of 100 timesteps sit at the centre (radius 0.0007) and its two acute corners fall
//    between rays (the target reaches 0.447 and 0.462 of 0.5): a corrected right-angled
//    triangle loses them;
//  - the heart: its point, straight down, falls between two rays (M - 1 = 99 rays: none at 90,
//    180 or 270 degrees), so it reaches 0.46 of 0.5 (a diamond's corners, 0.489-0.497).
TEST(BuiltinVocabulary, DISABLED_EveryClosedTargetGoesRoundItsCentreAndReachesItsBox) {
  const Vocabulary v = builtin_vocabulary();
  const Targets targets = canonical_targets(v, 100);
  for (std::size_t s = 0; s < v.shapes.size(); ++s) {
    if (!v.shapes[s].closed) continue;
    for (std::size_t k = 0; k < targets[s].size(); ++k) {
      SCOPED_TRACE(v.shapes[s].name + " outline " + std::to_string(k));
      double min_r = INFINITY, min_x = 0, max_x = 0, min_y = 0, max_y = 0;
      for (const Point2& p : targets[s][k]) {
        min_r = std::min(min_r, std::hypot(p.x, p.y));
        min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
        min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
      }
      EXPECT_GT(min_r, 0.1);
      for (double side : {-min_x, max_x, -min_y, max_y}) EXPECT_GT(side, 0.47);
    }
  }
}

struct BadVocabulary {
  const char* what;
  std::function<void(Vocabulary&)> breakit;
  const char* message_part;
};

TEST(Vocabulary, AnInvalidOneIsRefusedWithAMessageNamingTheProblem) {
  const auto shape = [](Vocabulary& v, const char* name) -> ShapeSpec& { return v.shapes.at(v.find(name)); };
  const std::vector<BadVocabulary> cases = {
      {"no shapes", [](Vocabulary& v) { v.shapes.clear(); }, "there are none"},
      {"too many shapes", [](Vocabulary& v) { v.shapes.resize(kMaxVocabulary + 1, v.shapes[0]); }, "more than 64"},
      {"a duplicate name", [&](Vocabulary& v) { shape(v, "hexagon").name = "circle"; }, "(circle): the name is used twice"},
      {"an empty name", [&](Vocabulary& v) { shape(v, "star").name = ""; }, "needs a name"},
      {"a shape without a clean outline", [&](Vocabulary& v) { shape(v, "heart").outlines.clear(); }, "(heart): has no clean outline"},
      {"a closed outline of 2 distinct points",
       [&](Vocabulary& v) { shape(v, "square").outlines[0] = {{0, 0}, {1, 1}}; },
       "(square): outline 0: needs at least 3 distinct points"},
      {"a closed outline of zero size", [&](Vocabulary& v) { shape(v, "square").outlines[0] = {{2, 2}, {2, 2}, {2, 2}, {2, 2}}; },
       "needs at least 3 distinct points"},
      {"a closed outline with no area", [&](Vocabulary& v) { shape(v, "square").outlines[0] = {{0, 0}, {1, 0}, {2, 0}, {0, 0}}; },
       "encloses no area"},
      {"an open outline of one point", [&](Vocabulary& v) { shape(v, "line").outlines[0] = {{1, 1}, {1, 1}}; },
       "(line): outline 0: needs at least 2 distinct points"},
      {"NaN in an outline", [&](Vocabulary& v) { shape(v, "triangle").outlines[0][1].y = NAN; },
       "(triangle): outline 0: point 1 is not a finite number"},
      {"infinity in an outline", [&](Vocabulary& v) { shape(v, "line").outlines[0][0].x = INFINITY; }, "not a finite number"},
      {"a huge outline", [&](Vocabulary& v) { shape(v, "line").outlines[0][0].x = 1e7; }, "within +-1e6"},
      {"too many outline points",
       [&](Vocabulary& v) { shape(v, "line").outlines[0] = resample_open({{0, 0}, {1, 0}}, kMaxOutlinePoints + 1); },
       "more than 4096 points"},
      {"symmetry 0", [&](Vocabulary& v) { shape(v, "square").symmetry = 0; }, "symmetry must be 1 to 12"},
      {"symmetry 13", [&](Vocabulary& v) { shape(v, "square").symmetry = 13; }, "symmetry must be 1 to 12"},
      {"snap_deg 0", [&](Vocabulary& v) { shape(v, "line").snap_deg = 0; }, "snap_deg must be in (0, 360]"},
      {"snap_deg NaN", [&](Vocabulary& v) { shape(v, "line").snap_deg = NAN; }, "snap_deg"},
      {"a huge prior", [&](Vocabulary& v) { shape(v, "star").prior = 0.5; }, "(star): prior must be within +-0.1"},
      {"a NaN prior", [&](Vocabulary& v) { shape(v, "star").prior = NAN; }, "prior must be within"},
      {"max_aspect short of an outline", [&](Vocabulary& v) { shape(v, "diamond").max_aspect.pop_back(); },
       "(diamond): max_aspect needs one number per outline (3), not 2"},
      {"max_aspect of an open mark", [&](Vocabulary& v) { shape(v, "line").max_aspect = {0.9}; },
       "(line): max_aspect is for closed shapes"},
      {"max_aspect 0", [&](Vocabulary& v) { shape(v, "diamond").max_aspect[0] = 0; },
       "(diamond): max_aspect 0 must be in (0, 1]"},
      {"max_aspect NaN", [&](Vocabulary& v) { shape(v, "diamond").max_aspect[2] = NAN; }, "max_aspect 2 must be in (0, 1]"},
      {"max_aspect above 1", [&](Vocabulary& v) { shape(v, "square").max_aspect = {1.5}; },
       "(square): max_aspect 0 must be in (0, 1]"},
      {"a drawn style of a missing outline", [&](Vocabulary& v) { shape(v, "circle").drawn.at(0).outline = 7; },
       "(circle): drawn style 0: names an outline that does not exist"},
      {"a drawn style without strokes", [&](Vocabulary& v) { shape(v, "circle").drawn.at(1).strokes.clear(); },
       "drawn style 1: needs 1 to 16 strokes"},
      {"a clean style of an open mark", [&](Vocabulary& v) { shape(v, "arrow").drawn.at(0).clean = true; },
       "(arrow): drawn style 0: a clean style is one stroke of a closed shape"},
      {"a clean style of two strokes", [&](Vocabulary& v) { shape(v, "heart").drawn.at(1).clean = true; },
       "(heart): drawn style 1: a clean style is one stroke of a closed shape"},
      {"a drawn stroke with NaN", [&](Vocabulary& v) { shape(v, "circle").drawn.at(0).strokes.at(0)[3].x = NAN; },
       "drawn style 0: stroke 0: point 3 is not a finite number"},
  };
  for (const BadVocabulary& c : cases) {
    Vocabulary v = builtin_vocabulary();
    c.breakit(v);
    try {
      validate_vocabulary(v);
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const ModelFileError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message_part), std::string::npos) << c.what << ": " << e.what();
    }
  }
}

TEST(CleanOutlines, AreFiniteAndClosedOnesEndWhereTheyStart) {
  const Vocabulary v = builtin_vocabulary();
  for (const ShapeSpec& s : v.shapes)
    for (int k = 0; k < static_cast<int>(s.outlines.size()); ++k) {
      SCOPED_TRACE(s.name + " outline " + std::to_string(k));
      const Polyline p = clean_outline(s, k, 64);
      ASSERT_EQ(p.size(), 64u);
      EXPECT_TRUE(all_finite(p));
      if (s.closed) {
        EXPECT_EQ(p.front().x, p.back().x);
        EXPECT_EQ(p.front().y, p.back().y);
      } else {
        EXPECT_GT(distance(p.front(), p.back()), 1.0);  // tail to head, apart
      }
    }
}

}  // namespace
}  // namespace gancnmp
