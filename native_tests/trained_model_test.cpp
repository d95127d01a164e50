// Behaviour of the shipped models (web/models/): human-like drawings of every shape of a
// model's vocabulary, at several turns, from a random start in either direction at a random
// place and size, are corrected as that shape, at its turn, where they were drawn; lines and
// arrows point the way they were drawn and snap; what is no shape is left alone.
//
// The models' quality on real drawings is still being tuned: these tests check robust
// properties of generated drawings (core/shapes.hpp) with margins below what the shipped
// models do (the rates are printed; the comments say what was measured with the models of
// 56dcb10, both trained on the nine built-in shapes). A decisive result (its shape, turn,
// points and confidence) comes from the pose search and the vocabulary's clean outlines, not
// from the network, so both models give the same ones; ItsNetworkBeatsAnUntrainedOne and the
// decisive test look at the network's own output. A model whose vocabulary lacks a shape (a
// version 1 file: the paper's four, upright) skips the tests that need it.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <map>

#include "canonical.hpp"
#include "classify.hpp"
#include "grouping.hpp"
#include "model_file.hpp"
#include "perturbations.hpp"
#include "rng.hpp"
#include "shape_ops.hpp"
#include "shapes.hpp"
#include "sharp_corners.hpp"
#include "test_support.hpp"
#include "training.hpp"

