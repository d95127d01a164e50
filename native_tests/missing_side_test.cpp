// When the gap between a stroke's ends is the one side of a polygon never drawn
// (missing_side.hpp), and when it is an open mark's.
#include <gtest/gtest.h>

#include <cmath>

#include "grouping.hpp"
#include "missing_side.hpp"
#include "shape_ops.hpp"
#include "test_support.hpp"

namespace gancnmp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The corners of a regular polygon of `sides` about the origin, radius 100, turned by `deg`,
// the first `drawn` sides of it as a path (with `steps` points a side).
Polyline polygon_sides(int sides, int drawn, double deg, int steps = 10) {
  Polyline path;
  auto corner = [&](int k) {
    const double a = (deg + 360.0 * k / sides) * kPi / 180;
    return Point2{100 * std::cos(a), 100 * std::sin(a)};
  };
  for (int k = 0; k < drawn; ++k)
    for (int i = 0; i < steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const Point2 a = corner(k), b = corner(k + 1);
      path.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  path.push_back(corner(drawn));
  return path;
}

TEST(MissingSide, AHexagonWithOneSideUndrawnClosesByThatSideAtAnyTurn) {
  for (const double deg : {0.0, 17.0, 30.0, 45.0, 100.0, 250.0}) {
    const MissingSide m = missing_side_of(polygon_sides(6, 5, deg));
    EXPECT_TRUE(m.is_side) << deg;
    EXPECT_EQ(m.corners, 4) << deg;
    EXPECT_NEAR(m.share, 1.0 / 6, 0.01) << deg;
    EXPECT_NEAR(m.adjacent[0], 1.0, 0.15) << deg;
    EXPECT_NEAR(m.adjacent[1], 1.0, 0.15) << deg;
  }
  // An octagon's too (its corners turn 45 degrees); a pentagon's.
  EXPECT_TRUE(missing_side_of(polygon_sides(8, 7, 10)).is_side);
  EXPECT_TRUE(missing_side_of(polygon_sides(5, 4, 10)).is_side);
}

TEST(MissingSide, MarksPeopleWriteAreNoPolygonWithASideUndrawn) {
  // A square with a side missing is a bracket by its geometry: three sides, two corners.
  EXPECT_FALSE(missing_side_of(polygon_sides(4, 3, 0)).is_side);
  EXPECT_FALSE(missing_side_of(polygon_sides(4, 3, 30)).is_side);
  // Two sides of a hexagon missing: the gap is two sides long (a third of the loop).
  EXPECT_FALSE(missing_side_of(polygon_sides(6, 4, 0)).is_side);
  // A caret, a V: one corner.
  EXPECT_FALSE(missing_side_of(resample_open(Polyline{{0, 0}, {50, 100}, {100, 0}}, 60)).is_side);
  // A C: an arc of 300 degrees, no corner.
  Polyline c;
  for (int i = 0; i <= 60; ++i) {
    const double a = (30 + 5.0 * i) * kPi / 180;
    c.push_back({100 * std::cos(a), 100 * std::sin(a)});
  }
  const MissingSide arc = missing_side_of(c);
  EXPECT_EQ(arc.corners, 0);
  EXPECT_FALSE(arc.is_side);
  // A zigzag turns both ways; a hexagon drawn past its start crosses itself.
  Polyline teeth;
  for (int i = 0; i <= 8; ++i) teeth.push_back({30.0 * i, i % 2 ? 40.0 : 0.0});
  EXPECT_FALSE(missing_side_of(resample_open(teeth, 120)).is_side);
  Polyline crossing = polygon_sides(6, 5, 0);
  crossing.push_back({crossing.front().x + 30, crossing.front().y + 60});
  EXPECT_FALSE(missing_side_of(crossing).is_side);
  // An arrow whose head is a closed triangle drawn on from its tip: the tip turns 150 degrees.
  EXPECT_FALSE(missing_side_of(resample_open(Polyline{{0, 0}, {200, 0}, {170, 25}, {170, -25}, {200, 0}}, 100)).is_side);
  // Nothing to judge: a point.
  EXPECT_FALSE(missing_side_of(Polyline{{1, 1}, {1, 1}}).is_side);
}

// A polygon's gap is at a corner, not a side: a caret or a V drawn narrow (its ends a third of
// its height apart), closed by the chord, is a triangle by its outline, but only two of its
// sides were drawn; a triangle whose stroke stops as far short of its start, on its third side,
// drew all three.
TEST(MissingSide, ANarrowCaretIsNoTriangleButATriangleOpenAtACornerIs) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  for (const double width : {30.0, 40.0, 50.0}) {
    const Stroke narrow = testing_support::as_stroke(resample_open(Polyline{{0, 100}, {width / 2, 0}, {width, 100}}, 60));
    const ShapeResult caret = correct(model, narrow);
    EXPECT_LT(caret.confidence, kConfident) << width << ": " << caret.shape;
    // A group of one stroke, as a drawing's (correct_drawing) or `gancnmp group`'s, alike.
    EXPECT_LT(correct_group(model, {narrow}).confidence, kConfident) << width;
  }
  // Corners (0, 100), (50, 0), (100, 100) drawn round from the first, stopping 35 short of it.
  const ShapeResult open = correct(model, testing_support::as_stroke(resample_open(Polyline{{0, 100}, {50, 0}, {100, 100}, {35, 100}}, 80)));
  EXPECT_EQ(open.shape, "triangle");
  EXPECT_GE(open.confidence, kConfident);
}

}  // namespace
}  // namespace gancnmp
