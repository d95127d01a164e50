// The results pipeline's written marks (tools/written_marks.hpp): letters, digits and signs
// drawn by formula as they are meant (sizes, turns, either way round), the same for a seed, and
// the shipped model leaving them as drawn (what `gancnmp realeval --written` reports).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gancnmp.hpp"
#include "test_support.hpp"
#include "written_marks.hpp"

namespace gancnmp::cli {
namespace {

Polyline ink(const Drawing& d) {
  Polyline all;
  for (const Stroke& s : d)
    for (const StrokePoint& p : s) all.push_back({p.x, p.y});
  return all;
}

TEST(WrittenMarks, AreWrittenAtTheirSizesEitherWayRoundTheSameForASeed) {
  const std::vector<WrittenMark> marks = written_marks(7), again = written_marks(7), other = written_marks(8);
  ASSERT_GE(marks.size(), 50u);
  ASSERT_EQ(marks.size(), again.size());
  bool differs = false;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const WrittenMark& m = marks[i];
    ASSERT_EQ(m.drawings.size(), 6u) << m.name;
    for (std::size_t k = 0; k < m.drawings.size(); ++k) {
      const Drawing& d = m.drawings[k];
      ASSERT_EQ(d.size(), m.drawings.front().size()) << m.name;  // every writing has the glyph's strokes
      const Polyline all = ink(d);
      for (const Point2& p : all) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << m.name;
      // Its box's long side 60-150 px before the turn (at most sqrt 2 times that after it), give
      // or take the jitter (0.8 px a point); its points a few percent of that apart.
      EXPECT_GE(extent(all), 60 / std::sqrt(2.0) - 4) << m.name;
      EXPECT_LE(extent(all), 150 * std::sqrt(2.0) + 4) << m.name;
      for (const Stroke& s : d)
        for (std::size_t j = 1; j < s.size(); ++j) {
          EXPECT_LE(distance({s[j - 1].x, s[j - 1].y}, {s[j].x, s[j].y}), 0.04 * extent(all) + 6) << m.name;
          EXPECT_GT(s[j].t, s[j - 1].t) << m.name;
        }
      EXPECT_EQ(again[i].drawings[k].front().front().x, d.front().front().x) << m.name;
      differs = differs || other[i].drawings[k].front().front().x != d.front().front().x;
    }
    // Every other writing goes the other way round: its first stroke starts where the one
    // before's ended, as far as the glyph's shape is concerned (both upright writings here).
    const Drawing &forth = m.drawings[0], &back = m.drawings[1];
    const Polyline f = ink({forth.front()}), b = ink({back.front()});
    const double fx = (f.front().x - f.back().x) / extent(f), bx = (b.front().x - b.back().x) / extent(b);
    const double fy = (f.front().y - f.back().y) / extent(f), by = (b.front().y - b.back().y) / extent(b);
    if (std::hypot(fx, fy) > 0.5) EXPECT_LT(fx * bx + fy * by, 0) << m.name;  // ends apart: the other way
  }
  EXPECT_TRUE(differs);
}

// 19 in 20 written marks are left as drawn (`realeval --written`: 96.9% at seed 1; 84.7% before
// the session-18 rules), every D written as its stem and its bowl, narrow or not, stem first
// or not, and 5 of 6 of each D and big-bowled P written in one stroke (their stems a straight
// side no circle or hexagon has: 1 of 6 D's and P's was left without that).
TEST(WrittenMarks, TheShippedModelLeavesNineteenInTwentyAsDrawn) {
  const Model& model = testing_support::shipped_model("gan-cnmp.json");
  int left = 0, n = 0;
  for (const WrittenMark& m : written_marks(1)) {
    const int mark_left = judge_written(model, m).left;
    if (m.name.rfind("D (", 0) == 0 || m.name.rfind("D narrow (", 0) == 0) EXPECT_EQ(mark_left, 6) << m.name;
    if (m.name == "D" || m.name == "D from the top" || m.name == "P big bowl") EXPECT_GE(mark_left, 5) << m.name;
    left += mark_left, n += static_cast<int>(m.drawings.size());
  }
  std::printf("[ written marks ] left as drawn: %d of %d\n", left, n);
  EXPECT_GE(left, 0.95 * n);
}

}  // namespace
}  // namespace gancnmp::cli