namespace gancnmp {
namespace {

using namespace testing_support;

class ShippedModel : public ::testing::TestWithParam<const char*> {
 protected:
  const Model& model() const { return shipped_model(GetParam()); }
};

// The index of a shape in the model's vocabulary; skips the test when the model does not know it.
#define SKIP_UNLESS_KNOWN(index, name)                \
  const int index = model().vocabulary.find(name);    \
  if (index < 0) GTEST_SKIP() << GetParam() << " does not know a " << name << " (" << model().vocabulary.names() << ")"

struct Box {
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  double size() const { return std::max(max_x - min_x, max_y - min_y); }
  Point2 centre() const { return {0.5 * (min_x + max_x), 0.5 * (min_y + max_y)}; }
};
Box box_of(const Polyline& p) {
  Box b;
  for (const Point2& q : p)
    b.min_x = std::min(b.min_x, q.x), b.max_x = std::max(b.max_x, q.x), b.min_y = std::min(b.min_y, q.y), b.max_y = std::max(b.max_y, q.y);
  return b;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The turns a shape is drawn at in these tests: the 0, 30, 75, 135 and 200 degrees
// where it turns (for a square 135 is upright diamond: 110 instead), upright otherwise.
std::vector<double> test_turns(const ShapeSpec& s) {
  if (!s.turns) return {0};
  if (s.symmetry % 4 == 0) return {0, 30, 75, 110, 200};
  return {0, 30, 75, 135, 200};
}

HumanDrawing drawing_at(const Vocabulary& v, int shape, double turn_deg, double roughness, Rng& rng) {
  HumanStrokeOptions o;
  o.roughness = roughness;
  o.turn_probability = -1;
  o.turn_deg = turn_deg;
  return human_like_drawing(v, shape, rng, o);
}

// Measured on these 40 drawings per shape (roughness 0.5-1, the turns above), both models:
// circle, square, triangle, hexagon, heart, line 40/40; diamond, star 39; arrow 36 (4 lines:
// arrows with narrow heads). (With the models and core of 4433cf8: diamond 26-28, drawn as a
// gem never a diamond.)
constexpr double kMinimumRate = 0.85;

TEST_P(ShippedModel, CorrectsHumanLikeDrawingsOfEveryShapeAsThatShapeWhereTheyWereDrawn) {
  const Model& m = model();
  const Vocabulary& v = m.vocabulary;
  for (int s = 0; s < static_cast<int>(v.shapes.size()); ++s) {
    const ShapeSpec& spec = v.shapes[s];
    SCOPED_TRACE(spec.name);
    const std::vector<double> turns = test_turns(spec);
    Rng rng(2024 + s);
    const int n = 40;
    int right = 0, closer = 0;
    std::map<std::string, int> named;
    std::vector<double> out_errors, raw_errors;
    for (int i = 0; i < n; ++i) {
      const HumanDrawing h = drawing_at(v, s, turns[i % turns.size()], rng.uniform(0.5, 1.0), rng);
      const Stroke stroke = h.joined();
      const ShapeResult r = correct(m, stroke);
      expect_sane(r, m);
      ++named[r.shape];
      if (r.shape != spec.name) continue;
      ++right;
      out_errors.push_back(shape_error(r.points, h.truth));
      raw_errors.push_back(shape_error(positions(stroke), h.truth));
      closer += out_errors.back() < raw_errors.back();
      // Where it was drawn, about its size (CorrectsEveryShapeAtTheSizeItWasDrawn: closer).
      const Box a = box_of(r.points), b = box_of(h.truth);
      EXPECT_NEAR(a.size() / b.size(), 1.0, 0.45);
      EXPECT_LT(distance(a.centre(), b.centre()), 0.2 * b.size());
      EXPECT_LT(out_errors.back(), 0.1);
    }
    std::string names;
    for (const auto& [name, count] : named) names += " " + name + "=" + std::to_string(count);
    std::printf("[ rates    ] %s %-9s named right %2d/%d, closer to the truth %2d/%d, median error %.4f (stroke %.4f);%s\n",
                GetParam(), spec.name.c_str(), right, n, closer, right, out_errors.empty() ? NAN : median(out_errors),
                raw_errors.empty() ? NAN : median(raw_errors), names.c_str());
    EXPECT_GE(right, kMinimumRate * n) << names;
    // Near the true shape. (Not "closer to it than the stroke for 85%", as the old test had it
    // for the paper's four shapes: measured 4/36 arrows (their heads are drawn narrower or wider
    // than the clean one), 16/39 stars, 18/40 lines, 28-36 for the others.)
    if (!out_errors.empty()) EXPECT_LT(median(out_errors), 0.05);
  }
}

// A polygon comes out with its corners drawn exactly: as many points turn at all as the outline
// has vertices, and their turns sum to one round; every other point lies straight on a side.
// (The outline sampled at the model's clock times cut each corner by a chord: a square had
// eight points turning about 45 degrees, 4% of its side apart.)
TEST_P(ShippedModel, ItsPolygonsHaveSharpCornersNotCutOnes) {
  const Model& m = model();
  for (const char* name : {"square", "triangle", "hexagon"}) {
    const int s = m.vocabulary.find(name);
    if (s < 0) continue;
    const std::size_t sides = outline_vertices(m.vocabulary.shapes[s].outlines[0]).corners.size();
    Rng rng(77 + s);
    int checked = 0;
    for (int i = 0; i < 12; ++i) {
      const HumanDrawing h = drawing_at(m.vocabulary, s, 37.0 * i, rng.uniform(0.5, 1.0), rng);
      const ShapeResult r = correct(m, h.joined());
      if (r.shape != name) continue;
      ++checked;
      const std::size_t n = r.points.size() - 1;  // (the last repeats the first)
      std::size_t turning = 0;
      double round = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const double turn = signed_turn_deg(r.points[(k + n - 1) % n], r.points[k], r.points[k + 1]);
        if (std::fabs(turn) > 1e-6) ++turning, round += turn;
      }
      EXPECT_EQ(turning, sides) << name << " drawn at " << 37.0 * i << " degrees";
      EXPECT_NEAR(std::fabs(round), 360, 0.5) << name;
    }
    EXPECT_GE(checked, 9) << name;
  }
}

// Measured medians: 0.96-1.02 for every shape (both models). Failed while a decisive result was
// the network's output for the clean outline (its template) put into the stroke's box:
// gan-cnmp.json's star template spanned 70% of the box, and corrected stars came out at 0.63-0.80
// of the size drawn (triangles 0.71-0.99); fixed by f7f4807 (the clean outline itself).
TEST_P(ShippedModel, CorrectsEveryShapeAtTheSizeItWasDrawn) {
  const Model& m = model();
  const Vocabulary& v = m.vocabulary;
  for (int s = 0; s < static_cast<int>(v.shapes.size()); ++s) {
    Rng rng(99 + s);
    std::vector<double> ratios;
    for (int i = 0; i < 12; ++i) {
      const HumanDrawing h = drawing_at(v, s, test_turns(v.shapes[s])[i % test_turns(v.shapes[s]).size()], 0.5, rng);
      const ShapeResult r = correct(m, h.joined());
      if (r.shape == v.shapes[s].name) ratios.push_back(box_of(r.points).size() / box_of(h.truth).size());
    }
    ASSERT_FALSE(ratios.empty()) << v.shapes[s].name;
    std::printf("[ sizes    ] %s %-9s median size / drawn size %.2f\n", GetParam(), v.shapes[s].name.c_str(), median(ratios));
    EXPECT_NEAR(median(ratios), 1.0, 0.1) << v.shapes[s].name;
  }
}

TEST_P(ShippedModel, CompletesTheRestOfAPartialStroke) {
  const Model& m = model();
  const Vocabulary& v = m.vocabulary;
  Rng rng(77);
  int right = 0, total = 0;
  for (int s = 0; s < static_cast<int>(v.shapes.size()); ++s) {
    if (!v.shapes[s].closed) continue;
    for (int i = 0; i < 12; ++i) {
      HumanStrokeOptions o;
      o.roughness = rng.uniform(0.5, 1.0);
      HumanDrawing h = human_like_drawing(v, s, rng, o);
      if (h.strokes.size() != 1) continue;  // (a shape drawn in several strokes: complete_group)
      const Stroke& stroke = h.strokes[0];
      const Stroke head(stroke.begin(), stroke.begin() + static_cast<long>(rng.uniform(0.55, 0.8) * stroke.size()));
      const ShapeResult r = complete(m, head);
      expect_sane(r, m);
      right += r.shape == v.shapes[s].name;
      ++total;
      EXPECT_GT(r.fraction, 0.2);
      EXPECT_LE(r.fraction, 1.0);
    }
  }
  std::printf("[ rates    ] %s completion named right %d/%d\n", GetParam(), right, total);
  // Measured: gan-cnmp.json 60/81 (74%), cnmp.json 63/81 (78%); with the paper's four shapes
  // (the old cnmp.json) 48/48. Auto-complete is not yet tuned for the nine shapes (60% of a
  // circle is also most of a heart).
  EXPECT_GE(right, total * 60 / 100);
}

// The network's own output (not decisive: a decisive result is the shape's clean form, which
// the pose search places whatever the weights).
TEST_P(ShippedModel, ItsNetworkBeatsAnUntrainedOne) {
  const Model untrained = untrained_model();
  const Vocabulary& v = model().vocabulary;
  ShapeOptions network_output;
  network_output.decisive = false;
  Rng rng(3);
  double err_trained = 0, err_untrained = 0;
  for (int i = 0; i < 20; ++i) {
    const HumanDrawing h = human_like_drawing(v, i % static_cast<int>(v.shapes.size()), rng);
    const ShapeResult trained = correct(model(), h.joined(), network_output);
    expect_sane(trained, model());
    err_trained += shape_error(trained.points, h.truth);
    err_untrained += shape_error(correct(untrained, h.joined(), network_output).points, h.truth);
  }
  std::printf("[ network  ] %s (%s, %lld steps): mean error %.4f, untrained %.4f\n", GetParam(), model().training.mode.c_str(),
              model().training.steps, err_trained / 20, err_untrained / 20);
  EXPECT_LT(err_trained, 0.5 * err_untrained);
}

TEST_P(ShippedModel, GivesTheTurnOfASquareUpToItsSymmetry) {
  SKIP_UNLESS_KNOWN(square, "square");
  if (!model().vocabulary.shapes[square].turns) GTEST_SKIP() << GetParam() << ": its squares do not turn";
  Rng rng(30);
  int near = 0;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const ShapeResult r = correct(model(), drawing_at(model().vocabulary, square, 30, rng.uniform(0.5, 1.0), rng).joined());
    expect_sane(r, model());
    near += r.shape == "square" && std::fabs(angle_gap(r.angle_deg, 30, 90)) < 10;
  }
  std::printf("[ turns    ] %s squares at 30 degrees: %d/%d within 10 (mod 90)\n", GetParam(), near, n);
  EXPECT_GE(near, n - 2);  // measured: 11/12
}

TEST_P(ShippedModel, GivesAbout180ForATrianglePointingDown) {
  SKIP_UNLESS_KNOWN(triangle, "triangle");
  if (!model().vocabulary.shapes[triangle].turns) GTEST_SKIP() << GetParam() << ": its triangles do not turn";
  Rng rng(180);
  int near = 0, n = 0;
  while (n < 12) {
    const HumanDrawing h = drawing_at(model().vocabulary, triangle, 180, rng.uniform(0.5, 1.0), rng);
    // The isosceles outline, taller than wide: a triangle near equilateral points three ways
    // at once (its turn is only known up to 120 degrees), a right-angled one another way.
    const Box b = box_of(h.truth);
    if (h.outline != 0 || b.max_x - b.min_x > b.max_y - b.min_y) continue;
    ++n;
    const ShapeResult r = correct(model(), h.joined());
    expect_sane(r, model());
    near += r.shape == "triangle" && std::fabs(angle_gap(r.angle_deg, 180)) < 12;
  }
  std::printf("[ turns    ] %s triangles pointing down: %d/%d within 12 of 180\n", GetParam(), near, n);
  EXPECT_GE(near, n - 2);  // measured: 11/12
}

// A shape drawn at any turn comes out as the same shape turned: the stroke turned by a random
// angle about its box's centre, its result turned back, lies where the unturned stroke's result
// lies. A triangle framed a few degrees off the pose search's coarse turns could fit another of
// its turns better there (the frame's per-axis stretch makes another triangle of it), and the
// turn refined by the score was pulled towards upright by the turn prior. Rough triangles
// (roughness 1-1.5), within 2% of the size: 44 of 60 with the grid's nearest turn refined by
// score, 48 with the two nearest local minima refined by distance (pose.cpp, kNearestTurns; on
// real shapes turned, closer than the stroke 84.0 -> 88.7%).
TEST_P(ShippedModel, ATriangleTurnedAnyWayComesOutAsTheSameTriangleTurned) {
  SKIP_UNLESS_KNOWN(triangle, "triangle");
  if (!model().vocabulary.shapes[triangle].turns) GTEST_SKIP() << GetParam() << ": its triangles do not turn";
  Rng rng(120);
  int same = 0;
  const int n = 60;
  for (int i = 0; i < n; ++i) {
    const Stroke stroke = drawing_at(model().vocabulary, triangle, 0, rng.uniform(1.0, 1.5), rng).joined();
    const double deg = rng.uniform(0, 360);
    const Point2 centre = box_of(positions(stroke)).centre();
    Stroke turned = stroke;
    for (StrokePoint& p : turned) {
      const Point2 q = turned_about({p.x, p.y}, centre, deg * kPi / 180);
      p.x = q.x, p.y = q.y;
    }
    const ShapeResult upright = correct(model(), stroke), r = correct(model(), turned);
    expect_sane(r, model());
    Polyline back;
    for (const Point2& p : r.points) back.push_back(turned_about(p, centre, -deg * kPi / 180));
    same += r.shape == "triangle" && upright.shape == "triangle" && shape_error(back, upright.points) < 0.02;
  }
  std::printf("[ turns    ] %s triangles turned by a random angle: %d/%d as the upright one turned\n", GetParam(), same, n);
  EXPECT_GE(same, 47);
}

// The direction a stroke was drawn in, from its first point to its last, counter-clockwise as
// seen on a screen (y down).
double drawn_direction(const Stroke& s) {
  return std::atan2(-(s.back().y - s.front().y), s.back().x - s.front().x) * 180 / kPi;
}

TEST_P(ShippedModel, LinesAndArrowsInEitherDirectionPointTheWayTheyWereDrawn) {
  SKIP_UNLESS_KNOWN(line, "line");
  SKIP_UNLESS_KNOWN(arrow, "arrow");
  Rng rng(45);
  int lines_right = 0, arrows_right = 0, n = 0;
  for (double turn : {20.0, 200.0, 70.0, 250.0, -110.0, 70.0 - 180, 160.0, -20.0}) {
    ++n;
    // A line: its result starts where the pen did and runs the way the pen went.
    const HumanDrawing l = drawing_at(model().vocabulary, line, turn, rng.uniform(0.5, 1.0), rng);
    const Stroke ls = l.joined();
    const ShapeResult lr = correct(model(), ls);
    expect_sane(lr, model());
    EXPECT_FALSE(lr.closed);
    if (lr.shape == "line") {
      ++lines_right;
      EXPECT_NEAR(angle_gap(lr.angle_deg, drawn_direction(ls)), 0, 10) << "line at " << turn;
      ASSERT_EQ(lr.points.size(), 2u);
      EXPECT_LT(distance(lr.points.front(), positions(ls).front()), distance(lr.points.front(), positions(ls).back()));
    }
    // An arrow points where its head is, whichever way it was drawn (and in however many strokes).
    const HumanDrawing a = drawing_at(model().vocabulary, arrow, turn, rng.uniform(0.5, 1.0), rng);
    const ShapeResult ar = correct(model(), a.joined());
    expect_sane(ar, model());
    EXPECT_FALSE(ar.closed);
    if (ar.shape == "arrow") {
      ++arrows_right;
      EXPECT_NEAR(angle_gap(ar.angle_deg, turn), 0, 10) << "arrow at " << turn;
    }
  }
  std::printf("[ turns    ] %s lines %d/%d, arrows %d/%d\n", GetParam(), lines_right, n, arrows_right, n);
  EXPECT_GE(lines_right, n - 1);   // measured: 8/8
  EXPECT_GE(arrows_right, n - 2);  // measured: 7/8
}

TEST_P(ShippedModel, ANearlyHorizontalLineSnapsExactlyHorizontal) {
  SKIP_UNLESS_KNOWN(line, "line");
  Rng rng(5);
  for (double turn : {5.0, -4.0, 185.0}) {
    const HumanDrawing h = drawing_at(model().vocabulary, line, turn, 0.3, rng);  // the hand's tilt up to 2.4 degrees
    const Stroke s = h.joined();
    const ShapeResult r = correct(model(), s);
    expect_sane(r, model());
    ASSERT_EQ(r.shape, "line") << turn;
    EXPECT_NEAR(angle_gap(r.angle_deg, 0, 180), 0, 1e-9) << turn << ": " << r.angle_deg;
    ASSERT_EQ(r.points.size(), 2u);
    if (r.angle_deg == 0) {
      EXPECT_EQ(r.points[0].y, r.points[1].y) << turn;  // exactly
    } else {  // drawn right to left: turned by pi, whose sine is 1e-16, not 0
      EXPECT_NEAR(r.points[0].y, r.points[1].y, 1e-12 * extent(r.points)) << turn;
    }
    EXPECT_GT(r.confidence, 0.5);
  }
  // A straight stroke at 5 degrees, from left to right.
  const ShapeResult r = correct(model(), straight({100, 300}, {100 + 200 * std::cos(5 * kPi / 180), 300 - 200 * std::sin(5 * kPi / 180)}));
  ASSERT_EQ(r.shape, "line");
  EXPECT_EQ(r.angle_deg, 0);
  EXPECT_EQ(r.points[0].y, r.points[1].y);
  EXPECT_NEAR(r.points[0].y, 300 - 100 * std::sin(5 * kPi / 180), 1e-6);  // through the middle of the stroke
}

// A star looks the same a fifth of a round on, so one drawn 3 degrees off upright may be framed
// at 75 or -69: it snaps onto the turn that looks upright (or point down, 36 on) all the same,
// and one drawn 20 degrees off does not.
TEST_P(ShippedModel, AStarDrawnNearlyUprightOrPointDownSnapsAtWhateverTurnItIsFramed) {
  SKIP_UNLESS_KNOWN(star, "star");
  Rng rng(72);
  for (double turn : {3.0, 75.0, -69.0, 40.0, 141.0}) {
    const HumanDrawing h = drawing_at(model().vocabulary, star, turn, 0.3, rng);
    const ShapeResult r = correct(model(), h.joined());
    expect_sane(r, model());
    ASSERT_EQ(r.shape, "star") << turn;
    EXPECT_NEAR(angle_gap(r.angle_deg, 0, 36), 0, 1e-9) << turn << ": " << r.angle_deg;
  }
  const ShapeResult r = correct(model(), drawing_at(model().vocabulary, star, 20, 0.3, rng).joined());
  ASSERT_EQ(r.shape, "star");
  EXPECT_GT(std::fabs(angle_gap(r.angle_deg, 0, 36)), 5) << r.angle_deg;
}

// So does a hexagon, every 60 degrees: drawn a few degrees off a side level (0, 60) or upright
// (30, 90), it snaps so, wherever it is framed.
TEST_P(ShippedModel, AHexagonDrawnNearlyLevelSnapsAtWhateverTurnItIsFramed) {
  SKIP_UNLESS_KNOWN(hexagon, "hexagon");
  Rng rng(60);
  for (double turn : {4.0, 63.0, -57.0, 33.0, 86.0}) {
    const ShapeResult r = correct(model(), drawing_at(model().vocabulary, hexagon, turn, 0.3, rng).joined());
    expect_sane(r, model());
    ASSERT_EQ(r.shape, "hexagon") << turn;
    EXPECT_NEAR(angle_gap(r.angle_deg, 0, 30), 0, 1e-9) << turn << ": " << r.angle_deg;
  }
}

TEST_P(ShippedModel, ALineAt40DegreesSnapsTo45) {
  SKIP_UNLESS_KNOWN(line, "line");
  Rng rng(40);
  for (double turn : {40.0, 220.0, 50.0}) {
    const HumanDrawing h = drawing_at(model().vocabulary, line, turn, 0.3, rng);
    const ShapeResult r = correct(model(), h.joined());
    expect_sane(r, model());
    ASSERT_EQ(r.shape, "line") << turn;
    EXPECT_NEAR(angle_gap(r.angle_deg, 45, 180), 0, 1e-9) << turn << ": " << r.angle_deg;
    // The result runs at 45 degrees on the screen.
    const Point2 a = r.points.front(), b = r.points.back();
    EXPECT_NEAR(std::fabs(b.x - a.x), std::fabs(b.y - a.y), 1e-9 * extent(r.points));
  }
  // 20 degrees is left alone.
  const ShapeResult r = correct(model(), straight({0, 0}, {200 * std::cos(20 * kPi / 180), -200 * std::sin(20 * kPi / 180)}));
  ASSERT_EQ(r.shape, "line");
  EXPECT_NEAR(r.angle_deg, 20, 1);
}

// Things to leave as drawn, made procedurally here (they are no shape of any vocabulary).
Stroke spiral(double turns, double inner_radius) {
  Stroke s;
  for (int i = 0; i <= 200; ++i) {
    const double a = turns * 2 * kPi * i / 200, r = inner_radius + (70 - inner_radius) * i / 200.0;
    s.push_back({300 + r * std::cos(a), 300 + r * std::sin(a), 8.0 * i});
  }
  return s;
}
// Teeth `width` wide and `height` high, in a row.
Stroke zigzag(int teeth, double width, double height) {
  Stroke s;
  for (int i = 0; i <= 2 * teeth; ++i) s.push_back({i * width / 2, i % 2 ? 0.0 : height, 20.0 * i});
  return s;
}
// Handwriting, roughly: a sum of sines along x, loops and all (x runs back a little);
// `advance`: how far the pen moves right per radian (40: a long stretched word).
Stroke scribble(double advance, double phase) {
  Stroke s;
  for (int i = 0; i <= 240; ++i) {
    const double t = i / 240.0 * 6 * kPi;
    s.push_back({advance * t + 25 * std::sin(2.3 * t + phase), 40 * std::sin(1.7 * t + phase) + 18 * std::sin(4.1 * t),
                 5.0 * i});
  }
  return s;
}

// A figure eight (or the digit) in one stroke: the upper loop one way round, the lower one the
// other, each `wide` wide and `high` high, meeting at the waist.
Stroke figure_eight(double wide, double high) {
  Stroke s;
  for (int i = 0; i <= 240; ++i) {
    const bool upper = i <= 120;
    const double a = (upper ? i : 240 - i) / 120.0 * 2 * kPi, side = upper ? 1 : -1;
    // from the waist (200, 200): round the upper loop clockwise, then the lower one anticlockwise
    const double cy = 200 - side * high / 2;
    s.push_back({200 + side * wide / 2 * std::sin(a), cy + side * high / 2 * std::cos(a), 6.0 * i});
  }
  return s;
}

void expect_left_alone(const char* model_name, const Model& m, const std::vector<std::pair<std::string, Stroke>>& things) {
  for (const auto& [what, stroke] : things) {
    const ShapeResult r = correct(m, stroke);
    expect_sane(r, m);
    std::printf("[ alone    ] %s %-26s -> %-8s confidence %.3f\n", model_name, what.c_str(), r.shape.c_str(), r.confidence);
    EXPECT_LT(r.confidence, 0.5) << what << " named " << r.shape;
  }
}

// Measured (both models): spirals 0.05 and below, zigzags 0.06, scribbles 0.05 and below; a
// square 0.99.
TEST_P(ShippedModel, LeavesSpiralsZigzagsAndScribblesAlone) {
  const Model& m = model();
  expect_left_alone(GetParam(), m, {{"spiral of 1.25 turns", spiral(1.25, 10)}, {"spiral of 1.5 turns", spiral(1.5, 10)},
                        {"spiral of 1.5 turns, wide", spiral(1.5, 30)}, {"zigzag of 3 teeth", zigzag(3, 100, 60)},
                        {"zigzag of 6 tall teeth", zigzag(6, 40, 80)}, {"scribble", scribble(20, 0)},
                        {"another scribble", scribble(12, 1.3)}, {"a third scribble", scribble(8, 0.4)}});
  // ... while a shape gets a high one.
  Rng rng(5);
  EXPECT_GT(correct(m, human_like_drawing(m.vocabulary, 1, rng).joined()).confidence, 0.5);
}

// A T, drawn as a bar and then a stem (both ways round, upright and on its side), is a letter:
// joined, it fitted an arrow whose barbs stand square to the shaft (arrow 0.91 before the bent
// head had to keep the outline's shape, OpenFit::turn_from_outline_deg). An arrow drawn as a
// shaft and a head of one stroke, the same size, stays an arrow.
TEST_P(ShippedModel, ATDrawnAsBarAndStemIsNoArrow) {
  const Model& m = model();
  for (const double turn : {0.0, 90.0, 180.0}) {
    const double c = std::cos(turn * kPi / 180), s = std::sin(turn * kPi / 180);
    auto at = [&](double x, double y) { return Point2{300 + c * x - s * y, 300 + s * x + c * y}; };
    for (const bool stem_first : {false, true}) {
      const Stroke bar = straight(at(-60, -70), at(60, -70)), stem = straight(at(0, -70), at(0, 70));
      const ShapeResult r = correct_group(m, stem_first ? std::vector<Stroke>{stem, bar} : std::vector<Stroke>{bar, stem});
      expect_sane(r, m);
      EXPECT_LT(r.confidence, 0.5) << "a T turned " << turn << (stem_first ? ", stem first," : ",") << " named " << r.shape;
    }
    Stroke head = straight(at(-40, 40), at(0, 70), 12);
    const Stroke barb = straight(at(0, 70), at(40, 40), 12);
    for (std::size_t k = 1; k < barb.size(); ++k) head.push_back({barb[k].x, barb[k].y, head.back().t + 10});
    const ShapeResult arrow = correct_group(m, {straight(at(0, -70), at(0, 70)), head});
    EXPECT_EQ(arrow.shape, "arrow") << "turned " << turn;
    EXPECT_GT(arrow.confidence, 0.5) << "turned " << turn;
  }
}

// An arrow drawn as a shaft and then each barb from the tip outwards, a hand's wobble on every
// point (a pixel), is an arrow at any turn, its head small or wide. Joined by plain pen-up
// distance, the wide head (barbs 0.9 of the shaft's half apart at their ends, 0.96 long) went
// from the first barb's end across to the second's and closed into a triangle: confidence
// 0.19-0.39 (join_strokes: a jump back to a junction counts half along ink).
TEST_P(ShippedModel, AnArrowDrawnAsAShaftAndTwoBarbsFromTheTipIsAnArrow) {
  const Model& m = model();
  for (const double barb_x : {0.55, 0.15})  // the vocabulary's two heads (the tip at x = 1)
    for (const double turn : {0.0, 30.0, 135.0, 250.0}) {
      const double c = std::cos(turn * kPi / 180), s = std::sin(turn * kPi / 180), half = barb_x > 0.5 ? 0.25 : 0.45;
      int k = 0;
      auto at = [&](double x, double y) {
        const double wobble = ((k++ * 7919) % 11 - 5) * 0.2;  // -1..1 px, no pattern along the stroke
        return Point2{300 + 100 * (c * x - s * y) + wobble, 300 + 100 * (s * x + c * y) - wobble};
      };
      auto wobbly = [&](double x0, double y0, double x1, double y1) {
        Stroke st;
        for (int i = 0; i <= 30; ++i) {
          const Point2 p = at(x0 + (x1 - x0) * i / 30, y0 + (y1 - y0) * i / 30);
          st.push_back({p.x, p.y, 10.0 * i});
        }
        return st;
      };
      const ShapeResult r =
          correct_group(m, {wobbly(-1, 0, 1, 0), wobbly(1, 0, barb_x, half), wobbly(1, 0, barb_x, -half)});
      expect_sane(r, m);
      EXPECT_EQ(r.shape, "arrow") << "head at " << barb_x << ", turned " << turn;
      EXPECT_GT(r.confidence, 0.5) << "head at " << barb_x << ", turned " << turn;
    }
}

// A convex shape's result must not cut across a deep dent of the stroke: a figure eight's
// loop (its waist 39-44% of its width deep) was a confident circle or square, 0.75-0.78 (both
// models).
// A circle, a square and a triangle drawn with a shaky hand: densely sampled (150 points) and
// every point off by 2% of the drawing's size. Before the stroke was denoised (geometry.hpp) the
// jitter grew the box that frames it and spread its turning from the corners to every step:
// such real rectangles were named rightly 13% of the time, triangles 18% (read as circles and
// stars); these generated ones 5-9 of 12 each.
// Of 12 human-like drawings of `name` (roughness 0.5) at `points` points each, every point off
// by 2% of the drawing's size: how many are named rightly and confidently.
int named_when_shaky(const Model& m, const char* name, int points, Rng& rng) {
  const int shape = m.vocabulary.find(name);
  EXPECT_GE(shape, 0) << name;
  if (shape < 0) return 0;
  int named = 0;
  for (int k = 0; k < 12; ++k) {
    HumanStrokeOptions o;
    o.roughness = 0.5;
    const Polyline drawn = resample_open(positions(human_like_drawing(m.vocabulary, shape, rng, o).joined()), points);
    const double size = extent(drawn);
    Stroke shaky;
    for (const Point2& p : drawn) shaky.push_back({p.x + rng.normal(0, 0.02 * size), p.y + rng.normal(0, 0.02 * size), NAN});
    const ShapeResult r = correct(m, shaky);
    expect_sane(r, m);
    named += r.shape == name && r.confidence >= 0.5;
  }
  return named;
}

TEST_P(ShippedModel, NamesShapesDrawnWithAShakyHand) {
  Rng rng(21);
  for (const char* name : {"circle", "square", "triangle"}) {
    const int named = named_when_shaky(model(), name, 150, rng);
    std::printf("[ shaky    ] %s %-8s named rightly %d of 12\n", GetParam(), name, named);
    EXPECT_GE(named, 11) << name;
  }
}

// The same shaky hand on strokes sampled as sparsely as Quick, Draw!'s (50 points): the noise
// is then a fraction of denoise's 128 steps that a step's smoothing left in (the stroke not 1.1
// times as long as it, so untouched): a line's wiggles read as too much ink for one (real lines
// under 2% jitter named rightly 65%), a square's as corners spread round a circle (63%). The
// smoothing now as wide as the noise (point_noise), within the point spacing: real lines 86%,
// squares 93%; these generated lines 6 of 12 before, 12 now (squares 10 -> 11).
TEST_P(ShippedModel, NamesSparselySampledShapesDrawnWithAShakyHand) {
  Rng rng(23);
  for (const char* name : {"square", "line"}) {
    const int named = named_when_shaky(model(), name, 50, rng);
    std::printf("[ sparse   ] %s %-8s named rightly %d of 12\n", GetParam(), name, named);
    EXPECT_GE(named, 10) << name;
  }
}

// A hand that shakes (a tremor, the wobble correlated over about 5 points: perturbations.hpp)
// by 2% of the drawing's size, on strokes of 150 points. Its wobble, as long as a 48th of the
// outline, turned every step of the corner share (geometry.hpp) and took the corners' share:
// squares and hexagons read as circles (the real drawings under a tremor of 2%, realeval
// --perturb seeds 1-3: 83.0-83.3% named rightly, now 84.3-85.0%). Here squares 13 and
// hexagons 7 of 16 before, 15 and 10 now.
TEST_P(ShippedModel, NamesPolygonsDrawnWithATremor) {
  Rng rng(29);
  for (const auto& [name, least] : {std::pair<const char*, int>{"square", 14}, {"hexagon", 9}}) {
    const int shape = model().vocabulary.find(name);
    ASSERT_GE(shape, 0) << name;
    int named = 0;
    for (int k = 0; k < 16; ++k) {
      HumanStrokeOptions o;
      o.roughness = 0.5;
      Stroke drawn;
      for (const Point2& p : resample_open(positions(human_like_drawing(model().vocabulary, shape, rng, o).joined()), 150))
        drawn.push_back({p.x, p.y, NAN});
      const ShapeResult r = correct(model(), cli::with_tremor({drawn}, 0.02, rng)[0]);
      expect_sane(r, model());
      named += r.shape == name && r.confidence >= 0.5;
    }
    std::printf("[ tremor   ] %s %-8s named rightly %d of 16\n", GetParam(), name, named);
    EXPECT_GE(named, least) << name;
  }
}

// A shape drawn on round past its start, over what it drew (a third and three fifths of the
// way round again, the second pass 3% out: a hand that cannot see its ink, a circle gone over),
// is the shape: trim_overshoot cuts the retrace. Before, 1.3 and 1.6 times round was no closed
// stroke and left as drawn (2 times round closes on itself and was the shape).
TEST_P(ShippedModel, NamesShapesDrawnOnRoundOverTheirStart) {
  Rng rng(31);
  for (const char* name : {"circle", "square", "triangle", "hexagon"}) {
    const int shape = model().vocabulary.find(name);
    ASSERT_GE(shape, 0) << name;
    int named = 0, tried = 0;
    for (const double again : {0.3, 0.6})
      for (int k = 0; k < 6; ++k, ++tried) {
        HumanStrokeOptions o;
        o.roughness = 0.5;
        const Polyline once = resample_open(positions(human_like_drawing(model().vocabulary, shape, rng, o).joined()), 150);
        Point2 c{0, 0};
        for (const Point2& p : once) c.x += p.x / once.size(), c.y += p.y / once.size();
        Polyline drawn = once;
        for (int i = 1; i <= static_cast<int>(again * 150); ++i)
          drawn.push_back({c.x + 1.03 * (once[i].x - c.x), c.y + 1.03 * (once[i].y - c.y)});
        Stroke s;
        for (const Point2& p : drawn) s.push_back({p.x, p.y, NAN});
        const ShapeResult r = correct(model(), s);
        expect_sane(r, model());
        named += r.shape == name && r.confidence >= 0.5;
      }
    std::printf("[ retraced ] %s %-8s named rightly %d of %d\n", GetParam(), name, named, tried);
    EXPECT_GE(named, tried - 2) << name;
  }
}

// A human-like drawing (core/shapes.hpp) of a polygon with the side its pen started on never
// drawn: the stroke from its point nearest the first corner of the clean truth it passes to
// its point nearest the last (the truth's corners: where it turns 15 degrees or more, the
// sharpest of any 7 neighbours).
Stroke with_first_side_undrawn(const HumanDrawing& d) {
  const Stroke s = d.joined();
  const Polyline& t = d.truth;
  const std::size_t n = t.size() - 1;  // (the last point repeats the first)
  std::vector<double> turn(n);
  for (std::size_t i = 0; i < n; ++i) turn[i] = turn_deg(t[(i + n - 1) % n], t[i], t[(i + 1) % n]);
  std::size_t first = s.size(), last = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool sharpest = turn[i] >= 15;
    for (std::size_t k = 1; k <= 3 && sharpest; ++k) sharpest = turn[i] > turn[(i + n - k) % n] && turn[i] >= turn[(i + k) % n];
    if (!sharpest) continue;
    std::size_t nearest = 0;
    for (std::size_t j = 1; j < s.size(); ++j)
      if (distance({s[j].x, s[j].y}, t[i]) < distance({s[nearest].x, s[nearest].y}, t[i])) nearest = j;
    first = std::min(first, nearest), last = std::max(last, nearest);
  }
  return Stroke(s.begin() + static_cast<long>(first), s.begin() + static_cast<long>(last) + 1);
}

