// The decisive result's corners drawn exactly (core/sharp_corners.hpp), on outlines whose
// answer is known by hand: a square and a triangle sampled so that every corner falls between
// two samples (the result's points as they were: corners cut by a chord), a heart-like loop
// with a point, a circle (no corner: untouched), and degenerate outlines.
#include <gtest/gtest.h>

#include <cmath>

#include "sharp_corners.hpp"

namespace gancnmp {
namespace {

// `outline` (closed, its last point repeating its first) at `n` equal arc-length steps started
// half a step along: no step falls on a vertex whose arc length is a multiple of the step.
Polyline sampled_beside_corners(const Polyline& outline, int n) {
  const Polyline fine = resample_closed(outline, 4 * n);  // (4n + 1 points, every vertex on one)
  Polyline out;
  for (int i = 0; i < n; ++i) out.push_back(point_on_loop(fine, (i + 0.5) / n));
  out.push_back(out.front());
  return out;
}

// How many points turn at all, and by how much in all.
std::pair<int, double> turning_points(const Polyline& loop) {
  const std::size_t n = loop.size() - 1;
  int turning = 0;
  double round = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double turn = signed_turn_deg(loop[(k + n - 1) % n], loop[k], loop[k + 1]);
    if (std::fabs(turn) > 1e-6) ++turning, round += turn;
  }
  return {turning, round};
}

// The frame that puts the model frame's [-0.5, 0.5]^2 on a box 200 wide and 100 high at
// (300, 200), y up (no turn): the outline stretched as a result is.
Frame box_frame() {
  Frame f;
  f.cx = 300, f.cy = 200, f.hx = 100, f.hy = 50;
  return f;
}

TEST(SharpCorners, FindsAPolygonsVerticesAsCornersAndACirclesAsNone) {
  const Polyline square = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
  const OutlineVertices v = outline_vertices(square);
  ASSERT_EQ(v.points.size(), 4u);  // (the repeated last point left out)
  EXPECT_TRUE(v.polygon());
  EXPECT_NEAR(v.points[0].x, -0.5, 1e-12);  // the box onto [-0.5, 0.5]^2
  EXPECT_NEAR(v.points[0].y, 0.5, 1e-12);
  Polyline circle;
  for (int k = 0; k <= 96; ++k) circle.push_back({std::cos(2 * M_PI * k / 96), std::sin(2 * M_PI * k / 96)});
  EXPECT_TRUE(outline_vertices(circle).corners.empty());
  EXPECT_FALSE(outline_vertices(circle).polygon());
  EXPECT_TRUE(outline_vertices({{0, 0}, {1, 1}}).points.empty());          // too few points
  EXPECT_TRUE(outline_vertices({{0, 0}, {1, 0}, {2, 0}}).points.empty());  // no area
}

// The turns a polygon outline looks the same at (the snap's period, pose.hpp), counted.
TEST(SharpCorners, CountsHowOftenAPolygonLooksTheSameInARound) {
  auto regular = [](int n, double first_deg, double centre_x) {
    Polyline p;
    for (int k = 0; k <= n; ++k) {
      const double a = (first_deg + 360.0 * k / n) * M_PI / 180;
      p.push_back({centre_x + std::cos(a), std::sin(a)});
    }
    return p;
  };
  EXPECT_EQ(outline_turn_order(regular(6, 0, 0)), 6);
  EXPECT_EQ(outline_turn_order(regular(6, 0, 5)), 6);  // about its own centre, wherever it is
  EXPECT_EQ(outline_turn_order(regular(3, 90, 0)), 3);
  EXPECT_EQ(outline_turn_order({{-1, 1}, {1, 1}, {1, -1}, {-1, -1}, {-1, 1}}), 4);
  EXPECT_EQ(outline_turn_order({{-2, 1}, {2, 1}, {2, -1}, {-2, -1}, {-2, 1}}), 2);  // a rectangle
  EXPECT_EQ(outline_turn_order({{0, 1}, {1, -1}, {-1, -1}, {0, 1}}), 1);            // isosceles
  EXPECT_EQ(outline_turn_order({{0, 1}, {1, 0.3}, {0, -1}, {-1, 0.3}, {0, 1}}), 1);  // a kite
  Polyline star;
  for (int k = 0; k <= 10; ++k) {
    const double a = (90 + 36.0 * k) * M_PI / 180, r = k % 2 ? 0.38 : 1.0;
    star.push_back({r * std::cos(a), r * std::sin(a)});
  }
  EXPECT_EQ(outline_turn_order(star), 5);
  EXPECT_EQ(outline_turn_order(regular(96, 0, 0)), 0);  // no polygon: a circle's samples are no corners
}

TEST(SharpCorners, PutsASquaresAndATrianglesCutCornersBack) {
  const Frame f = box_frame();
  for (const Polyline& outline : {Polyline{{-1, 1}, {1, 1}, {1, -1}, {-1, -1}, {-1, 1}},
                                  Polyline{{0, 1}, {1, -1}, {-1, -1}, {0, 1}}}) {
    const OutlineVertices v = outline_vertices(outline);
    Polyline framed;  // the outline as the result's points should draw it
    for (const Point2& q : v.points) framed.push_back(from_model(f, q));
    framed.push_back(framed.front());
    Polyline points = sampled_beside_corners(framed, 100);
    const std::size_t count = points.size();
    const auto [cut, cut_round] = turning_points(points);
    EXPECT_EQ(cut, 2 * static_cast<int>(v.points.size()));  // two points a corner, on its chord
    sharpen_corners(outline, f, points);
    ASSERT_EQ(points.size(), count);
    const auto [turning, round] = turning_points(points);
    EXPECT_EQ(turning, static_cast<int>(v.points.size()));
    EXPECT_NEAR(std::fabs(round), 360, 1e-6);
    for (std::size_t c = 0; c + 1 < framed.size(); ++c) {  // every corner is one of the points
      double nearest = INFINITY;
      for (const Point2& p : points) nearest = std::min(nearest, distance(p, framed[c]));
      EXPECT_LT(nearest, 1e-9);
    }
    for (const Point2& p : points) EXPECT_LT(distance_to_polyline(p, framed), 1e-9);  // on a side
    EXPECT_EQ(points.front().x, points.back().x);
    EXPECT_EQ(points.front().y, points.back().y);
  }
}

TEST(SharpCorners, DrawsAPointedLoopsPointAndLeavesACircleAlone) {
  const Frame f = box_frame();
  // A drop: round at the top, pointed at the bottom (a heart's tip), 60 vertices of a curve.
  Polyline drop;
  for (int k = 0; k < 60; ++k) {
    const double a = 2 * M_PI * k / 60;
    drop.push_back({std::sin(a) * std::pow(std::sin(a / 2), 2), std::cos(a)});
  }
  drop.push_back(drop.front());
  const OutlineVertices v = outline_vertices(drop);
  ASSERT_EQ(v.corners.size(), 1u);  // the point at the bottom (k = 30)
  const Point2 tip = from_model(f, v.points[v.corners[0]]);
  Polyline framed;
  for (const Point2& q : v.points) framed.push_back(from_model(f, q));
  framed.push_back(framed.front());
  Polyline points = sampled_beside_corners(framed, 100);
  double before = INFINITY;
  for (const Point2& p : points) before = std::min(before, distance(p, tip));
  EXPECT_GT(before, 0.1);  // blunt: no point at the tip
  sharpen_corners(drop, f, points);
  double after = INFINITY;
  for (const Point2& p : points) after = std::min(after, distance(p, tip));
  EXPECT_LT(after, 1e-9);
  // A circle has no corner: its points stay exactly as they were.
  Polyline circle;
  for (int k = 0; k <= 96; ++k) circle.push_back({std::cos(2 * M_PI * k / 96), std::sin(2 * M_PI * k / 96)});
  Polyline round = sampled_beside_corners(circle, 100);
  const Polyline as_was = round;
  sharpen_corners(circle, f, round);
  for (std::size_t i = 0; i < round.size(); ++i) {
    EXPECT_EQ(round[i].x, as_was[i].x);
    EXPECT_EQ(round[i].y, as_was[i].y);
  }
}

TEST(SharpCorners, LeavesTooFewPointsAndDegenerateOutlinesAsTheyWere) {
  const Frame f = box_frame();
  const Polyline square = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
  Polyline three = {{0, 0}, {1, 0}, {0, 0}};
  sharpen_corners(square, f, three);
  EXPECT_EQ(three.size(), 3u);
  EXPECT_EQ(three[1].x, 1);
  Polyline points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}};
  const Polyline as_was = points;
  sharpen_corners({{0, 0}, {1, 0}, {2, 0}}, f, points);  // an outline of no area
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(points[i].x, as_was[i].x);
}

}  // namespace
}  // namespace gancnmp
