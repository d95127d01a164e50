// The results pipeline's device-like perturbations (tools/perturbations.hpp) each do what they
// say on hand-made drawings, the same for a seed; and realeval --perturb's "none" row is
// realeval's own figures (tools/perturbed_eval.hpp against tools/real_measures.hpp).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "gancnmp.hpp"
#include "perturbations.hpp"
#include "perturbed_eval.hpp"
#include "real_measures.hpp"
#include "real_sets.hpp"
#include "shapes.hpp"
#include "test_support.hpp"

namespace gancnmp::cli {
namespace {

using testing_support::shipped_model;

// An L and a bent line beside it, with times: two strokes, box x 10..70, y 20..80.
Drawing hand_made() {
  return {{{10, 20, 0}, {30, 20, 10}, {30, 60, 30}, {10, 60, 40}},
          {{50, 40, 100}, {70, 40, 120}, {70, 80, 150}}};
}

const Perturbation& named(const std::string& name) {
  for (const Perturbation& p : perturbations())
    if (name == p.name) return p;
  throw std::runtime_error("no perturbation '" + name + "'");
}

bool same(const Drawing& a, const Drawing& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].size() != b[i].size()) return false;
    for (std::size_t k = 0; k < a[i].size(); ++k) {
      const StrokePoint &p = a[i][k], &q = b[i][k];
      if (p.x != q.x || p.y != q.y || !(p.t == q.t || (std::isnan(p.t) && std::isnan(q.t)))) return false;
    }
  }
  return true;
}

// `flipped` is `d` mirrored about its box centre (40, 50): in x, in y, or both; times kept.
void expect_flipped(const Drawing& d, const Drawing& flipped, bool in_x, bool in_y) {
  ASSERT_EQ(flipped.size(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_EQ(flipped[i].size(), d[i].size());
    for (std::size_t k = 0; k < d[i].size(); ++k) {
      EXPECT_DOUBLE_EQ(flipped[i][k].x, in_x ? 80 - d[i][k].x : d[i][k].x);
      EXPECT_DOUBLE_EQ(flipped[i][k].y, in_y ? 100 - d[i][k].y : d[i][k].y);
      EXPECT_EQ(flipped[i][k].t, d[i][k].t);
    }
  }
}

TEST(Perturbations, MirroredFlipsXAboutTheBoxCentre) {
  const Drawing d = hand_made(), m = mirrored(d);
  expect_flipped(d, m, true, false);
  EXPECT_TRUE(same(mirrored(m), d));
}

TEST(Perturbations, UpsideDownFlipsYAboutTheBoxCentre) {
  const Drawing d = hand_made(), u = upside_down(d);
  expect_flipped(d, u, false, true);
  EXPECT_TRUE(same(upside_down(u), d));
}

TEST(Perturbations, SquashedScalesOneSideAboutTheBoxCentre) {
  const Drawing d = hand_made(), h = squashed(d, 1, 0.5), w = squashed(d, 0.6, 1);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t k = 0; k < d[i].size(); ++k) {
      EXPECT_EQ(h[i][k].x, d[i][k].x);
      EXPECT_DOUBLE_EQ(h[i][k].y, 50 + 0.5 * (d[i][k].y - 50));  // centre y 50: height 60 -> 30
      EXPECT_DOUBLE_EQ(w[i][k].x, 40 + 0.6 * (d[i][k].x - 40));
      EXPECT_EQ(w[i][k].y, d[i][k].y);
    }
  EXPECT_DOUBLE_EQ(drawing_extent(h), 60);  // the width, now the larger side
  EXPECT_DOUBLE_EQ(drawing_extent(squashed(d, 0.5, 0.5)), 30);
}

TEST(Perturbations, OnIntegerPixelsLiesOnIntegersAndStepsAPixelAtATime) {
  for (const double size : {40.0, 80.0}) {
    const Drawing d = hand_made(), px = on_integer_pixels(d, size);
    const double k = size / 60;
    ASSERT_EQ(px.size(), d.size());
    EXPECT_NEAR(drawing_extent(px), size, 1);
    for (std::size_t i = 0; i < d.size(); ++i) {
      const Stroke& s = px[i];
      EXPECT_EQ(s.front().x, std::round(k * d[i].front().x));
      EXPECT_EQ(s.back().y, std::round(k * d[i].back().y));
      std::size_t length = 0;  // the drawn path, in pixels
      for (std::size_t j = 1; j < d[i].size(); ++j)
        length += static_cast<std::size_t>(std::hypot(d[i][j].x - d[i][j - 1].x, d[i][j].y - d[i][j - 1].y) * k);
      EXPECT_GE(s.size(), length * 9 / 10) << "a point on about every pixel";
      for (std::size_t j = 0; j < s.size(); ++j) {
        EXPECT_EQ(s[j].x, std::round(s[j].x));
        EXPECT_EQ(s[j].y, std::round(s[j].y));
        if (j == 0) continue;
        const double dx = std::fabs(s[j].x - s[j - 1].x), dy = std::fabs(s[j].y - s[j - 1].y);
        EXPECT_TRUE(dx <= 1 && dy <= 1 && dx + dy > 0) << "neighbours " << j << ": " << dx << ", " << dy;
        EXPECT_GT(s[j].t, s[j - 1].t);
      }
    }
  }
}