// A hexagon drawn with every side but one closes by the side never drawn (missing_side.hpp):
// half-drawn real Quick, Draw! hexagons, their gap 0.5-0.6 of their size, were hexagons at
// confidence 0.03-0.38 or diamonds (4 of these 18 named rightly before). A square drawn so is
// a bracket by its geometry (three sides), and a circle with a quarter undrawn a C: both stay
// as drawn. (A C open by a sixth, its gap 0.38 of its size, is a circle at 0.94, as before:
// within the gap every closed shape is allowed, 0.35.)
TEST_P(ShippedModel, AHexagonDrawnWithOneSideUndrawnIsAHexagonAtAnyTurn) {
  const Model& m = model();
  SKIP_UNLESS_KNOWN(hexagon, "hexagon");
  SKIP_UNLESS_KNOWN(square, "square");
  SKIP_UNLESS_KNOWN(circle, "circle");
  Rng rng(33);
  int named = 0, tried = 0;
  for (const double deg : {0.0, 30.0, 75.0, 140.0, 210.0, 300.0})
    for (int k = 0; k < 3; ++k) {
      HumanStrokeOptions o;
      o.turn_probability = -1, o.turn_deg = deg;
      const ShapeResult r = correct(m, with_first_side_undrawn(human_like_drawing(m.vocabulary, hexagon, rng, o)));
      expect_sane(r, m);
      named += r.shape == "hexagon" && r.confidence >= 0.5, ++tried;
    }
  std::printf("[ 5 sides  ] %s hexagons named rightly %d of %d\n", GetParam(), named, tried);
  // (14 of 18; the four others' rounded corners hold under half their turning, as a sloppy
  // circle's may: missing_side.cpp, kMinAtCorners)
  EXPECT_GE(named, tried - 6);
  std::vector<std::pair<std::string, Stroke>> alone;
  for (const double deg : {0.0, 30.0, 120.0}) {
    HumanStrokeOptions o;
    o.turn_probability = -1, o.turn_deg = deg;
    alone.push_back({"square, a side undrawn, at " + std::to_string(static_cast<int>(deg)),
                     with_first_side_undrawn(human_like_drawing(m.vocabulary, square, rng, o))});
    const Stroke round = human_like_drawing(m.vocabulary, circle, rng, o).joined();
    alone.push_back({"circle, a quarter undrawn (a C)", Stroke(round.begin() + static_cast<long>(round.size() / 8),
                                                               round.end() - static_cast<long>(round.size() / 8))});
  }
  alone.push_back({"bracket", as_stroke({{140, 100}, {100, 100}, {100, 260}, {140, 260}})});
  expect_left_alone(GetParam(), m, alone);
}

