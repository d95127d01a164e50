// The smoothness measures (core/smoothness.hpp) on outlines whose answer is known by hand: a
// regular polygon, a circle, an open corner, and squares with straight, chamfered and bowed sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "smoothness.hpp"

namespace gancnmp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A regular polygon of `corners` corners on a circle of `radius`, the first at `first_deg`,
// closed (the last point repeats the first).
Polyline regular(int corners, double radius = 1, double first_deg = 90) {
  Polyline p;
  for (int k = 0; k <= corners; ++k) {
    const double a = (first_deg - 360.0 * k / corners) * kPi / 180;
    p.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return p;
}

Polyline turned(const Polyline& in, double deg, double sx = 1, double sy = 1) {
  const double a = deg * kPi / 180;
  Polyline out;
  for (const Point2& p : in)
    out.push_back({std::cos(a) * sx * p.x - std::sin(a) * sy * p.y, std::sin(a) * sx * p.x + std::cos(a) * sy * p.y});
  return out;
}

// A unit square centred at the origin whose four sides are circular arcs through its corners,
// each bulging out (bulge > 0) or in (bulge < 0) by an arc of half-angle `half_deg`, starting
// at its top-left corner.
Polyline bowed_square(double half_deg, bool outward, int per_side = 500) {
  const double alpha = half_deg * kPi / 180, R = 0.5 / std::sin(alpha);
  Polyline p;
  const Point2 corners[4] = {{-0.5, 0.5}, {0.5, 0.5}, {0.5, -0.5}, {-0.5, -0.5}};
  for (int side = 0; side < 4; ++side) {
    const Point2 a = corners[side], b = corners[(side + 1) % 4];
    const Point2 mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    const Point2 out{mid.x * 2, mid.y * 2};  // the side's outward normal (unit: mid is 0.5 out)
    // The arc's centre lies on the normal through the side's middle, R cos(alpha) from it.
    const double sign = outward ? -1 : 1;
    const Point2 centre{mid.x + sign * R * std::cos(alpha) * out.x, mid.y + sign * R * std::cos(alpha) * out.y};
    const double a0 = std::atan2(a.y - centre.y, a.x - centre.x);
    double a1 = std::atan2(b.y - centre.y, b.x - centre.x);
    // The short way round from a to b.
    while (a1 - a0 > kPi) a1 -= 2 * kPi;
    while (a1 - a0 < -kPi) a1 += 2 * kPi;
    for (int k = 0; k < per_side; ++k) {
      const double t = a0 + (a1 - a0) * k / per_side;
      p.push_back({centre.x + R * std::cos(t), centre.y + R * std::sin(t)});
    }
  }
  p.push_back(p.front());
  return p;
}

TEST(Smoothness, ARegularPolygonTurnsOnlyAtItsCornersByTheirExteriorAngle) {
  // A pentagon from a corner: its sides are 20 steps each, so every corner falls on a step.
  const std::vector<double> turns = step_turns_deg(regular(5));
  ASSERT_EQ(turns.size(), 100u);
  int corners = 0;
  for (double t : turns)
    if (t > 1e-6) {
      EXPECT_NEAR(t, 72.0, 1e-6);
      ++corners;
    }
  EXPECT_EQ(corners, 5);
  EXPECT_NEAR(sharpest_step_turn_deg(regular(5)), 72.0, 1e-6);
  EXPECT_NEAR(outline_turning_deg(regular(5)), 360.0, 1e-6);
  // A hexagon's corners fall between steps: each corner's 60 degrees shared by two steps.
  const double hex = sharpest_step_turn_deg(regular(6));
  EXPECT_GE(hex, 30.0 - 1e-6);
  EXPECT_LE(hex, 60.0 + 1e-6);
  EXPECT_NEAR(outline_turning_deg(regular(6)), 360.0, 1e-6);
}

TEST(Smoothness, ACircleTurnsThreePointSixDegreesAtEveryStepHoweverDenselyItIsSampled) {
  for (int n : {400, 5000}) {
    EXPECT_NEAR(sharpest_step_turn_deg(regular(n, 3.0)), 3.6, 0.01);
    EXPECT_NEAR(outline_turning_deg(regular(n, 3.0)), 360.0, 1e-6);
  }
  // Faceted: a 20-gon turns 18 degrees at each of its corners.
  EXPECT_NEAR(sharpest_step_turn_deg(regular(20)), 18.0, 1e-6);
  // The same circle as an ellipse at any turn is as smooth at its flattest and sharper at its ends.
  const double ellipse = sharpest_step_turn_deg(turned(regular(2000), 30, 2, 1));
  EXPECT_GT(ellipse, 3.6);
  EXPECT_LT(ellipse, 15.0);  // about 11: curvature 2 over a step of 1% of 9.7
}

TEST(Smoothness, AnOpenLineTurnsOnlyWhereItBends) {
  EXPECT_NEAR(open_turning_deg({{0, 0}, {3, 0}, {7, 0}}), 0.0, 1e-9);
  EXPECT_NEAR(sharpest_step_turn_deg({{0, 0}, {1, 0}, {1, 1}}, false), 90.0, 1e-6);  // the corner at 50%
  EXPECT_NEAR(open_turning_deg({{0, 0}, {1, 0}, {1, 1}}), 90.0, 1e-6);
  EXPECT_EQ(step_turns_deg({{0, 0}, {1, 0}}, false).size(), 99u);
  // Its turn from the end back to the start is no turn of an open line.
  EXPECT_NEAR(total_turning_deg({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, false), 180.0, 1e-9);
  EXPECT_NEAR(total_turning_deg({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true), 360.0, 1e-9);
}

TEST(Smoothness, ARectangleHasStraightSidesAtAnyAspectAndTurnAndWithItsCornersCut) {
  const Polyline square = regular(4, std::sqrt(0.5), 45);
  EXPECT_NEAR(sharpest_step_turn_deg(square), 90.0, 1e-6);  // sides of 25 steps from a corner
  EXPECT_NEAR(rectangle_side_bow(square), 0.0, 1e-9);
  for (double deg : {0.0, 17.0, 30.0, 45.0, 80.0})
    EXPECT_NEAR(rectangle_side_bow(turned(square, deg, 2.0, 0.7)), 0.0, 1e-9) << deg;
  // Corners chamfered by 3% of a side, as an outline sampled at a few timesteps cuts them.
  const double c = 0.03;
  const Polyline chamfered{{-0.5 + c, 0.5}, {0.5 - c, 0.5}, {0.5, 0.5 - c}, {0.5, -0.5 + c}, {0.5 - c, -0.5},
                           {-0.5 + c, -0.5}, {-0.5, -0.5 + c}, {-0.5, 0.5 - c}, {-0.5 + c, 0.5}};
  EXPECT_NEAR(rectangle_side_bow(chamfered), 0.0, 1e-9);
}

TEST(Smoothness, ABowedSquaresSidesDepartFromTheirChordsByTheSagittaOfTheirMiddleEightTenths) {
  // Each side an arc of half-angle 20 degrees over a chord of 1: radius R = 0.5 / sin 20; the
  // middle 80% of it (the tenth next to each corner left out) spans 16 degrees either side,
  // its sagitta R (1 - cos 16). Bulging out, the square's extent is 1 + 2 R (1 - cos 20).
  const double R = 0.5 / std::sin(20 * kPi / 180);
  const double sagitta = R * (1 - std::cos(16 * kPi / 180));
  EXPECT_NEAR(rectangle_side_bow(bowed_square(20, true)), sagitta / (1 + 2 * R * (1 - std::cos(20 * kPi / 180))),
              2e-4);
  EXPECT_NEAR(rectangle_side_bow(bowed_square(20, false)), sagitta / 1.0, 2e-4);  // pinched in: extent 1
  // About 4.8% and 5.7% of the size: far from straight.
  EXPECT_GT(rectangle_side_bow(bowed_square(20, true)), 0.045);
  // A slight bow, turned and from another start, reads the same.
  const double slight = rectangle_side_bow(bowed_square(3, true));
  const double r3 = 0.5 / std::sin(3 * kPi / 180);
  EXPECT_NEAR(slight, r3 * (1 - std::cos(2.4 * kPi / 180)) / (1 + 2 * r3 * (1 - std::cos(3 * kPi / 180))), 2e-4);
  Polyline shifted = turned(bowed_square(3, true), 33);
  shifted.pop_back();
  std::rotate(shifted.begin(), shifted.begin() + 777, shifted.end());
  shifted.push_back(shifted.front());
  EXPECT_NEAR(rectangle_side_bow(shifted), slight, 2e-4);
}

TEST(Smoothness, OnlyFourCornersAtRightAnglesAreARectangle) {
  EXPECT_TRUE(is_rectangle({{-1, 1}, {1, 1}, {1, -1}, {-1, -1}, {-1, 1}}));
  EXPECT_TRUE(is_rectangle(turned({{-2, 1}, {2, 1}, {2, -1}, {-2, -1}}, 30)));
  EXPECT_FALSE(is_rectangle({{0, 1}, {2, 0}, {0, -1}, {-2, 0}}));  // a rhombus
  EXPECT_FALSE(is_rectangle({{0, 1}, {1, -1}, {-1, -1}}));
  EXPECT_FALSE(is_rectangle(regular(96)));
}

}  // namespace
TEST(Smoothness, TheLongestStraightSideOfALoopIsItsLongestSideAndACurveHasNone) {
  // A square's sides are a quarter of it each; a 2 x 1 rectangle's long sides a third.
  EXPECT_NEAR(longest_straight_share({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}, 96, 0.025), 0.25, 1.0 / 96);
  EXPECT_NEAR(longest_straight_share({{0, 0}, {2, 0}, {2, 1}, {0, 1}, {0, 0}}, 96, 0.025), 1.0 / 3, 1.0 / 96);
  // A circle of diameter 1 is straight within 0.025 over an arc whose sagitta 0.5 (1 - cos(pi a))
  // is 0.025 at most: a share a of 0.1.
  Polyline circle, d;
  for (int i = 0; i <= 480; ++i) circle.push_back({0.5 * std::cos(2 * kPi * i / 480), 0.5 * std::sin(2 * kPi * i / 480)});
  EXPECT_NEAR(longest_straight_share(circle, 96, 0.025), 0.1, 1.5 / 96);
  // A D: its stem, 2 of the 2 + pi of its length, is its one straight side.
  for (int i = 0; i <= 240; ++i) d.push_back({std::sin(kPi * i / 240), std::cos(kPi * i / 240)});
  d.push_back({0, 1});
  EXPECT_NEAR(longest_straight_share(d, 96, 0.025), 2 / (2 + kPi), 1.5 / 96);
  EXPECT_EQ(longest_straight_share({{0, 0}, {0, 0}}, 96, 0.025), 0.0);  // no length: no side
}

}  // namespace gancnmp
