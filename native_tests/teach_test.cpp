// Teaching the shipped GAN-CNMP a shape of one's own (core/teach.hpp): a closed plus and an
// open check mark, each taught from five human-like drawings of an ad-hoc shape (the one stroke
// generator, core/shapes.hpp), are named and corrected as themselves on new drawings; the
// built-in shapes' results on a fixed set of drawings stay as they were; the taught model
// survives a save and a load; a taught shape is forgotten or taught more; bad drawings are
// refused with a message. The models are taught once (a shared fixture) with few fine-tuning
// steps: the decisions come from the pose search over the vocabulary, the steps only tune
// the network's sigma and templates.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "errors.hpp"
#include "model_file.hpp"
#include "shape_ops.hpp"
#include "shapes.hpp"
#include "teach.hpp"
#include "test_support.hpp"

namespace gancnmp {
namespace {

using namespace testing_support;

constexpr long long kTestSteps = 60;

ShapeSpec plus_spec() {
  ShapeSpec s;
  s.name = "plus";
  const double a = 0.3;
  s.outlines = {{{-a, 1}, {a, 1}, {a, a}, {1, a}, {1, -a}, {a, -a}, {a, -1}, {-a, -1}, {-a, -a}, {-1, -a}, {-1, a}, {-a, a}, {-a, 1}}};
  s.symmetry = 4;
  return s;
}
ShapeSpec check_spec() {
  ShapeSpec s;
  s.name = "check";
  s.closed = false;
  s.outlines = {{{-1, 0.1}, {-0.45, -0.5}, {1, 0.9}}};
  s.symmetry = 1;
  s.snap_deg = 45;
  return s;
}

// Drawings of an ad-hoc shape, upright, as a person sketches it.
std::vector<Drawing> drawings_of(const ShapeSpec& spec, int n, std::uint64_t seed, std::vector<Polyline>* truths = nullptr) {
  Vocabulary v;
  v.shapes = {spec};
  Rng rng(seed);
  std::vector<Drawing> out;
  for (int i = 0; i < n; ++i) {
    HumanStrokeOptions o;
    o.roughness = 0.7;
    o.turn_probability = 0;
    const HumanDrawing h = human_like_drawing(v, 0, rng, o);
    out.push_back(h.strokes);
    if (truths) truths->push_back(h.truth);
  }
  return out;
}

// A fixed set of drawings of every built-in shape, and what the shipped model made of them.
struct BuiltinSet {
  std::vector<Drawing> drawings;
  std::vector<std::string> shapes;
};
BuiltinSet builtin_set() {
  const Vocabulary v = builtin_vocabulary();
  Rng rng(20261215);
  BuiltinSet set;
  for (int s = 0; s < static_cast<int>(v.shapes.size()); ++s)
    for (int i = 0; i < 8; ++i) {
      set.drawings.push_back(human_like_drawing(v, s, rng).strokes);
      set.shapes.push_back(v.shapes[s].name);
    }
  return set;
}
ShapeResult result_of(const Model& m, const Drawing& d) { return d.size() == 1 ? correct(m, d[0]) : correct_group(m, d); }

class Teach : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Model& base = shipped_model("gan-cnmp.json");
    TeachOptions o;
    o.steps = kTestSteps;
    plus_ = std::make_unique<Model>(teach(base, "plus", drawings_of(plus_spec(), 5, 11), o));
    both_ = std::make_unique<Model>(teach(*plus_, "check", drawings_of(check_spec(), 5, 12), o));
  }
  static void TearDownTestSuite() { plus_.reset(), both_.reset(); }
  static const Model& base() { return shipped_model("gan-cnmp.json"); }
  static std::unique_ptr<Model> plus_, both_;
};
std::unique_ptr<Model> Teach::plus_, Teach::both_;