TEST_P(ShippedModel, AFigureEightIsNoCircle) {
  expect_left_alone(GetParam(), model(), {{"figure eight", figure_eight(80, 100)},
                                         {"wide figure eight", figure_eight(130, 80)},
                                         {"tall figure eight", figure_eight(70, 120)}});
}

// A letter P drawn from the foot of its stem, upright and turned: cut off as overshoot, the stem
// below the bowl left a closed bowl, a heart (0.92), a triangle (0.89) or a diamond (0.93) for
// half of six such P's (trim_overshoot: kMaxTailReach).
TEST_P(ShippedModel, APDrawnFromTheFootOfItsStemIsNoShape) {
  std::vector<std::pair<std::string, Stroke>> ps;
  for (const double turn : {0.0, 8.0, -8.0, 90.0}) {
    const double c = std::cos(turn * kPi / 180), s = std::sin(turn * kPi / 180);
    Stroke p;
    auto add = [&](double x, double y) {  // y up, 100 px to the unit, turned about (300, 300)
      p.push_back({300 + 100 * (c * x - s * y), 300 - 100 * (s * x + c * y), 8.0 * p.size()});
    };
    for (int i = 0; i <= 40; ++i) add(-0.6, -1 + 2.0 * i / 40);
    for (int i = 1; i <= 40; ++i) add(-0.6 + 0.9 * std::sin(kPi * i / 40), 0.5 + 0.5 * std::cos(kPi * i / 40));
    ps.push_back({"P turned " + std::to_string(static_cast<int>(turn)), p});
  }
  expect_left_alone(GetParam(), model(), ps);
}

