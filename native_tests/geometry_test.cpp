// Resampling, the model's frames (closed outlines and open marks), the human-like drawings and
// the model-free classifier.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "canonical.hpp"
#include "classify.hpp"
#include "model.hpp"
#include "shapes.hpp"
#include "rng.hpp"
#include "test_support.hpp"
#include "vectorised.hpp"

namespace gancnmp {
namespace {

using namespace testing_support;

const ShapeSpec& builtin(const std::string& name) {
  static const Vocabulary v = builtin_vocabulary();
  return v.shapes.at(v.find(name));
}

TEST(PaperVocabulary, IsTheFourShapesOfThePaperUprightStartingAtTheTopAndGoingClockwise) {
  const Vocabulary v = paper_vocabulary();
  ASSERT_EQ(v.names(), "circle, square, triangle, diamond");
  for (const ShapeSpec& s : v.shapes) {
    SCOPED_TRACE(s.name);
    EXPECT_TRUE(s.closed);
    EXPECT_FALSE(s.turns);  // the paper's shapes are upright
    const Polyline p = canonical_target(s, 0, 100);
    ASSERT_EQ(p.size(), 100u);
    EXPECT_NEAR(p.front().x, 0.0, 1e-9);  // timestep 0 is straight up from the centre:
    EXPECT_NEAR(p.front().y, 0.5, 1e-6);  // the top of each of these four
    EXPECT_EQ(p.front().x, p.back().x);   // closed
    EXPECT_EQ(p.front().y, p.back().y);
    EXPECT_LT(signed_area(p), 0.0);  // clockwise (y up)
    EXPECT_GT(p[5].x, 0.0);          // heading right first
  }
}

TEST(Hull, ConvexHullIsTheCornersCounterClockwiseAndDentsAreMeasuredFromIt) {
  // A unit square with points inside and on its sides, given in no order.
  const Polyline pts = {{0.5, 0.5}, {1, 1}, {0, 0}, {0.5, 0}, {1, 0}, {0.2, 0.7}, {0, 1}, {1, 0.5}, {0, 0}};
  const Polyline hull = convex_hull(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_GT(signed_area(Polyline{hull[0], hull[1], hull[2], hull[3], hull[0]}), 0);  // counter-clockwise
  EXPECT_NEAR(signed_area(Polyline{hull[0], hull[1], hull[2], hull[3], hull[0]}), 1.0, 1e-12);
  const std::vector<double> depth = depths_inside(hull, {{0.5, 0.5}, {0.9, 0.5}, {1.5, 0.5}});
  ASSERT_EQ(depth.size(), 3u);
  EXPECT_NEAR(depth[0], 0.5, 1e-12);
  EXPECT_NEAR(depth[1], 0.1, 1e-12);
  EXPECT_NEAR(depth[2], -0.5, 1e-12);
  EXPECT_EQ(convex_hull({{0, 0}, {1, 1}, {2, 2}}).size(), 2u);  // on one line: no area
  EXPECT_EQ(depths_inside(convex_hull({{0, 0}, {1, 1}, {2, 2}}), {{1, 1}}), std::vector<double>{-INFINITY});
  // The square's loop is convex; notched at the top middle down to y = 0.7, it dents 0.3.
  EXPECT_NEAR(concavity_depth({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}), 0.0, 1e-12);
  EXPECT_NEAR(concavity_depth({{0, 0}, {1, 0}, {1, 1}, {0.5, 0.7}, {0, 1}, {0, 0}}), 0.3, 1e-12);
}

TEST(Hull, EvenlySpacedPointsAlongTurnedSidesWrapTheWholeShape) {
  // A drawn side's points lie on one line only within rounding. Wrapping from a point on a
  // side, such a point behind it (on the edge just wrapped) seemed right of every line, was
  // taken, and the wrapping turned back: 7 of these 200 rectangles lost half their hull.
  for (int k = 0; k < 200; ++k) {
    const double turn = 0.0123 + 0.0317 * k;
    const Point2 corners[4] = {{-1, -0.6}, {1, -0.6}, {1, 0.6}, {-1, 0.6}};
    Polyline pts;
    for (int side = 0; side < 4; ++side)
      for (int i = 0; i < 25; ++i) {
        const Point2 a = corners[side], b = corners[(side + 1) % 4];
        const Point2 p{a.x + i / 25.0 * (b.x - a.x), a.y + i / 25.0 * (b.y - a.y)};
        pts.push_back(turned_about({p.x + 0.3, p.y - 0.2}, {0.3, -0.2}, turn));
      }
    Polyline hull = convex_hull(pts);
    hull.push_back(hull.front());
    EXPECT_NEAR(signed_area(hull), 2.4, 1e-9) << "turn " << turn;
  }
  // A heart whose notch is shallow (every third point of its frame's loop): its notch dents it.
  const Polyline heart = {{0, 0.38182}, {0.08941, 0.46388}, {0.19974, 0.49892}, {0.31132, 0.48442}, {0.40606, 0.42586},
                          {0.47118, 0.33553}, {0.4991, 0.22793}, {0.48789, 0.11836}, {0.44, 0.02096}, {0.37722, -0.05424},
                          {0.16112, -0.31254}, {0.04329, -0.45338}, {-0.04329, -0.45338}, {-0.16112, -0.31254},
                          {-0.37722, -0.05424}, {-0.44, 0.02096}, {-0.48789, 0.11836}, {-0.4991, 0.22793},
                          {-0.47118, 0.33553}, {-0.40606, 0.42586}, {-0.31132, 0.48442}, {-0.19974, 0.49892},
                          {-0.08941, 0.46388}, {0, 0.38182}};
  EXPECT_NEAR(concavity_depth(heart), 0.117, 0.002);
}

TEST(Corners, ASquareTurnsOnlyAtItsCornersAndACircleEverywhere) {
  // A square's 48 steps: all its turning (four quarter turns) at its four corners, in the
  // sharpest quarter of the steps.
  EXPECT_NEAR(corner_share({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}), 1.0, 1e-9);
  // A circle turns the same at every step: the sharpest quarter holds a quarter.
  Polyline circle;
  for (int i = 0; i <= 480; ++i) circle.push_back({std::cos(2 * kPi * i / 480), std::sin(2 * kPi * i / 480)});
  EXPECT_NEAR(corner_share(circle), 0.25, 0.01);
  EXPECT_EQ(corner_share({{0, 0}, {0, 0}}), 0);  // no turning at all
}

TEST(Corners, WigglesShorterThanAStepDoNotTakeASquaresTurningFromItsCorners) {
  // A unit square whose sides wiggle across by 1% of a side, 0.7 of a step (48 steps round
  // it) from crest to crest, as a shaking hand's: read at each step's point, the wiggles turn
  // at every step (the share falls to 0.64, a drawn circle's); the loop's mean over each
  // step keeps it a polygon's (0.83).
  Polyline wiggly;
  const Point2 corner[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const double wavelength = 0.7 * 4.0 / 48;
  for (int side = 0; side < 4; ++side) {
    const Point2 a = corner[side], b = corner[(side + 1) % 4];
    const Point2 across{-(b.y - a.y), b.x - a.x};
    for (int i = 0; i < 400; ++i) {
      const double u = i / 400.0, wiggle = 0.01 * std::sin(2 * kPi * (side + u) / wavelength) * std::sin(kPi * u);
      wiggly.push_back({a.x + u * (b.x - a.x) + wiggle * across.x, a.y + u * (b.y - a.y) + wiggle * across.y});
    }
  }
  wiggly.push_back(wiggly.front());
  EXPECT_GT(corner_share(wiggly), 0.8);
  EXPECT_GT(corner_turnings(wiggly, 4).back(), 0.2);  // each corner still a quarter, nearly
}

TEST(Crossings, APentagramCrossesItselfFiveTimesAnOutlineNever) {
  Polyline pentagram, circle;
  for (int k = 0; k <= 5; ++k) pentagram.push_back({std::cos(kPi / 2 + 4 * kPi * k / 5), std::sin(kPi / 2 + 4 * kPi * k / 5)});
  EXPECT_EQ(self_crossings(pentagram), 5);
  for (int i = 0; i <= 96; ++i) circle.push_back({std::cos(2 * kPi * i / 96), std::sin(2 * kPi * i / 96)});
  EXPECT_EQ(self_crossings(circle), 0);  // its ends meet, they do not cross
  // Drawn a tenth past its start, it crosses its first step once; a figure eight crosses once.
  for (int i = 1; i <= 10; ++i) circle.push_back({std::cos(2 * kPi * i / 96 + 0.01), 1.02 * std::sin(2 * kPi * i / 96)});
  EXPECT_EQ(self_crossings(circle), 1);
  EXPECT_EQ(self_crossings({{0, 0}, {1, 1}, {1, 0}, {0, 1}, {0, 0}}), 1);
  // Touching is not crossing: an L's corner, a V's point, a segment drawn back over itself.
  EXPECT_EQ(self_crossings({{0, 1}, {0, 0}, {1, 0}}), 0);
  EXPECT_EQ(self_crossings({{0, 0}, {1, 0}, {0.5, 0}, {2, 0}}), 0);
}

TEST(Resampling, OpenResamplingIsUniformInArcLength) {
  const Polyline line{{0, 0}, {1, 0}, {1, 3}};
  const Polyline r = resample_open(line, 5);
  ASSERT_EQ(r.size(), 5u);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(distance(r[i - 1], r[i]), 1.0, 1e-12);
  EXPECT_NEAR(r[1].x, 1.0, 1e-12);
  EXPECT_NEAR(r[4].y, 3.0, 1e-12);
}

TEST(Canonical, FrameRoundTripsAnyPointAtAnyTurn) {
  const Polyline box{{10, 20}, {50, 20}, {50, 100}, {10, 100}};
  for (bool y_down : {false, true}) {
    Frame f = bounding_frame(box, y_down);
    const Point2 corner = to_model(f, {50, y_down ? 20.0 : 100.0});
    EXPECT_NEAR(corner.x, 0.5, 1e-12);
    EXPECT_NEAR(corner.y, 0.5, 1e-12);
    for (double turn : {0.0, 0.7, -2.1, 3.14159}) {
      f.turn = turn;
      for (Point2 p : {Point2{10, 20}, Point2{33.3, 77.7}, Point2{-5, 400}}) {
        const Point2 q = from_model(f, to_model(f, p));
        EXPECT_NEAR(q.x, p.x, 1e-9) << turn;
        EXPECT_NEAR(q.y, p.y, 1e-9) << turn;
      }
    }
  }
}

// A square drawn anywhere, any size, from any start, either way, gives the same canonical loop.
TEST(Canonical, StartPointDirectionPlaceAndSizeDoNotMatter) {
  const ShapeSpec& square = builtin("square");
  const Polyline reference = canonical_target(square, 0, 100);
  const Polyline outline = clean_outline(square, 0, 101);
  for (double start : {0.0, 0.13, 0.5, 0.77})
    for (bool reverse : {false, true}) {
      Polyline s;
      for (int i = 0; i <= 200; ++i) {
        const double k = std::fmod(start + (reverse ? -1.0 : 1.0) * i / 200.0 + 1.0, 1.0);
        const Point2 p = point_on_loop(outline, k);
        s.push_back({300 + 80 * p.x, 40 - 30 * p.y});  // screen: y down, wide
      }
      const CanonicalLoop c = canonicalise_closed(s, 100, /*y_down=*/true);
      EXPECT_EQ(c.reversed, reverse);
      for (int j = 0; j < 100; ++j) ASSERT_LT(distance(c.points[j], reference[j]), 0.02) << "start " << start << " j " << j;
    }
}

// Replaces the old upright_tilt_deg: a turned stroke framed at its turn is the upright shape
// (the pose search, pose_test.cpp, finds the turn).
TEST(Canonical, ATurnedSquareFramedAtItsTurnIsTheUprightSquare) {
  const ShapeSpec& square = builtin("square");
  const Polyline reference = canonical_target(square, 0, 100);
  const Polyline outline = clean_outline(square, 0, 201);
  for (double turn : {-12.0, -7.0, 4.0, 10.0, 30.0, 63.0, 150.0}) {
    const ClosedFramer framer(on_screen(outline, turn), /*y_down=*/true);
    double worst = 0;
    const CanonicalLoop c = framer.at(turn, 100);
    for (int j = 0; j < 100; ++j) worst = std::max(worst, distance(c.points[j], reference[j]));
    EXPECT_LT(worst, 0.02) << turn;
    // ... and framed upright, it is not.
    const CanonicalLoop upright = framer.at(0, 100);
    double off = 0;
    for (int j = 0; j < 100; ++j) off = std::max(off, distance(upright.points[j], reference[j]));
    EXPECT_GT(off, 0.05) << turn;
  }
}

TEST(Canonical, OvershootPastTheStartIsTrimmed) {
  Polyline s;
  for (int i = 0; i <= 230; ++i) {  // 15% past the start
    const double a = 2 * kPi * i / 200.0;
    s.push_back({std::sin(a), std::cos(a)});
  }
  const Polyline t = trim_overshoot(s);
  EXPECT_NEAR(path_length(t), 2 * kPi, 0.1);  // one full turn is left
  EXPECT_LT(distance(t.front(), t.back()), 0.05);
}

// A P drawn from the foot of its stem: the stem below the bowl (20% of the stroke) would close
// the bowl if cut, but it reaches out of the bowl's box by about 0.7 of its height: it is no
// overshoot, and nothing is cut. A square whose stroke starts a fifth of a side outside its
// corner (a lead-in) is cut to the square.
TEST(Canonical, AStemAsLongAsTheLoopIsHighIsNoOvershootButALeadInIs) {
  Polyline p;
  for (int i = 0; i <= 40; ++i) p.push_back({0, -1 + 2.0 * i / 40});  // the stem, up
  for (int i = 1; i <= 60; ++i) {                                      // the bowl, right and down to the stem's middle
    const double a = kPi / 2 - kPi * i / 60;
    p.push_back({0.9 * std::cos(a), 0.5 + 0.5 * std::sin(a)});
  }
  EXPECT_EQ(trim_overshoot(p).size(), p.size());
  Polyline lead_in{{-0.2, -0.05}};
  for (const Point2& q : Polyline{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}) lead_in.push_back(q);
  const Polyline cut = trim_overshoot(lead_in);
  EXPECT_LT(distance(cut.front(), {0, 0}), 0.05);
  EXPECT_LT(distance(cut.back(), {0, 0}), 0.05);
}

// A unit square drawn along three sides: the fourth, less the reach at either end, has no ink
// near it (0.8 of a side, 0.2 of the loop); drawn all round, none; drawn elsewhere, all of it.
TEST(Geometry, TheLongestUncoveredStretchIsTheSideNobodyDrew) {
  const Polyline square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  const Polyline three_sides = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(longest_uncovered_share(square, {three_sides}, 0.1), 0.2, 0.011);
  EXPECT_EQ(longest_uncovered_share(square, {square}, 0.1), 0.0);
  // In two strokes (the right side, the upper half of the left): the stretch across the loop's
  // start is one, 0.4 up the left side and 0.9 along the bottom (1.3 of 4).
  EXPECT_NEAR(longest_uncovered_share(square, {{{1, 0}, {1, 1}}, {{0, 1}, {0, 0.5}}}, 0.1), 0.325, 0.011);
  EXPECT_EQ(longest_uncovered_share(square, {{{5, 5}, {6, 6}}}, 0.1), 1.0);
  EXPECT_EQ(longest_uncovered_share(square, {three_sides}, 0.0), 0.0);  // no reach: nothing to judge
}

// The unit square's outline from (0, 0), `per_side` points a side, back to its start.
Polyline square_outline(int per_side) {
  Polyline square;
  const Point2 corners[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < per_side; ++i) {
      const double f = static_cast<double>(i) / per_side;
      square.push_back({corners[side].x + f * (corners[side + 1].x - corners[side].x),
                        corners[side].y + f * (corners[side + 1].y - corners[side].y)});
    }
  square.push_back({0, 0});
  return square;
}

// A clean stroke is given back as it is; one jittered at every point (by 2% of its size, as a
// shaky hand or a small drawing's pixels do) is smoothed: its ends kept, far shorter than the
// jittered line, and nearer the clean square than the jittered points are.
TEST(Geometry, DenoisingSmoothsAJitteredStrokeAndLeavesACleanOneAlone) {
  const Polyline clean = square_outline(40);
  Polyline same = clean;
  denoise(same);
  ASSERT_EQ(same.size(), clean.size());
  for (std::size_t i = 0; i < clean.size(); ++i) EXPECT_EQ(distance(same[i], clean[i]), 0.0) << i;

  Rng rng(3);
  Polyline shaky = clean;
  for (Point2& p : shaky) p.x += rng.normal(0, 0.02), p.y += rng.normal(0, 0.02);
  Polyline smooth = shaky;
  denoise(smooth);
  ASSERT_EQ(smooth.size(), static_cast<std::size_t>(kDenoiseSteps));
  EXPECT_EQ(distance(smooth.front(), shaky.front()), 0.0);
  EXPECT_EQ(distance(smooth.back(), shaky.back()), 0.0);
  EXPECT_LT(kNoisyLength * path_length(smooth), path_length(shaky));
  EXPECT_LT(mean_distance_to_curve(smooth, clean), 0.6 * mean_distance_to_curve(shaky, clean));
}

// point_noise reads a point's own noise, not the shape: nearly nothing on a clean square (its
// four corners cannot move the median) or on a circle sampled at only 16 points (its bend
// changes slowly), and the deviation asked, within a fifth, of Gaussian noise added to either.
TEST(Geometry, PointNoiseIsTheNoisesDeviationAndNotTheShapes) {
  const Polyline square = square_outline(15);
  Polyline circle;
  for (int i = 0; i <= 16; ++i) circle.push_back({0.5 * std::cos(i * M_PI / 8), 0.5 * std::sin(i * M_PI / 8)});
  EXPECT_LT(point_noise(square), 1e-12);
  EXPECT_LT(point_noise(circle), 1e-12);
  EXPECT_EQ(point_noise({{0, 0}, {1, 1}, {2, 0}}), 0.0);  // no change to measure
  Rng rng(5);
  for (const Polyline* clean : std::initializer_list<const Polyline*>{&square, &circle})
    for (double sd : {0.005, 0.02}) {
      double sum = 0;
      for (int trial = 0; trial < 20; ++trial) {
        Polyline noisy = *clean;
        for (Point2& p : noisy) p.x += rng.normal(0, sd), p.y += rng.normal(0, sd);
        sum += point_noise(noisy) / 20;
      }
      EXPECT_NEAR(sum, sd, 0.2 * sd) << clean->size() << " points, sd " << sd;
    }
}

// A square of 80 points jittered by 2% of its size: its length is seldom 1.1 times its
// smoothing at one of denoise's steps (its spacing is 1.6 steps: 5 of 20 were smoothed), but
// mostly is at the noise's own width (15 of 20), and then nearer the clean square; the clean one
// is still left alone.
TEST(Geometry, DenoisingSmoothsASparseJitteredStrokeAtTheNoisesWidth) {
  const Polyline clean = square_outline(20);
  Polyline same = clean;
  denoise(same);
  ASSERT_EQ(same.size(), clean.size());
  Rng rng(9);
  int smoothed = 0;
  double nearer = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Polyline shaky = clean;
    for (Point2& p : shaky) p.x += rng.normal(0, 0.02), p.y += rng.normal(0, 0.02);
    Polyline smooth = shaky;
    denoise(smooth);
    if (smooth.size() != static_cast<std::size_t>(kDenoiseSteps)) continue;
    ++smoothed;
    nearer = std::max(nearer, mean_distance_to_curve(smooth, clean) / mean_distance_to_curve(shaky, clean));
  }
  EXPECT_GE(smoothed, 12);
  EXPECT_LT(nearer, 0.8);  // every one smoothed
}

// The ink is binned in cells of the reach, and a loop point looks only in its own cell and
// the eight around it: that must find what trying every ink point finds, whatever the ink
// (several strokes, some of them off the loop's box, lying on cell edges or not).
TEST(Geometry, TheUncoveredStretchOfBinnedInkIsWhatEveryInkPointSays) {
  Rng rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    Polyline loop;
    const double rx = rng.uniform(0.3, 2), ry = rng.uniform(0.3, 2);
    for (int i = 0; i < 40; ++i) {
      const double a = 2 * kPi * i / 40, r = 1 + rng.uniform(-0.15, 0.15);
      loop.push_back({rx * r * std::cos(a), ry * r * std::sin(a)});
    }
    loop.push_back(loop.front());
    std::vector<Polyline> ink;
    for (int s = 0, strokes = 1 + trial % 3; s < strokes; ++s) {
      Polyline stroke;
      const double from = rng.uniform(0, 2 * kPi), span = rng.uniform(0.3, 5), off = rng.uniform(-0.3, 0.3);
      for (int i = 0; i < 25; ++i) {
        const double a = from + span * i / 24;
        stroke.push_back({rx * (1 + off) * std::cos(a) + (s == 2 ? 3 : 0), ry * (1 + off) * std::sin(a)});
      }
      ink.push_back(stroke);
    }
    const double reach = rng.uniform(0.02, 0.3) * std::max(rx, ry);
    // Every ink point (resampled as the function resamples it) against every loop step.
    std::vector<Point2> points;
    for (const Polyline& s : ink)
      for (const Point2& p : resample_open(s, std::max(2, static_cast<int>(std::ceil(4 * path_length(s) / reach))) + 1))
        points.push_back(p);
    const Polyline steps = resample_closed(loop, 101);
    int longest = 0, run = 0;
    for (int i = 0; i < 200; ++i) {
      bool covered = false;
      for (const Point2& q : points) covered = covered || distance(q, steps[i % 100]) <= reach;
      run = covered ? 0 : run + 1;
      longest = std::max(longest, std::min(run, 100));
    }
    EXPECT_EQ(longest_uncovered_share(loop, ink, reach), longest / 100.0) << "trial " << trial;
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Geometry, TheMainAxisOfSpreadIsTheLineThePointsLieAlongPointedTheWayAsked) {
  constexpr double kPi = 3.14159265358979323846;
  for (const double angle : {0.0, 0.5, -1.2, kPi / 2}) {
    Spread spread;
    // points along the line at `angle`, pushed off it a little on alternate sides
    for (int i = -5; i <= 5; ++i) {
      const double along = i, off = (i % 2 ? 0.1 : -0.1);
      spread.add({along * std::cos(angle) - off * std::sin(angle), along * std::sin(angle) + off * std::cos(angle)});
    }
    // an axis has no direction: it is the angle or the angle a half turn away
    EXPECT_NEAR(std::remainder(spread.main_axis() - angle, kPi), 0, 1e-12) << angle;
    const Point2 way{std::cos(angle), std::sin(angle)}, back{-way.x, -way.y};
    EXPECT_NEAR(std::remainder(spread.main_axis_towards(way) - angle, 2 * kPi), 0, 1e-12) << angle;
    EXPECT_NEAR(std::remainder(spread.main_axis_towards(back) - angle - kPi, 2 * kPi), 0, 1e-12) << angle;
  }
}

TEST(Geometry, SquareRootsTakenTogetherAreStdSqrtsBitForBit) {
  // Eigen's vector square root of doubles is an approximation on AVX-512 (EIGEN_FAST_MATH):
  // it differed in the last bit, and the pose search's distances with it.
  Rng rng(3);
  std::vector<double> values = {0.0, -0.0, 1.0, 2.0, std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(), -1.0};
  for (int i = 0; i < 2000; ++i) values.push_back(std::ldexp(rng.uniform(0.5, 1.0), static_cast<int>(rng.uniform(-60, 60))));
  for (std::size_t n : {values.size(), std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{9}, std::size_t{17}}) {
    std::vector<double> roots(values.begin(), values.begin() + static_cast<long>(n));
    square_roots(roots.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
      SCOPED_TRACE(values[i]);
      if (std::isnan(std::sqrt(values[i]))) EXPECT_TRUE(std::isnan(roots[i]));
      else EXPECT_TRUE(same_bits(roots[i], std::sqrt(values[i]))) << roots[i] << " vs " << std::sqrt(values[i]);
    }
  }
}

TEST(Geometry, MeanDistanceToACurveIsTheMeanOfEachPointsDistanceBitForBit) {
  // (however it is worked out, e.g. segment by segment over all the points, each point's
  // minimum must be the one distance_to_polyline finds)
  Rng rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    Polyline a, b;
    for (int i = 0; i < 1 + trial % 37; ++i) a.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1)});
    for (int i = 0; i < 1 + trial % 13; ++i) b.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1)});
    if (trial % 5 == 0) b.push_back(b.back());  // a segment of no length
    double sum = 0;
    for (const Point2& p : a) sum += distance_to_polyline(p, b);
    EXPECT_TRUE(same_bits(mean_distance_to_curve(a, b), sum / static_cast<double>(a.size()))) << trial;
  }
}

