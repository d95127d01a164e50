// Model files: an exact round trip (weights, settings and the vocabulary), every kind of
// broken file refused with a clear message, and version 1 files read with the paper's shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "model_file.hpp"
#include "shape_ops.hpp"
#include "test_support.hpp"

namespace gancnmp {
namespace {

using nlohmann::json;

Model tiny_trained_model(const std::string& mode) {
  TrainingInfo info;
  info.mode = mode;
  info.steps = 5;
  info.pool_per_class = 2;
  Trainer t(ModelConfig{}, info);
  for (int i = 0; i < 5; ++i) t.step();
  return t.snapshot();
}

TEST(ModelFile, RoundTripKeepsEveryWeightAndSetting) {
  for (const char* mode : {"gan", "cnmp"}) {
    const Model m = tiny_trained_model(mode);
    const LoadedModel back = model_from_json(model_to_json(m));
    EXPECT_EQ(back.model.cnmp.params, m.cnmp.params);
    EXPECT_EQ(back.model.training.mode, mode);
    EXPECT_EQ(back.model.discriminator.has_value(), std::string(mode) == "gan");
    if (m.discriminator) EXPECT_EQ(back.model.discriminator->params, m.discriminator->params);
    EXPECT_FALSE(back.checkpoint.has_value());
    EXPECT_EQ(model_to_json(back.model), model_to_json(m));
  }
}

TEST(ModelFile, TheNetworksActivationAndTimeFeaturesAreStoredAndDefaultToThePapers) {
  ModelConfig config;
  config.cnmp.activation = Activation::tanh;
  config.cnmp.time_features = 3;
  TrainingInfo info;
  info.steps = 3;
  info.pool_per_class = 2;
  info.curvature_weight = 0.25;
  Trainer t(config, info);
  for (int i = 0; i < 3; ++i) t.step();
  const Model m = t.snapshot();
  const Model back = model_from_json(model_to_json(m)).model;
  EXPECT_EQ(back.config.cnmp.activation, Activation::tanh);
  EXPECT_EQ(back.config.cnmp.time_features, 3);
  EXPECT_EQ(back.training.curvature_weight, 0.25);
  EXPECT_EQ(back.cnmp.params, m.cnmp.params);
  EXPECT_EQ(back.cnmp.encoder.front().in, 8);
  EXPECT_EQ(model_to_json(back), model_to_json(m));
  for (std::size_t s = 0; s < m.templates.size(); ++s)
    for (std::size_t o = 0; o < m.templates[s].size(); ++o)
      for (std::size_t j = 0; j < m.templates[s][o].size(); ++j) {
        EXPECT_EQ(back.templates[s][o][j].x, m.templates[s][o][j].x);
        EXPECT_EQ(back.templates[s][o][j].y, m.templates[s][o][j].y);
      }

  // A file written before these fields existed is the paper's network: ReLU, t itself.
  json j = json::parse(model_to_json(tiny_trained_model("cnmp")));
  j["architecture"].erase("activation");
  j["architecture"].erase("time_features");
  j["training"].erase("curvature_weight");
  const Model old = model_from_json(j.dump()).model;
  EXPECT_EQ(old.config.cnmp.activation, Activation::relu);
  EXPECT_EQ(old.config.cnmp.time_features, 0);
  EXPECT_EQ(old.training.curvature_weight, 0.0);
  EXPECT_EQ(old.cnmp.encoder.front().in, 3);
}

TEST(ModelFile, CheckpointKeepsTheOptimiserState) {
  TrainingInfo info;
  info.steps = 8;
  info.pool_per_class = 2;
  Trainer t(ModelConfig{}, info);
  for (int i = 0; i < 4; ++i) t.step();
  const std::string file = model_to_json(t.snapshot(), &t.optimizer_state());
  const LoadedModel cp = model_from_json(file);
  ASSERT_TRUE(cp.checkpoint.has_value());
  // Resuming gives exactly the losses the uninterrupted run gives.
  Trainer resumed(ModelConfig{}, info);
  resumed.restore(cp.model, *cp.checkpoint);
  for (int i = 0; i < 4; ++i) {
    const StepLosses a = t.step(), b = resumed.step();
    EXPECT_EQ(a.rec, b.rec);
    EXPECT_EQ(a.d, b.d);
  }
}

// A run with a training setting of `info`'s, stopped after 4 of 8 steps and written with its
// checkpoint: the file read back (for the caller to find the setting in), after checking that
// the run resumed from it is the run straight through.
Model stopped_and_resumed(TrainingInfo info) {
  info.steps = 8;
  info.pool_per_class = 2;
  Trainer t(ModelConfig{}, info);
  for (int i = 0; i < 4; ++i) t.step();
  const LoadedModel cp = model_from_json(model_to_json(t.snapshot(), &t.optimizer_state()));
  EXPECT_TRUE(cp.checkpoint.has_value());
  if (cp.checkpoint) {
    Trainer resumed(ModelConfig{}, cp.model.training);
    resumed.restore(cp.model, *cp.checkpoint);
    testing_support::expect_the_same_run(t, resumed, 4);
  }
  return cp.model;
}

TEST(ModelFile, InstanceNoiseIsStoredResumesExactlyAndIsAbsentFromAFileWithout) {
  TrainingInfo info;
  info.instance_noise = 0.03;
  info.instance_noise_final = 0.01;
  // The noise is the trainer's Rng's, which the checkpoint holds: the resumed run draws the
  // same noise and so gives exactly the losses of the run straight through.
  const Model m = stopped_and_resumed(info);
  EXPECT_EQ(m.training.instance_noise, 0.03);
  EXPECT_EQ(m.training.instance_noise_final, 0.01);

  // Without noise the fields are not written (the file is the one written before they
  // existed), and a file without them reads as none.
  const json plain = json::parse(model_to_json(tiny_trained_model("gan")));
  EXPECT_FALSE(plain["training"].contains("instance_noise"));
  EXPECT_FALSE(plain["training"].contains("instance_noise_final"));
  const Model old = model_from_json(plain.dump()).model;
  EXPECT_EQ(old.training.instance_noise, 0.0);
  EXPECT_EQ(old.training.instance_noise_final, 0.0);
}

TEST(ModelFile, AGradientPenaltyIsStoredResumesExactlyAndIsAbsentFromAFileWithout) {
  TrainingInfo info;
  info.gradient_penalty = 10;
  EXPECT_EQ(stopped_and_resumed(info).training.gradient_penalty, 10.0);

  const json plain = json::parse(model_to_json(tiny_trained_model("gan")));
  EXPECT_FALSE(plain["training"].contains("gradient_penalty"));
  EXPECT_EQ(model_from_json(plain.dump()).model.training.gradient_penalty, 0.0);
}

TEST(ModelFile, AnOutlineDiscriminatorIsStoredAndResumesExactlyAndWindowIsTheDefault) {
  ModelConfig config;
  config.discriminator_input = DiscriminatorInput::outline;
  TrainingInfo info;
  info.steps = 8;
  info.pool_per_class = 2;
  info.batch = 4;
  Trainer t(config, info);
  for (int i = 0; i < 4; ++i) t.step();
  const Model m = t.snapshot();
  ASSERT_TRUE(m.discriminator.has_value());
  // All M timesteps and a one-hot over the vocabulary's shapes.
  EXPECT_EQ(m.discriminator->layers.front().in, 2 * config.timesteps + static_cast<int>(m.vocabulary.shapes.size()));
  const LoadedModel cp = model_from_json(model_to_json(m, &t.optimizer_state()));
  EXPECT_EQ(cp.model.config.discriminator_input, DiscriminatorInput::outline);
  EXPECT_EQ(cp.model.discriminator->params, m.discriminator->params);
  EXPECT_EQ(model_to_json(cp.model), model_to_json(m));
  ASSERT_TRUE(cp.checkpoint.has_value());
  Trainer resumed(config, info);
  resumed.restore(cp.model, *cp.checkpoint);
  testing_support::expect_the_same_run(t, resumed, 4);

  // A file without the field is the paper's window discriminator; an unknown kind is refused,
  // and so is an outline kind the stored window weights do not fit.
  json j = json::parse(model_to_json(tiny_trained_model("gan")));
  j["architecture"].erase("discriminator_input");
  const Model old = model_from_json(j.dump()).model;
  EXPECT_EQ(old.config.discriminator_input, DiscriminatorInput::window);
  EXPECT_EQ(old.discriminator->layers.front().in, 22);
  for (const char* kind : {"whole", "outline"}) {
    j["architecture"]["discriminator_input"] = kind;
    try {
      model_from_json(j.dump());
      ADD_FAILURE() << kind << ": accepted";
    } catch (const ModelFileError& e) {
      EXPECT_NE(std::string(e.what()).find("architecture.discriminator"), std::string::npos) << e.what();
    }
  }
}

struct BrokenCase {
  const char* name;
  std::function<void(json&)> breakit;
  const char* message_part;
};

// Each case breaks a copy of the good file; loading it must throw a message holding message_part.
void expect_each_refused(const std::string& good, const std::vector<BrokenCase>& cases) {
  for (const BrokenCase& c : cases) {
    json j = json::parse(good);
    c.breakit(j);
    try {
      model_from_json(j.dump());
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const ModelFileError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message_part), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

// Weights as base64 float32 bytes (what is written) and as decimal numbers (what versions 1
// and 2 wrote, and WeightText::numbers) give the very same model, checkpoint included.
TEST(ModelFile, WeightsAsBase64AndAsNumbersReadBackExactly) {
  Trainer t(ModelConfig{}, TrainingInfo{});
  for (int i = 0; i < 3; ++i) t.step();
  const Model m = t.snapshot();
  const std::string b64 = model_to_json(m, &t.optimizer_state()),
                    numbers = model_to_json(m, &t.optimizer_state(), WeightText::numbers);
  EXPECT_TRUE(json::parse(b64)["weights"]["cnmp"]["encoder"][0]["W"].is_string());
  EXPECT_TRUE(json::parse(numbers)["weights"]["cnmp"]["encoder"][0]["W"].is_array());
  for (const std::string* file : {&b64, &numbers}) {
    const LoadedModel back = model_from_json(*file);
    EXPECT_EQ(back.model.cnmp.params, m.cnmp.params);
    ASSERT_TRUE(back.model.discriminator && m.discriminator);
    EXPECT_EQ(back.model.discriminator->params, m.discriminator->params);
    ASSERT_TRUE(back.checkpoint);
    EXPECT_EQ(back.checkpoint->generator.m, t.optimizer_state().generator.m);
    EXPECT_EQ(back.checkpoint->generator.v, t.optimizer_state().generator.v);
  }
  // Written again from what was read, byte for byte the same file.
  EXPECT_EQ(model_to_json(model_from_json(b64).model), model_to_json(m));
  // A trained model's weights (the shipped one's) take under half the text as base64.
  const Model shipped =
      model_from_json(testing_support::slurp(std::string(GANCNMP_SOURCE_DIR) + "/web/models/gan-cnmp.json")).model;
  EXPECT_LT(model_to_json(shipped).size(), model_to_json(shipped, nullptr, WeightText::numbers).size() / 2);
}

// Each case puts other float32s in place of the first three of encoder[0].b (12 bytes: 16
// base64 characters, no padding) or breaks the text.
TEST(ModelFile, BrokenBase64WeightsAreRefusedWithAClearMessage) {
  const std::string good = model_to_json(tiny_trained_model("gan"));
  const auto put_first = [](json& j, const std::string& sixteen) {
    const std::string b = j["weights"]["cnmp"]["encoder"][0]["b"];
    j["weights"]["cnmp"]["encoder"][0]["b"] = sixteen + b.substr(16);
  };
  const std::vector<BrokenCase> cases = {
      {"NaN bytes", [&](json& j) { put_first(j, "AADAfwAAAAAAAAAA"); }, "weights.cnmp.encoder[0].b[0]: is not a finite weight"},
      {"infinity bytes", [&](json& j) { put_first(j, "AACAfwAAAAAAAAAA"); }, "is not a finite weight"},
      {"huge weight", [&](json& j) { put_first(j, "mXaWfgAAAAAAAAAA"); }, "is not a finite weight"},
      {"not base64", [&](json& j) { put_first(j, "AA*AfwAAAAAAAAAA"); }, "weights.cnmp.encoder[0].b: is not base64 (character 2)"},
      {"cut short", [](json& j) {
         std::string w = j["weights"]["cnmp"]["decoder"][1]["W"];
         j["weights"]["cnmp"]["decoder"][1]["W"] = w.substr(0, w.size() - 8);
       }, "weights.cnmp.decoder[1].W: has"},
      {"ragged length", [](json& j) {
         std::string w = j["weights"]["cnmp"]["decoder"][1]["W"];
         j["weights"]["cnmp"]["decoder"][1]["W"] = w.substr(0, w.size() - 1);
       }, "not a multiple of 4"},
      {"padding inside", [](json& j) {
         std::string w = j["weights"]["cnmp"]["decoder"][1]["W"];
         w[4] = '=';
         j["weights"]["cnmp"]["decoder"][1]["W"] = w;
       }, "is not base64 (character 4)"},
  };
  expect_each_refused(good, cases);
}

TEST(ModelFile, EveryKindOfBrokenFileIsRefusedWithAClearMessage) {
  // Weights as numbers, so that single weights can be broken (the base64 cases are above).
  const std::string good = model_to_json(tiny_trained_model("gan"), nullptr, WeightText::numbers);
  const std::vector<BrokenCase> cases = {
      {"wrong format", [](json& j) { j["format"] = "something-else"; }, "format"},
      {"future version", [](json& j) { j["version"] = 99; }, "version"},
      {"missing weights", [](json& j) { j.erase("weights"); }, "missing \"weights\""},
      {"missing architecture", [](json& j) { j.erase("architecture"); }, "architecture"},
      {"hidden size mismatch", [](json& j) { j["architecture"]["hidden"] = 64; }, "architecture.encoder"},
      {"short weight array", [](json& j) { j["weights"]["cnmp"]["decoder"][1]["W"].erase(0); }, "weights.cnmp.decoder[1].W"},
      {"NaN-like weight", [](json& j) { j["weights"]["cnmp"]["encoder"][0]["b"][3] = "nan"; }, "is not a number"},
      {"huge weight", [](json& j) { j["weights"]["cnmp"]["encoder"][0]["b"][3] = 1e300; }, "not a finite weight"},
      {"bad mode", [](json& j) { j["training"]["mode"] = "vae"; }, "training.mode"},
      {"negative steps", [](json& j) { j["training"]["steps"] = -1; }, "training.steps"},
      {"bad sigma floor", [](json& j) { j["architecture"]["sigma_floor"] = 0; },
       "architecture.sigma_floor: must be a finite number in [1e-09, 1]"},
      {"a huge wall time", [](json& j) { j["training"]["wall_seconds"] = 2e12; },
       "training.wall_seconds: must be a finite number in [0, 1e+12]"},
      {"a huge GAN weight", [](json& j) { j["training"]["gan_weight"] = 1001.5; },
       "training.gan_weight: must be a finite number in [0, 1000]"},
      {"wrong layer count", [](json& j) { j["weights"]["cnmp"]["decoder"].erase(3); }, "layers, expected 4"},
      {"discriminator missing", [](json& j) { j["weights"].erase("discriminator"); }, "discriminator"},
      {"layer shape lies", [](json& j) { j["weights"]["cnmp"]["encoder"][0]["in"] = 4; }, "shape must be 3 x 128"},
      {"unknown activation", [](json& j) { j["architecture"]["activation"] = "gelu"; },
       "architecture.activation: must be \"relu\", \"tanh\" or \"softplus\""},
      {"activation not a string", [](json& j) { j["architecture"]["activation"] = 1; }, "architecture.activation"},
      {"negative time features", [](json& j) { j["architecture"]["time_features"] = -1; },
       "architecture.time_features: must be in [0, 32]"},
      {"time features beyond the limit", [](json& j) { j["architecture"]["time_features"] = 33; },
       "architecture.time_features"},
      // The weights are a ReLU, raw-t network's: 3 encoder inputs, not 2 * 4 + 2.
      {"time features the weights lack", [](json& j) { j["architecture"]["time_features"] = 4; },
       "architecture.encoder"},
      {"negative curvature weight", [](json& j) { j["training"]["curvature_weight"] = -1; },
       "training.curvature_weight"},
      {"negative instance noise", [](json& j) { j["training"]["instance_noise"] = -0.1; },
       "training.instance_noise: must be a finite number in [0, 1]"},
      {"instance noise beyond the frame", [](json& j) { j["training"]["instance_noise_final"] = 2; },
       "training.instance_noise_final"},
      {"negative gradient penalty", [](json& j) { j["training"]["gradient_penalty"] = -1; },
       "training.gradient_penalty: must be a finite number in [0, 1000]"},
      {"gradient penalty not a number", [](json& j) { j["training"]["gradient_penalty"] = "10"; },
       "training.gradient_penalty: must be a number"},
  };
  expect_each_refused(good, cases);
  for (const std::string& text : {std::string(""), std::string("{"), std::string("[1,2]"), std::string("null"),
                                  good.substr(0, good.size() / 2), std::string("\xff\xfe garbage")}) {
    EXPECT_THROW(model_from_json(text), ModelFileError) << text.substr(0, 20);
  }
}

// ---- the vocabulary in the file (format version 2) ----

// Every field of two vocabularies, exactly (doubles bit for bit), or with the outlines' points
// within `tolerance` (a vocabulary computed by another build: trigonometry differs in the last
// bits between the release and the sanitizer builds).
void expect_same_vocabulary(const Vocabulary& a, const Vocabulary& b, double tolerance = 0) {
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    const ShapeSpec &x = a.shapes[i], &y = b.shapes[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.closed, y.closed);
    EXPECT_EQ(x.symmetry, y.symmetry);
    EXPECT_EQ(x.turns, y.turns);
    EXPECT_EQ(x.snap_deg, y.snap_deg);
    EXPECT_EQ(x.prior, y.prior);
    EXPECT_EQ(x.bends, y.bends);
    EXPECT_EQ(x.max_aspect, y.max_aspect);
    const auto same_line = [tolerance](const Polyline& p, const Polyline& q) {
      if (p.size() != q.size()) return false;
      for (std::size_t j = 0; j < p.size(); ++j)
        if (!(std::fabs(p[j].x - q[j].x) <= tolerance && std::fabs(p[j].y - q[j].y) <= tolerance)) return false;
      return true;
    };
    ASSERT_EQ(x.outlines.size(), y.outlines.size());
    for (std::size_t k = 0; k < x.outlines.size(); ++k) EXPECT_TRUE(same_line(x.outlines[k], y.outlines[k])) << "outline " << k;
    ASSERT_EQ(x.drawn.size(), y.drawn.size());
    for (std::size_t k = 0; k < x.drawn.size(); ++k) {
      EXPECT_EQ(x.drawn[k].outline, y.drawn[k].outline);
      EXPECT_EQ(x.drawn[k].clean, y.drawn[k].clean);
      ASSERT_EQ(x.drawn[k].strokes.size(), y.drawn[k].strokes.size());
      for (std::size_t j = 0; j < x.drawn[k].strokes.size(); ++j)
        EXPECT_TRUE(same_line(x.drawn[k].strokes[j], y.drawn[k].strokes[j])) << "drawn " << k << " stroke " << j;
    }
  }
}

// Not the built-in one: every field away from its default, coordinates that are not short
// decimals, a shape that does not turn, an open one with a head and several drawn styles.
Vocabulary unusual_vocabulary() {
  Vocabulary v;
  ShapeSpec pent;
  pent.name = "pentagon (tilted)";
  pent.outlines.resize(1);
  for (int k = 0; k <= 5; ++k) {
    const double a = 0.1 + 2 * testing_support::kPi * (k % 5) / 5;
    pent.outlines[0].push_back({std::cos(a) / 3, std::sin(a) * 0.7});
  }
  pent.symmetry = 5;
  pent.turns = false;
  pent.snap_deg = 72.5;
  pent.max_aspect = {0.87654321};
  pent.drawn = {{0, {pent.outlines[0]}}, {0, {{{0.1, 0.2}, {0.3, -0.4}}, {{0.3, -0.4}, {-1e-7, 1.0 / 3}, {0.1, 0.2}}}}};
  DrawnStyle pentagram{0, {{}}};
  for (int k = 0; k <= 5; ++k) pentagram.strokes[0].push_back(pent.outlines[0][(2 * k) % 5]);
  pentagram.clean = true;  // given back as drawn so
  pent.drawn.push_back(pentagram);
  v.shapes.push_back(pent);
  ShapeSpec tick;
  tick.name = "tick";
  tick.closed = false;
  tick.outlines = {{{-1, 0.2}, {-0.4, -0.5}, {1, 0.6}}, {{-1, 0}, {1, 0.123456789012345}}};
  tick.symmetry = 1;
  tick.snap_deg = 15;
  tick.drawn = {{1, {{{-1, 0}, {1, 0.123456789012345}}}}};
  v.shapes.push_back(tick);
  return v;
}

Model with_vocabulary(Model m, const Vocabulary& v) {
  m.vocabulary = v;
  prepare(m);
  return m;
}

TEST(ModelFileVocabulary, AVersion2FileRoundTripsItsVocabularyExactly) {
  const Model tiny = tiny_trained_model("cnmp");
  for (const Vocabulary& v : {builtin_vocabulary(), paper_vocabulary(), unusual_vocabulary()}) {
    SCOPED_TRACE(v.names());
    const Model m = with_vocabulary(tiny, v);
    const std::string file = model_to_json(m);
    EXPECT_EQ(json::parse(file)["version"], kModelFormatVersion);
    const LoadedModel back = model_from_json(file);
    expect_same_vocabulary(back.model.vocabulary, v);
    EXPECT_EQ(model_to_json(back.model), file);
    // What the loaded model derives from it is there too.
    ASSERT_EQ(back.model.templates.size(), v.shapes.size());
    for (std::size_t s = 0; s < v.shapes.size(); ++s) EXPECT_EQ(back.model.templates[s].size(), v.shapes[s].outlines.size());
  }
}

TEST(ModelFileVocabulary, ATrainedModelKeepsTheVocabularyItWasTrainedOn) {
  const Model m = tiny_trained_model("gan");
  expect_same_vocabulary(m.vocabulary, builtin_vocabulary());
  expect_same_vocabulary(model_from_json(model_to_json(m)).model.vocabulary, builtin_vocabulary());
}

TEST(ModelFileVocabulary, ABrokenVocabularyIsRefusedWithAMessageNamingTheProblem) {
  const std::string good = model_to_json(with_vocabulary(tiny_trained_model("cnmp"), unusual_vocabulary()));
  const std::vector<BrokenCase> cases = {
      {"no vocabulary", [](json& j) { j.erase("vocabulary"); }, "top level: missing \"vocabulary\""},
      {"not an array", [](json& j) { j["vocabulary"] = json::object(); }, "vocabulary: must be an array of shapes"},
      {"no shapes", [](json& j) { j["vocabulary"] = json::array(); }, "there are none"},
      {"a shape that is not an object", [](json& j) { j["vocabulary"][1] = 5; }, "vocabulary[1]: must be an object"},
      {"an unknown shape kind", [](json& j) { j["vocabulary"][1]["kind"] = "squiggle"; },
       "vocabulary[1].kind: unknown shape kind"},
      {"a kind that is not a string", [](json& j) { j["vocabulary"][0]["kind"] = true; }, "unknown shape kind"},
      {"a missing name", [](json& j) { j["vocabulary"][0].erase("name"); }, "vocabulary[0]: missing \"name\""},
      {"a missing kind", [](json& j) { j["vocabulary"][1].erase("kind"); }, "vocabulary[1]: missing \"kind\""},
      {"missing outlines", [](json& j) { j["vocabulary"][0].erase("outlines"); }, "vocabulary[0]: missing \"outlines\""},
      {"a missing symmetry", [](json& j) { j["vocabulary"][0].erase("symmetry"); }, "vocabulary[0]: missing \"symmetry\""},
      {"missing turns", [](json& j) { j["vocabulary"][1].erase("turns"); }, "vocabulary[1]: missing \"turns\""},
      {"a missing snap_deg", [](json& j) { j["vocabulary"][1].erase("snap_deg"); }, "vocabulary[1]: missing \"snap_deg\""},
      {"a name that is not a string", [](json& j) { j["vocabulary"][0]["name"] = 3; }, "vocabulary[0].name: must be a string"},
      {"an empty name", [](json& j) { j["vocabulary"][0]["name"] = ""; }, "needs a name"},
      {"a duplicate name", [](json& j) { j["vocabulary"][1]["name"] = j["vocabulary"][0]["name"]; }, "the name is used twice"},
      {"a shape without a clean outline", [](json& j) { j["vocabulary"][1]["outlines"] = json::array(); },
       "shape 1 (tick): has no clean outline"},
      {"outlines that are not an array", [](json& j) { j["vocabulary"][1]["outlines"] = 1; }, "must be an array of outlines"},
      {"an empty outline", [](json& j) { j["vocabulary"][0]["outlines"][0] = json::array(); },
       "vocabulary[0].outlines[0]: must be a non-empty array"},
      {"a closed outline of 2 distinct points", [](json& j) { j["vocabulary"][0]["outlines"][0] = {{0, 0}, {1, 1}}; },
       "outline 0: needs at least 3 distinct points"},
      {"a closed outline of zero size", [](json& j) { j["vocabulary"][0]["outlines"][0] = {{1, 1}, {1, 1}, {1, 1}}; },
       "outline 0: needs at least 3 distinct points"},
      {"a flat closed outline", [](json& j) { j["vocabulary"][0]["outlines"][0] = {{0, 0}, {1, 0}, {3, 0}}; },
       "encloses no area"},
      {"an open outline of zero size", [](json& j) { j["vocabulary"][1]["outlines"][1] = {{2, 2}, {2, 2}}; },
       "shape 1 (tick): outline 1: needs at least 2 distinct points"},
      {"NaN in an outline (JSON null)", [](json& j) { j["vocabulary"][0]["outlines"][0][2][1] = NAN; },
       "vocabulary[0].outlines[0][2]: must be a point [x, y]"},
      {"NaN in an outline (a string)", [](json& j) { j["vocabulary"][1]["outlines"][0][1][0] = "NaN"; },
       "vocabulary[1].outlines[0][1]: must be a point [x, y]"},
      {"a huge coordinate", [](json& j) { j["vocabulary"][1]["outlines"][0][1][0] = 1e300; }, "not a finite number within +-1e6"},
      {"a point of three numbers", [](json& j) { j["vocabulary"][1]["outlines"][0][0] = {1, 2, 3}; }, "must be a point [x, y]"},
      {"symmetry 0", [](json& j) { j["vocabulary"][0]["symmetry"] = 0; }, "vocabulary[0].symmetry: must be in [1, 12]"},
      {"a fractional symmetry", [](json& j) { j["vocabulary"][0]["symmetry"] = 2.5; }, "symmetry: must be an integer"},
      {"turns not a boolean", [](json& j) { j["vocabulary"][0]["turns"] = "yes"; }, "vocabulary[0].turns: must be true or false"},
      // The bounds as printf's %g writes them (model_file.cpp's bound_text, not std::to_string).
      {"snap_deg 0", [](json& j) { j["vocabulary"][1]["snap_deg"] = 0; },
       "vocabulary[1].snap_deg: must be a finite number in [0.001, 360]"},
      {"snap_deg not a number", [](json& j) { j["vocabulary"][1]["snap_deg"] = "45"; }, "snap_deg: must be a number"},
      {"a prior out of range", [](json& j) { j["vocabulary"][1]["prior"] = 3; }, "vocabulary[1].prior: must be a finite number in [-0.1, 0.1]"},
      {"bends not a boolean", [](json& j) { j["vocabulary"][1]["bends"] = 1; }, "vocabulary[1].bends: must be true or false"},
      {"max_aspect not an array", [](json& j) { j["vocabulary"][0]["max_aspect"] = 0.9; },
       "vocabulary[0].max_aspect: must be an array of one number per outline"},
      {"max_aspect 0", [](json& j) { j["vocabulary"][0]["max_aspect"][0] = 0; },
       "vocabulary[0].max_aspect[0]: must be a number in (0, 1]"},
      {"max_aspect above 1", [](json& j) { j["vocabulary"][0]["max_aspect"][0] = 1.5; },
       "vocabulary[0].max_aspect[0]: must be a number in (0, 1]"},
      {"max_aspect a string", [](json& j) { j["vocabulary"][0]["max_aspect"][0] = "0.9"; },
       "vocabulary[0].max_aspect[0]: must be a number in (0, 1]"},
      {"max_aspect one too many", [](json& j) { j["vocabulary"][0]["max_aspect"].push_back(0.5); },
       "(pentagon (tilted)): max_aspect needs one number per outline (1), not 2"},
      {"max_aspect of an open mark", [](json& j) { j["vocabulary"][1]["max_aspect"] = {0.9, 0.9}; },
       "(tick): max_aspect is for closed shapes"},
      {"drawn not an array", [](json& j) { j["vocabulary"][0]["drawn"] = 1; }, "vocabulary[0].drawn: must be an array"},
      {"a drawn style of a missing outline", [](json& j) { j["vocabulary"][1]["drawn"][0]["outline"] = 2; },
       "drawn style 0: names an outline that does not exist"},
      {"a drawn style without strokes", [](json& j) { j["vocabulary"][0]["drawn"][1]["strokes"] = json::array(); },
       "drawn style 1: needs 1 to 16 strokes"},
      {"clean not a boolean", [](json& j) { j["vocabulary"][0]["drawn"][2]["clean"] = 1; },
       "vocabulary[0].drawn[2].clean: must be true or false"},
      {"a clean style of an open mark", [](json& j) { j["vocabulary"][1]["drawn"][0]["clean"] = true; },
       "a clean style is one stroke of a closed shape"},
      {"a clean style of two strokes", [](json& j) { j["vocabulary"][0]["drawn"][1]["clean"] = true; },
       "a clean style is one stroke of a closed shape"},
      {"a drawn stroke of one point", [](json& j) { j["vocabulary"][0]["drawn"][1]["strokes"][0] = {{0, 0}, {0, 0}}; },
       "drawn style 1: stroke 0: needs at least 2 distinct points"},
  };
  expect_each_refused(good, cases);
  // An overflowing number in the text itself (JSON has no NaN or infinity).
  std::string text = good;
  const std::string snap = "\"snap_deg\":15";
  ASSERT_NE(text.find(snap), std::string::npos);
  text.replace(text.find(snap), snap.size(), "\"snap_deg\":1e999");
  EXPECT_THROW(model_from_json(text), ModelFileError);
}

TEST(ModelFileVocabulary, AVersion1FileLoadsWithThePapersFourShapes) {
  json j = json::parse(model_to_json(tiny_trained_model("gan")));
  j["version"] = 1;
  j.erase("vocabulary");  // version 1 files had none
  const Model m = model_from_json(j.dump()).model;
  expect_same_vocabulary(m.vocabulary, paper_vocabulary());
  EXPECT_EQ(m.vocabulary.names(), "circle, square, triangle, diamond");
  // Written back, it is a file of this version that stores them.
  const json again = json::parse(model_to_json(m));
  EXPECT_EQ(again["version"], kModelFormatVersion);
  expect_same_vocabulary(model_from_json(again.dump()).model.vocabulary, paper_vocabulary());
}

TEST(ModelFileVocabulary, TheShippedModelsLoadWithTheirVocabularies) {
  // gan-cnmp.json: this version (3: weights in base64; version 2 before, the same weights),
  // trained on the built-in shapes. cnmp.json: the same since 56dcb10 (before, a version 1
  // file, read with the paper's four: still accepted).
  const Model& gan = testing_support::shipped_model("gan-cnmp.json");
  EXPECT_EQ(json::parse(testing_support::slurp(std::string(GANCNMP_SOURCE_DIR) + "/web/models/gan-cnmp.json"))["version"], kModelFormatVersion);
  // Exactly the built-in vocabulary (a change to it, such as a prior, must reach the shipped files).
  expect_same_vocabulary(gan.vocabulary, builtin_vocabulary(), 1e-9);
  const json cnmp_file = json::parse(testing_support::slurp(std::string(GANCNMP_SOURCE_DIR) + "/web/models/cnmp.json"));
  const Model& cnmp = testing_support::shipped_model("cnmp.json");
  if (cnmp_file["version"] == 1) {
    expect_same_vocabulary(cnmp.vocabulary, paper_vocabulary());
  } else {
    expect_same_vocabulary(cnmp.vocabulary, builtin_vocabulary(), 1e-9);
  }
}

}  // namespace
}  // namespace gancnmp
