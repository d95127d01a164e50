// Shapes drawn in several strokes: joining, grouping, and bad groups.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "errors.hpp"
#include "grouping.hpp"
#include "perturbations.hpp"
#include "rng.hpp"
#include "shapes.hpp"
#include "test_support.hpp"
#include "written_marks.hpp"

namespace gancnmp {
namespace {

Stroke segment_stroke(std::vector<Point2> pts, double t0) {
  Stroke s;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    for (int k = 0; k < 10; ++k) {
      const double a = k / 10.0;
      s.push_back({pts[i].x + a * (pts[i + 1].x - pts[i].x), pts[i].y + a * (pts[i + 1].y - pts[i].y), t0});
      t0 += 10;
    }
  s.push_back({pts.back().x, pts.back().y, t0});
  return s;
}

TEST(Joining, TurnsStrokesRoundToConnectThem) {
  // A diamond as two V's, both drawn left to right: the second one must be reversed.
  const Stroke top = segment_stroke({{0, 50}, {50, 0}, {100, 50}}, 0);
  const Stroke bottom = segment_stroke({{0, 50}, {50, 100}, {100, 50}}, 500);
  const Stroke joined = join_strokes({top, bottom});
  ASSERT_EQ(joined.size(), top.size() + bottom.size());
  EXPECT_EQ(joined.back().x, 0);  // ends where it began: back at the left corner
  EXPECT_EQ(joined.back().y, 50);
  EXPECT_TRUE(group_is_closed({top, bottom}));
  EXPECT_FALSE(group_is_closed({top}));
}

TEST(Joining, TheFirstStrokeIsTurnedWhenTheSecondFitsItsStart) {
  const Stroke a = segment_stroke({{100, 0}, {0, 0}}, 0);  // drawn right to left
  const Stroke b = segment_stroke({{100, 0}, {100, 100}}, 300);
  const Stroke j = join_strokes({a, b});
  EXPECT_EQ(j.front().x, 0);
  EXPECT_EQ(j.back().y, 100);
}

TEST(Grouping, AHouseIsThreeShapesAndATwoVDiamondIsOne) {
  const Stroke roof = segment_stroke({{0, 100}, {100, 0}, {200, 100}, {0, 100}}, 0);
  const Stroke body = segment_stroke({{0, 100}, {200, 100}, {200, 250}, {0, 250}, {0, 100}}, 1000);
  const Stroke door = segment_stroke({{80, 250}, {80, 180}, {120, 180}, {120, 250}, {80, 250}}, 2000);
  const auto house = group_strokes({roof, body, door});
  ASSERT_EQ(house.size(), 3u);
  // Its roof drawn as an open caret (the body's top is its base), first: the body, closed by
  // itself, is a shape of its own, not the roof's next side (joined, the two were one loop).
  const Stroke caret = segment_stroke({{0, 100}, {100, 0}, {200, 100}}, 0);
  EXPECT_EQ(group_strokes({caret, body, door}), (std::vector<std::vector<int>>{{0}, {1}, {2}}));
  const std::vector<DrawingShape> drawn = correct_drawing(testing_support::shipped_model("gan-cnmp.json"), {caret, body, door});
  ASSERT_EQ(drawn.size(), 3u);
  ASSERT_TRUE(drawn[1].result);
  EXPECT_EQ(drawn[1].result->shape, "square");
  const Stroke v1 = segment_stroke({{0, 50}, {50, 0}, {100, 50}}, 0);
  const Stroke v2 = segment_stroke({{0, 50}, {50, 100}, {100, 50}}, 400);
  const auto diamond = group_strokes({v1, v2});
  ASSERT_EQ(diamond.size(), 1u);
  EXPECT_EQ(diamond[0].size(), 2u);
  // A triangle as three lines, then a separate circle-ish loop far away.
  const Stroke l1 = segment_stroke({{0, 100}, {50, 0}}, 0), l2 = segment_stroke({{50, 0}, {100, 100}}, 300),
               l3 = segment_stroke({{100, 100}, {0, 100}}, 600);
  const Stroke far = segment_stroke({{500, 500}, {600, 500}, {600, 600}, {500, 600}, {500, 500}}, 900);
  const auto g = group_strokes({l1, l2, l3, far});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].size(), 3u);
}

TEST(Outline, MarksInsideAShapeAndDotsAreNotItsOutline) {
  // A gem: its outline as two V's, a facet line across it, a cross inside and a dot beside it.
  const Stroke top = segment_stroke({{0, 50}, {50, 0}, {100, 50}}, 0);
  const Stroke bottom = segment_stroke({{100, 50}, {50, 110}, {0, 50}}, 400);
  const Stroke facet = segment_stroke({{10, 50}, {90, 50}}, 800);
  const Stroke cross = segment_stroke({{40, 40}, {60, 70}}, 1200);
  const Stroke dot = segment_stroke({{110, 110}, {112, 111}}, 1600);
  EXPECT_EQ(outline_strokes({top, bottom, facet, cross, dot}), (std::vector<int>{0, 1}));
  // A square's four sides are all outline (each lies on the hull of the other three), and so
  // is a shape's one stroke.
  const std::vector<Stroke> sides = {segment_stroke({{0, 0}, {100, 0}}, 0), segment_stroke({{100, 0}, {100, 100}}, 300),
                                     segment_stroke({{100, 100}, {0, 100}}, 600), segment_stroke({{0, 100}, {0, 0}}, 900)};
  EXPECT_EQ(outline_strokes(sides), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(outline_strokes({top}), (std::vector<int>{0}));
}

TEST(Outline, AShapeDrawnWithMarksInsideIsCorrectedByItsOutlineAlone) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  // A gem: two V's, then a facet across it from corner to corner, which the chain of joined
  // strokes follows (it starts where the outline ended), leaving that chain's ends far apart.
  // (Wider than tall: a rhombus of equal diagonals is a square turned 45 degrees.)
  const Stroke top = segment_stroke({{0, 50}, {65, 0}, {130, 50}}, 0);
  const Stroke bottom = segment_stroke({{130, 50}, {65, 100}, {0, 50}}, 400);
  const Stroke facet = segment_stroke({{10, 52}, {120, 52}}, 800);
  const std::vector<Stroke> gem = {top, bottom, facet};
  ShapeOptions o;
  EXPECT_LT(correct(model, join_strokes(gem), o).confidence, kConfident);  // as one chain: no shape
  const ShapeResult r = correct_group(model, gem, o);
  EXPECT_EQ(r.shape, "diamond");
  EXPECT_GE(r.confidence, kConfident);
  EXPECT_EQ(r.strokes, (std::vector<int>{0, 1}));
  // A drawing (grouped first: the V's close, the facet starts a group of its own): the
  // diamond stands for its two V's, the facet for itself.
  const std::vector<DrawingShape> d = correct_drawing(model, gem, o);
  ASSERT_EQ(d.size(), 2u);
  ASSERT_TRUE(d[0].result.has_value());
  EXPECT_EQ(d[0].result->shape, "diamond");
  EXPECT_EQ(d[0].strokes, (std::vector<int>{0, 1}));
  EXPECT_EQ(d[1].strokes, (std::vector<int>{2}));
  // A rule that puts all three in one group: the shape found for it stands for the V's only,
  // and the facet is a shape of its own.
  GroupingRule one_group;
  one_group.join_distance = 2, one_group.closed_gap = 0;
  const std::vector<DrawingShape> split = correct_drawing(model, gem, o, one_group);
  ASSERT_EQ(split.size(), 2u);
  ASSERT_TRUE(split[0].result.has_value());
  EXPECT_EQ(split[0].result->shape, "diamond");
  EXPECT_EQ(split[0].strokes, (std::vector<int>{0, 1}));
  EXPECT_EQ(split[0].result->strokes, (std::vector<int>{0, 1}));
  EXPECT_EQ(split[1].strokes, (std::vector<int>{2}));
  // A group that is a shape as a whole stands for all its strokes.
  EXPECT_TRUE(correct_group(model, {top, bottom}, o).strokes.empty());
}