TEST(OpenFrame, TheAxisPointsTheWayThePenWent) {
  struct Case {
    Point2 from, to;
    double axis_deg;  // counter-clockwise as seen on a screen (y down)
  };
  for (const Case& c : {Case{{0, 0}, {100, 0}, 0}, Case{{100, 0}, {0, 0}, 180}, Case{{0, 0}, {100, -100}, 45},
                        Case{{0, 0}, {0, 100}, -90}, Case{{50, 50}, {-50, 150}, -135}}) {
    Polyline line;
    for (int i = 0; i <= 20; ++i) line.push_back({c.from.x + i * (c.to.x - c.from.x) / 20, c.from.y + i * (c.to.y - c.from.y) / 20});
    const OpenFramer f(line, /*y_down=*/true);
    EXPECT_NEAR(angle_gap(f.axis_deg(), c.axis_deg), 0, 1e-6) << c.axis_deg;
    EXPECT_GE(f.closure_gap(), 1.0 - 1e-9);  // its ends are (at least) its box apart: open
    // Framed along its axis, a straight line is the flat envelope from u = -0.5 to 0.5.
    const CanonicalLoop loop = f.at(f.axis_deg(), 100);
    ASSERT_EQ(loop.points.size(), 100u);
    EXPECT_NEAR(loop.points.front().x, -0.5, 1e-9);
    EXPECT_NEAR(loop.points[49].x, 0.5, 1e-9);
    for (const Point2& p : loop.points) EXPECT_NEAR(p.y, 0.0, 1e-9);
    EXPECT_EQ(loop.points.front().x, loop.points.back().x);
    // The frame maps the ends back onto the drawing.
    const Point2 tail = from_model(loop.frame, {-0.5, 0}), head = from_model(loop.frame, {0.5, 0});
    EXPECT_NEAR(distance(tail, c.from), 0, 1e-6);
    EXPECT_NEAR(distance(head, c.to), 0, 1e-6);
  }
}

