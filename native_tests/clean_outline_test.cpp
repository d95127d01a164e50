// The corner-aware cleaning of a decoded trajectory (core/clean_outline.hpp) on outlines whose
// answer is known by hand: a noisy, bowed square, faceted circles, a triangle with its corners
// cut, open polylines, and degenerate input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "clean_outline.hpp"
#include "rng.hpp"
#include "smoothness.hpp"

namespace gancnmp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A regular polygon of `corners` corners on a circle of `radius`, the first at `first_deg`,
// taken at `points` equal arc-length steps (the last repeating the first), as a decoder's
// M = 100 timesteps would give it.
Polyline regular(int corners, int points = 100, double radius = 1, double first_deg = 90) {
  Polyline p;
  for (int k = 0; k <= corners; ++k) {
    const double a = (first_deg - 360.0 * k / corners) * kPi / 180;
    p.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return resample_closed(p, points);
}

// The unit square's corners, clockwise from the top left.
const Polyline kSquare{{-0.5, 0.5}, {0.5, 0.5}, {0.5, -0.5}, {-0.5, -0.5}};

// A unit square of 100 points starting an eighth of the way along its top side, each side
// bowed out by `bow` of its length (a half-sine bulge), every point moved across by noise of
// up to `noise`.
Polyline noisy_square(double bow, double noise, std::uint64_t seed = 7) {
  Rng rng(seed);
  Polyline p;
  for (int i = 0; i < 99; ++i) {
    const double s = std::fmod(0.125 / 4 + i / 99.0, 1.0) * 4;  // sides 0..4
    const int side = static_cast<int>(s);
    const double u = s - side;
    const Point2 a = kSquare[side], b = kSquare[(side + 1) % 4];
    const Point2 out{0.5 * (a.x + b.x) * 2, 0.5 * (a.y + b.y) * 2};  // the side's outward normal
    const double across = bow * std::sin(kPi * u) + rng.uniform(-noise, noise);
    p.push_back({a.x + u * (b.x - a.x) + across * out.x, a.y + u * (b.y - a.y) + across * out.y});
  }
  p.push_back(p.front());
  return p;
}

double nearest_distance(Point2 q, const Polyline& line) {
  double best = INFINITY;
  for (const Point2& p : line) best = std::min(best, distance(p, q));
  return best;
}

double mean_moved(const Polyline& a, const Polyline& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += distance(a[i], b[i]);
  return sum / a.size();
}

TEST(CleanOutline, ANoisyBowedSquareBecomesStraightSidedWithItsFourCornersInPlace) {
  const Polyline drawn = noisy_square(0.04, 0.01);
  ASSERT_GT(rectangle_side_bow(drawn), 0.03);  // as bowed as the network's squares (5%)
  // Its corners found where they are: a quarter of the way round from one another, the first
  // (the top right) 7/8 of a side from the start.
  const std::vector<double> corners = trajectory_corners(drawn, true);
  ASSERT_EQ(corners.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(corners[k], (0.875 + k) / 4, 0.015) << k;

  const Polyline clean = clean_outline(drawn, true);
  ASSERT_EQ(clean.size(), drawn.size());
  EXPECT_EQ(clean.back().x, clean.front().x);
  EXPECT_EQ(clean.back().y, clean.front().y);
  EXPECT_LT(rectangle_side_bow(clean), 0.005);
  EXPECT_EQ(trajectory_corners(clean, true).size(), 4u);
  // Sharp corners, at the square's (the bow moves a side's line out by about 2/3 of it), each a
  // point of the result.
  for (const Point2& c : kSquare) EXPECT_LT(nearest_distance({c.x * 1.05, c.y * 1.05}, clean), 0.03);
  // (at 1% steps a corner between two steps is shared by them: 45 degrees each at least)
  EXPECT_GT(sharpest_step_turn_deg(clean), 45.0);
  // The turning is the square's: 90 at each corner, nothing along the sides.
  EXPECT_NEAR(outline_turning_deg(clean), 360.0, 1.0);
  EXPECT_LT(mean_moved(clean, drawn), 0.03);
}

TEST(CleanOutline, AFacetedCircleBecomesACircleWithoutCorners) {
  // A 24-gon: facets of 15 degrees. And a 14-gon: 25.7 degrees, a ReLU decoder's real circles.
  for (const int facets : {24, 14}) {
    const Polyline drawn = regular(facets, 100, 2.0, 10);
    EXPECT_GT(sharpest_step_turn_deg(drawn), 14.0) << facets;
    EXPECT_TRUE(trajectory_corners(drawn, true).empty()) << facets;
    const Polyline clean = clean_outline(drawn, true);
    ASSERT_EQ(clean.size(), drawn.size());
    EXPECT_NEAR(sharpest_step_turn_deg(clean), 3.6, 0.6) << facets;
    EXPECT_NEAR(outline_turning_deg(clean), 360.0, 1.0) << facets;
    // On the circle between the facets' inner and outer radius, each point near its own place.
    for (const Point2& p : clean) EXPECT_NEAR(std::hypot(p.x, p.y), 2.0, 2.0 * (1 - std::cos(kPi / facets))) << facets;
    EXPECT_LT(mean_moved(clean, drawn), 0.03 * 2.0) << facets;
  }
  // A smooth ellipse (aspect 2) at a turn stays itself, within 1% of its size (three harmonics
  // draw it; it is sampled at equal angles, not equal arc lengths).
  Polyline ellipse;
  for (int i = 0; i <= 99; ++i) {
    const double a = 2 * kPi * i / 99, x = 2 * std::cos(a), y = std::sin(a);
    ellipse.push_back({0.8 * x - 0.6 * y, 0.6 * x + 0.8 * y});
  }
  EXPECT_TRUE(trajectory_corners(ellipse, true).empty());
  EXPECT_LT(mean_moved(clean_outline(ellipse, true), ellipse), 0.01 * 4);
}

TEST(CleanOutline, ATriangleKeepsItsThreeCornersAndGetsBackTheOnesCutRound) {
  const Polyline corners{{0, 1}, {0.866, -0.5}, {-0.866, -0.5}};
  Polyline sharp = corners;
  sharp.push_back(corners.front());
  // Each corner cut by a chamfer 4% of a side either way, as a few timesteps cut it.
  Polyline cut;
  for (int k = 0; k < 3; ++k) {
    const Point2 a = corners[k], b = corners[(k + 1) % 3];
    for (const double u : {0.04, 0.96}) cut.push_back({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)});
  }
  cut.push_back(cut.front());
  for (const Polyline& drawn : {resample_closed(sharp, 100), resample_closed(cut, 100)}) {
    EXPECT_EQ(trajectory_corners(drawn, true).size(), 3u);
    const Polyline clean = clean_outline(drawn, true);
    for (const Point2& c : corners) EXPECT_LT(nearest_distance(c, clean), 1e-6);
    EXPECT_NEAR(outline_turning_deg(clean), 360.0, 1e-6);
  }
  // A corner that was cut is not where any point of the cut outline was.
  EXPECT_GT(nearest_distance(corners[1], resample_closed(cut, 100)), 0.04);
}

TEST(CleanOutline, AnOpenPolylineKeepsItsEndsAndItsCorner) {
  // An L: 1.0 down, 0.6 across, noise of 0.5%, 60 points.
  Rng rng(3);
  Polyline drawn = resample_open({{0, 1}, {0, 0}, {0.6, 0}}, 60);
  for (std::size_t i = 1; i + 1 < drawn.size(); ++i) drawn[i].x += rng.uniform(-0.005, 0.005), drawn[i].y += rng.uniform(-0.005, 0.005);
  const std::vector<double> found = trajectory_corners(drawn, false);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0], 1.0 / 1.6, 0.01);
  const Polyline clean = clean_outline(drawn, false);
  ASSERT_EQ(clean.size(), drawn.size());
  EXPECT_LT(distance(clean.front(), drawn.front()), 0.01);
  EXPECT_LT(distance(clean.back(), drawn.back()), 0.01);
  EXPECT_LT(nearest_distance({0, 0}, clean), 0.01);
  EXPECT_NEAR(open_turning_deg(clean), 90.0, 1.0);  // straight legs, one right angle

  // A straight line with noise becomes straight, end to end where it was.
  Polyline line = resample_open({{0, 0}, {2, 1}}, 40);
  for (std::size_t i = 0; i < line.size(); ++i) line[i].y += (i % 2 ? 0.01 : -0.01);
  const Polyline straight = clean_outline(line, false);
  EXPECT_TRUE(trajectory_corners(line, false).empty());
  EXPECT_NEAR(open_turning_deg(straight), 0.0, 1e-6);
  EXPECT_LT(distance(straight.front(), line.front()), 0.02);
  EXPECT_LT(distance(straight.back(), line.back()), 0.02);

  // A curved open stroke (a half circle) keeps its ends exactly and stays a smooth arc.
  Polyline arc;
  for (int i = 0; i < 50; ++i) arc.push_back({std::cos(kPi * i / 49), std::sin(kPi * i / 49)});
  const Polyline smooth = clean_outline(arc, false);
  EXPECT_EQ(smooth.front().x, arc.front().x);
  EXPECT_EQ(smooth.front().y, arc.front().y);
  EXPECT_EQ(smooth.back().x, arc.back().x);
  EXPECT_EQ(smooth.back().y, arc.back().y);
  EXPECT_LT(mean_moved(smooth, arc), 0.005);
  // Hardly sharper than the 50-point arc itself (3.6 degrees at each of its points; five
  // half-sine harmonics leave a ripple of about 4% of that near the ends).
  EXPECT_LT(sharpest_step_turn_deg(smooth, false), 1.05 * sharpest_step_turn_deg(arc, false));

  // An arrow as its open mark is drawn: tail, tip, a barb out and back, the other barb.
  const Polyline arrow = resample_open({{0, 0}, {1, 0}, {0.8, 0.15}, {1, 0}, {0.8, -0.15}}, 100);
  const Polyline clean_arrow = clean_outline(arrow, false);
  EXPECT_EQ(trajectory_corners(arrow, false).size(), 3u);
  for (const Point2& q : {Point2{1, 0}, Point2{0.8, 0.15}, Point2{0.8, -0.15}, Point2{0, 0}})
    EXPECT_LT(nearest_distance(q, clean_arrow), 0.01);
}