// A stroke and a dot beyond its end are a letter or a sign (an exclamation mark, an i), no line:
// its outline alone (the stroke) was a confident line, the dot left beside the straightened
// stroke, in a drawing too. A mark beside a line, not beyond its end, is not drawn into it and
// leaves it the line it is: joined, the mark lengthened the line by the pen-up gap (a
// confident line of both strokes, 0.84).
TEST(Outline, AStrokeAndADotBeyondItsEndAreASignButAMarkBesideALineLeavesItALine) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  const Stroke line = segment_stroke({{50, 0}, {50, 150}}, 0);
  const Stroke dot = segment_stroke({{48, 178}, {52, 180}, {50, 183}}, 600);  // a tick below it
  ShapeOptions o;
  ASSERT_EQ(group_strokes({line, dot}).size(), 1u);  // the dot starts near the line's end
  // (A dot closed by itself is a shape of its own.)
  EXPECT_EQ(group_strokes({line, segment_stroke({{48, 178}, {52, 180}, {50, 183}, {48, 178}}, 600)}).size(), 2u);
  EXPECT_TRUE(dotted_stroke({line, dot}));
  EXPECT_LT(correct_group(model, {line, dot}, o).confidence, kConfident);
  for (const DrawingShape& d : correct_drawing(model, {line, dot}, o))
    EXPECT_FALSE(d.result && d.result->confidence >= kConfident) << d.result->shape;
  // An i: the dot above a shorter stroke, a little aside, either stroke first.
  const Stroke stem = segment_stroke({{50, 60}, {50, 150}}, 0);
  const Stroke i_dot = segment_stroke({{54, 30}, {57, 27}}, 600);
  EXPECT_TRUE(dotted_stroke({stem, i_dot}));
  EXPECT_TRUE(dotted_stroke({i_dot, stem}));
  EXPECT_LT(correct_group(model, {stem, i_dot}, o).confidence, kConfident);

  // The mark beside the line's end, out of its line: the line, the mark left as drawn.
  const Stroke beside = segment_stroke({{78, 140}, {82, 142}, {80, 145}}, 600);
  EXPECT_FALSE(dotted_stroke({line, beside}));
  const ShapeResult r = correct_group(model, {line, beside}, o);
  EXPECT_EQ(r.shape, "line");
  EXPECT_GE(r.confidence, kConfident);
  EXPECT_EQ(r.strokes, (std::vector<int>{0}));
  // The line ends where its stroke does.
  double lowest = -INFINITY;
  for (const Point2& p : r.points) lowest = std::max(lowest, p.y);
  EXPECT_NEAR(lowest, 150, 3);
  // Two strokes of a line's size are no letter and its dot.
  EXPECT_FALSE(dotted_stroke({line, segment_stroke({{50, 170}, {50, 260}}, 600)}));
}

// Whether each stroke of a drawn style after the first starts or ends where an earlier one
// starts or ends (in the outline's units): what the grouping rule looks for.
bool end_to_end(const DrawnStyle& style) {
  for (std::size_t i = 1; i < style.strokes.size(); ++i) {
    bool meets = false;
    for (std::size_t j = 0; j < i; ++j)
      for (const Point2& a : {style.strokes[i].front(), style.strokes[i].back()})
        for (const Point2& b : {style.strokes[j].front(), style.strokes[j].back()}) meets = meets || distance(a, b) < 0.05;
    if (!meets) return false;
  }
  return true;
}

// How many of n human-like drawings in one drawn style of several strokes are grouped as one
// shape (and, each with a second one far away and later, as two).
int grouped_whole(const Vocabulary& builtin, int shape, const DrawnStyle& style, int n, std::uint64_t seed) {
  Vocabulary one = builtin;
  one.shapes[shape].drawn = {style};
  Rng rng(seed);
  int whole = 0;
  for (int i = 0; i < n; ++i) {
    HumanStrokeOptions o;
    o.roughness = rng.uniform(0.5, 1.0);
    const HumanDrawing h = human_like_drawing(one, shape, rng, o);
    EXPECT_EQ(h.strokes.size(), style.strokes.size());
    whole += group_strokes(h.strokes).size() == 1;
    std::vector<Stroke> two = h.strokes;
    for (Stroke st : human_like_drawing(one, shape, rng, o).strokes) {
      for (StrokePoint& p : st) p.x += 5000, p.t += 1e5;
      two.push_back(st);
    }
    EXPECT_GE(group_strokes(two).size(), 2u);
  }
  return whole;
}

// Human-like drawings in each drawn style whose strokes meet end to end (a heart as two
// halves, an arrow as a shaft and two barbs) are grouped as one shape; two far apart as two.
TEST(Grouping, EveryDrawnStyleOfStrokesMeetingEndToEndIsOneShape) {
  const Vocabulary builtin = builtin_vocabulary();
  int styles = 0;
  for (int s = 0; s < static_cast<int>(builtin.shapes.size()); ++s)
    for (const DrawnStyle& style : builtin.shapes[s].drawn) {
      if (style.strokes.size() < 2 || !end_to_end(style)) continue;
      ++styles;
      // Measured: 10/10 for each.
      EXPECT_GE(grouped_whole(builtin, s, style, 10, 10 + styles), 9)
          << builtin.shapes[s].name << " in " << style.strokes.size() << " strokes";
    }
  EXPECT_GE(styles, 2);  // the heart's two halves, the arrow's shaft and barbs
}

// An arrow drawn as a shaft and a head in one stroke (barb, tip, barb: the vocabulary's own
// arrow style) is one shape: the head's ends, its barbs, are 26% (small head) or 48% (large
// head) of the arrow's length from the tip, so continues_group looks at the head's tip too.
// Before it did, 8-10/10 and 0/10 were grouped, and correct_drawing corrected the shaft and
// the head each on its own.
TEST(Grouping, AnArrowDrawnAsAShaftAndAOneStrokeHeadIsOneShape) {
  const Vocabulary builtin = builtin_vocabulary();
  const int arrow = builtin.find("arrow");
  int styles = 0;
  for (const DrawnStyle& style : builtin.shapes[arrow].drawn) {
    if (style.strokes.size() < 2 || end_to_end(style)) continue;
    ++styles;
    EXPECT_GE(grouped_whole(builtin, arrow, style, 10, 50 + styles), 9) << "a head of " << style.strokes[1].size() << " points";
  }
  EXPECT_GE(styles, 1);
}

