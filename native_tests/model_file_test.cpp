// Model files: an exact round trip, and every kind of broken file refused with a clear message.
#include <gtest/gtest.h>

#include <functional>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "model_file.hpp"
#include "shape_ops.hpp"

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

struct BrokenCase {
  const char* name;
  std::function<void(json&)> breakit;
  const char* message_part;
};

TEST(ModelFile, EveryKindOfBrokenFileIsRefusedWithAClearMessage) {
  const std::string good = model_to_json(tiny_trained_model("gan"));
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
      {"bad sigma floor", [](json& j) { j["architecture"]["sigma_floor"] = 0; }, "sigma_floor"},
      {"wrong layer count", [](json& j) { j["weights"]["cnmp"]["decoder"].erase(3); }, "layers, expected 4"},
      {"discriminator missing", [](json& j) { j["weights"].erase("discriminator"); }, "discriminator"},
      {"layer shape lies", [](json& j) { j["weights"]["cnmp"]["encoder"][0]["in"] = 4; }, "shape must be 3 x 128"},
  };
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
  for (const std::string& text : {std::string(""), std::string("{"), std::string("[1,2]"), std::string("null"),
                                  good.substr(0, good.size() / 2), std::string("\xff\xfe garbage")}) {
    EXPECT_THROW(model_from_json(text), ModelFileError) << text.substr(0, 20);
  }
}

}  // namespace
}  // namespace gancnmp