// A D drawn in one stroke (its stem, then its bowl round to the stem's foot, or the other way)
// is a closed loop the circle fits within the confidence's allowance once the hand shakes a
// little (0.8 px here), but its stem is a straight side longer than any of a circle's
// (shape_ops.cpp, kMaxExtraStraight): it was a circle at 0.83-0.86. (Drawn without a shake it
// is a square at 0.8, left: its bowl's arcs, stretched to the box, are as straight and as near
// a square's corners as a sloppy square's sides are.) A circle with a flat side is a circle.
TEST_P(ShippedModel, ADIsNoCircleButACircleWithAFlatSideIs) {
  Rng rng(7);
  for (const double turn : {0.0, 5.0, -90.0, 30.0})
    for (const bool from_top : {true, false}) {
      const double c = std::cos(turn * kPi / 180), s = std::sin(turn * kPi / 180);
      Polyline d;
      for (int i = 0; i <= 40; ++i) d.push_back({-0.5, 1 - 2.0 * i / 40});                                        // the stem, down
      for (int i = 1; i <= 60; ++i) d.push_back({-0.5 + 1.2 * std::sin(kPi * i / 60), -std::cos(kPi * i / 60)});  // the bowl, up
      if (!from_top) std::reverse(d.begin(), d.end());
      Stroke stroke;  // y up, 100 px to the unit, turned about (300, 300), shaken
      for (const Point2& q : d)
        stroke.push_back({300 + 100 * (c * q.x - s * q.y) + rng.normal(0, 0.8), 300 - 100 * (s * q.x + c * q.y) + rng.normal(0, 0.8),
                          8.0 * stroke.size()});
      const ShapeResult r = correct(model(), stroke);
      expect_sane(r, model());
      std::printf("[ D        ] %s turned %g %s -> %s %.3f\n", GetParam(), turn, from_top ? "from the top" : "from the foot",
                  r.shape.c_str(), r.confidence);
      EXPECT_FALSE(r.shape == "circle" && r.confidence >= 0.5) << "turned " << turn << (from_top ? " from the top" : " from the foot");
    }
  // Flattened along a sixth of its loop (a chord at 0.87 of its radius), a circle is a circle.
  Stroke flat;
  for (int i = 0; i <= 90; ++i) {
    const double a = 2 * kPi * i / 90;
    flat.push_back({300 + 100 * std::max(std::cos(a), -0.87), 300 - 100 * std::sin(a), 8.0 * i});
  }
  const ShapeResult r = correct(model(), flat);
  EXPECT_EQ(r.shape, "circle");
  EXPECT_GE(r.confidence, 0.5);
}