// An arrow whose head is small (barbs 8-12.5% of its length, at 35 degrees to the shaft), drawn
// as a shaft and a V or a shaft and two barbs, is one arrow, as it is drawn in one stroke. The
// head lay within a retrace's reach of the group's size of the shaft (8% of the extent), so it
// was left out of the chain as the shaft drawn over again, and the shaft alone was a line, as
// sure of itself as the whole was an arrow; a retrace now runs within 0.3 of its own size of the
// ink too, and the whole arrow wins over its shaft alone.
TEST(Grouping, AnArrowWithASmallHeadInSeveralStrokesIsOneArrow) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  for (const double head : {0.08, 0.1, 0.125})
    for (const double turn : {0.0, 30.0, 150.0}) {
      const double a = 35 * 3.14159265358979 / 180, b = head * 300;
      auto at = [&](double x, double y) { return turned_about({x, y}, {250, 300}, turn * 3.14159265358979 / 180); };
      const Point2 tail = at(100, 300), tip = at(400, 300), barb1 = at(400 - b * std::cos(a), 300 - b * std::sin(a)),
                   barb2 = at(400 - b * std::cos(a), 300 + b * std::sin(a));
      const std::vector<std::vector<Stroke>> drawings = {
          {segment_stroke({tail, tip}, 0), segment_stroke({barb1, tip, barb2}, 800)},
          {segment_stroke({tail, tip}, 0), segment_stroke({tip, barb1}, 800), segment_stroke({tip, barb2}, 1200)}};
      for (const std::vector<Stroke>& arrow : drawings) {
        const std::vector<DrawingShape> d = correct_drawing(model, arrow);
        ASSERT_EQ(d.size(), 1u) << head << " " << turn << " " << arrow.size();
        ASSERT_TRUE(d[0].result);
        EXPECT_EQ(d[0].result->shape, "arrow") << head << " " << turn << " " << arrow.size();
        EXPECT_GE(d[0].result->confidence, kConfident) << head << " " << turn << " " << arrow.size();
        EXPECT_EQ(d[0].strokes.size(), arrow.size());
      }
    }
}

// A double-headed arrow is not in the vocabulary: with small heads (a tenth to a sixth of its
// length) it was an arrow, 0.60-0.84 sure, its tail's head dropped. Ink spreading to both sides
// of an arrow's tail is a head there: no arrow (a single-headed one with a hook at its tail is
// still one, ShippedModel's arrows). Drawn in three strokes, the shaft may be a line on its own.
TEST(Grouping, ADoubleHeadedArrowIsNoArrow) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  for (const double head : {0.1, 0.15, 0.25}) {
    const double a = 30 * 3.14159265358979 / 180, b = head * 300, dx = b * std::cos(a), dy = b * std::sin(a);
    const Point2 tail{100, 300}, tip{400, 300};
    const Stroke one = segment_stroke({{100 + dx, 300 - dy}, tail, {100 + dx, 300 + dy}, tail, tip, {400 - dx, 300 - dy}, tip, {400 - dx, 300 + dy}}, 0);
    EXPECT_LT(correct(model, one).confidence, kConfident) << head;
    const std::vector<Stroke> three = {segment_stroke({tail, tip}, 0), segment_stroke({{400 - dx, 300 - dy}, tip, {400 - dx, 300 + dy}}, 800),
                                       segment_stroke({{100 + dx, 300 - dy}, tail, {100 + dx, 300 + dy}}, 1600)};
    for (const DrawingShape& d : correct_drawing(model, three))
      EXPECT_FALSE(d.result && d.result->shape == "arrow" && d.result->confidence >= kConfident) << head;
  }
}

// A human-like drawing of `name`, upright, its strokes; the generator's own.
std::vector<Stroke> drawn(const char* name, std::uint64_t seed, double roughness = 0.7) {
  const Vocabulary builtin = builtin_vocabulary();
  Vocabulary one = builtin;
  const int shape = builtin.find(name);
  one.shapes[shape].drawn.clear();  // its clean outline in one stroke
  Rng rng(seed);
  HumanStrokeOptions o;
  o.roughness = roughness, o.turn_probability = -1, o.turn_deg = 0;
  return human_like_drawing(one, shape, rng, o).strokes;
}

// The stroke drawn back the other way, `shift` of its extent across, later.
Stroke drawn_over(const Stroke& s, double shift) {
  Stroke back(s.rbegin(), s.rend());
  const double d = shift * extent(positions(s));
  for (StrokePoint& p : back) p.x += d, p.y += d, p.t = s.back().t + 400;
  return back;
}

TEST(Joining, ALineDrawnTwiceOverIsOneLine) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  int lines = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Stroke line = drawn("line", seed)[0];
    const std::vector<Stroke> twice = {line, drawn_over(line, 0.015)};
    const std::vector<char> retraced = retraced_strokes(twice);
    EXPECT_EQ(retraced[0] + retraced[1], 1);  // one of them, the other kept
    // Joined back and forth it would draw twice a line's ink, which no line does (kMaxInk).
    EXPECT_EQ(join_strokes(twice).size(), line.size());
    const ShapeResult r = correct_group(model, twice);
    lines += r.shape == "line" && r.confidence >= kConfident;
  }
  EXPECT_GE(lines, 9);  // measured: 10 of 10
  // A square's sides, a diamond's two V's and an x's two strokes go over nothing drawn.
  const Stroke a = segment_stroke({{0, 0}, {100, 100}}, 0), b = segment_stroke({{0, 100}, {100, 0}}, 300);
  EXPECT_EQ(retraced_strokes({a, b}), (std::vector<char>{0, 0}));
  const Stroke top = segment_stroke({{0, 50}, {50, 0}, {100, 50}}, 0);
  const Stroke bottom = segment_stroke({{0, 50}, {50, 100}, {100, 50}}, 500);
  EXPECT_EQ(retraced_strokes({top, bottom}), (std::vector<char>{0, 0}));
  // A square drawn once, then gone over again: one square.
  const Stroke square = drawn("square", 3)[0];
  const ShapeResult r = correct_group(model, {square, drawn_over(square, 0.01)});
  EXPECT_EQ(r.shape, "square");
  EXPECT_GE(r.confidence, kConfident);
}

// A line drawn in three strokes that overlap, the second one back the other way (the
// generator's line given that drawn style): joined end to end they fold back along the line
// (before band_midline: 0 of 10 lines, named arrow, heart or triangle). Every stroke lies in
// one straight band, so it is one line.
TEST(Band, ALineDrawnInThreeOverlappingStrokesIsOneLine) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  Vocabulary pieces = builtin_vocabulary();
  const int line = pieces.find("line");
  pieces.shapes[line].drawn = {{0, {{{-1, 0}, {0.3, 0}}, {{1, 0}, {-0.2, 0}}, {{-0.6, 0}, {1, 0}}}}};
  Rng rng(7);
  int lines = 0;
  for (int i = 0; i < 10; ++i) {
    HumanStrokeOptions o;
    o.roughness = rng.uniform(0.5, 1.0);
    const HumanDrawing h = human_like_drawing(pieces, line, rng, o);
    ASSERT_EQ(h.strokes.size(), 3u);
    EXPECT_TRUE(band_midline(h.strokes).has_value()) << "drawing " << i;
    const ShapeResult r = correct_group(model, h.strokes);
    lines += r.shape == "line" && r.confidence >= kConfident;
  }
  EXPECT_GE(lines, 9);  // measured: 10 of 10
}

