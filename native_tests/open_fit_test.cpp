// An open mark's outline bent onto a stroke (open_fit.hpp): the vertices go where the stroke
// puts them, the clean path is as symmetric as the outline, and a stroke that only resembles
// the outline by folding it (a check mark as an arrow) shows as such.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "open_fit.hpp"

namespace gancnmp {
namespace {

// The built-in arrow's outline shape (tail, tip, barb, tip, barb) in a model frame: length 1.
Polyline arrow(double barb_back, double barb_out) {
  return {{-0.5, 0}, {0.5, 0}, {0.5 - barb_back, barb_out}, {0.5, 0}, {0.5 - barb_back, -barb_out}};
}

// As auto-correct bends an arrow: from the built-in arrow's small and large heads, the better fit.
OpenFit bent_arrow(const Polyline& stroke) {
  const OpenFit small = fit_open_outline(arrow(0.225, 0.125), stroke);
  const OpenFit large = fit_open_outline(arrow(0.425, 0.225), stroke);
  return small.error <= large.error ? small : large;
}

// A path drawn through the points, densely, as a stroke.
Polyline drawn_through(const Polyline& corners) { return resample_open(corners, 300); }

TEST(OpenFit, MirrorPairsOfAnArrowPairTheBarbsAndKeepTheShaftOnItsAxis) {
  const Polyline v{{-0.5, 0}, {0.5, 0}, {0.3, 0.1}, {0.3, -0.1}};
  const std::vector<int> m = mirror_pairs(v);
  EXPECT_EQ(m, (std::vector<int>{0, 1, 3, 2}));
  EXPECT_EQ(mirror_pairs({{0, 0}, {1, 0.2}}), (std::vector<int>{-1, -1}));  // not symmetric
}

TEST(OpenFit, ALopsidedHeadIsFoundAndGivenBackAsTheMeanSymmetricHead) {
  // Drawn: one barb long and low (20 degrees off the shaft), the other short and steep (60).
  const double pi = 3.14159265358979323846;
  const Point2 tip{0.5, 0};
  const Point2 low{tip.x - 0.35 * std::cos(20 * pi / 180), 0.35 * std::sin(20 * pi / 180)};
  const Point2 steep{tip.x - 0.2 * std::cos(60 * pi / 180), -0.2 * std::sin(60 * pi / 180)};
  const Polyline stroke = drawn_through({{-0.5, 0}, tip, low, tip, steep});
  const OpenFit fit = bent_arrow(stroke);
  // Each vertex where it was drawn, within 1.5% of the length.
  EXPECT_LT(distance(fit.bent[2], low), 0.015);
  EXPECT_LT(distance(fit.bent[4], steep), 0.015);
  EXPECT_LT(distance(fit.bent[1], tip), 0.015);
  EXPECT_LT(fit.error, 0.01);
  // The clean head: mirror images about the shaft, between the two drawn barbs.
  const Point2 a = fit.clean[0], b = fit.clean[1];
  const double len = distance(a, b);
  const Point2 dir{(b.x - a.x) / len, (b.y - a.y) / len};
  const auto along = [&](Point2 p) { return (p.x - a.x) * dir.x + (p.y - a.y) * dir.y; };
  const auto across = [&](Point2 p) { return -(p.x - a.x) * dir.y + (p.y - a.y) * dir.x; };
  EXPECT_NEAR(along(fit.clean[2]), along(fit.clean[4]), 1e-9);
  EXPECT_NEAR(across(fit.clean[2]), -across(fit.clean[4]), 1e-9);
  EXPECT_NEAR(fit.clean[0].y, 0, 0.01);
  const double drawn_back = 0.5 * ((tip.x - low.x) + (tip.x - steep.x)), drawn_out = 0.5 * (low.y - steep.y);
  EXPECT_NEAR(tip.x - fit.clean[2].x, drawn_back, 0.02);
  EXPECT_NEAR(std::fabs(fit.clean[2].y), drawn_out, 0.02);
  EXPECT_GT(fit.asymmetry, 0.05);  // it was lopsided
  EXPECT_GT(fit.spread, 0.4);      // but its barbs were on either side
  EXPECT_LT(distance(fit.axis_from, {-0.5, 0}), 0.015);
  EXPECT_LT(distance(fit.axis_to, tip), 0.015);
}

// Points from a to b along a parabola bowed `bow` of the chord's length to its left, b included.
Polyline bowed(Point2 a, Point2 b, double bow, int n = 20) {
  const double len = distance(a, b);
  const Point2 normal{-(b.y - a.y) / len, (b.x - a.x) / len};
  Polyline out;
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n, off = 4 * t * (1 - t) * bow * len;
    out.push_back({a.x + t * (b.x - a.x) + off * normal.x, a.y + t * (b.y - a.y) + off * normal.y});
  }
  return out;
}

// A rounded head: out straight to the upper barb, then back in a curve, a ')' about the tip,
// each of its two barbs an arc bowed 30% of its length outwards. Judged with straight barbs it
// was 0.056 of the length off the bent path (confidence 0.42, as three real one-stroke arrows
// at 0.42-0.45); a barb may bow (fit_error), and it is 0.026 off. The shaft may not: a line
// drawn as an arc stays a poor line.
TEST(OpenFit, ABarbDrawnAsAnArcFitsAsABarb) {
  const Point2 tail{-0.5, 0}, tip{0.5, 0}, up{0.2, 0.16}, down{0.2, -0.16};
  Polyline corners{tail, tip, up};
  for (const Polyline& piece : {bowed(up, tip, 0.3), bowed(tip, down, 0.3)})
    corners.insert(corners.end(), piece.begin(), piece.end());
  const OpenFit fit = bent_arrow(drawn_through(corners));
  EXPECT_LT(fit.error, 0.035);
  EXPECT_GT(fit.spread, 0.8);
  Polyline arc{tail};
  for (const Point2& p : bowed(tail, tip, 0.15)) arc.push_back(p);
  EXPECT_GT(fit_open_outline({{-0.5, 0}, {0.5, 0}}, drawn_through(arc)).error, 0.05);
}

// A head drawn in one stroke comes back past the tip, not onto it; drawn in the mirror image
// (the lower barb first: the same arrow pointing the other way, or drawn the other way round
// its head) it fits alike, the outline being fitted both ways round its axis (fit_open_outline).
// (Before, the bend started from the outline's own order only: the mirrored head fitted worse.)
TEST(OpenFit, AHeadDrawnEitherWayRoundFitsAlike) {
  for (const double past : {0.06, 0.1}) {
    const Polyline head{{-0.5, 0}, {0.5, 0}, {0.25, 0.15}, {0.5 + past, 0.03}, {0.25, -0.15}};
    Polyline mirrored;
    for (const Point2& p : head) mirrored.push_back({p.x, -p.y});
    const double as_drawn = bent_arrow(drawn_through(head)).error, other_way = bent_arrow(drawn_through(mirrored)).error;
    std::printf("[ head     ] past the tip by %.2f: as drawn %.4f, the other way round %.4f\n", past, as_drawn, other_way);
    EXPECT_NEAR(other_way, as_drawn, 0.15 * as_drawn) << "past the tip by " << past;  // (before: 60% and 23% worse)
    EXPECT_LT(other_way, 0.03) << "past the tip by " << past;
  }
  // An outline that is no mirror image of itself (a hook: a shaft with one barb) is not fitted
  // reflected: drawn with its barb on the other side it is another mark, and fits badly.
  const Polyline hook{{-0.5, 0}, {0.5, 0}, {0.3, 0.15}};
  EXPECT_LT(fit_open_outline(hook, drawn_through(hook)).error, 0.01);
  EXPECT_GT(fit_open_outline(hook, drawn_through({{-0.5, 0}, {0.5, 0}, {0.3, -0.15}})).error, 0.02);
}

TEST(OpenFit, AStrokeMissingABarbFitsBadlyOrFoldsTheBarbs) {
  // A check mark seen as an arrow pointing at its corner: a long arm and a short one.
  const Polyline check = drawn_through({{-0.5, 0}, {0.5, 0}, {0.38, 0.15}});
  const OpenFit fit = bent_arrow(check);
  EXPECT_TRUE(fit.error > 0.05 || fit.spread < 0.25) << "error " << fit.error << " spread " << fit.spread;
}

TEST(OpenFit, ALineIsStraightenedThroughTheStroke) {
  // A wobbly line from (-0.5, 0.02) to (0.5, -0.02): the bent line's ends follow it.
  Polyline stroke;
  for (int i = 0; i <= 100; ++i) {
    const double u = -0.5 + i / 100.0;
    stroke.push_back({u, -0.04 * u + 0.01 * std::sin(20 * u)});
  }
  const OpenFit fit = fit_open_outline({{-0.5, 0}, {0.5, 0}}, stroke);
  ASSERT_EQ(fit.clean.size(), 2u);
  EXPECT_NEAR(fit.clean[0].y, 0.02, 0.012);
  EXPECT_NEAR(fit.clean[1].y, -0.02, 0.012);
  EXPECT_NEAR(fit.clean[0].x, -0.5, 0.02);
  EXPECT_NEAR(fit.clean[1].x, 0.5, 0.02);
  EXPECT_LT(fit.error, 0.02);
  EXPECT_NEAR(fit.asymmetry, 0.0, 1e-12);
}

}  // namespace
}  // namespace gancnmp
