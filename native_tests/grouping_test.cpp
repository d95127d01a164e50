// Shapes drawn in several strokes: joining, grouping, and bad groups.
#include <gtest/gtest.h>

#include "errors.hpp"
#include "grouping.hpp"

namespace gancnmp {
namespace {

Stroke segment_stroke(std::vector<Point2> pts, double t0) {
  Stroke s;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    for (int k = 0; k < 10; ++k) {
      const double a = k / 10.0;
      s.push_back({pts[i].x + a * (pts[i + 1].x - pts[i].x), pts[i].y + a * (pts[i + 1].y - pts[i].y), t0});
      t0 += 10;
    }
  s.push_back({pts.back().x, pts.back().y, t0});
  return s;
}

TEST(Joining, TurnsStrokesRoundToConnectThem) {
  // A diamond as two V's, both drawn left to right: the second one must be reversed.
  const Stroke top = segment_stroke({{0, 50}, {50, 0}, {100, 50}}, 0);
  const Stroke bottom = segment_stroke({{0, 50}, {50, 100}, {100, 50}}, 500);
  const Stroke joined = join_strokes({top, bottom});
  ASSERT_EQ(joined.size(), top.size() + bottom.size());
  EXPECT_EQ(joined.back().x, 0);  // ends where it began: back at the left corner
  EXPECT_EQ(joined.back().y, 50);
  EXPECT_TRUE(group_is_closed({top, bottom}));
  EXPECT_FALSE(group_is_closed({top}));
}

TEST(Joining, TheFirstStrokeIsTurnedWhenTheSecondFitsItsStart) {
  const Stroke a = segment_stroke({{100, 0}, {0, 0}}, 0);  // drawn right to left
  const Stroke b = segment_stroke({{100, 0}, {100, 100}}, 300);
  const Stroke j = join_strokes({a, b});
  EXPECT_EQ(j.front().x, 0);
  EXPECT_EQ(j.back().y, 100);
}

TEST(Grouping, AHouseIsThreeShapesAndATwoVDiamondIsOne) {
  const Stroke roof = segment_stroke({{0, 100}, {100, 0}, {200, 100}, {0, 100}}, 0);
  const Stroke body = segment_stroke({{0, 100}, {200, 100}, {200, 250}, {0, 250}, {0, 100}}, 1000);
  const Stroke door = segment_stroke({{80, 250}, {80, 180}, {120, 180}, {120, 250}, {80, 250}}, 2000);
  const auto house = group_strokes({roof, body, door});
  ASSERT_EQ(house.size(), 3u);
  const Stroke v1 = segment_stroke({{0, 50}, {50, 0}, {100, 50}}, 0);
  const Stroke v2 = segment_stroke({{0, 50}, {50, 100}, {100, 50}}, 400);
  const auto diamond = group_strokes({v1, v2});
  ASSERT_EQ(diamond.size(), 1u);
  EXPECT_EQ(diamond[0].size(), 2u);
  // A triangle as three lines, then a separate circle-ish loop far away.
  const Stroke l1 = segment_stroke({{0, 100}, {50, 0}}, 0), l2 = segment_stroke({{50, 0}, {100, 100}}, 300),
               l3 = segment_stroke({{100, 100}, {0, 100}}, 600);
  const Stroke far = segment_stroke({{500, 500}, {600, 500}, {600, 600}, {500, 600}, {500, 500}}, 900);
  const auto g = group_strokes({l1, l2, l3, far});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].size(), 3u);
}

TEST(Grouping, ALongPauseStartsANewShape) {
  const Stroke a = segment_stroke({{0, 0}, {100, 0}}, 0);
  const Stroke b = segment_stroke({{100, 0}, {100, 100}}, 10000);  // 10 s later
  EXPECT_FALSE(continues_group({a}, b));
  const Stroke c = segment_stroke({{100, 0}, {100, 100}}, 300);
  EXPECT_TRUE(continues_group({a}, c));
}

TEST(Grouping, BadGroupsAreRefusedClearly) {
  EXPECT_THROW(join_strokes({}), InputError);
  EXPECT_THROW(join_strokes({Stroke{}}), InputError);
  std::vector<Stroke> many(kMaxGroupStrokes + 1, segment_stroke({{0, 0}, {1, 1}}, 0));
  EXPECT_THROW(join_strokes(many), InputError);
  // Hundreds of strokes in a drawing are fine (each a short dash far from the last).
  std::vector<Stroke> dashes;
  for (int i = 0; i < 300; ++i) dashes.push_back(segment_stroke({{i * 50.0, 0}, {i * 50.0 + 5, 0}}, i * 3000.0));
  EXPECT_EQ(group_strokes(dashes).size(), 300u);
  // One-point strokes can join groups but never crash.
  const Stroke dot{{5, 5, 0}};
  EXPECT_NO_THROW(group_strokes({dot, dot, segment_stroke({{0, 0}, {9, 9}}, 100)}));
}

}  // namespace
}  // namespace gancnmp