TEST(HumanDrawings, AreNoisyButCloseToTheirTrueShapeForEveryShape) {
  const Vocabulary v = builtin_vocabulary();
  Rng rng(9);
  for (int s = 0; s < static_cast<int>(v.shapes.size()); ++s) {
    SCOPED_TRACE(v.shapes[s].name);
    for (int i = 0; i < 4; ++i) {
      const HumanDrawing h = human_like_drawing(v, s, rng);
      EXPECT_EQ(h.shape, s);
      ASSERT_FALSE(h.strokes.empty());
      const Stroke joined = h.joined();
      ASSERT_GE(joined.size(), 8u);
      for (const Stroke& st : h.strokes)
        for (std::size_t k = 1; k < st.size(); ++k) ASSERT_GE(st[k].t, st[k - 1].t);  // times in order
      const double err = shape_error(positions(joined), h.truth);
      EXPECT_GT(err, 0.001);
      EXPECT_LT(err, 0.1);
      const ShapeSpec& spec = v.shapes[s];
      if (spec.closed) {
        EXPECT_LT(distance(h.truth.front(), h.truth.back()), 1e-9);
      }
    }
  }
}

TEST(HumanDrawings, AtAGivenTurnAreTurnedByIt) {
  const Vocabulary v = builtin_vocabulary();
  const int line = v.find("line");
  Rng rng(4);
  for (double turn : {0.0, 40.0, 135.0, -100.0}) {
    HumanStrokeOptions o;
    o.turn_probability = -1;
    o.turn_deg = turn;
    const HumanDrawing h = human_like_drawing(v, line, rng, o);
    EXPECT_EQ(h.turn_deg, turn);
    // The truth runs from tail to head along the turn (y down on screen).
    const Point2 a = h.truth.front(), b = h.truth.back();
    EXPECT_NEAR(angle_gap(std::atan2(-(b.y - a.y), b.x - a.x) * 180 / kPi, turn), 0, 1e-6);
  }
}