// New drawings of `spec`: the share named `name`, and the share corrected confidently as
// `name`, close to what was meant.
struct Rates {
  double named = 0, corrected = 0;
};
Rates recognised(const Model& m, const ShapeSpec& spec, const std::string& name, std::uint64_t seed) {
  std::vector<Polyline> truths;
  const std::vector<Drawing> ds = drawings_of(spec, 20, seed, &truths);
  int named = 0, ok = 0;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const ShapeResult r = result_of(m, ds[i]);
    expect_sane(r, m);
    const double size = extent(truths[i]);
    const double off = 0.5 * (mean_distance_to_curve(r.points, truths[i]) + mean_distance_to_curve(truths[i], r.points)) / size;
    named += r.shape == name;
    ok += r.shape == name && r.confidence >= kConfident && off < 0.08;
  }
  std::printf("[ rate     ] %s: %d of %zu named %s, %d corrected as one\n", spec.name.c_str(), named, ds.size(),
              name.c_str(), ok);
  return {static_cast<double>(named) / ds.size(), static_cast<double>(ok) / ds.size()};
}

TEST_F(Teach, AClosedShapeTaughtFromFiveDrawingsIsRecognisedAndCorrected) {
  EXPECT_GE(recognised(*both_, plus_spec(), "plus", 99).corrected, 0.8);
  // Before it was taught, nothing was a plus (and most pluses were left alone or named otherwise).
  EXPECT_LT(base().vocabulary.find("plus"), 0);
}

// A taught open mark is judged by its drawing order (ordered_match.hpp): by the envelope and the
// worst stretch alone, as lines and arrows are, 6 of 20 sloppy check marks were corrected
// (models of 9cb3fda); in drawing order 20 of 20.
TEST_F(Teach, AnOpenMarkTaughtFromFiveDrawingsIsRecognisedAndCorrected) {
  const Rates r = recognised(*both_, check_spec(), "check", 98);
  EXPECT_GE(r.named, 0.9);
  EXPECT_GE(r.corrected, 0.8);
}

// A mark drawn in two strokes (an x: one diagonal, then the other) is taught and known as one:
// a new drawing's strokes are tried in every order and direction against the drawings' strokes
// as they were drawn (the strokes joined as grouping.hpp joins them: 3 of 10, as the join of
// an x's two diagonals goes either way).
TEST_F(Teach, AMarkOfTwoStrokesIsKnownAsOne) {
  ShapeSpec x;
  x.name = "cross", x.closed = false, x.symmetry = 2;
  x.outlines = {{{-1, 1}, {1, -1}, {1, 1}, {-1, -1}}};
  x.drawn = {{0, {{{-1, 1}, {1, -1}}, {{1, 1}, {-1, -1}}}}};
  TeachOptions o;
  o.steps = 0;
  const Model m = teach(base(), "cross", drawings_of(x, 5, 41), o);
  int known = 0;
  for (const Drawing& d : drawings_of(x, 10, 42)) {
    ASSERT_EQ(d.size(), 2u);
    const ShapeResult r = result_of(m, d);
    known += r.shape == "cross" && r.confidence >= kConfident;
  }
  EXPECT_GE(known, 8);
}

// A taught mark is known at the turn it was drawn at: check marks taught lying on their side are
// corrected when drawn so and left alone when drawn upright, after a save and a load, and after
// being taught more (the earlier drawings keep their turn).
std::vector<Drawing> on_their_side(std::vector<Drawing> ds) {
  for (Drawing& d : ds)
    for (Stroke& s : d)
      for (StrokePoint& p : s) p = {-p.y, p.x, p.t};
  return ds;
}
TEST_F(Teach, AMarkIsKnownAtTheTurnItWasDrawnAt) {
  TeachOptions o;
  o.steps = 0;
  const Model taught = teach(base(), "check", on_their_side(drawings_of(check_spec(), 5, 12)), o);
  const Model loaded = model_from_json(model_to_json(taught)).model;
  const Model more = teach(loaded, "check", on_their_side(drawings_of(check_spec(), 2, 14)), o);
  for (const Model* m : {&taught, &loaded, &more}) {
    int sideways = 0, upright = 0;
    for (const Drawing& d : on_their_side(drawings_of(check_spec(), 10, 98))) {
      const ShapeResult r = result_of(*m, d);
      sideways += r.shape == "check" && r.confidence >= kConfident;
    }
    for (const Drawing& d : drawings_of(check_spec(), 10, 98)) {
      const ShapeResult r = result_of(*m, d);
      upright += r.shape == "check" && r.confidence >= kConfident;
    }
    EXPECT_GE(sideways, 8);
    EXPECT_LE(upright, 1);
  }
}