// Strokes side by side, across each other or apart along a line are no band: an equals sign (two lines a third of
// their length apart), an x, a T, a plus, an arrow of a shaft and a head (each of the
// vocabulary's arrow styles in several strokes, small head and large), a square of four sides,
// a triangle of three, a dashed line (and an exclamation mark: Outline.AnExclamationMarks...).
// The equals sign is two lines; two pieces of one line that overlap are one band.
TEST(Band, AnEqualsSignACrossAnArrowAndASquareAreNoLine) {
  const Stroke top = segment_stroke({{0, 0}, {100, 0}}, 0), bottom = segment_stroke({{0, 33}, {100, 33}}, 300);
  EXPECT_FALSE(band_midline({top, bottom}));
  const std::vector<DrawingShape> equals = correct_drawing(testing_support::shipped_model("gan-cnmp.json"), {top, bottom});
  ASSERT_EQ(equals.size(), 2u);
  for (const DrawingShape& d : equals) {
    ASSERT_TRUE(d.result);
    EXPECT_EQ(d.result->shape, "line");
  }
  EXPECT_FALSE(band_midline({segment_stroke({{0, 0}, {100, 100}}, 0), segment_stroke({{0, 100}, {100, 0}}, 300)}));
  // Two dashes of a dashed line, a fifth of its length apart along it: marks apart.
  EXPECT_FALSE(band_midline({segment_stroke({{0, 0}, {40, 0}}, 0), segment_stroke({{60, 0}, {100, 0}}, 300)}));
  EXPECT_TRUE(band_midline({segment_stroke({{0, 0}, {60, 0}}, 0), segment_stroke({{40, 1}, {100, 1}}, 300)}));
  EXPECT_FALSE(band_midline({segment_stroke({{0, 0}, {100, 0}}, 0), segment_stroke({{50, 0}, {50, 100}}, 300)}));
  EXPECT_FALSE(band_midline({segment_stroke({{0, 50}, {100, 50}}, 0), segment_stroke({{50, 0}, {50, 100}}, 300)}));
  EXPECT_FALSE(band_midline({segment_stroke({{0, 0}, {100, 0}}, 0), segment_stroke({{100, 0}, {100, 100}}, 300),
                             segment_stroke({{100, 100}, {0, 100}}, 600), segment_stroke({{0, 100}, {0, 0}}, 900)}));
  EXPECT_FALSE(band_midline({segment_stroke({{0, 100}, {50, 0}}, 0), segment_stroke({{50, 0}, {100, 100}}, 300),
                             segment_stroke({{100, 100}, {0, 100}}, 600)}));
  const Vocabulary builtin = builtin_vocabulary();
  const int arrow = builtin.find("arrow");
  Rng rng(11);
  int styles = 0;
  for (const DrawnStyle& style : builtin.shapes[arrow].drawn) {
    if (style.strokes.size() < 2) continue;
    ++styles;
    Vocabulary one = builtin;
    one.shapes[arrow].drawn = {style};
    for (int i = 0; i < 20; ++i) {
      HumanStrokeOptions o;
      o.roughness = rng.uniform(0.5, 1.0);
      EXPECT_FALSE(band_midline(human_like_drawing(one, arrow, rng, o).strokes)) << "arrow style " << styles << ", drawing " << i;
    }
  }
  EXPECT_EQ(styles, 4);  // a one- and a two-stroke head, small and large
}

// Two straight lines side by side, joined end to end, make a loop whose other two sides are
// the pen-up jumps between them: no rectangle was drawn (an equals sign, a pause sign's bars),
// whatever their distance; the group is no shape, and the drawing is two lines. A polygon
// drawn in as few strokes with its sides in them stays one shape: a square as two L's, a
// hexagon as two halves of three sides each.
TEST(Grouping, TwoStraightLinesSideBySideAreNoRectangle) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  for (const double apart : {15.0, 20.0, 25.0, 30.0, 40.0})
    for (const bool upright : {false, true}) {
      auto at = [&](double along, double across) { return upright ? Point2{across, along} : Point2{along, across}; };
      const std::vector<Stroke> pair = {segment_stroke({at(0, 0), at(100, 0)}, 0), segment_stroke({at(0, apart), at(100, apart)}, 300)};
      EXPECT_LT(correct_group(model, pair).confidence, kConfident) << apart << (upright ? " upright" : "");
      for (const DrawingShape& d : correct_drawing(model, pair)) {
        ASSERT_TRUE(d.result);
        EXPECT_EQ(d.result->shape, "line") << apart << (upright ? " upright" : "");
      }
    }
  const ShapeResult square = correct_group(model, {segment_stroke({{0, 0}, {100, 0}, {100, 100}}, 0),
                                                   segment_stroke({{100, 100}, {0, 100}, {0, 0}}, 300)});
  EXPECT_EQ(square.shape, "square");
  EXPECT_GE(square.confidence, kConfident);
  Polyline corners;
  for (int k = 0; k <= 6; ++k) corners.push_back({50 + 50 * std::cos(testing_support::kPi * k / 3), 50 + 50 * std::sin(testing_support::kPi * k / 3)});
  const ShapeResult hexagon = correct_group(model, {segment_stroke({corners[0], corners[1], corners[2], corners[3]}, 0),
                                                    segment_stroke({corners[3], corners[4], corners[5], corners[6]}, 300)});
  EXPECT_EQ(hexagon.shape, "hexagon");
  EXPECT_GE(hexagon.confidence, kConfident);
}

// A D written as its stem and its bowl (stem first or last, narrow, round or wide, with and
// without a hand's tremor) is a letter: joined, stem and bowl are a loop that read as a circle,
// a hexagon, a triangle or a diamond (19 of 20 such D's were one). A polygon's strokes turn at
// its corners, not along an arc; a circle has no straight stroke a third of its length.
TEST(Grouping, ADOfAStemAndABowlIsNoShapeNorAreItsStrokes) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  for (const double width : {35.0, 50.0, 70.0})
    for (const bool stem_first : {true, false})
      for (const std::uint64_t seed : {0, 1, 2, 3}) {
        Polyline arc;
        for (int k = 0; k <= 40; ++k) {
          const double a = testing_support::kPi * (0.5 - k / 40.0);
          arc.push_back({width * std::cos(a), 50 - 50 * std::sin(a)});
        }
        const Stroke stem = segment_stroke({{0, 100}, {0, 0}}, 0), bowl = segment_stroke(arc, 400);
        std::vector<Stroke> d = stem_first ? std::vector<Stroke>{stem, bowl} : std::vector<Stroke>{bowl, stem};
        if (seed > 0) {
          Rng rng(seed);
          d = cli::with_tremor(d, 0.01, rng);
        }
        const std::string what = "width " + std::to_string(width) + (stem_first ? " stem first" : " bowl first") + " seed " + std::to_string(seed);
        const ShapeResult r = correct_group(model, d);
        EXPECT_LT(r.confidence, kConfident) << what << ": " << r.shape << " " << r.confidence;
        // In a drawing its stem is no line either: the bowl joined to it is no shape, and the
        // two are one letter, left as drawn.
        for (const DrawingShape& s : correct_drawing(model, d))
          if (s.result) EXPECT_LT(s.result->confidence, kConfident) << what << ": " << s.result->shape;
      }
  // A circle of two arcs and a triangle of a side and two are still shapes.
  Polyline left, right;
  for (int k = 0; k <= 40; ++k) {
    const double a = testing_support::kPi * (0.5 + k / 40.0), b = testing_support::kPi * (1.5 + k / 40.0);
    left.push_back({50 + 50 * std::cos(a), 50 - 50 * std::sin(a)});
    right.push_back({50 + 50 * std::cos(b), 50 - 50 * std::sin(b)});
  }
  const ShapeResult circle = correct_group(model, {segment_stroke(left, 0), segment_stroke(right, 400)});
  EXPECT_EQ(circle.shape, "circle");
  EXPECT_GE(circle.confidence, kConfident);
  const ShapeResult triangle = correct_group(model, {segment_stroke({{0, 100}, {0, 0}}, 0), segment_stroke({{0, 0}, {80, 50}, {0, 100}}, 400)});
  EXPECT_EQ(triangle.shape, "triangle");
  EXPECT_GE(triangle.confidence, kConfident);
}