TEST(CleanOutline, DegenerateInputComesBackAsItWasAndNeverAsNaN) {
  EXPECT_TRUE(clean_outline({}, true).empty());
  for (const Polyline& p : {Polyline{{1, 2}}, Polyline{{1, 2}, {3, 4}}, Polyline{{1, 1}, {1, 1}, {1, 1}, {1, 1}}})
    for (const bool closed : {true, false}) {
      const Polyline out = clean_outline(p, closed);
      ASSERT_EQ(out.size(), p.size());
      for (std::size_t i = 0; i < p.size(); ++i) EXPECT_TRUE(out[i].x == p[i].x && out[i].y == p[i].y);
      EXPECT_TRUE(trajectory_corners(p, closed).empty());
    }
  // A closed loop folded flat onto a line (there and back) and one with repeated points: finite.
  for (const Polyline& p : {Polyline{{0, 0}, {1, 0}, {2, 0}, {1, 0}, {0, 0}},
                            Polyline{{0, 0}, {0, 0}, {1, 0}, {1, 0}, {1, 1}, {1, 1}, {0, 0}}})
    for (const bool closed : {true, false})
      for (const Point2& q : clean_outline(p, closed)) EXPECT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
  // A point that is not finite: as it was, no corners (never NaN spread over the others).
  for (const Polyline& p : {Polyline{{0, 0}, {NAN, 1}, {1, 1}, {2, 0}}, Polyline{{0, 0}, {1, INFINITY}, {1, 1}, {2, 0}}})
    for (const bool closed : {true, false}) {
      const Polyline out = clean_outline(p, closed);
      ASSERT_EQ(out.size(), p.size());
      for (std::size_t i = 0; i < p.size(); ++i)
        if (i != 1) EXPECT_TRUE(out[i].x == p[i].x && out[i].y == p[i].y);
      EXPECT_TRUE(trajectory_corners(p, closed).empty());
    }
}

}  // namespace
}  // namespace gancnmp
