// The pose search (pose.hpp), model-free: clean outlines of every built-in shape, turned, are
// found as that shape at their turn; turns near a multiple of snap_deg are snapped onto it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>

#include "geometry.hpp"
#include "pose.hpp"
#include "rng.hpp"
#include "shapes.hpp"
#include "test_support.hpp"

namespace gancnmp {
namespace {

using namespace testing_support;

constexpr int M = 100;

const Vocabulary& vocabulary() {
  static const Vocabulary v = builtin_vocabulary();
  return v;
}
const Targets& targets() {
  static const Targets t = canonical_targets(vocabulary(), M);
  return t;
}

// A clean outline, stretched along its own x axis by `aspect`, turned and put on a screen.
Polyline drawn(const std::string& shape, int outline, double turn_deg, double aspect = 1) {
  Polyline p = clean_outline(vocabulary().shapes.at(vocabulary().find(shape)), outline, 200);
  for (Point2& q : p) q.x *= aspect;
  return on_screen(p, turn_deg);
}

struct PoseCase {
  const char* shape;
  int outline;
  double turn_deg;
  // The outline's own turning symmetry, for comparing turns: a regular hexagon is itself
  // turned by 60 degrees and a star by 72 (a vocabulary's `symmetry` is that of the shape
  // stretched per axis); 0: the turn is meaningless (a circle).
  double period;
  double aspect = 1;
};

std::string case_name(const ::testing::TestParamInfo<PoseCase>& info) {
  const PoseCase& c = info.param;
  std::string n = std::string(c.shape) + (c.outline ? "_outline" + std::to_string(c.outline) : "") + "_at_" +
                  (c.turn_deg < 0 ? "minus" : "") + std::to_string(static_cast<int>(std::fabs(c.turn_deg)));
  if (c.aspect != 1) n += "_stretched";
  return n;
}

class CleanOutlineTurned : public ::testing::TestWithParam<PoseCase> {};

TEST_P(CleanOutlineTurned, IsFoundAsThatShapeAtItsTurn) {
  const PoseCase& c = GetParam();
  if (c.outline >= static_cast<int>(vocabulary().shapes.at(vocabulary().find(c.shape)).outlines.size()))
    GTEST_SKIP() << c.shape << " has no outline " << c.outline;
  const StrokePoser poser(drawn(c.shape, c.outline, c.turn_deg, c.aspect), /*y_down=*/true);
  const std::vector<Pose> poses = poser.fit(vocabulary(), targets(), M);
  ASSERT_EQ(poses.size(), [] {
    std::size_t n = 0;
    for (const ShapeSpec& s : vocabulary().shapes) n += s.outlines.size();
    return n;
  }());  // one pose per outline, best first
  for (std::size_t i = 1; i < poses.size(); ++i) EXPECT_LE(poses[i - 1].score, poses[i].score);
  const Pose& best = poses.front();
  EXPECT_EQ(vocabulary().shapes[best.shape].name, c.shape);
  EXPECT_LT(best.distance, 0.015);
  if (c.period > 0) EXPECT_NEAR(angle_gap(best.turn_deg, c.turn_deg, c.period), 0, 3) << "found at " << best.turn_deg;
  // The loop is the stroke framed at the pose's turn.
  const CanonicalLoop again = poser.frame(vocabulary().shapes[best.shape], best.turn_deg, M);
  ASSERT_EQ(again.points.size(), best.loop.points.size());
}

// Turns from the issue: 0, 30, 75, 135, 200 where the shape turns; near upright otherwise.
// (A diamond here is a rhombus of unequal diagonals: one of equal diagonals is a square turned
// 45 degrees, tested below. A triangle at 200 is a known core bug, also below.)
INSTANTIATE_TEST_SUITE_P(
    PoseSearch, CleanOutlineTurned,
    ::testing::Values(PoseCase{"circle", 0, 0, 0}, PoseCase{"circle", 0, 75, 0}, PoseCase{"circle", 0, 200, 0},
                      PoseCase{"square", 0, 0, 90}, PoseCase{"square", 0, 30, 90}, PoseCase{"square", 0, 75, 90},
                      PoseCase{"square", 0, 200, 90},
                      PoseCase{"triangle", 0, 0, 360}, PoseCase{"triangle", 0, 30, 360}, PoseCase{"triangle", 0, 75, 360},
                      PoseCase{"triangle", 0, 135, 360}, PoseCase{"triangle", 0, 180, 360},
                      PoseCase{"diamond", 0, 0, 90, 0.7}, PoseCase{"diamond", 0, -4, 90, 1.4}, PoseCase{"diamond", 0, 2, 90, 0.8},
                      PoseCase{"diamond", 0, 8, 90, 0.7}, PoseCase{"diamond", 0, -8, 90, 1.4},
                      PoseCase{"diamond", 0, 4, 90, 0.7},
                      PoseCase{"hexagon", 0, 0, 60}, PoseCase{"hexagon", 0, 30, 60}, PoseCase{"hexagon", 0, 75, 60},
                      PoseCase{"hexagon", 0, 135, 60}, PoseCase{"hexagon", 0, 200, 60},
                      PoseCase{"star", 0, 0, 72}, PoseCase{"star", 0, 30, 72}, PoseCase{"star", 0, 75, 72},
                      PoseCase{"star", 0, 135, 72}, PoseCase{"star", 0, 200, 72},
                      PoseCase{"heart", 0, 0, 360}, PoseCase{"heart", 0, 30, 360}, PoseCase{"heart", 0, 75, 360},
                      PoseCase{"heart", 0, 135, 360}, PoseCase{"heart", 0, 200, 360},
                      PoseCase{"line", 0, 0, 180}, PoseCase{"line", 0, 30, 180}, PoseCase{"line", 0, 75, 180},
                      PoseCase{"line", 0, 135, 180}, PoseCase{"line", 0, 200, 180},
                      PoseCase{"arrow", 0, 0, 360}, PoseCase{"arrow", 0, 30, 360}, PoseCase{"arrow", 0, 75, 360},
                      PoseCase{"arrow", 0, 135, 360}, PoseCase{"arrow", 0, 200, 360}, PoseCase{"arrow", 1, 30, 360},
                      PoseCase{"arrow", 1, 200, 360}),
    case_name);

// The frame stretches a stroke per axis, which only quarter turns leave alone: a star squashed
// along one of its arms, turned by any angle, is framed along that arm as well as unturned
// (when the search covered 72 degrees only, the turn equivalent to -30 degrees was 42, whose
// frame squashed the star along another line). At -20, -40, 100 and 200 degrees the 15-degree
// coarse grid fixed at 0 led the refinement to the turn 72 degrees away; started at the
// stroke's main axis it meets every turn of the star alike (TurningAStrokeTurnsThePose...).
TEST(PoseSearch, AStarSquashedAlongAnArmIsFramedAlongItAtAnyTurn) {
  auto star_pose = [](double turn) {
    const StrokePoser poser(drawn("star", 0, turn, 1.3), true);
    for (const Pose& p : poser.fit(vocabulary(), targets(), M))
      if (vocabulary().shapes[p.shape].name == "star") return p;
    return Pose{};
  };
  const double upright = star_pose(0).distance;
  for (double turn : {-30.0, -20.0, -40.0, 100.0, 200.0}) {
    const Pose p = star_pose(turn);
    EXPECT_LT(p.distance, upright + 0.005) << turn;
    EXPECT_NEAR(std::remainder(p.turn_deg - turn, 360.0), 0, 2) << turn;
  }
}

// The turn prior weighs which shape a stroke is, not which of a shape's turns it is: turning
// the paper turns the ellipse found with it. Chosen by its score, an upright ellipse's prior
// outweighed the better fit of a sloppy stroke tilted, so the same circle came out tilted
// one way drawn upright and another drawn turned: Quick, Draw! circles turned by a random
// angle came out closer to their true shape than the stroke 88% of the time, 98% with the
// turn chosen by the fit (the unistroke gestures' circles 80 -> 93%).
TEST(PoseSearch, TurningAnEllipseTurnsTheEllipseFound) {
  Rng rng(11);
  HumanStrokeOptions o;
  o.turn_probability = -1;
  o.roughness = 1.5;
  const int circle = vocabulary().find("circle");
  auto found_turn = [&](const Polyline& stroke) {
    const StrokePoser poser(stroke, true);
    const Pose best = poser.fit(vocabulary(), targets(), M).front();
    EXPECT_EQ(best.shape, circle);
    return best.turn_deg;
  };
  int alike = 0;
  for (int i = 0; i < 40; ++i) {
    o.turn_deg = rng.uniform(-90, 90);
    const Polyline stroke = positions(human_like_drawing(vocabulary(), circle, rng, o).joined());
    const double deg = rng.uniform(20, 70);
    Polyline turned;
    for (const Point2& p : stroke) turned.push_back(turned_about(p, {0, 0}, deg * M_PI / 180));
    // (y down: turning by deg turns the drawing clockwise as seen, its turn by -deg; a drawn
    // circle is nearly round, so its tilt is found to within a few degrees only)
    const double a = found_turn(stroke), b = found_turn(turned);
    alike += std::fabs(angle_gap(b, a - deg, 90)) <= 10;
  }
  EXPECT_GE(alike, 30);  // of 40 (24 when a shape's turn was chosen by its score)
}

// Turning the paper turns the pose found with it, for every closed shape that turns: the
// coarse grid of turns starts at the stroke's own main axis, so a stroke turned by any angle
// meets the same grid turned with it. With the grid fixed at 0 a turned stroke met it at other
// places between its 15-degree steps, and the refining did not always make up for it: 23 of
// these 48 generated strokes (6 of 8 stars, 5 hexagons, 4 squares, 4 triangles) came out more
// than half a degree away from their pose found unturned, and fitting differently (real stars
// turned by a random angle 6-17 degrees; realeval's turned shapes closer than the stroke 88.7 ->
// 90.6%). Now 46; the two others nearly round strokes fitting within 0.0006 at another turn.
TEST(PoseSearch, TurningAStrokeTurnsThePoseFoundForItsShape) {
  Rng rng(5);
  HumanStrokeOptions o;
  o.turn_probability = -1;
  auto pose_of = [&](const Polyline& stroke, int shape) {
    const StrokePoser poser(stroke, true);
    for (const Pose& p : poser.fit(vocabulary(), targets(), M))
      if (p.shape == shape) return p;
    return Pose{};
  };
  int tried = 0, alike = 0;
  for (int s = 0; s < static_cast<int>(vocabulary().shapes.size()); ++s) {
    const ShapeSpec& spec = vocabulary().shapes[s];
    if (!spec.closed || !spec.turns) continue;
    for (int i = 0; i < 8; ++i) {
      o.turn_deg = rng.uniform(-180, 180);
      const Polyline stroke = positions(human_like_drawing(vocabulary(), s, rng, o).joined());
      const double deg = rng.uniform(10, 350);
      Polyline turned;
      for (const Point2& p : stroke) turned.push_back(turned_about(p, {300, 200}, deg * M_PI / 180));
      // (y down: turning by deg turns the drawing clockwise as seen, its turn by -deg; turns a
      // search period apart frame the stroke alike)
      const Pose a = pose_of(stroke, s), b = pose_of(turned, s);
      ++tried;
      // (a nearly round stroke fits alike at many turns: the same fit is the same pose)
      const bool same = std::fabs(angle_gap(b.turn_deg, a.turn_deg - deg, 360.0 / std::gcd(spec.symmetry, 4))) <= 0.5 ||
                        std::fabs(b.distance - a.distance) <= 1e-4;
      alike += same;
      if (!same)
        std::printf("  %s turned %.0f: %.2f unturned, %.2f turned back, distance %.4f / %.4f\n", spec.name.c_str(), deg,
                    a.turn_deg, b.turn_deg + deg, a.distance, b.distance);
    }
  }
  ASSERT_EQ(tried, 48);  // six closed shapes that turn, 8 strokes each
  EXPECT_GE(alike, 44);
}

// Of 20 human-like squares (core/shapes.hpp) turned by from_deg + i % span degrees, every other
// one the other way, how many the pose search finds as squares.
int human_squares_found_as_squares(std::uint64_t seed, double from_deg, int span) {
  Rng rng(seed);
  HumanStrokeOptions o;
  o.turn_probability = -1;
  int squares = 0;
  for (int i = 0; i < 20; ++i) {
    o.turn_deg = (i % 2 ? 1 : -1) * (from_deg + i % span);
    const HumanDrawing h = human_like_drawing(vocabulary(), vocabulary().find("square"), rng, o);
    const StrokePoser poser(positions(h.joined()), true);
    squares += vocabulary().shapes[poser.fit(vocabulary(), targets(), M).front().shape].name == "square";
  }
  return squares;
}

// Square or diamond? (README): a rhombus whose diagonals are equal within 10% is a square turned
// 45 degrees, so a square turned 45 degrees stays a square at that turn (before the diamond's
// max_aspect it was an upright diamond, the same picture); a rhombus whose diagonals differ
// by more is a diamond. The result's outline is the same either way: only the name differs.
TEST(PoseSearch, ASquareTurned45DegreesStaysASquare) {
  for (double turn : {45.0, 135.0, -45.0, 43.0, -47.0}) {
    const StrokePoser poser(drawn("square", 0, turn), true);
    const Pose best = poser.fit(vocabulary(), targets(), M).front();
    EXPECT_EQ(vocabulary().shapes[best.shape].name, "square") << turn;
    EXPECT_NEAR(angle_gap(best.turn_deg, turn, 90), 0, 3) << turn << ": found at " << best.turn_deg;
  }
  // A rectangle turned 45 degrees (its box is square, but it is no rhombus) stays a rectangle.
  for (double aspect : {0.8, 1.25}) {
    const StrokePoser poser(drawn("square", 0, 45, aspect), true);
    EXPECT_EQ(vocabulary().shapes[poser.fit(vocabulary(), targets(), M).front().shape].name, "square") << aspect;
  }
  // Human-like squares (core/shapes.hpp: wobble, aspect, rounded corners) turned by 42-48
  // degrees either way: squares (20 of 20; 16 before, the other 4 upright diamonds).
  EXPECT_GE(human_squares_found_as_squares(11, 42, 7), 19);
}

TEST(PoseSearch, ARhombusOfUnequalDiagonalsDrawnUprightIsADiamond) {
  for (double aspect : {0.5, 0.75, 0.85, 1 / 0.85, 1.6})
    for (double tilt : {0.0, 3.0, -6.0}) {
      const StrokePoser poser(drawn("diamond", 0, tilt, aspect), true);
      const Pose best = poser.fit(vocabulary(), targets(), M).front();
      EXPECT_EQ(vocabulary().shapes[best.shape].name, "diamond") << aspect << " at " << tilt;
      EXPECT_EQ(best.outline, 0) << aspect << " at " << tilt;
    }
  // Kites and gems have square boxes: any aspect of them is a diamond.
  for (int outline : {1, 2}) {
    const StrokePoser poser(drawn("diamond", outline, 0), true);
    EXPECT_EQ(vocabulary().shapes[poser.fit(vocabulary(), targets(), M).front().shape].name, "diamond") << outline;
  }
}

// What a rhombus framed more nearly square than its max_aspect costs: nothing up to it, then
// kAspectWeight (1) per unit of aspect; kites, gems and shapes without max_aspect pay nothing.
TEST(PoseSearch, AnOutlineDrawnMoreNearlySquareThanItsMaxAspectPays) {
  const ShapeSpec& diamond = vocabulary().shapes.at(vocabulary().find("diamond"));
  const ShapeSpec& square = vocabulary().shapes.at(vocabulary().find("square"));
  ASSERT_EQ(diamond.max_aspect.size(), 3u);
  EXPECT_EQ(aspect_prior(diamond, 0, 0.6), 0);
  EXPECT_EQ(aspect_prior(diamond, 0, diamond.max_aspect[0]), 0);
  EXPECT_NEAR(aspect_prior(diamond, 0, 1.0), 1.0 - diamond.max_aspect[0], 1e-12);
  EXPECT_GT(aspect_prior(diamond, 0, 0.97), aspect_prior(diamond, 0, 0.93));
  EXPECT_EQ(aspect_prior(diamond, 1, 1.0), 0);
  EXPECT_EQ(aspect_prior(diamond, 2, 1.0), 0);
  EXPECT_EQ(aspect_prior(square, 0, 1.0), 0);
}

// The same stroke is a right-angled rhombus tilted by u and a square turned by 45 - u: a
// square, as above, at any turn; a rhombus of unequal diagonals is a diamond at any allowed
// tilt (its aspect fits no square). When a tilt cost what a turn of a shape without symmetry
// costs, all of these were diamonds.
TEST(PoseSearch, ARightAngledRhombusTiltedPastFiveDegreesIsTheSquareTurnedAsDrawn) {
  for (double turn : {34.0, -34.0, 36.0, -36.0, 53.0, 128.0}) {
    const StrokePoser poser(drawn("square", 0, turn), true);
    const Pose best = poser.fit(vocabulary(), targets(), M).front();
    EXPECT_EQ(vocabulary().shapes[best.shape].name, "square") << turn;
    EXPECT_NEAR(angle_gap(best.turn_deg, turn, 90), 0, 3) << turn;
  }
  for (double tilt : {-8.0, 8.0})
    for (double aspect : {0.7, 1.4}) {
      const StrokePoser poser(drawn("diamond", 0, tilt, aspect), true);
      EXPECT_EQ(vocabulary().shapes[poser.fit(vocabulary(), targets(), M).front().shape].name, "diamond")
          << tilt << " " << aspect;
    }
  // Human-like squares (core/shapes.hpp) turned by 35-40 degrees either way stay squares.
  EXPECT_GE(human_squares_found_as_squares(7, 35, 6), 16);
}

TEST(PoseSearch, EveryOutlineOfEveryShapeIsNamedRightAtAnyTurn) {
  // Names only: a triangle's outlines overlap (a right-angled isosceles triangle is also the
  // isosceles one, stretched), so which outline and turn is not asked. An outline that may not
  // be drawn as nearly square as its clean form (a rhombus: max_aspect) is drawn stretched.
  for (const ShapeSpec& s : vocabulary().shapes)
    for (int k = 0; k < static_cast<int>(s.outlines.size()); ++k)
      for (double turn : s.turns ? std::vector<double>{20, 110} : std::vector<double>{0}) {
        const double aspect = s.max_aspect.empty() || s.max_aspect[k] >= 1 ? 1 : 0.7;
        const StrokePoser poser(drawn(s.name, k, turn, aspect), true);
        EXPECT_EQ(vocabulary().shapes[poser.fit(vocabulary(), targets(), M).front().shape].name, s.name)
            << s.name << " outline " << k << " at " << turn;
      }
}

TEST(PoseSearch, AnOpenStrokeIsNoClosedShapeAndAClosedOneNoOpenMark) {
  // A circle and a 'C' (three quarters of it): the closure prior decides.
  Polyline full, arc;
  for (int i = 0; i <= 100; ++i) {
    const double a = 2 * kPi * i / 100;
    full.push_back({std::cos(a), std::sin(a)});
    if (i <= 75) arc.push_back({std::cos(a), std::sin(a)});
  }
  const StrokePoser closed(on_screen(full, 0), true), open(on_screen(arc, 0), true);
  for (const Pose& p : closed.fit(vocabulary(), targets(), M))
    if (!vocabulary().shapes[p.shape].closed) EXPECT_GE(p.score, 0.1) << vocabulary().shapes[p.shape].name;
  for (const Pose& p : open.fit(vocabulary(), targets(), M))
    if (vocabulary().shapes[p.shape].closed) EXPECT_GE(p.score, 0.1) << vocabulary().shapes[p.shape].name;
}

// The coarse search samples turns on a 15 degree grid. A sharp triangle's distance has a basin
// narrower than the grid around its true turn, and one nearly as deep 120 degrees away, so a
// clean isosceles triangle at 200 degrees was posed at 77.5 (distance 0.03 instead of ~0; at
// 202: 78.75, at 205: 328.75) while one turn per outline was kept: the corrected triangle
// pointed another way than the one drawn. The two lowest local minima of the grid's distance
// are refined too (pose.cpp, kNearestTurns). (A clean rhombus tilted by 4-8 degrees was named
// a square at about 50 with the core of 4433cf8; fixed since, in the table above.)
TEST(PoseSearch, ASharpTriangleBetweenTheGridTurnsIsFoundAtItsTurn) {
  for (double turn : {200.0, 202.0, 205.0, 320.0}) {
    const StrokePoser poser(drawn("triangle", 0, turn), true);
    const Pose best = poser.fit(vocabulary(), targets(), M).front();
    EXPECT_EQ(vocabulary().shapes[best.shape].name, "triangle");
    EXPECT_NEAR(angle_gap(best.turn_deg, turn), 0, 3) << "at " << turn << " found at " << best.turn_deg;
  }
}

// A shape whose clean outline looks the same only every quarter turn or less often snaps onto
// the nearest multiple of its snap_deg, as it always did; a star's turn onto any that looks like
// a multiple of 180 (point up or down), a hexagon's onto any that looks like a multiple of 90
// (a side level or upright).
TEST(PoseSearch, SnapStepsGoToTheNearestTurnThatLooksLikeAnAxis) {
  for (const char* name : {"circle", "square", "triangle", "diamond", "heart", "line", "arrow"}) {
    const int s = vocabulary().find(name);
    const ShapeSpec& spec = vocabulary().shapes[s];
    for (int outline = 0; outline < static_cast<int>(spec.outlines.size()); ++outline)
      for (double turn = -200; turn <= 400; turn += 0.75) {
        const double nearest = spec.snap_deg * std::round(turn / spec.snap_deg);
        const double step = std::fabs(nearest - turn) <= kSnapTolerance ? nearest - turn : 0.0;
        ASSERT_NEAR(snap_step_deg(spec, outline, turn), step, 1e-9) << name << " at " << turn;
        ASSERT_NEAR(snap_turn_deg(spec, outline, turn), turn + step, 1e-9) << name << " at " << turn;
      }
  }
  struct Looks {
    const char* name;
    double period, axes_deg;  // the outline's own period; the turns that look axis-aligned, every axes_deg
  };
  for (const Looks& l : {Looks{"star", 72, 36}, Looks{"hexagon", 60, 30}}) {
    SCOPED_TRACE(l.name);
    const ShapeSpec& spec = vocabulary().shapes[vocabulary().find(l.name)];
    EXPECT_EQ(snap_period_of(spec, 0), l.period);
    int snapped = 0;
    for (double turn = 0; turn < 360; turn += 0.5) {
      const double step = snap_step_deg(spec, 0, turn);
      if (step == 0) continue;
      ++snapped;
      EXPECT_LE(std::fabs(step), kSnapTolerance);
      const double off_axis = std::remainder(turn + step, l.axes_deg);
      EXPECT_EQ(off_axis, 0.0) << turn;  // exactly
    }
    EXPECT_EQ(snapped, static_cast<int>(360 / l.axes_deg) * 32);  // 8 degrees either side of each axis (on one, no step)
  }
}

struct SnapCase {
  const char* shape;
  double turn_deg;
  double snapped_deg;  // as reported: a closed shape's turn nearest upright among equivalent ones
  bool snaps;
};

TEST(PoseSearch, SnappedTurnsNearAMultipleOfSnapDegOntoItAndLeavesTwentyDegreesAlone) {
  ASSERT_EQ(kSnapTolerance, 8);
  const std::vector<SnapCase> cases = {
      {"square", 6, 0, true},     {"square", -7, 0, true},   {"square", 84, 0, true},   {"square", 20, 20, false},
      {"square", 110, 20, false}, {"heart", 186, 180, true}, {"heart", 20, 20, false},  {"line", 5, 0, true},
      {"line", 40, 45, true},     {"line", 93, 90, true},    {"line", 20, 20, false},   {"line", 160, 160, false},
      {"arrow", 220, 225, true},  {"arrow", -130, -135, true}, {"arrow", 20, 20, false}, {"hexagon", 20, 20, false},
      // A regular hexagon looks the same every 60 degrees: at 64 it is 4 from level, at 93 3
      // from a side upright (90 = 30 + 60; reported as -90, the same hexagon framed alike).
      {"hexagon", 64, 60, true},  {"hexagon", 93, -90, true},
      // A star looks as it does a fifth of a round on (72 degrees): at 75 it is 3 from point
      // up, at 40 4 from point down (36 = 180 - 2 x 72); sideways (18) is no axis of it.
      {"star", 75, 72, true},     {"star", -69, -72, true},  {"star", 40, 36, true},    {"star", 20, 20, false},
  };
  for (const SnapCase& c : cases) {
    SCOPED_TRACE(std::string(c.shape) + " at " + std::to_string(c.turn_deg));
    const int s = vocabulary().find(c.shape);
    const ShapeSpec& spec = vocabulary().shapes[s];
    const StrokePoser poser(drawn(c.shape, 0, c.turn_deg), true);
    Pose pose;
    for (const Pose& p : poser.fit(vocabulary(), targets(), M))
      if (p.shape == s && p.outline == 0) pose = p;
    ASSERT_EQ(pose.shape, s);
    EXPECT_NEAR(angle_gap(pose.turn_deg, c.turn_deg, 360.0 / spec.symmetry), 0, 3) << "found at " << pose.turn_deg;
    const Pose snapped = poser.snapped(pose, spec, targets()[s][0]);
    if (c.snaps) {
      EXPECT_NEAR(angle_gap(snapped.turn_deg, c.snapped_deg), 0, 1e-9) << snapped.turn_deg;
    } else {
      EXPECT_NEAR(angle_gap(snapped.turn_deg, c.snapped_deg), 0, 3) << snapped.turn_deg;
      EXPECT_NE(std::fmod(snapped.turn_deg, spec.snap_deg), 0.0);
    }
    // The snapped pose is the stroke framed at the snapped turn, its distance recomputed.
    const CanonicalLoop framed = poser.frame(spec, snapped.turn_deg, M);
    ASSERT_EQ(framed.points.size(), snapped.loop.points.size());
    for (std::size_t j = 0; j < framed.points.size(); ++j) ASSERT_EQ(distance(framed.points[j], snapped.loop.points[j]), 0);
    EXPECT_GE(snapped.score - spec.prior, snapped.distance);  // the other priors are costs
    if (c.snaps) EXPECT_GT(snapped.distance, 0.0);  // (the stroke is a few degrees off the snapped turn)
  }
}

// fit() shares its framings between shapes tried at the same turn: every pose it hands out as
// finely framed must be exactly the stroke framed at its turn, and the ones it does not are
// the coarse search's (fewer points).
TEST(PoseSearch, EveryPoseNotMarkedCoarseIsTheStrokeFramedAtItsTurn) {
  int fine = 0, coarse = 0;
  for (const char* shape : {"square", "triangle", "heart", "arrow", "circle"})
    for (double turn : {0.0, 7.0, 40.0}) {
      SCOPED_TRACE(std::string(shape) + " at " + std::to_string(turn));
      const StrokePoser poser(drawn(shape, 0, turn), true);
      for (const Pose& p : poser.fit(vocabulary(), targets(), M)) {
        const ShapeSpec& spec = vocabulary().shapes[p.shape];
        if (p.coarse) {
          EXPECT_TRUE(spec.closed);
          EXPECT_LT(p.loop.points.size(), static_cast<std::size_t>(M));
          ++coarse;
          continue;
        }
        const CanonicalLoop framed = poser.frame(spec, p.turn_deg, M);
        ASSERT_EQ(framed.points.size(), p.loop.points.size()) << spec.name;
        for (std::size_t j = 0; j < framed.points.size(); ++j)
          ASSERT_EQ(distance(framed.points[j], p.loop.points[j]), 0) << spec.name << " at " << p.turn_deg;
        EXPECT_EQ(framed.frame.turn, p.loop.frame.turn);
        ++fine;
      }
    }
  EXPECT_GT(fine, 0);
  EXPECT_GT(coarse, 0);
}

TEST(PoseSearch, PriorsFavourUprightAndTheRightKind) {
  const ShapeSpec& square = vocabulary().shapes[vocabulary().find("square")];
  const ShapeSpec& line = vocabulary().shapes[vocabulary().find("line")];
  EXPECT_EQ(turn_prior(square, 0), 0);
  EXPECT_EQ(turn_prior(square, 90), 0);  // a square turned a quarter is upright
  EXPECT_GT(turn_prior(square, 30), turn_prior(square, 10));
  EXPECT_NEAR(turn_prior(square, 30), turn_prior(square, -30), 1e-12);
  EXPECT_NEAR(turn_prior(square, 30), turn_prior(square, 120), 1e-12);
  EXPECT_EQ(closure_prior(square, 0.0), 0);   // a closed stroke is fine for a closed shape
  EXPECT_GT(closure_prior(square, 1.0), 0.1);  // an open one is not
  EXPECT_EQ(closure_prior(line, 1.0), 0);      // and the other way round
  EXPECT_GT(closure_prior(line, 0.0), 0.1);
}

// A heart needs its notch drawn: a triangle's loop (no dent) costs about half of a poor fit on
// the heart, a heart's or a star's own loop nothing; a dent the shape lacks costs nothing here
// (the distance sees it).
TEST(PoseSearch, AStrokeMustDentAsDeepAsTheShapeDoes) {
  const Polyline& heart = targets()[vocabulary().find("heart")][0];
  const Polyline& star = targets()[vocabulary().find("star")][0];
  const Polyline& triangle = targets()[vocabulary().find("triangle")][0];
  // A loop without a dent pays the whole of what is asked of one, 0.13 (kDentEnough), not
  // the heart's own 0.24 less the 0.06 slack: 0.2 x 0.13; and for no notch at all, less than
  // 0.01 (kNotchDrawn) deep, 3 x 0.01 more.
  EXPECT_NEAR(dent_prior(triangle, heart), 0.2 * 0.13 + 3 * 0.01, 1e-12);
  EXPECT_NEAR(notch_dent(triangle, heart), 0, 1e-9);
  EXPECT_EQ(notch_dent(heart, triangle), 0);  // (a convex target has no notch)
  EXPECT_GT(notch_dent(heart, heart), 0.2);
  EXPECT_EQ(dent_prior(heart, heart), 0);
  EXPECT_EQ(dent_prior(star, star), 0);
  EXPECT_EQ(dent_prior(heart, triangle), 0);
  EXPECT_GT(concavity_depth(heart), 0.2);
  EXPECT_NEAR(concavity_depth(triangle), 0, 1e-9);
  // The dent must be where the shape's is: a circle pushed in 0.3 at its bottom (a shaking hand,
  // a corner drawn with a loop) pays as the triangle does on the heart, pushed in at its top (the
  // heart's notch, where both loops start) nothing.
  const Polyline& circle = targets()[vocabulary().find("circle")][0];
  auto pushed_in_at = [&](std::size_t at) {
    Polyline loop = circle;
    const long n = static_cast<long>(loop.size()) - 1, reach = n / 20;  // (the last point repeats the first)
    for (long k = -reach; k <= reach; ++k) {
      Point2& p = loop[static_cast<std::size_t>(((static_cast<long>(at) + k) % n + n) % n)];
      const double r = std::hypot(p.x, p.y), in = 0.3 * (1 - std::fabs(static_cast<double>(k)) / (reach + 1));
      p = {p.x * (r - in) / r, p.y * (r - in) / r};
    }
    loop.back() = loop.front();
    return loop;
  };
  const Polyline dented_below = pushed_in_at(circle.size() / 2), dented_above = pushed_in_at(0);
  EXPECT_GT(sparse_dent(dented_below), 0.13);
  EXPECT_NEAR(dent_prior(dented_below, heart), 0.2 * 0.13 + 3 * 0.01, 1e-12);
  EXPECT_GT(dent_near(dented_above, 0), 0.13);
  EXPECT_EQ(dent_prior(dented_above, heart), 0);
}

// A hexagon's loop turns at its corners, a circle's everywhere: each costs something on the
// other's shape, nothing on its own; a square and a hexagon are alike in this.
TEST(PoseSearch, AStrokeMustTurnAtCornersAsTheShapeDoes) {
  const Polyline& circle = targets()[vocabulary().find("circle")][0];
  const Polyline& hexagon = targets()[vocabulary().find("hexagon")][0];
  const Polyline& square = targets()[vocabulary().find("square")][0];
  EXPECT_GT(corner_prior(hexagon, circle), 0.02);
  EXPECT_GT(corner_prior(circle, hexagon), 0.02);
  EXPECT_EQ(corner_prior(circle, circle), 0);
  EXPECT_EQ(corner_prior(hexagon, hexagon), 0);
  EXPECT_EQ(corner_prior(square, hexagon), 0);
}

// A triangle has three corners, a gem (a flat top over a point) five: a triangle's loop costs
// something on the gem, nothing on itself, and a square's or a gem's loop nothing on the gem.
// Human-like triangles turned to point down or sideways stay triangles (without the rule a
// flat top over a point fitted the gem better than the triangle, which pays the full turn).
TEST(PoseSearch, AStrokeMustTurnAtAsManyCornersAsTheShape) {
  const Polyline& triangle = targets()[vocabulary().find("triangle")][0];
  const Polyline& square = targets()[vocabulary().find("square")][0];
  const Polyline& gem = targets()[vocabulary().find("diamond")][2];
  const std::vector<double> three = corner_turnings(clean_outline(vocabulary().shapes[vocabulary().find("triangle")], 0, 400), 5);
  ASSERT_GE(three.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(three[k], 1.0 / 3, 0.02) << k;
  EXPECT_NEAR(extra_corner_share(triangle), 0, 0.02);
  EXPECT_NEAR(extra_corner_share(square), 0.25, 0.03);
  EXPECT_NEAR(extra_corner_share(gem), 0.28, 0.03);
  EXPECT_GT(extra_corner_prior(extra_corner_share(triangle), gem), 0.02);
  EXPECT_EQ(extra_corner_prior(extra_corner_share(triangle), triangle), 0);
  EXPECT_EQ(extra_corner_prior(extra_corner_share(square), gem), 0);
  EXPECT_EQ(extra_corner_prior(extra_corner_share(gem), gem), 0);
  // Three corners only cost on any shape of four or more (kFourthCorner): on a kite too, whose
  // share (0.20) is within the slack of a triangle's; a heart's turning is not at corners.
  const Polyline& kite = targets()[vocabulary().find("diamond")][1];
  const Polyline& heart = targets()[vocabulary().find("heart")][0];
  EXPECT_GT(extra_corner_prior(extra_corner_share(triangle), kite), 0.1);
  EXPECT_GT(extra_corner_prior(0.08, gem), extra_corner_prior(0.11, gem));
  EXPECT_LT(extra_corner_prior(extra_corner_share(triangle), heart), 0.001);

  Rng rng(11);
  HumanStrokeOptions o;
  o.turn_probability = -1;
  int triangles = 0;
  for (int i = 0; i < 20; ++i) {
    o.turn_deg = 180 + (i % 3 - 1) * 90 + (i % 5 - 2) * 3;  // pointing left, down or right
    const HumanDrawing h = human_like_drawing(vocabulary(), vocabulary().find("triangle"), rng, o);
    const StrokePoser poser(positions(h.joined()), true);
    triangles += vocabulary().shapes[poser.fit(vocabulary(), targets(), M).front().shape].name == "triangle";
  }
  EXPECT_GE(triangles, 17);
}

// A triangle pointing down, its two top corners drawn round (as people draw them with a mouse
// or in a hurry): a flat top over a point, which a gem or a kite tilted a little fits as well
// as the triangle. Its turning is at three corners, so it is the triangle at any roundness a
// person would still call a corner, in either direction; a gem's outline drawn with its round
// corners stays a diamond. (Without kFourthCorner the rounder ones were diamonds.)
TEST(PoseSearch, ATrianglePointingDownWithRoundTopCornersIsATriangle) {
  // The loop through `corners` (y up), the ones marked round cut by a quadratic curve from
  // `cut` of the side before it to `cut` of the side after.
  auto rounded = [](const Polyline& corners, const std::vector<bool>& round, double cut) {
    Polyline loop;
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 prev = corners[(i + n - 1) % n], at = corners[i], next = corners[(i + 1) % n];
      if (!round[i]) {
        loop.push_back(at);
        continue;
      }
      const Point2 a{at.x + cut * (prev.x - at.x), at.y + cut * (prev.y - at.y)};
      const Point2 b{at.x + cut * (next.x - at.x), at.y + cut * (next.y - at.y)};
      for (int k = 0; k <= 12; ++k) {
        const double u = k / 12.0, wa = (1 - u) * (1 - u), wc = 2 * u * (1 - u), wb = u * u;
        loop.push_back({wa * a.x + wc * at.x + wb * b.x, wa * a.y + wc * at.y + wb * b.y});
      }
    }
    return resample_closed(loop, 200);
  };
  auto named = [](const Polyline& screen) {
    const StrokePoser poser(screen, true);
    return vocabulary().shapes[poser.fit(vocabulary(), targets(), M).front().shape].name;
  };
  for (double cut : {0.2, 0.25, 0.3})      // of each half of the top side and of each slanted side
    for (double bulge : {0.0, 0.15})        // the top side drawn bulging (its middle that much higher)
      for (double tilt : {-5.0, 0.0, 5.0})
        for (bool reverse : {false, true}) {
          Polyline loop = rounded({{-1, 1}, {0, 1 + bulge}, {1, 1}, {0, -1}}, {true, false, true, false}, cut);
          if (reverse) std::reverse(loop.begin(), loop.end());
          EXPECT_EQ(named(on_screen(loop, tilt)), "triangle")
              << "cut " << cut << " bulge " << bulge << " tilt " << tilt << (reverse ? " reversed" : "");
        }
  EXPECT_EQ(named(on_screen(rounded({{-0.5, 1}, {0.5, 1}, {1, 0.4}, {0, -1}, {-1, 0.4}}, {true, true, true, false, true}, 0.2), 0)),
            "diamond");
}

// A star drawn as a pentagram crosses itself five times: free on the star (one of its drawn
// styles), costly on a triangle or a heart (whose outlines never cross), one crossing of slack
// either way (a loop drawn past its start). A human-like pentagram is found as a star.
TEST(PoseSearch, AStrokeMustCrossItselfAsTheShapeIsDrawn) {
  const ShapeSpec& star = vocabulary().shapes[vocabulary().find("star")];
  const ShapeSpec& triangle = vocabulary().shapes[vocabulary().find("triangle")];
  const ShapeSpec& line = vocabulary().shapes[vocabulary().find("line")];
  for (int c : {0, 1, 4, 5, 6}) EXPECT_EQ(crossing_prior(star, c), 0) << c;
  EXPECT_GT(crossing_prior(star, 3), 0);
  EXPECT_EQ(crossing_prior(triangle, 1), 0);
  EXPECT_GT(crossing_prior(triangle, 5), 0.03);
  EXPECT_EQ(crossing_prior(line, 5), 0);  // open marks: their bent fit judges them

  Rng rng(4);
  int stars = 0, crossed = 0;
  const ShapeSpec pentagram_only = [&] {
    ShapeSpec s = star;
    s.drawn = {s.drawn[0]};  // the pentagram (its clean style)
    return s;
  }();
  Vocabulary drawn_as_pentagrams = vocabulary();
  drawn_as_pentagrams.shapes[vocabulary().find("star")] = pentagram_only;
  for (int i = 0; i < 20; ++i) {
    const HumanDrawing h = human_like_drawing(drawn_as_pentagrams, vocabulary().find("star"), rng);
    const Polyline stroke = positions(h.joined());
    crossed += self_crossings(resample_open(stroke, 96)) >= 4;
    const StrokePoser poser(stroke, true);
    stars += vocabulary().shapes[poser.fit(vocabulary(), targets(), M).front().shape].name == "star";
  }
  EXPECT_GE(crossed, 18);
  EXPECT_GE(stars, 18);
}

// fit(..., PoseScope::best_shape) leaves closed shapes that cannot win unrefined: the best pose
// is the one every_shape gives (bit for bit), and far fewer shapes are refined (on the bench's
// strokes 55% of the refinements are passed over; lines and arrows pass over every closed one
// that the closure prior puts out of reach).
TEST(PoseSearch, OnlyShapesThatCouldWinAreRefinedForTheBestShape) {
  Rng rng(21);
  int refined_every = 0, refined_best = 0;
  for (int s = 0; s < static_cast<int>(vocabulary().shapes.size()); ++s)
    for (int i = 0; i < 8; ++i) {
      const HumanDrawing h = human_like_drawing(vocabulary(), s, rng);
      const StrokePoser poser(positions(h.joined()), true);
      const std::vector<Pose> every = poser.fit(vocabulary(), targets(), M);
      const std::vector<Pose> best = poser.fit(vocabulary(), targets(), M, PoseScope::best_shape);
      ASSERT_EQ(best.size(), every.size());
      EXPECT_EQ(best[0].shape, every[0].shape) << vocabulary().shapes[s].name << " " << i;
      EXPECT_EQ(best[0].outline, every[0].outline);
      EXPECT_EQ(best[0].turn_deg, every[0].turn_deg);
      EXPECT_EQ(best[0].score, every[0].score);
      ASSERT_EQ(best[0].loop.points.size(), every[0].loop.points.size());
      for (std::size_t k = 0; k < best[0].loop.points.size(); ++k) {
        EXPECT_EQ(best[0].loop.points[k].x, every[0].loop.points[k].x);
        EXPECT_EQ(best[0].loop.points[k].y, every[0].loop.points[k].y);
      }
      for (std::size_t k = 1; k < best.size(); ++k) EXPECT_LE(best[k - 1].score, best[k].score);
      auto refined = [](const std::vector<Pose>& poses) {
        int n = 0;
        for (const Pose& p : poses) n += vocabulary().shapes[p.shape].closed && !p.coarse;
        return n;
      };
      refined_every += refined(every), refined_best += refined(best);
    }
  EXPECT_LT(refined_best, 0.7 * refined_every) << refined_best << " of " << refined_every;
}

}  // namespace
}  // namespace gancnmp