// A human-like square cut into its four sides at a quarter of its length each, given in the
// order top, bottom, right, left with every other one turned round.
TEST(Joining, ASquareDrawnAsFourSidesInMixedOrderAndDirectionsIsOneSquare) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  int squares = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Stroke whole = drawn("square", 20 + seed)[0];
    const Polyline line = positions(whole);
    std::vector<double> along{0};
    for (std::size_t i = 1; i < line.size(); ++i) along.push_back(along.back() + distance(line[i - 1], line[i]));
    std::vector<Stroke> sides(4);
    for (std::size_t i = 0; i < whole.size(); ++i)
      sides[std::min<std::size_t>(3, static_cast<std::size_t>(4 * along[i] / along.back()))].push_back(whole[i]);
    std::vector<Stroke> mixed = {sides[0], sides[2], sides[1], sides[3]};
    for (const int k : {1, 3}) {  // turned round, its times still in order
      const Stroke forth = mixed[k];
      for (std::size_t i = 0; i < forth.size(); ++i) mixed[k][i].x = forth[forth.size() - 1 - i].x, mixed[k][i].y = forth[forth.size() - 1 - i].y;
    }
    // Joined, the pen-up jumps are the gaps between the sides, not jumps across the square.
    const Polyline joined = positions(join_strokes(mixed));
    double longest = 0;
    for (std::size_t i = 1; i < joined.size(); ++i) longest = std::max(longest, distance(joined[i - 1], joined[i]));
    EXPECT_LT(longest, 0.2 * extent(joined)) << "seed " << seed;
    const ShapeResult r = correct_group(model, mixed);
    squares += r.shape == "square" && r.confidence >= kConfident;
  }
  EXPECT_GE(squares, 9);
}

// A box drawn as four straight strokes, each running past the corners at both of its ends by
// `over` of the box's short side, in the order top, left, bottom, right, every other one the
// other way round; turned by `turn_deg` about its centre.
std::vector<Stroke> box_crossing_at_its_corners(double w, double h, double over, double turn_deg) {
  auto at = [&](double x, double y) { return turned_about({300 + x, 300 + y}, {300, 300}, turn_deg * 3.14159265358979323846 / 180); };
  const double e = over * std::min(w, h), x = w / 2, y = h / 2;
  return {segment_stroke({at(-x - e, -y), at(x + e, -y)}, 0), segment_stroke({at(-x, -y - e), at(-x, y + e)}, 500),
          segment_stroke({at(x + e, y), at(-x - e, y)}, 1000), segment_stroke({at(x, y + e), at(x, -y - e)}, 1500)};
}

// Joined, the sides of a box that cross at its corners made a loop crossing itself at every
// corner, and the box was a star (a pentagram crosses itself five times; 39 of 40 generated
// boxes whose sides ran 15% of the short side past the corners, all of them at 25%); at 8%,
// each side lay inside the hull of the other three (their ends past it) and one side alone was
// a line (4 of 40). The chain now cuts a stroke's tail and the next one's head where they
// cross (within kOvershootShare of each), and an open mark leaves out no stroke but dots. An X
// (two strokes crossing in the middle) is joined whole.
TEST(Joining, ABoxOfFourStrokesCrossingAtItsCornersIsASquare) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  for (const double over : {0.08, 0.15, 0.25})
    for (const double turn : {0.0, 30.0, 90.0}) {
      const std::vector<Stroke> box = box_crossing_at_its_corners(160, 100, over, turn);
      EXPECT_EQ(self_crossings(positions(join_strokes(box))), 0) << over << " " << turn;
      const ShapeResult r = correct_group(model, box);
      EXPECT_EQ(r.shape, "square") << over << " " << turn;
      EXPECT_GE(r.confidence, kConfident) << over << " " << turn;
      EXPECT_TRUE(r.strokes.empty()) << over << " " << turn;  // it stands for every side
    }
  const std::vector<Stroke> x = {segment_stroke({{0, 0}, {100, 100}}, 0), segment_stroke({{100, 0}, {0, 100}}, 500)};
  EXPECT_EQ(join_strokes(x).size(), x[0].size() + x[1].size());
}

// A box drawn top, bottom, then its sides: the bottom meets no end of the top, so grouping in
// drawing order starts a new shape there, and the drawing was a line and three sides (three
// lines: not sure enough of a square), 8-15 of 40 generated boxes drawn so. Two groups one
// after the other that together are one closed shape are that shape. A line drawn well below
// a square stays a line beside it.
TEST(Grouping, ABoxDrawnTopBottomThenItsSidesIsOneSquare) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  const std::vector<Stroke> box = {segment_stroke({{100, 100}, {260, 100}}, 0), segment_stroke({{260, 200}, {100, 200}}, 500),
                                   segment_stroke({{100, 200}, {100, 100}}, 1000), segment_stroke({{260, 100}, {260, 200}}, 1500)};
  ASSERT_EQ(group_strokes(box).size(), 2u);  // (the top alone, the rest together)
  const std::vector<DrawingShape> d = correct_drawing(model, box);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].strokes, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_TRUE(d[0].result);
  EXPECT_EQ(d[0].result->shape, "square");
  EXPECT_GE(d[0].result->confidence, kConfident);

  const std::vector<Stroke> square_and_line = {
      segment_stroke({{100, 100}, {200, 100}, {200, 200}, {100, 200}, {100, 100}}, 0),
      segment_stroke({{100, 300}, {200, 300}}, 1000)};
  const std::vector<DrawingShape> two = correct_drawing(model, square_and_line);
  ASSERT_EQ(two.size(), 2u);
  ASSERT_TRUE(two[0].result && two[1].result);
  EXPECT_EQ(two[0].result->shape, "square");
  EXPECT_EQ(two[1].result->shape, "line");
}