// A zigzag of steep teeth hugs a line's envelope, but draws far more ink than a line: it is
// never straightened into one (it was a line, 0.74, before the mark's ink was weighed: a
// stroke more than 1.3 times its bent path's length is no open mark of it, shape_ops.cpp).
// A line drawn with a hook at its end is still a line.
TEST_P(ShippedModel, NeverStraightensAZigzagOfSteepTeethIntoALine) {
  const ShapeResult r = correct(model(), zigzag(6, 60, 40));
  EXPECT_FALSE(r.shape == "line" && r.confidence >= 0.5) << r.shape << " " << r.confidence;
  Stroke hooked = straight({100, 200}, {400, 200});
  for (int i = 1; i <= 6; ++i) hooked.push_back({400 - 3.0 * i, 200 + 4.0 * i, NAN});
  const ShapeResult line = correct(model(), hooked);
  EXPECT_EQ(line.shape, "line");
  EXPECT_GE(line.confidence, 0.5);
}

// How many drawings of a glyph (y up, at each of `turns`, either way round) come out as
// `shape` with confidence (as any shape when it is empty), each result sane.
int confident_results(const Model& model, const Polyline& glyph, std::initializer_list<double> turns, const std::string& shape = "") {
  int confident = 0;
  for (const double turn : turns)
    for (const bool reversed_way : {false, true}) {
      Polyline p = glyph;
      if (reversed_way) std::reverse(p.begin(), p.end());
      const ShapeResult r = correct(model, as_stroke(on_screen(p, turn)));
      expect_sane(r, model);
      confident += r.confidence >= kConfident && (shape.empty() || r.shape == shape);
    }
  return confident;
}

// A B written in one stroke (its stem, then both bowls, the waist back at the stem) and an @
// (the a, then the ring round it) are no square and no circle: framed by angle round their
// centre, their notch was stepped over (a B was a square 6 of 6 times, an @ a circle); the
// stroke's own points dent 0.21-0.29 of the frame.
TEST_P(ShippedModel, NeverSquaresABOrCirclesAnAtSign) {
  auto arc = [](Polyline& p, double cx, double cy, double rx, double ry, double from_deg, double to_deg) {
    for (int i = 0; i <= 40; ++i) {
      const double a = (from_deg + (to_deg - from_deg) * i / 40) * testing_support::kPi / 180;
      p.push_back({cx + rx * std::cos(a), cy + ry * std::sin(a)});
    }
  };
  Polyline b, at;
  for (int i = 0; i <= 20; ++i) b.push_back({-0.6, -1 + i / 10.0});
  arc(b, -0.6, 0.5, 0.8, 0.5, 90, -90);
  arc(b, -0.6, -0.5, 0.9, 0.5, 90, -90);
  arc(at, 0, 0, 0.4, 0.4, 0, 360);
  for (int i = 1; i <= 6; ++i) at.push_back({0.4, -0.05 * i});
  arc(at, 0, 0, 0.9, 0.9, -20, 300);
  const int changed = confident_results(model(), b, {0.0, 8.0, -8.0}) + confident_results(model(), at, {0.0, 8.0, -8.0});
  EXPECT_EQ(changed, 0) << "of 12";
}

// A D or a P with a big bowl, written in one stroke (the stem, then the bowl back to it), is no
// shape: its bowl turns round without corners where a square would have two (without the
// corner check all 18 of these were confident shapes), and its stem is a straight side longer
// than a circle's or a hexagon's allows (a P's big bowl was a circle, a D a hexagon, when
// written smaller and jittered: WrittenMarks.TheShippedModelLeaves...).
TEST_P(ShippedModel, LeavesALetterDOrPWrittenInOneStrokeAsDrawn) {
  auto stem_and_bowl = [](double cy, double rx, double ry, bool from_top) {
    Polyline p;
    for (int i = 0; i <= 20; ++i) p.push_back({-0.6, from_top ? 1 - i / 10.0 : -1 + i / 10.0});
    for (int i = 1; i <= 40; ++i) {
      const double a = testing_support::kPi * (from_top ? -0.5 + i / 40.0 : 0.5 - i / 40.0);
      p.push_back({-0.6 + rx * std::cos(a), cy + ry * std::sin(a)});
    }
    return p;
  };
  // (A D from the top or the bottom; a P from the bottom: from the top its pen goes back up
  // the stem before the bowl.)
  int shapes = 0, n = 0;
  for (const auto& [cy, rx, ry, from_top] :
       {std::tuple{0.0, 1.2, 1.0, false}, std::tuple{0.0, 1.2, 1.0, true}, std::tuple{0.3, 0.9, 0.7, false}}) {
    shapes += confident_results(model(), stem_and_bowl(cy, rx, ry, from_top), {0.0, 8.0, -8.0});
    n += 6;
  }
  std::printf("[ %s ] one-stroke D's and P's made shapes: %d of %d\n", GetParam(), shapes, n);
  EXPECT_EQ(shapes, 0);
}

// A block arrow (a diagram's fat arrow: a shaft 30-60% as high as its head, the head a third of
// its length), drawn in one stroke round its outline, is no shape of the vocabulary: the
// notches where the head overhangs the shaft dent its own points 0.19-0.28 of the frame (real
// one-stroke convex shapes 0.14 at most). With kMaxDrawnDent 0.2 half of these were triangles
// or diamonds.
TEST_P(ShippedModel, LeavesABlockArrowAsDrawn) {
  int shapes = 0, n = 0;
  for (const auto& [shaft, head] : {std::pair{0.3, 1.0}, {0.4, 1.0}, {0.4, 1.4}, {0.6, 1.4}}) {
    const Polyline outline = {{-1.1, -shaft / 2}, {0.4, -shaft / 2}, {0.4, -head / 2}, {1.1, 0},   {0.4, head / 2},
                              {0.4, shaft / 2},   {-1.1, shaft / 2}, {-1.1, -shaft / 2}};
    shapes += confident_results(model(), resample_open(outline, 120), {0.0, 90.0, 180.0, 35.0});
    n += 8;
  }
  std::printf("[ %s ] one-stroke block arrows made shapes: %d of %d\n", GetParam(), shapes, n);
  EXPECT_LE(shapes, 2);
}

// A curly brace drawn narrow (an eighth as wide as it is tall, as people draw it: each half
// swings out before it cuts in to the point) lies within a line's tolerance of its chord (it
// was a line, 0.51-0.74), but turns at its point: it is no line. A line drawn with a slight bow,
// or shaken (an even wobble of 1% of its length), still is one.
TEST_P(ShippedModel, NeverStraightensANarrowCurlyBraceIntoALine) {
  for (const double width : {1.2, 1.4, 1.6}) {
    Polyline corners{{10, 0}, {5, 10}, {4, 32}, {8, 46}, {0, 49}, {5, 54}, {4, 70}, {5, 88}, {10, 100}};
    for (Point2& p : corners) p.x *= width;
    const ShapeResult r = correct(model(), as_stroke(resample_open(corners, 80)));
    EXPECT_FALSE(r.shape == "line" && r.confidence >= 0.5) << width << ": " << r.shape << " " << r.confidence;
  }
  Stroke bowed, shaken;
  for (int i = 0; i <= 60; ++i) {
    const double u = i / 60.0;
    bowed.push_back({100 + 300 * u, 200 + 12 * std::sin(kPi * u), NAN});
    shaken.push_back({100 + 300 * u, 200 + 3 * std::sin(2 * kPi * 7 * u), NAN});
  }
  for (const Stroke& s : {bowed, shaken}) {
    const ShapeResult r = correct(model(), s);
    EXPECT_EQ(r.shape, "line");
    EXPECT_GE(r.confidence, 0.5);
  }
}