TEST(Perturbations, ReversedRunsBackwardsWithItsTimesStillIncreasing) {
  const Drawing d = hand_made(), r = reversed(d);
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r[0].size(), d[1].size());
  ASSERT_EQ(r[1].size(), d[0].size());
  for (std::size_t k = 0; k < d[1].size(); ++k) {
    EXPECT_EQ(r[0][k].x, d[1][d[1].size() - 1 - k].x);
    EXPECT_EQ(r[0][k].y, d[1][d[1].size() - 1 - k].y);
  }
  EXPECT_EQ(r[1].back().x, d[0].front().x);
  double last = -INFINITY;
  for (const Stroke& s : r)
    for (const StrokePoint& p : s) EXPECT_GT(p.t, last), last = p.t;
  EXPECT_EQ(r[0].front().t, 0);  // the whole drawing takes as long as before
  EXPECT_EQ(r[1].back().t, 150);
  EXPECT_TRUE(same(reversed(r), d));
}

TEST(Perturbations, EveryThirdPointKeepsBothEnds) {
  Stroke ten, eleven;
  for (int i = 0; i < 11; ++i) {
    if (i < 10) ten.push_back({double(i), 0, double(i)});
    eleven.push_back({double(i), 0, double(i)});
  }
  const Drawing out = every_nth_point({ten, eleven}, 3);
  std::vector<double> a, b;
  for (const StrokePoint& p : out[0]) a.push_back(p.x);
  for (const StrokePoint& p : out[1]) b.push_back(p.x);
  EXPECT_EQ(a, (std::vector<double>{0, 3, 6, 9}));      // the last is a 3rd: not twice
  EXPECT_EQ(b, (std::vector<double>{0, 3, 6, 9, 10}));  // the last kept
}

TEST(Perturbations, FourTimesThePointsKeepsTheOriginalsAndFillsTheSegments) {
  const Drawing d = hand_made(), out = subdivided(d, 4);
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_EQ(out[i].size(), 4 * (d[i].size() - 1) + 1);
    for (std::size_t k = 0; k + 1 < d[i].size(); ++k)
      for (int j = 0; j <= 4; ++j) {
        const StrokePoint& p = out[i][4 * k + j];
        const StrokePoint &a = d[i][k], &b = d[i][k + 1];
        EXPECT_DOUBLE_EQ(p.x, a.x + j / 4.0 * (b.x - a.x));
        EXPECT_DOUBLE_EQ(p.y, a.y + j / 4.0 * (b.y - a.y));
        EXPECT_DOUBLE_EQ(p.t, a.t + j / 4.0 * (b.t - a.t));
      }
  }
}

TEST(Perturbations, TinyAndHugeScaleAndMoveEveryPoint) {
  Rng rng(1);
  const Drawing d = hand_made(), tiny = named("tiny").apply(d, rng), huge = named("huge").apply(d, rng);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t k = 0; k < d[i].size(); ++k) {
      EXPECT_DOUBLE_EQ(tiny[i][k].x, 0.01 * d[i][k].x);
      EXPECT_DOUBLE_EQ(huge[i][k].y, 1000 * d[i][k].y - 2e6);
    }
  EXPECT_DOUBLE_EQ(drawing_extent(huge), 60000);
}

// Offsets of a perturbation of a long straight stroke (extent 100): their standard deviation
// over the size, and the correlation of each with the next.
std::pair<double, double> offsets(const Drawing& before, const Drawing& after) {
  std::vector<double> o;
  for (std::size_t k = 0; k < before[0].size(); ++k) o.push_back(after[0][k].y - before[0][k].y);
  double sum2 = 0, lag = 0;
  for (std::size_t k = 0; k < o.size(); ++k) sum2 += o[k] * o[k], lag += k ? o[k] * o[k - 1] : 0;
  return {std::sqrt(sum2 / o.size()) / drawing_extent(before), lag / sum2};
}