// A hexagon drawn side by side out of order (its top, its bottom, then its sides two at a time,
// pausing after each): grouping in drawing order makes four groups (the top, the bottom, each
// pair of sides), and no two of them one after the other are a closed shape, so the drawing was
// six lines. Up to kMergedRun groups in a row that together are one closed shape are that shape.
// But not where the run is part of something more: an octagon drawn long sides first, then its
// corners, stays eight lines (its first four sides are a square whose corners nobody drew), and
// a hash sign's last three lines are no square (the first line, drawn just before, joined on
// takes the square away; realeval --written's hash signs).
TEST(Grouping, AHexagonDrawnSideBySideOutOfOrderIsOneHexagon) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  std::vector<Point2> corner;
  for (int k = 0; k < 6; ++k) corner.push_back({300 + 100 * std::cos(k * 3.14159265358979 / 3), 300 - 100 * std::sin(k * 3.14159265358979 / 3)});
  // top, bottom, then the left pair and the right pair, or the right pair first
  for (const std::vector<int>& sides : {std::vector<int>{1, 4, 2, 3, 0, 5}, std::vector<int>{1, 4, 0, 5, 2, 3}}) {
    std::vector<Stroke> hexagon;
    for (std::size_t i = 0; i < sides.size(); ++i)
      hexagon.push_back(segment_stroke({corner[sides[i]], corner[(sides[i] + 1) % 6]}, 700.0 * i));
    ASSERT_EQ(group_strokes(hexagon).size(), 4u);
    const std::vector<DrawingShape> d = correct_drawing(model, hexagon);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].strokes, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    ASSERT_TRUE(d[0].result);
    EXPECT_EQ(d[0].result->shape, "hexagon");
    EXPECT_GE(d[0].result->confidence, kConfident);
  }

  // (a 300 px box, its corners cut 0.2 of its side off, each side 6 px short of them)
  const double c = 60, g = 6, s = 300;
  const std::vector<std::pair<Point2, Point2>> octagon = {
      {{c + g, 0}, {s - c - g, 0}}, {{c + g, s}, {s - c - g, s}}, {{s, c + g}, {s, s - c - g}}, {{0, c + g}, {0, s - c - g}},
      {{s - c + g, g}, {s - g, c - g}}, {{c - g, g}, {g, c - g}}, {{g, s - c + g}, {c - g, s - g}}, {{s - g, s - c + g}, {s - c + g, s - g}}};
  std::vector<Stroke> sides;
  for (const auto& [a, b] : octagon) sides.push_back(segment_stroke({{100 + a.x, 100 + a.y}, {100 + b.x, 100 + b.y}}, 500.0 * sides.size()));
  for (const DrawingShape& d : correct_drawing(model, sides)) {
    EXPECT_EQ(d.strokes.size(), 1u);
    ASSERT_TRUE(d.result);
    EXPECT_EQ(d.result->shape, "line");
  }

  int hashes = 0;
  for (const std::uint64_t seed : {1, 2, 3})
    for (const cli::WrittenMark& mark : cli::written_marks(seed)) {
      if (mark.name != "hash") continue;
      for (const Drawing& hash : mark.drawings) {
        ++hashes;
        for (const DrawingShape& d : correct_drawing(model, hash))
          EXPECT_FALSE(d.result && d.result->closed && d.result->confidence >= kConfident) << "seed " << seed;
      }
    }
  EXPECT_EQ(hashes, 18);
}

// A circle sketched in four arcs, each begun 45 degrees back along the one before (either way
// round), is one group and one circle, as a line drawn on in overlapping pieces is one group;
// a T's stem, begun on its bar and running across it, and a branch off a line join nothing.
TEST(Grouping, ACircleSketchedInOverlappingArcsIsOneCircle) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  for (const double dir : {1.0, -1.0}) {
    std::vector<Stroke> arcs;
    for (int k = 0; k < 4; ++k) {
      Stroke arc;
      for (int i = 0; i <= 30; ++i) {
        const double a = dir * (90 * k - 22.5 + 135.0 * i / 30) * 3.14159265358979 / 180;
        arc.push_back({300 + 100 * std::cos(a), 300 + 100 * std::sin(a), 600.0 * k + 10 * i});
      }
      arcs.push_back(arc);
    }
    EXPECT_EQ(group_strokes(arcs).size(), 1u);
    const std::vector<DrawingShape> d = correct_drawing(model, arcs);
    ASSERT_EQ(d.size(), 1u);
    ASSERT_TRUE(d[0].result);
    EXPECT_EQ(d[0].result->shape, "circle");
  }
  const std::vector<Stroke> t = {segment_stroke({{100, 100}, {300, 100}}, 0), segment_stroke({{200, 100}, {200, 300}}, 500)};
  EXPECT_FALSE(continues_group({t[0]}, t[1]));
  const std::vector<Stroke> fork = {segment_stroke({{100, 100}, {300, 100}}, 0), segment_stroke({{220, 100}, {290, 200}}, 500)};
  EXPECT_FALSE(continues_group({fork[0]}, fork[1]));  // (a branch off it, turned 55 degrees)
  const std::vector<Stroke> on = {segment_stroke({{100, 100}, {300, 100}}, 0), segment_stroke({{200, 102}, {400, 102}}, 500)};
  EXPECT_TRUE(continues_group({on[0]}, on[1]));  // (a line drawn on in overlapping pieces)
}

// A human-like one-stroke drawing cut into `pieces` strokes at uneven places, each cut point
// in both pieces (the pen lifted and put down again there).
std::vector<Stroke> cut_into(const Stroke& whole, int pieces, Rng& rng) {
  std::vector<std::size_t> cuts{0};
  for (int c = 1; c < pieces; ++c)
    cuts.push_back(static_cast<std::size_t>(whole.size() * (c + rng.uniform(-0.3, 0.3)) / pieces));
  cuts.push_back(whole.size() - 1);
  std::vector<Stroke> out;
  for (int c = 0; c < pieces; ++c) out.emplace_back(whole.begin() + cuts[c], whole.begin() + cuts[c + 1] + 1);
  return out;
}

// Points a piece drawn the other way: its positions reversed, its times still in order.
Stroke turned_round(const Stroke& s) {
  Stroke back = s;
  for (std::size_t i = 0; i < s.size(); ++i) back[i].x = s[s.size() - 1 - i].x, back[i].y = s[s.size() - 1 - i].y;
  return back;
}

// People draw a shape's sides in any order: each shape of the vocabulary drawn in one stroke,
// cut into 2-4 pieces given in a random order and direction, is one shape. The chain built
// stroke by stroke from the first piece jumped across the shape when the first piece lay in
// the middle of the path (a line drawn middle first, then extended at both ends: back and
// forth, twice a line's ink).
TEST(Joining, AShapeCutIntoPiecesInAnyOrderAndDirectionIsOneShape) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  Rng rng(31);
  for (const char* name : {"circle", "square", "triangle", "diamond", "hexagon", "star", "heart", "line"}) {
    int right = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      std::vector<Stroke> pieces = cut_into(drawn(name, 40 + seed)[0], std::string(name) == "line" ? 3 : rng.integer(2, 4), rng);
      for (std::size_t i = pieces.size() - 1; i > 0; --i) std::swap(pieces[i], pieces[rng.integer(0, static_cast<int>(i))]);
      for (Stroke& p : pieces)
        if (rng.uniform(0, 1) < 0.5) p = turned_round(p);
      const ShapeResult r = correct_group(model, pieces);
      right += r.shape == name && r.confidence >= kConfident;
    }
    EXPECT_GE(right, 9) << name;
  }
  // A line drawn middle first, then extended to the left and to the right: joined with no
  // pen-up jump longer than the gaps between the pieces, and a line.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const std::vector<Stroke> thirds = cut_into(drawn("line", 60 + seed)[0], 3, rng);
    const std::vector<Stroke> middle_first = {thirds[1], turned_round(thirds[0]), thirds[2]};
    const Polyline joined = positions(join_strokes(middle_first));
    double longest = 0;
    for (std::size_t i = 1; i < joined.size(); ++i) longest = std::max(longest, distance(joined[i - 1], joined[i]));
    EXPECT_LT(longest, 0.2 * extent(joined)) << "seed " << seed;
    const ShapeResult r = correct_group(model, middle_first);
    EXPECT_EQ(r.shape, "line") << "seed " << seed;
    EXPECT_GE(r.confidence, kConfident) << "seed " << seed;
  }
}