// (Stretched a little: an upright rhombus of aspect 1 is also a square turned 45 degrees, and
// classify_outline, unlike the pose search, has no prior for upright.)
TEST(Classifier, NamesEachCleanOutlineOfEveryShape) {
  const Vocabulary v = builtin_vocabulary();
  for (int s = 0; s < static_cast<int>(v.shapes.size()); ++s)
    for (int k = 0; k < static_cast<int>(v.shapes[s].outlines.size()); ++k) {
      Polyline p = clean_outline(v.shapes[s], k, 120);
      for (Point2& q : p) q = {200 + 60 * q.x, 50 * q.y};
      const OutlineFit f = classify_outline(v, p, /*y_down=*/false);
      EXPECT_EQ(f.name, v.shapes[s].name) << "outline " << k;
      EXPECT_LT(f.distance, 0.01) << v.shapes[s].name << " outline " << k;
      EXPECT_GT(f.second, f.distance) << v.shapes[s].name << " outline " << k;
    }
}

TEST(Classifier, NamesTheTrueShapeOfHumanDrawings) {
  const Vocabulary v = builtin_vocabulary();
  Rng rng(9);
  for (int s = 0; s < static_cast<int>(v.shapes.size()); ++s)
    for (int i = 0; i < 3; ++i) {
      HumanStrokeOptions o;
      o.turn_probability = 0;  // upright: a square turned 45 degrees is a diamond
      const HumanDrawing h = human_like_drawing(v, s, rng, o);
      EXPECT_EQ(classify_outline(v, h.truth, /*y_down=*/true).name, v.shapes[s].name);
    }
}

}  // namespace
}  // namespace gancnmp