TEST(Perturbations, JitterAndTremorMoveThePointsAsMuchAsTheySayAndTremorIsCorrelated) {
  const Drawing line = {testing_support::straight({0, 0}, {100, 0}, 20000)};
  Rng rng(3);
  const auto [jitter_sd, jitter_lag] = offsets(line, jittered(line, 0.02, rng));
  const auto [tremor_sd, tremor_lag] = offsets(line, with_tremor(line, 0.02, rng));
  EXPECT_NEAR(jitter_sd, 0.02, 0.001);
  EXPECT_NEAR(jitter_lag, 0, 0.03);
  EXPECT_NEAR(tremor_sd, 0.02, 0.002);
  EXPECT_NEAR(tremor_lag, 0.8, 0.03);
  // Jitter 2% is jitter 1%'s noise doubled, from the same seed.
  Rng a(5), b(5);
  const Drawing one = jittered(line, 0.01, a), two = jittered(line, 0.02, b);
  for (std::size_t k = 0; k < 100; ++k) EXPECT_NEAR(two[0][k].y, 2 * one[0][k].y, 1e-12);
}

TEST(Perturbations, TheTableIsDeterministicPerSeedAndGivesValidDrawings) {
  const Model& model = shipped_model("gan-cnmp.json");
  ASSERT_EQ(std::string(perturbations().front().name), "none");
  std::set<std::string> names;
  Rng shapes(11);
  std::vector<Drawing> drawings{hand_made()};
  for (int s = 0; s < static_cast<int>(model.vocabulary.shapes.size()); ++s)
    drawings.push_back(human_like_drawing(model.vocabulary, s, shapes).strokes);
  for (const Perturbation& p : perturbations()) {
    EXPECT_TRUE(names.insert(p.name).second) << "two rows named " << p.name;
    EXPECT_GT(std::string(p.what).size(), 3u) << p.name;
    bool any_other = false;
    for (const Drawing& d : drawings) {
      Rng a(7), b(7), c(8);
      const Drawing once = p.apply(d, a);
      EXPECT_TRUE(same(once, p.apply(d, b))) << p.name;
      any_other |= !same(once, p.apply(d, c));
      for (const Stroke& s : once) validate_stroke(s);  // throws InputError for a stroke the product would refuse
      if (p.name == std::string("none")) EXPECT_TRUE(same(once, d));
    }
    // Only the noisy ones depend on the seed.
    const bool random = std::string(p.name).rfind("jitter", 0) == 0 || std::string(p.name).rfind("tremor", 0) == 0;
    EXPECT_EQ(any_other, random) << p.name;
  }
  for (const char* asked : {"none", "every 3rd point", "4x points", "jitter 1%", "jitter 2%", "integer pixels 40 px",
                            "integer pixels 80 px", "tremor 1%", "tremor 2%", "squashed x 0.6", "squashed y 0.6",
                            "reversed", "mirrored", "upside down", "tiny", "huge"})
    EXPECT_TRUE(names.count(asked)) << asked;
}

// realeval's figures (measure_real_set, real_totals) and the "none" row of perturbed_eval on
// the same sets: the same tallies, collection by collection.
void expect_none_row_is_realevals(const Model& model, const std::vector<RealSet>& sets) {
  Rng rng(1);
  std::vector<Stats> stats;
  for (const RealSet& set : sets) stats.push_back(measure_real_set(model, set, rng));
  const RealTotals realeval = real_totals(sets, stats);
  const std::vector<PerturbedRow> rows = perturbed_eval(model, sets, {perturbations().front()}, 1);
  ASSERT_EQ(rows.size(), 1u);
  const RealTotals& none = rows[0].totals;
  ASSERT_EQ(none.collections.size(), realeval.collections.size());
  for (std::size_t i = 0; i < none.collections.size(); ++i) {
    const CollectionTotals &a = none.collections[i], &b = realeval.collections[i];
    EXPECT_EQ(a.collection, b.collection);
    for (auto [x, y] : {std::pair{&a.shapes, &b.shapes}, std::pair{&a.left, &b.left}}) {
      EXPECT_EQ(x->single.n, y->single.n) << a.collection;
      EXPECT_EQ(x->single.ok, y->single.ok) << a.collection;
      EXPECT_EQ(x->grouped.n, y->grouped.n) << a.collection;
      EXPECT_EQ(x->grouped.ok, y->grouped.ok) << a.collection;
      EXPECT_EQ(x->missed, y->missed) << a.collection;
      EXPECT_EQ(x->named, y->named) << a.collection;
    }
  }
  EXPECT_EQ(none.shapes.all().ok, realeval.shapes.all().ok);
  EXPECT_EQ(none.left.all().ok, realeval.left.all().ok);
  const std::string table = perturbed_table(rows);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3) << "two header lines and the row:\n" << table;
  char overall[64];
  std::snprintf(overall, sizeof overall, "%.1f%%", 100 * realeval.shapes.all().rate());
  EXPECT_NE(table.find(overall), std::string::npos) << table;
}