// The chain starts with the pen's first stroke, unless another start saves pen-up travel.
TEST(Joining, TheChainStartsWithTheFirstStrokeUnlessAnotherStartIsShorter) {
  // A line's middle, then its left and right ends: starting from the middle would jump.
  const Stroke middle = segment_stroke({{40, 0}, {60, 0}}, 0), left = segment_stroke({{38, 0}, {0, 0}}, 300),
               right = segment_stroke({{62, 0}, {100, 0}}, 600);
  const Stroke j = join_strokes({middle, left, right});
  EXPECT_EQ(std::min(j.front().x, j.back().x), 0);
  EXPECT_EQ(std::max(j.front().x, j.back().x), 100);
  // A square's sides from the top, the last one nearly closing it: from the first stroke.
  const Stroke top = segment_stroke({{0, 0}, {100, 0}}, 0), right_side = segment_stroke({{100, 2}, {100, 100}}, 300),
               bottom = segment_stroke({{100, 100}, {0, 100}}, 600), left_side = segment_stroke({{0, 100}, {0, 3}}, 900);
  const Stroke sq = join_strokes({top, right_side, bottom, left_side});
  EXPECT_EQ(sq.front().x, 0);
  EXPECT_EQ(sq.front().y, 0);
}

// A stroke that goes over another a little aside (6% of the drawing's size: a side gone over
// again by a hand, a finger) is left out of the join; at 5% it was joined in, back along the
// side, and (chained where it costs least travel) most shapes with it were no shape.
TEST(Joining, AStrokeGoneOverAgainALittleAsideIsLeftOut) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  Rng rng(5);
  int right = 0, tried = 0;
  for (const char* name : {"circle", "square", "triangle", "diamond", "hexagon", "line"})
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      std::vector<Stroke> pieces = cut_into(drawn(name, 80 + seed)[0], 2, rng);
      pieces.push_back(drawn_over(pieces[0], 0.06 / std::sqrt(2.0)));  // moved 6% of its extent
      const std::vector<char> retraced = retraced_strokes(pieces);
      EXPECT_EQ(retraced[0] + retraced[2], 1) << name << " seed " << seed;
      const ShapeResult r = correct_group(model, pieces);
      right += r.shape == name && r.confidence >= kConfident, ++tried;
    }
  EXPECT_GE(right, tried - 2);
}

// A stroke's samples say nothing of where it lies: a facet whose device samples crowd where
// it meets the outline (the pen slowed there, or the stroke was simplified to its corners)
// is still inside the outline.
TEST(Outline, AStrokeIsInsideByItsLengthNotByWhereItsSamplesCrowd) {
  const Stroke top = segment_stroke({{0, 50}, {50, 0}, {100, 50}}, 0);
  const Stroke bottom = segment_stroke({{100, 50}, {50, 110}, {0, 50}}, 400);
  Stroke facet = segment_stroke({{50, 40}, {50, 104}}, 800);  // from the middle to the bottom corner
  const Stroke slowed = segment_stroke({{50, 100}, {50, 104}}, 900);
  for (int k = 0; k < 4; ++k) facet.insert(facet.end(), slowed.begin(), slowed.end());
  for (StrokePoint& p : facet) p.t = NAN;  // (its times would run back)
  EXPECT_EQ(outline_strokes({top, bottom, facet}), (std::vector<int>{0, 1}));
}

// Detail inside a shape (a gem's facets, a face's features) does not stop its outline being
// the shape, also when the whole group with them is confidently some other shape: each shape
// of the vocabulary cut into 2-4 pieces with two chords across it is corrected by its outline,
// the chords left as drawn.
TEST(Outline, DetailStrokesInsideAnyShapeLeaveItsOutlineTheShape) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  Rng rng(17);
  for (const char* name : {"circle", "square", "triangle", "diamond", "hexagon", "star", "heart"}) {
    int right = 0, as_outline = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Stroke whole = drawn(name, 100 + seed)[0];
      std::vector<Stroke> strokes = cut_into(whole, rng.integer(2, 4), rng);
      const std::size_t outline = strokes.size();
      const Polyline line = positions(whole);
      for (int c = 0; c < 2; ++c) {  // across it, between two points of the outline, 8% short of each
        const int n = static_cast<int>(line.size()), i = rng.integer(0, n - 1);
        const Point2 a = line[i], b = line[(i + static_cast<int>(rng.uniform(0.3, 0.7) * n)) % n];
        const Point2 m{(a.x + b.x) / 2, (a.y + b.y) / 2};
        strokes.push_back(segment_stroke({{a.x + 0.08 * (m.x - a.x), a.y + 0.08 * (m.y - a.y)},
                                          {b.x + 0.08 * (m.x - b.x), b.y + 0.08 * (m.y - b.y)}},
                                         whole.back().t + 500 * (c + 1)));
      }
      const ShapeResult r = correct_group(model, strokes);
      right += r.shape == name && r.confidence >= kConfident;
      std::vector<int> first(outline);
      for (std::size_t i = 0; i < outline; ++i) first[i] = static_cast<int>(i);
      as_outline += r.strokes == first;
    }
    // measured: named rightly 9-10 of 10 each, standing for the outline's strokes alone 7-10
    EXPECT_GE(right, 8) << name;
    EXPECT_GE(as_outline, 6) << name;
  }
}