TEST_F(Teach, TheTaughtShapeIsMadeFromTheDrawingsWithItsSymmetryAndKind) {
  const ShapeSpec& plus = both_->vocabulary.shapes[both_->vocabulary.find("plus")];
  EXPECT_TRUE(plus.taught);
  EXPECT_TRUE(plus.closed);
  EXPECT_EQ(plus.symmetry, 4);  // a plus turned by 90 degrees is itself
  EXPECT_EQ(plus.drawn.size(), 5u);
  const ShapeSpec& check = both_->vocabulary.shapes[both_->vocabulary.find("check")];
  EXPECT_FALSE(check.closed);
  EXPECT_TRUE(check.taught);
  EXPECT_EQ(check.symmetry, 1);  // the generator draws it either way round
  // The clean outline is near the shape meant (both at their reference pose and size, compared
  // at the best turn of 90 degrees for the plus) and is none of the drawings.
  const Polyline clean = clean_outline(plus, 0, 200), truth = clean_outline(plus_spec(), 0, 200);
  double best = INFINITY;
  for (int q = 0; q < 4; ++q) {
    Polyline t;
    for (const Point2& p : truth) t.push_back({std::cos(q * kPi / 2) * p.x - std::sin(q * kPi / 2) * p.y,
                                               std::sin(q * kPi / 2) * p.x + std::cos(q * kPi / 2) * p.y});
    best = std::min(best, mean_distance_to_curve(clean, t) + mean_distance_to_curve(t, clean));
  }
  EXPECT_LT(best / 2, 0.06) << "the taught plus is not a plus";
  for (const DrawnStyle& d : plus.drawn) EXPECT_GT(mean_distance_to_curve(d.strokes[0], plus.outlines[0]), 1e-3);
  // Its corners are sharp: few points, not a rounded blob.
  EXPECT_LE(plus.outlines[0].size(), 30u);
}

TEST_F(Teach, LeavesTheBuiltInShapesResultsAsTheyWere) {
  const BuiltinSet set = builtin_set();
  int changed = 0, right_before = 0, right_after = 0;
  double confidence_change = 0;
  for (std::size_t i = 0; i < set.drawings.size(); ++i) {
    const ShapeResult a = result_of(base(), set.drawings[i]), b = result_of(*both_, set.drawings[i]);
    changed += a.shape != b.shape;
    right_before += a.shape == set.shapes[i] && a.confidence >= kConfident;
    right_after += b.shape == set.shapes[i] && b.confidence >= kConfident;
    if (a.shape == b.shape) confidence_change = std::max(confidence_change, std::fabs(a.confidence - b.confidence));
  }
  std::printf("[ rate     ] built-in: %d of %zu right before, %d after; %d renamed\n", right_before, set.drawings.size(),
              right_after, changed);
  EXPECT_LE(changed, 2);
  EXPECT_GE(right_after, right_before - 2);
  EXPECT_LT(confidence_change, 1e-9);  // same shape, same decisive result
}