// A one-stroke arrow's head as many people draw it: out along one barb in a curve, then back
// in one curve that swings past the tip and on down to the other barb. Judged with the tip's
// two passes at one point, such a head was 0.05-0.06 of the length off the bent outline
// (confidence 0.44-0.52 here), and 7 of the 60 real one-stroke arrows were left as drawn.
TEST_P(ShippedModel, CorrectsAnArrowWhoseHeadCurlsPastTheTip) {
  auto curve = [](Stroke& s, Point2 a, Point2 via, Point2 b, int n) {  // a quadratic one, a excluded
    for (int i = 1; i <= n; ++i) {
      const double u = static_cast<double>(i) / n, ca = (1 - u) * (1 - u), cv = 2 * u * (1 - u), cb = u * u;
      s.push_back({ca * a.x + cv * via.x + cb * b.x, ca * a.y + cv * via.y + cb * b.y, NAN});
    }
  };
  for (const double past : {10.0, 20.0})
    for (const bool mirrored : {false, true}) {
      Stroke s = straight({100, 200}, {400, 200});
      curve(s, {400, 200}, {390, 145}, {320, 150}, 20);                 // the first barb, swung out
      curve(s, {320, 150}, {400 + 2 * past, 200}, {320, 250}, 30);      // back past the tip, the second
      for (StrokePoint& p : s) {
        p.t = NAN;  // (pieces joined: no times)
        if (mirrored) p.x = 500 - p.x;
      }
      const ShapeResult r = correct(model(), s);
      EXPECT_EQ(r.shape, "arrow") << past << (mirrored ? " mirrored" : "");
      EXPECT_GE(r.confidence, 0.5) << past << (mirrored ? " mirrored" : "");
      EXPECT_NEAR(std::remainder(r.angle_deg - (mirrored ? 180 : 0), 360.0), 0, 1) << past;
    }
}

// An arrow whose second barb runs back along the shaft to near where the pen started is a
// closed loop (its ends 0.1 of its size apart), and was corrected as a confident hexagon or
// square, through whose inside the shaft ran (real unistroke arrows: 4 of 60). A closed result
// with a stretch of outline no ink lies near is no longer confident, and the stroke is the
// open mark that bends onto it when that fits (core/shape_ops.cpp, kMaxUncoveredRun).
TEST_P(ShippedModel, AnArrowWhoseBarbRunsBackToItsStartIsNoClosedShape) {
  int arrows = 0, n = 0;
  // (A barb that ends 40 or more below the shaft's start makes a thin quadrilateral of the
  // loop, on the rule's edge: there the sanitizer build's arithmetic, not the rule, decides.)
  for (const double drop : {20.0, 25.0, 30.0})
    for (const double back : {110.0, 130.0})
      for (const bool mirrored : {false, true}) {
        Stroke s = straight({100, 200}, {400, 200});
        const Stroke up = straight({400, 200}, {330, 150}, 15), down = straight({330, 150}, {400, 200}, 15),
                     barb = straight({400, 200}, {back, 200 + drop}, 60);
        for (const Stroke* piece : {&up, &down, &barb}) s.insert(s.end(), piece->begin() + 1, piece->end());
        for (StrokePoint& p : s) {
          p.t = NAN;  // (pieces joined: no times)
          if (mirrored) p.x = 500 - p.x;
        }
        const ShapeResult r = correct(model(), s);
        ++n;
        arrows += r.shape == "arrow" && r.confidence >= 0.5;
        const int index = model().vocabulary.find(r.shape);
        if (index >= 0 && model().vocabulary.shapes[index].closed)
          EXPECT_LT(r.confidence, 0.5) << r.shape << " drop " << drop << " back to " << back << (mirrored ? " mirrored" : "");
      }
  std::printf("[ arrows   ] %s arrows drawn back to their start: %d/%d confident arrows\n", GetParam(), arrows, n);
}

// Core bugs (enable when fixed; measured confidences, both models):
//  - a spiral of two or more turns is a confident circle (0.99 for 2 turns from radius 30 to
//    70; 0.57 for 3 turns from 10): the closed frame keeps only the outermost crossing of each
//    ray (so that a gem's facets are ignored), the inner turns vanish, and neither the fit nor
//    the closure gap sees them;
//  - a zigzag of low, close teeth is a confident line (0.98 for teeth 30 wide and 10 high); one
//    of teeth 40 high (slopes of 53 degrees) an arrow (0.73), as is a long stretched scribble
//    (0.58, 0.55): an open mark's fit is measured on its upper and lower envelopes, which a
//    zigzag's teeth hug.
TEST_P(ShippedModel, DISABLED_LeavesSpiralsOfSeveralTurnsAndLowZigzagsAlone) {
  expect_left_alone(GetParam(), model(), {{"spiral of 2 turns", spiral(2, 30)}, {"spiral of 3 turns", spiral(3, 10)},
                              {"zigzag of low teeth", zigzag(6, 60, 10)}, {"zigzag of 53 degrees", zigzag(6, 60, 40)},
                              {"stretched scribble", scribble(40, 0)}, {"another stretched one", scribble(40, 1.3)}});
}

// A heart as many people draw one, in a style the stroke generator does not make: two round
// lobes (circles of radius 1 whose centres are `c` either side of the middle, so that they meet
// 1 - sqrt(1 - c^2) below their tops: the notch) and straight sides down to the point (y up,
// from the notch clockwise).
Polyline round_lobed_heart(double c, double depth = 2.6) {  // depth: the point, below the lobes' centres
  // The right lobe from the notch over its top to where the line to the point leaves it.
  const double from = std::atan2(std::sqrt(1 - c * c), -c);
  double to = std::atan2(-depth, -c) + std::acos(1 / std::hypot(c, depth));
  if (to > from) to -= 2 * M_PI;
  Polyline half;
  for (int i = 0; i <= 40; ++i) {
    const double a = from + (to - from) * i / 40;
    half.push_back({c + std::cos(a), std::sin(a)});
  }
  const Point2 leave = half.back();
  for (int i = 1; i <= 20; ++i) half.push_back({leave.x * (1 - i / 20.0), leave.y + (-depth - leave.y) * i / 20.0});
  Polyline heart = half;
  for (int i = static_cast<int>(half.size()) - 2; i >= 0; --i) heart.push_back({-half[i].x, half[i].y});
  return heart;
}

// Hearts with a notch of 8% and 11% of their height, upright and tilted, from the notch and from
// the point, either way round: hearts, not gems. Measured: 15 of 16; 11 with the dent asked of a
// heart as deep as its clean curve's (0.24) less the slack (kDentEnough, pose.cpp). A notch of
// 5.5% (lobes 0.6 apart) is still a gem upright.
TEST_P(ShippedModel, CorrectsAHeartWithRoundLobesAndAShallowNotchAsAHeart) {
  SKIP_UNLESS_KNOWN(heart, "heart");
  int hearts = 0, n = 0;
  for (const double c : {0.7, 0.8})
    for (const double turn : {0.0, 20.0})
      for (const bool from_point : {false, true})
        for (const bool reversed_way : {false, true}) {
          Polyline p = round_lobed_heart(c);
          if (from_point) std::rotate(p.begin(), p.begin() + 60, p.end() - 1), p.back() = p.front();
          if (reversed_way) std::reverse(p.begin(), p.end());
          const ShapeResult r = correct(model(), as_stroke(on_screen(p, turn)));
          expect_sane(r, model());
          hearts += r.shape == "heart" && r.confidence > 0.5;
          ++n;
          if (r.shape != "heart")
            std::printf("  lobes %.1f apart, turned %.0f%s%s: %s\n", c, turn, from_point ? ", from the point" : "",
                        reversed_way ? ", anticlockwise" : "", r.shape.c_str());
        }
  std::printf("[ %s ] round-lobed hearts corrected as hearts: %d of %d\n", GetParam(), hearts, n);
  EXPECT_GE(hearts, n - 2);
}

// Fat hearts (round lobes touching at the notch, the point only 1.4-2 lobe radii below their
// centres) dent at the notch about 0.2-0.4 of their box in a circle's frame, where no drawn
// circle dents more than 0.16: they are never made a circle (kMaxRoundDent, shape_ops.cpp).
// They may be left as drawn: the heart's outline is the classic curve, which fits them less
// well than a circle. With the polygons' limit (0.3: gems drawn with facets dent 0.27) 4 of
// these 36 were confident circles.
TEST_P(ShippedModel, NeverRoundsAFatHeartIntoACircle) {
  SKIP_UNLESS_KNOWN(heart, "heart");
  int circles = 0, n = 0;
  for (const double depth : {1.4, 1.7, 2.0})
    for (const bool from_point : {false, true}) {
      Polyline p = round_lobed_heart(1.0, depth);
      if (from_point) std::rotate(p.begin(), p.begin() + 60, p.end() - 1), p.back() = p.front();
      circles += confident_results(model(), p, {0.0, 20.0, -20.0}, "circle");
      n += 6;
    }
  std::printf("[ %s ] fat hearts made circles: %d of %d\n", GetParam(), circles, n);
  EXPECT_EQ(circles, 0);
}