// Lines drawn one soon after another that cross in their middles are a sign written in
// strokes (an x, a plus, a hash), left as drawn as the one-stroke x is, and so are lines joined
// at their middles by a line between them (an H, an I); a diagram's lines that meet at their
// ends (an L), end on another (a T), cross near their ends (a box's sides drawn past its
// corners, on their own) or cross but were drawn apart stay lines. (realeval --written, split column: X, plus, asterisk and hash 0 of 12 -> 12 of 12.)
TEST(Grouping, LinesCrossingOrJoinedAtTheirMiddlesAreWritingLeftAsDrawn) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  auto lines = [](const std::vector<std::pair<Point2, Point2>>& ends) {
    std::vector<Stroke> strokes;
    for (const auto& [a, b] : ends) strokes.push_back(segment_stroke({a, b}, 400.0 * strokes.size()));
    return strokes;
  };
  auto confident_lines = [&](const std::vector<Stroke>& strokes) {
    int n = 0;
    for (const DrawingShape& d : correct_drawing(model, strokes))
      n += d.result && d.result->shape == "line" && d.result->confidence >= kConfident;
    return n;
  };
  const std::vector<Stroke> x = lines({{{100, 100}, {200, 200}}, {{200, 100}, {100, 200}}});
  const std::vector<Stroke> plus = lines({{{150, 100}, {150, 200}}, {{100, 150}, {200, 150}}});
  const std::vector<Stroke> hash = lines({{{130, 100}, {130, 200}}, {{170, 100}, {170, 200}},
                                          {{100, 130}, {200, 130}}, {{100, 170}, {200, 170}}});
  // and lines joined at their middles by a line between them: an H (stems, then its bar), an I
  const std::vector<Stroke> h = lines({{{100, 100}, {100, 200}}, {{160, 100}, {160, 200}}, {{102, 150}, {158, 152}}});
  const std::vector<Stroke> i = lines({{{150, 100}, {150, 200}}, {{120, 100}, {180, 100}}, {{120, 200}, {180, 200}}});
  for (const std::vector<Stroke>* sign : {&x, &plus, &hash, &h, &i}) {
    const std::vector<DrawingShape> d = correct_drawing(model, *sign);
    EXPECT_EQ(d.size(), sign->size());  // each line its own, found and then left
    EXPECT_EQ(confident_lines(*sign), 0);
  }
  EXPECT_EQ(confident_lines(lines({{{100, 100}, {100, 300}}, {{100, 300}, {300, 300}}})), 2);  // an L
  EXPECT_EQ(confident_lines(lines({{{100, 100}, {300, 100}}, {{200, 100}, {200, 300}}})), 2);  // a T
  // an H's bar joining only one stem (the other drawn from the bar's end: a T beside an L)
  EXPECT_EQ(confident_lines(lines({{{100, 100}, {100, 200}}, {{160, 150}, {160, 250}}, {{100, 150}, {160, 150}}})), 3);
  // crossing 10% of each from an end: a corner drawn past
  EXPECT_EQ(confident_lines(lines({{{80, 100}, {300, 100}}, {{100, 80}, {100, 300}}})), 2);
  // Two lines of a diagram that cross, drawn apart: four strokes between them, or a pause of 5 s.
  std::vector<Stroke> apart = lines({{{100, 100}, {200, 200}}, {{400, 100}, {400, 150}}, {{450, 100}, {450, 150}},
                                     {{500, 100}, {500, 150}}, {{550, 100}, {550, 150}}, {{200, 100}, {100, 200}}});
  EXPECT_EQ(confident_lines(apart), 6);
  std::vector<Stroke> later = x;
  for (StrokePoint& p : later[1]) p.t += 5000;
  EXPECT_EQ(confident_lines(later), 2);

  // and the rule itself, on lines' results (times unknown: drawn soon enough)
  std::vector<DrawingShape> shapes(2);
  for (DrawingShape& d : shapes) d.result = ShapeResult{}, d.result->shape = "line", d.result->closed = false, d.result->confidence = 0.9;
  shapes[0].strokes = {0}, shapes[1].strokes = {1};
  shapes[0].result->points = {{0, 0}, {10, 10}};
  shapes[1].result->points = {{10, 0}, {0, 10}};
  const std::vector<Stroke> drawn = {{{0, 0, NAN}, {10, 10, NAN}}, {{10, 0, NAN}, {0, 10, NAN}}};
  leave_crossed_lines(shapes, drawn, 2);
  EXPECT_EQ(shapes[0].result->confidence, 0);
  EXPECT_EQ(shapes[1].result->confidence, 0);
  shapes[0].result->confidence = shapes[1].result->confidence = 0.9;
  leave_crossed_lines(shapes, drawn, 1);  // fewer than 1 stroke apart: none is
  EXPECT_EQ(shapes[0].result->confidence, 0.9);
  shapes[1].result->points = {{1, -1}, {1.5, -2}};  // apart: nothing left
  leave_crossed_lines(shapes, drawn, 2);
  EXPECT_EQ(shapes[0].result->confidence, 0.9);
}

// An F written as its top arm and stem in one stroke, then its middle bar from the stem: the
// stroke is no shape, and the bar, a line whose end lies on it, is part of the letter, left as
// drawn; so is an A's bar across its caret, and a K's stem under the corner of its "<". A
// connector from a box's side stays a line, and so does a bar drawn on a stroke left as drawn
// 5 s before.
TEST(Grouping, ALineDrawnOnAStrokeLeftAsDrawnIsPartOfIt) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  auto confident = [&](const std::vector<Stroke>& strokes) {
    std::vector<std::string> names;
    for (const DrawingShape& d : correct_drawing(model, strokes))
      if (d.result && d.result->confidence >= kConfident) names.push_back(d.result->shape);
    return names;
  };
  const std::vector<Stroke> f = {segment_stroke({{200, 100}, {100, 100}, {100, 200}}, 0),
                                 segment_stroke({{101, 150}, {170, 150}}, 400)};
  const std::vector<Stroke> a = {segment_stroke({{100, 200}, {150, 100}, {200, 200}}, 0),
                                 segment_stroke({{123, 155}, {177, 155}}, 400)};
  ASSERT_TRUE(confident({f[0]}).empty());  // (the stroke alone is no shape)
  ASSERT_EQ(confident({f[1]}), std::vector<std::string>{"line"});
  EXPECT_TRUE(confident(f).empty());
  EXPECT_TRUE(confident(a).empty());
  // a K: its stem, then its "<" whose corner is on the stem
  EXPECT_TRUE(confident({segment_stroke({{100, 100}, {100, 200}}, 0),
                         segment_stroke({{170, 100}, {101, 150}, {170, 200}}, 400)}).empty());
  const Stroke box = segment_stroke({{100, 100}, {200, 100}, {200, 200}, {100, 200}, {100, 100}}, 0);
  const std::vector<std::string> box_and_line = {"square", "line"};
  EXPECT_EQ(confident({box, segment_stroke({{200, 150}, {320, 150}}, 400)}), box_and_line);
  std::vector<Stroke> later = f;
  for (StrokePoint& p : later[1]) p.t += 5000;
  EXPECT_EQ(confident(later), std::vector<std::string>{"line"});
}

TEST(Grouping, ALongPauseStartsANewShape) {
  const Stroke a = segment_stroke({{0, 0}, {100, 0}}, 0);
  const Stroke b = segment_stroke({{100, 0}, {100, 100}}, 10000);  // 10 s later
  EXPECT_FALSE(continues_group({a}, b));
  const Stroke c = segment_stroke({{100, 0}, {100, 100}}, 300);
  EXPECT_TRUE(continues_group({a}, c));
}

TEST(Grouping, BadGroupsAreRefusedClearly) {
  EXPECT_THROW(join_strokes({}), InputError);
  EXPECT_THROW(join_strokes({Stroke{}}), InputError);
  std::vector<Stroke> many(kMaxGroupStrokes + 1, segment_stroke({{0, 0}, {1, 1}}, 0));
  EXPECT_THROW(join_strokes(many), InputError);
  // Hundreds of strokes in a drawing are fine (each a short dash far from the last).
  std::vector<Stroke> dashes;
  for (int i = 0; i < 300; ++i) dashes.push_back(segment_stroke({{i * 50.0, 0}, {i * 50.0 + 5, 0}}, i * 3000.0));
  EXPECT_EQ(group_strokes(dashes).size(), 300u);
  // One-point strokes can join groups but never crash.
  const Stroke dot{{5, 5, 0}};
  EXPECT_NO_THROW(group_strokes({dot, dot, segment_stroke({{0, 0}, {9, 9}}, 100)}));
}

}  // namespace
}  // namespace gancnmp