TEST_F(Teach, SurvivesASaveAndALoad) {
  const Model loaded = model_from_json(model_to_json(*both_)).model;
  ASSERT_EQ(loaded.vocabulary.names(), both_->vocabulary.names());
  for (std::size_t s = 0; s < loaded.vocabulary.shapes.size(); ++s)
    EXPECT_EQ(loaded.vocabulary.shapes[s].taught, both_->vocabulary.shapes[s].taught) << loaded.vocabulary.shapes[s].name;
  for (const Drawing& d : drawings_of(plus_spec(), 3, 7)) {
    const ShapeResult a = result_of(*both_, d), b = result_of(loaded, d);
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_NEAR(a.confidence, b.confidence, 1e-6);
  }
  // A file without "taught" (written before teaching existed) is read as all built in.
  const Model old = model_from_json(model_to_json(base())).model;
  for (const ShapeSpec& s : old.vocabulary.shapes) EXPECT_FALSE(s.taught);
  EXPECT_EQ(model_to_json(base()).find("\"taught\""), std::string::npos);
}

TEST_F(Teach, ForgetsATaughtShapeButNoBuiltInOne) {
  const Model m = forget(*both_, "plus");
  EXPECT_LT(m.vocabulary.find("plus"), 0);
  EXPECT_GE(m.vocabulary.find("check"), 0);
  for (const Drawing& d : drawings_of(plus_spec(), 3, 5)) EXPECT_NE(result_of(m, d).shape, "plus");
  const std::vector<std::pair<std::string, std::string>> refused = {{"circle", "built-in"}, {"spiral", "knows no shape"}};
  for (const auto& [name, why] : refused) {
    try {
      forget(*both_, name);
      ADD_FAILURE() << "forgot " << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
}

TEST_F(Teach, TeachesATaughtShapeMoreWithItsEarlierDrawings) {
  TeachOptions o;
  o.steps = 0;
  const Model more = teach(*both_, "check", drawings_of(check_spec(), 3, 13), o);
  EXPECT_EQ(more.vocabulary.shapes.size(), both_->vocabulary.shapes.size());
  EXPECT_EQ(more.vocabulary.shapes[more.vocabulary.find("check")].drawn.size(), 8u);
  EXPECT_GE(recognised(more, check_spec(), "check", 97).named, 0.9);
}

TEST_F(Teach, IsDeterministicForASeed) {
  TeachOptions o;
  o.steps = 10;
  o.seed = 3;
  const std::vector<Drawing> ds = drawings_of(plus_spec(), 3, 21);
  const Model a = teach(base(), "plus", ds, o), b = teach(base(), "plus", ds, o);
  EXPECT_EQ(a.cnmp.params, b.cnmp.params);
  EXPECT_NE(a.cnmp.params, base().cnmp.params);  // the steps did tune it
  EXPECT_EQ(model_to_json(a), model_to_json(b));
}

TEST_F(Teach, RefusesBadDrawingsAndNamesWithAMessage) {
  const std::vector<Drawing> good = drawings_of(plus_spec(), 3, 31);
  TeachOptions o;
  o.steps = 0;
  Drawing nan = good[0];
  nan[0][3].x = NAN;
  const struct {
    std::string name;
    std::vector<Drawing> drawings;
    std::string message;
  } cases[] = {
      {"plus", {}, "no drawings"},
      {"plus", {good[0], {{{10, 10, 0}}}}, "drawing 2 has only one point"},
      {"plus", {good[0], {}}, "drawing 2 has no strokes"},
      {"circle", good, "built-in"},
      {"plus", std::vector<Drawing>(10000, good[0]), "at most 32"},
      {"plus", {good[1], nan}, "drawing 2 point 3 has a coordinate that is not a finite number"},
      {"", good, "needs a name"},
      {"plus", {good[0], {straight({0, 0}, {300, 300})}, {straight({0, 300}, {200, 0})}}, "too unlike"},
  };
  for (const auto& c : cases) {
    try {
      teach(base(), c.name, c.drawings, o);
      ADD_FAILURE() << "taught '" << c.name << "' from bad drawings (" << c.message << ")";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  // A cancelled teaching throws and changes nothing.
  o.steps = 100;
  o.progress = [](const TeachProgress& p) { return p.step < 50; };
  EXPECT_THROW(teach(base(), "plus", good, o), Error);
}

}  // namespace
}  // namespace gancnmp
