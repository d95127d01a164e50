// The drawing-order match of taught marks (core/ordered_match.hpp): a stroke that is a template
// moved, scaled and turned a little lies on it at distance 0 and is placed back onto itself; the
// order counts (a mark drawn backwards is not its template unless the shape is drawn either
// way); the turn is held within kMaxOrderedTurn of the way the template was drawn; hand-worked
// distances; a mark paced differently still lies on its template; the banded distance kept between
// calls is the whole table's; a taught mark of a vocabulary is found among several; and near
// twins (a check and a v) are told apart by what tells the teacher's own drawings of them apart.
#include <gtest/gtest.h>

#include <cmath>

#include "ordered_match.hpp"
#include "teach.hpp"
#include "test_support.hpp"

namespace gancnmp {
namespace {

using namespace testing_support;

// A zigzag of four strokes, y up, about the origin: an asymmetric mark with a clear order.
Polyline zigzag() { return {{-1, 0.4}, {-0.5, -0.4}, {0, 0.4}, {0.5, -0.4}, {1, 0.6}}; }

Polyline moved(const Polyline& p, double turn_deg, double scale, Point2 shift) {
  const double a = turn_deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  Polyline out;
  for (const Point2& q : p) out.push_back({shift.x + scale * (c * q.x - s * q.y), shift.y + scale * (s * q.x + c * q.y)});
  return out;
}

TEST(OrderedMatch, AMovedScaledSlightlyTurnedTemplateLiesOnItAndIsPlacedBackOntoItself) {
  const Polyline stroke = moved(zigzag(), 10, 37, {200, -50});
  const OrderedFit f = fit_in_order(stroke, ordered_signature(zigzag()), false);
  EXPECT_LT(f.distance, 1e-9);
  EXPECT_NEAR(f.turn, -10 * kPi / 180, 1e-9);  // the stroke is turned back onto the template
  EXPECT_NEAR(f.stretch_x, 1, 1e-9);
  EXPECT_NEAR(f.stretch_y, 1, 1e-9);
  ShapeSpec spec;
  spec.name = "zigzag", spec.closed = false, spec.taught = true, spec.outlines = {zigzag()};
  const Polyline placed = place_in_order(spec, f);
  ASSERT_EQ(placed.size(), stroke.size());
  for (std::size_t i = 0; i < placed.size(); ++i) EXPECT_LT(distance(placed[i], stroke[i]), 1e-6) << i;
}

TEST(OrderedMatch, OrderCountsUnlessTheShapeIsDrawnEitherWay) {
  const Polyline forwards = zigzag(), backwards(forwards.rbegin(), forwards.rend());
  const Polyline sig = ordered_signature(zigzag());
  EXPECT_GT(fit_in_order(backwards, sig, false).distance, 0.5);
  const OrderedFit either = fit_in_order(backwards, sig, true);
  EXPECT_LT(either.distance, 1e-9);
  EXPECT_TRUE(either.reversed);
}

TEST(OrderedMatch, TheTurnIsHeldNearTheWayTheTemplateWasDrawn) {
  const Polyline sideways = moved(zigzag(), 90, 1, {0, 0});
  const Polyline sig = ordered_signature(zigzag());
  EXPECT_GT(fit_in_order(sideways, sig, false).distance, 0.3);  // kMaxOrderedTurn, 15 degrees
  EXPECT_LT(fit_in_order(sideways, sig, false, 180).distance, 1e-9);
}

// Warping in a band, worked by hand on three points along x: a = 0, 1, 2 against t = 0, 0, 2,
// one point of slack. The cheapest path pairs a's 0 with t's first two 0s (costs 0 and 0), a's 1
// with t's second 0 (cost 1, a step along a: weight 1), a's 2 with t's 2 (0, diagonal): 1 of a
// total weight of 2n = 6. Point by point (band 0) it is (0 + 1 + 0) / 3.
TEST(OrderedMatch, BandedDistanceOnAHandWorkedCase) {
  const Polyline a{{0, 0}, {1, 0}, {2, 0}}, t{{0, 0}, {0, 0}, {2, 0}};
  EXPECT_NEAR(banded_distance(a, t, 1), 1.0 / 6, 1e-12);
  EXPECT_NEAR(banded_distance(a, t, 0), 1.0 / 3, 1e-12);
  EXPECT_NEAR(banded_distance(a, a, 2), 0, 1e-12);
}

// A straight stroke against itself drawn the other way, one way only, and no turn allowed: the
// best stretch along the line would be negative (so none is applied) and the points meet their
// mirror images, point by point twice the mean distance of 64 evenly spaced points from the
// centre of a segment scaled to a root mean square radius of 1. The band lets the points near
// the middle pair with their neighbours across it, so the distance is less, though still far.
TEST(OrderedMatch, AReversedLineLiesNearlyTwiceItsMeanRadiusFromItself) {
  const Polyline line{{0, 0}, {10, 0}};
  const OrderedFit f = fit_in_order({{10, 0}, {0, 0}}, ordered_signature(line), false, 0);
  double mean_abs = 0, mean_sq = 0;
  for (int i = 0; i < kOrderedPoints; ++i) {
    const double u = -1 + 2.0 * i / (kOrderedPoints - 1);
    mean_abs += std::fabs(u) / kOrderedPoints, mean_sq += u * u / kOrderedPoints;
  }
  const double pointwise = 2 * mean_abs / std::sqrt(mean_sq);
  EXPECT_LT(f.distance, pointwise - 1e-3);
  EXPECT_GT(f.distance, 0.75 * pointwise);
}

// A mark started a little early (a lead-in a sixth of its length) shifts every point along
// the length: point by point it would not be taken for its template (confidence under 0.5),
// warped it is.
TEST(OrderedMatch, AMarkPacedDifferentlyStillLiesOnItsTemplate) {
  Polyline early = zigzag();
  early.insert(early.begin(), {-1.34, 0.94});  // back along the first side
  const Polyline a = ordered_signature(early), t = ordered_signature(zigzag());
  EXPECT_LT(ordered_confidence(banded_distance(a, t, 0)), 0.5);
  EXPECT_LT(banded_distance(a, t, kOrderedBand), 0.6 * banded_distance(a, t, 0));
  EXPECT_GT(ordered_confidence(fit_in_order(early, t, false).distance), 0.5);
}

// The banded table is kept between calls (only its band and the cells beside it written):
// each call equals the whole table filled afresh, whatever the calls before it were (a longer
// path, a wider band).
double full_table_distance(const Polyline& a, const Polyline& t, int band) {
  const int n = static_cast<int>(a.size());
  std::vector<std::vector<double>> d(n, std::vector<double>(n, INFINITY));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (std::abs(i - j) > band) continue;
      const double c = distance(a[i], t[j]);
      double best = i == 0 && j == 0 ? 2 * c : INFINITY;
      if (i > 0 && j > 0) best = std::min(best, d[i - 1][j - 1] + 2 * c);
      if (i > 0) best = std::min(best, d[i - 1][j] + c);
      if (j > 0) best = std::min(best, d[i][j - 1] + c);
      d[i][j] = best;
    }
  return d[n - 1][n - 1] / (2 * n);
}

TEST(OrderedMatch, TheBandedDistanceKeptBetweenCallsEqualsTheWholeTable) {
  Polyline early = zigzag();
  early.insert(early.begin(), {-1.34, 0.94});
  const Polyline a = ordered_signature(early), t = ordered_signature(zigzag());
  const Polyline a_short(a.begin(), a.begin() + 20), t_short(t.begin() + 10, t.begin() + 30);
  for (const int band : {12, 0, 6, 1, 30, 3})
    for (const bool whole : {true, false, true}) {
      const Polyline& x = whole ? a : a_short;
      const Polyline& y = whole ? t : t_short;
      EXPECT_NEAR(banded_distance(x, y, band), full_table_distance(x, y, band), 1e-12) << band << " " << whole;
    }
}

TEST(OrderedMatch, FindsTheTaughtMarkAmongSeveralAndIgnoresBuiltInShapes) {
  Vocabulary v = builtin_vocabulary();
  ShapeSpec z;
  z.name = "zigzag", z.closed = false, z.taught = true, z.symmetry = 2, z.outlines = {zigzag()};
  ShapeSpec hook;
  hook.name = "hook", hook.closed = false, hook.taught = true, hook.symmetry = 2;
  hook.outlines = {{{-1, 0}, {1, 0}, {1, 0.6}, {0.5, 0.6}}};
  v.shapes.push_back(hook);
  v.shapes.push_back(z);
  for (ShapeSpec& s : v.shapes)
    if (s.taught) s.drawn.push_back({0, {s.outlines[0]}, false, 0.0});
  const OrderedFit f = match_taught_marks(v, ordered_templates(v), moved(zigzag(), -5, 3, {1, 2}));
  ASSERT_GE(f.shape, 0);
  EXPECT_EQ(v.shapes[f.shape].name, "zigzag");
  EXPECT_GT(ordered_confidence(f.distance), 0.99);
  const Vocabulary builtin = builtin_vocabulary();
  EXPECT_EQ(match_taught_marks(builtin, ordered_templates(builtin), zigzag()).shape, -1);  // nothing taught
  EXPECT_NEAR(ordered_confidence(kOrderedHalf), 0.5, 1e-12);
}

// A mark of two arms in one stroke, y up, about 100 units: down the left arm (`ratio` of the
// right one's length, `left_deg` above the horizontal) to the lowest point, then up the right
// arm (`right_deg`), with a little wobble.
Stroke two_arms(double ratio, double left_deg, double right_deg, double wobble_phase) {
  const double a = left_deg * kPi / 180, b = right_deg * kPi / 180;
  const Point2 s{-ratio * std::cos(a), ratio * std::sin(a)}, e{std::cos(b), std::sin(b)};
  const int n1 = std::max(4, static_cast<int>(std::round(24 * ratio))), n2 = 24;
  Stroke out;
  for (int i = 0; i <= n1 + n2; ++i) {
    const double u = i <= n1 ? 1 - static_cast<double>(i) / n1 : static_cast<double>(i - n1) / n2;
    const Point2 p = i <= n1 ? Point2{s.x * u, s.y * u} : Point2{e.x * u, e.y * u};
    const double w = 0.01 * std::sin(0.7 * i + wobble_phase);
    out.push_back({100 * (p.x + w) + 300, 100 * (p.y - w) + 200, 10.0 * i});
  }
  return out;
}

// The twins step (ordered_match.hpp). A teacher's checks have a short first arm (0.3 of the long
// one; arms at 60 and 50 degrees), the same teacher's v's even arms at 70 degrees. Another
// person's checks, arms 0.7 and at 40 and 60 degrees, lie nearer the teacher's v's in drawing
// order (asserted: each mark taught alone); but their ends lie as far apart as the teacher's
// checks' (of the length), and they turn as little: named check. Without the step, 2 of 10.
TEST(OrderedMatch, NearTwinsAreToldApartByWhatTellsTheTeachersDrawingsApart) {
  std::vector<Drawing> checks, vs;
  for (int i = 0; i < 5; ++i) {
    const double j = (i - 2) * 0.5;
    checks.push_back({two_arms(0.3 * (1 + 0.08 * j), 60 + 3 * j, 50 - 2 * j, i)});
    vs.push_back({two_arms(1 + 0.06 * j, 70 - 2 * j, 70 + 3 * j, 2 * i)});
  }
  Vocabulary both, check_only, v_only;
  check_only.shapes = {shape_from_drawings("check", checks, /*y_down=*/false)};
  v_only.shapes = {shape_from_drawings("v", vs, /*y_down=*/false)};
  both.shapes = {check_only.shapes[0], v_only.shapes[0]};
  const OrderedTemplates both_t = ordered_templates(both), check_t = ordered_templates(check_only),
                         v_t = ordered_templates(v_only);
  int nearer_v = 0, named_check = 0;
  for (int i = 0; i < 10; ++i) {
    const double j = (i - 4.5) / 4.5;
    const Polyline other = positions(two_arms(0.7 * (1 + 0.1 * j), 40 + 4 * j, 60 - 3 * j, 3 * i));
    nearer_v += match_taught_marks(v_only, v_t, other).distance < match_taught_marks(check_only, check_t, other).distance;
    named_check += match_taught_marks(both, both_t, other).shape == 0;
  }
  EXPECT_GE(nearer_v, 7);
  EXPECT_GE(named_check, 9);
  // The teacher's own drawings are named as what they are.
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(match_taught_marks(both, both_t, positions(checks[i][0])).shape, 0) << i;
    EXPECT_EQ(match_taught_marks(both, both_t, positions(vs[i][0])).shape, 1) << i;
  }
  // The measures: where the lowest point lies along the stroke, and how far its ends are apart.
  const MarkFeatures f = mark_features({{-1, 1}, {0, 0}, {3, 3}});
  EXPECT_NEAR(f[0], 0.25, 1.0 / kOrderedPoints);
  EXPECT_NEAR(f[7], std::hypot(4, 2) / (std::sqrt(2.0) + std::sqrt(18.0)), 0.005);  // (resampled: the corner cut)
}

}  // namespace
}  // namespace gancnmp