// A triangle drawn with one side a round bulge and a hook where the pen stopped (the outline
// of a Quick, Draw! triangle, simplified): the bulge is a lobe, but nothing dents where a
// heart's notch would be. Before kNotchDrawn (pose.cpp) it was a heart at 21 of these 24
// turns; now a triangle 14 times, never a heart.
TEST_P(ShippedModel, ATriangleWithARoundSideIsNoHeartAtAnyTurn) {
  SKIP_UNLESS_KNOWN(heart, "heart");
  const Polyline drawn = {{899, 111}, {555, 557}, {994, 563}, {1087, 532}, {1163, 483}, {1209, 423}, {1229, 361},
                          {1221, 319}, {1185, 273}, {1128, 229}, {1039, 182}, {955, 152}, {868, 130}, {893, 114}};
  Polyline up;  // (y up, about the origin, as on_screen wants it)
  for (const Point2& q : drawn) up.push_back({(q.x - 890) / 340, -(q.y - 340) / 340});
  const Polyline stroke = resample_open(up, 120);
  int hearts = 0, triangles = 0;
  for (double turn = 0; turn < 360; turn += 15) {
    const ShapeResult r = correct(model(), as_stroke(on_screen(stroke, turn)));
    expect_sane(r, model());
    hearts += r.shape == "heart" && r.confidence >= 0.5;
    triangles += r.shape == "triangle" && r.confidence >= 0.5;
  }
  std::printf("[ %s ] a triangle with a round side, 24 turns: %d triangles, %d hearts\n", GetParam(), triangles, hearts);
  EXPECT_EQ(hearts, 0);
  EXPECT_GE(triangles, 10);
}

// Two V's, the second drawn the same way round as the first: joined into one rhombus.
std::vector<Stroke> two_vs(double width, double height) {
  Stroke v1, v2;
  for (int i = 0; i <= 20; ++i) {
    const double a = i / 20.0, x = a * width, dy = (a < 0.5 ? a : 1 - a) * height;
    v1.push_back({x, height / 2 - dy, NAN});
    v2.push_back({x, height / 2 + dy, NAN});
  }
  return {v1, v2};
}

TEST_P(ShippedModel, CorrectsADiamondDrawnAsTwoVsAsOneDiamond) {
  for (const auto& [w, h] : {std::pair{100.0, 140.0}, std::pair{80.0, 130.0}, std::pair{140.0, 100.0}}) {
    const ShapeResult r = correct_group(model(), two_vs(w, h));
    expect_sane(r, model());
    EXPECT_EQ(r.shape, "diamond") << w << " x " << h;
    EXPECT_EQ(r.angle_deg, 0);
    EXPECT_GT(r.confidence, 0.5);
  }
}

// The old test's two V's, 100 x 100: a right-angled rhombus drawn upright. Its diagonals are
// equal, so it is a square turned 45 degrees (README, "Square or diamond?"; before the diamond's
// max_aspect, an upright diamond: the same outline, another name); 100 x 125 is a diamond.
// (With the core of 4433cf8 choose() let the network's agreement with its templates outweigh
// the turn prior; the pose search alone decides since f7f4807.)
TEST_P(ShippedModel, CorrectsASquareRhombusDrawnAsTwoVsAsASquareTurned45Degrees) {
  const ShapeResult r = correct_group(model(), two_vs(100, 100));
  EXPECT_EQ(r.shape, "square");
  EXPECT_NEAR(std::fabs(r.angle_deg), 45, 1);
  EXPECT_GT(r.confidence, 0.5);
  EXPECT_EQ(correct_group(model(), two_vs(100, 125)).shape, "diamond");
}

// How people draw "a diamond" (Quick, Draw!): a flat top, two shoulders, a point at the
// bottom, and facet lines inside; here in three outline strokes and a facet (y down).
std::vector<Stroke> gem_with_a_facet() {
  const auto line = [](std::vector<Point2> corners) {
    Stroke s;
    for (std::size_t k = 0; k + 1 < corners.size(); ++k)
      for (int i = 0; i < 10; ++i) {
        const double a = i / 10.0;
        s.push_back({corners[k].x + a * (corners[k + 1].x - corners[k].x),
                     corners[k].y + a * (corners[k + 1].y - corners[k].y), NAN});
      }
    s.push_back({corners.back().x, corners.back().y, NAN});
    return s;
  };
  return {line({{-30, 0}, {30, 0}}), line({{30, 0}, {50, 25}, {0, 100}}), line({{0, 100}, {-50, 25}, {-30, 0}}),
          line({{-50, 25}, {50, 25}})};
}

// As the page and `gancnmp group` see it: the outline closes after three strokes, so the facet
// is a shape of its own (left as it is, or a line), and the outline a diamond.
TEST_P(ShippedModel, CorrectsAGemDrawnInStrokesWithFacetsAsADiamond) {
  const std::vector<DrawingShape> shapes = correct_drawing(model(), gem_with_a_facet());
  ASSERT_FALSE(shapes.empty());
  ASSERT_EQ(shapes[0].strokes, (std::vector<int>{0, 1, 2}));
  ASSERT_TRUE(shapes[0].result.has_value()) << shapes[0].error;
  EXPECT_EQ(shapes[0].result->shape, "diamond");
  EXPECT_GT(shapes[0].result->confidence, 0.5);
}

// All four strokes corrected as one group: join_strokes chains the facet on after the outline
// has closed, so the joined stroke ends 0.8 of the size from where it began (no closed shape);
// correct_group then corrects the outline alone (outline_strokes: the facet lies inside it).
TEST_P(ShippedModel, CorrectsAGemAndItsFacetAsOneGroupAsADiamond) {
  const ShapeResult r = correct_group(model(), gem_with_a_facet());
  EXPECT_EQ(r.shape, "diamond");
  EXPECT_GT(r.confidence, 0.5);
  EXPECT_EQ(r.strokes, (std::vector<int>{0, 1, 2}));
}

// The superellipse |x|^e + |y|^e = 1 as a stroke (e = 2 a circle, larger: a rounder square).
Stroke superellipse_stroke(double e) {
  Stroke st;
  for (int i = 0; i < 120; ++i) {
    const double th = 2 * kPi * i / 119, c = std::cos(th), s = std::sin(th);
    const double len = std::pow(std::pow(std::fabs(c), e) + std::pow(std::fabs(s), e), 1 / e);
    st.push_back({200 + 80 * c / len, 150 + 70 * s / len, NAN});
  }
  return st;
}

// A closed result framed like a stroke, at its own turn: its form, whatever its place, size
// and aspect.
Polyline form_of(const Model& m, const ShapeResult& r) {
  return ClosedFramer(r.points, /*y_down=*/true).at(r.angle_deg, m.config.timesteps).points;
}
double mean_distance(const Polyline& a, const Polyline& b) {
  double d = 0;
  for (std::size_t j = 0; j < a.size(); ++j) d += distance(a[j], b[j]);
  return d / a.size();
}

// Decisive: the result is one clean form per shape, whatever the stroke leans to (here from a
// circle to a square with round corners); the network's own output follows the stroke. (The
// old form of this test had the network blend circle and square for e = 3; trained on fuller
// circles, gan-cnmp.json no longer does. And which clean form, the network's output for the
// clean outline or the outline itself, is the core's choice: this test holds for either.)
TEST_P(ShippedModel, DecisiveResultIsOneCleanFormPerShapeWhateverTheStroke) {
  const Model& m = model();
  ShapeOptions network_output;
  network_output.decisive = false;
  std::map<std::string, std::vector<std::pair<Polyline, Polyline>>> forms;  // shape -> (decisive, network)
  for (double e : {2.0, 2.3, 2.6, 3.8, 5.0, 8.0}) {
    const Stroke stroke = superellipse_stroke(e);
    const ShapeResult decisive = correct(m, stroke), network = correct(m, stroke, network_output);
    expect_sane(decisive, m);
    expect_sane(network, m);
    EXPECT_EQ(decisive.shape, network.shape) << e;
    forms[decisive.shape].push_back({form_of(m, decisive), form_of(m, network)});
  }
  double spread_decisive = 0, spread_network = 0;
  for (const auto& [shape, f] : forms)
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) {
        spread_decisive = std::max(spread_decisive, mean_distance(f[i].first, f[j].first));
        spread_network = std::max(spread_network, mean_distance(f[i].second, f[j].second));
      }
  std::printf("[ decisive ] %s: %zu shapes; forms of one shape differ by %.4f decisive, %.4f network\n", GetParam(),
              forms.size(), spread_decisive, spread_network);
  EXPECT_LT(spread_decisive, 0.004);
  EXPECT_LT(2 * spread_decisive, spread_network);
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModel, ::testing::Values("gan-cnmp.json", "cnmp.json"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param).substr(0, std::string(info.param).find('.')) == "gan-cnmp"
                                      ? std::string("GanCnmp")
                                      : std::string("Cnmp");
                         });

}  // namespace
}  // namespace gancnmp