TEST(PerturbedEval, TheNoneRowIsRealevalsFiguresOnMadeDrawings) {
  const Model& model = shipped_model("gan-cnmp.json");
  Rng rng(21);
  HumanStrokeOptions sloppy;
  sloppy.roughness = 2;  // some misses, so that the tallies are not all 100%
  std::vector<RealSet> sets;
  for (const char* collection : {"made", "sloppy"})
    for (const char* shape : {"circle", "square", "triangle"}) {
      const int index = model.vocabulary.find(shape);
      ASSERT_GE(index, 0) << shape;
      RealSet set{collection, shape, Expect::shape, shape, {}, {}};
      const HumanStrokeOptions o = collection == std::string("made") ? HumanStrokeOptions{} : sloppy;
      for (int k = 0; k < 12; ++k) set.drawings.push_back(human_like_drawing(model.vocabulary, index, rng, o).strokes);
      sets.push_back(set);
    }
  RealSet zigzags{"sloppy", "zigzag", Expect::leave_alone, "", {}, {}};
  for (int teeth = 2; teeth < 9; ++teeth) {
    Polyline z;
    for (int k = 0; k <= teeth; ++k) z.push_back({20.0 * k, k % 2 ? 0.0 : 30.0 + teeth});
    zigzags.drawings.push_back({testing_support::as_stroke(z)});
  }
  sets.push_back(zigzags);
  expect_none_row_is_realevals(model, sets);
  const std::vector<PerturbedRow> rows = perturbed_eval(model, sets, {perturbations().front()}, 1);
  EXPECT_GT(rows[0].totals.shapes.all().ok, 0);
  EXPECT_GT(rows[0].totals.shapes.grouped.n + rows[0].totals.left.all().n, 0);
}

// On the real drawings themselves, when they are here (../shared/data beside the repository).
TEST(PerturbedEval, TheNoneRowIsRealevalsFiguresOnTheRealDrawings) {
  const std::string data = std::string(GANCNMP_SOURCE_DIR) + "/../shared/data";
  if (!std::filesystem::exists(data + "/quickdraw") || !std::filesystem::exists(data + "/unistroke/gestures.jsonl"))
    GTEST_SKIP() << "no real drawings at " << data;
  expect_none_row_is_realevals(shipped_model("gan-cnmp.json"),
                               read_real_sets(data + "/quickdraw", data + "/unistroke/gestures.jsonl"));
}

// The CLI's exit status and what it wrote (stdout and stderr).
std::pair<int, std::string> cli(const std::string& args) {
  const std::string cmd = std::string("'") + GANCNMP_CLI + "' " + args + " 2>&1";
  FILE* f = ::popen(cmd.c_str(), "r");
  std::string err;
  char buf[256];
  while (f && std::fgets(buf, sizeof buf, f)) err += buf;
  const int status = f ? ::pclose(f) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

TEST(PerturbedEval, TheCliRefusesBadFlagsWithAMessage) {
  const std::string model = std::string(GANCNMP_SOURCE_DIR) + "/web/models/gan-cnmp.json";
  const auto [misses, misses_err] = cli("realeval --model '" + model + "' --perturb --misses /nonexistent/dir");
  EXPECT_EQ(misses, 2);
  EXPECT_NE(misses_err.find("cannot be combined with --perturb"), std::string::npos) << misses_err;
  const auto [valued, valued_err] = cli("realeval --model '" + model + "' --perturb jitter");
  EXPECT_EQ(valued, 2);
  EXPECT_NE(valued_err.find("unknown option 'jitter'"), std::string::npos) << valued_err;
  const auto [seed, seed_err] = cli("realeval --model '" + model + "' --perturb --seed x");
  EXPECT_EQ(seed, 2);
  EXPECT_NE(seed_err.find("--seed must be an integer"), std::string::npos) << seed_err;
  const auto [help, help_out] = cli("realeval --help");
  EXPECT_EQ(help, 0);
  EXPECT_NE(help_out.find("integer pixels 40 px"), std::string::npos) << "the table's rows in --help";
}

}  // namespace
}  // namespace gancnmp::cli
