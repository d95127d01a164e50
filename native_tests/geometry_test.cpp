// Resampling, the canonical frame and the paper's data.
#include <gtest/gtest.h>

#include <cmath>

#include "canonical.hpp"
#include "classify.hpp"
#include "model.hpp"
#include "shapes.hpp"

namespace gancnmp {
namespace {

TEST(PaperData, FortyShapesOfTenSizesStartAtTheTopAndGoClockwise) {
  const auto shapes = paper_shapes(100);
  ASSERT_EQ(shapes.size(), 40u);
  for (const PaperShape& s : shapes) {
    ASSERT_EQ(s.points.size(), 100u);
    EXPECT_NEAR(s.points.front().x, 0.0, 1e-12);
    EXPECT_NEAR(s.points.front().y, s.size, 1e-12);            // top
    EXPECT_NEAR(distance(s.points.front(), s.points.back()), 0, 1e-12);  // closed
    EXPECT_LT(signed_area(s.points), 0.0);                      // clockwise (y up)
    EXPECT_GT(s.points[5].x, 0.0);                              // heading right first
  }
  EXPECT_NEAR(shapes[0].size, 0.1, 1e-12);
  EXPECT_NEAR(shapes[9].size, 0.5, 1e-12);
}

TEST(Resampling, OpenResamplingIsUniformInArcLength) {
  const Polyline line{{0, 0}, {1, 0}, {1, 3}};
  const Polyline r = resample_open(line, 5);
  ASSERT_EQ(r.size(), 5u);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(distance(r[i - 1], r[i]), 1.0, 1e-12);
  EXPECT_NEAR(r[1].x, 1.0, 1e-12);
  EXPECT_NEAR(r[4].y, 3.0, 1e-12);
}

TEST(Canonical, FrameRoundTripsAnyPoint) {
  const Polyline box{{10, 20}, {50, 20}, {50, 100}, {10, 100}};
  for (bool y_down : {false, true}) {
    const Frame f = bounding_frame(box, y_down);
    for (Point2 p : {Point2{10, 20}, Point2{33.3, 77.7}, Point2{-5, 400}}) {
      const Point2 q = from_model(f, to_model(f, p));
      EXPECT_NEAR(q.x, p.x, 1e-9);
      EXPECT_NEAR(q.y, p.y, 1e-9);
    }
    const Point2 corner = to_model(f, {50, y_down ? 20.0 : 100.0});
    EXPECT_NEAR(corner.x, 0.5, 1e-12);
    EXPECT_NEAR(corner.y, 0.5, 1e-12);
  }
}

// A square drawn anywhere, any size, from any start, either way, gives the same canonical loop.
TEST(Canonical, StartPointDirectionPlaceAndSizeDoNotMatter) {
  const Polyline reference = canonical_target(ShapeClass::square, 100);
  for (double start : {0.0, 0.13, 0.5, 0.77})
    for (bool reverse : {false, true}) {
      Polyline s;
      for (int i = 0; i <= 200; ++i) {
        const double k = std::fmod(start + (reverse ? -1.0 : 1.0) * i / 200.0 + 1.0, 1.0);
        const Point2 p = point_on_loop(ideal_shape(ShapeClass::square, 1.0, 101), k);
        s.push_back({300 + 80 * p.x, 40 - 30 * p.y});  // screen: y down, wide
      }
      const CanonicalLoop c = canonicalise_closed(s, 100, /*y_down=*/true);
      EXPECT_EQ(c.reversed, reverse);
      for (int j = 0; j < 100; ++j) ASSERT_LT(distance(c.points[j], reference[j]), 0.02) << "start " << start << " j " << j;
    }
}

Polyline turned_deg(const Polyline& p, double deg) {
  const double a = deg * M_PI / 180;
  Polyline out;
  for (const Point2& q : p) out.push_back({std::cos(a) * q.x - std::sin(a) * q.y, std::sin(a) * q.x + std::cos(a) * q.y});
  return out;
}

TEST(Canonical, ATiltedSquareIsTurnedUprightButADiamondAndACircleAreLeft) {
  const Polyline square = ideal_shape(ShapeClass::square, 50.0, 201);
  for (double tilt : {-12.0, -7.0, 4.0, 10.0}) {
    EXPECT_NEAR(upright_tilt_deg(turned_deg(square, tilt)), -tilt, 1.0) << tilt;
    // The model sees the upright square: its canonical points match the untilted square's.
    const CanonicalLoop c = canonicalise_closed(turned_deg(square, tilt), 100, false);
    const Polyline reference = canonical_target(ShapeClass::square, 100);
    double worst = 0;
    for (int j = 0; j < 100; ++j) worst = std::max(worst, distance(c.points[j], reference[j]));
    EXPECT_LT(worst, 0.03) << tilt;
  }
  EXPECT_EQ(upright_tilt_deg(square), 0);
  EXPECT_EQ(upright_tilt_deg(ideal_shape(ShapeClass::diamond, 50.0, 201)), 0);  // turning shrinks it up to 45 deg
  EXPECT_EQ(upright_tilt_deg(turned_deg(ideal_shape(ShapeClass::circle, 50.0, 201), 9)), 0);
  EXPECT_EQ(upright_tilt_deg(turned_deg(square, 30)), 0);  // beyond kMaxTilt: meant so
}

TEST(Canonical, OvershootPastTheStartIsTrimmed) {
  Polyline s;
  for (int i = 0; i <= 230; ++i) {  // 15% past the start
    const double a = 2 * M_PI * i / 200.0;
    s.push_back({std::sin(a), std::cos(a)});
  }
  const Polyline t = trim_overshoot(s);
  EXPECT_NEAR(path_length(t), 2 * M_PI, 0.1);  // one full turn is left
  EXPECT_LT(distance(t.front(), t.back()), 0.05);
}

TEST(HumanStrokes, AreNoisyButCloseToTheirTrueShape) {
  Rng rng(9);
  for (ShapeClass c : kAllShapes) {
    const HumanStroke h = human_like_stroke(c, rng);
    const double err = shape_error(positions(h.stroke), h.truth);
    EXPECT_GT(err, 0.001);
    EXPECT_LT(err, 0.1);
    EXPECT_EQ(classify_outline(h.truth, true).shape, c) << shape_name(c);
  }
}

TEST(Classifier, NamesEachIdealShape) {
  for (ShapeClass c : kAllShapes) {
    Polyline s = ideal_shape(c, 50, 120);
    for (Point2& p : s) p.x += 200;
    const OutlineFit f = classify_outline(s, /*y_down=*/false);
    EXPECT_EQ(f.shape, c);
    EXPECT_LT(f.distance, 0.01);
  }
}

}  // namespace
}  // namespace gancnmp
