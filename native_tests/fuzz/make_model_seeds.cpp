// make_model_seeds DIR: writes tiny model files for the model_file fuzzer's corpus (a real
// model is ~1 MB, too big to mutate quickly; these have hidden width 2, 8 timesteps and a
// vocabulary of four built-in shapes: closed and open, several outlines, drawn styles).
//   valid:   DIR/tiny_gan.json  DIR/tiny_cnmp.json  DIR/tiny_gan_checkpoint.json (version 2)
//            DIR/tiny_cnmp_v1.json (version 1: no vocabulary, read with the paper's shapes)
//   refused: DIR/hidden_mismatch.json  DIR/many_timesteps.json (allowed, but the weights are
//            for 8)  DIR/wrong_version.json  DIR/truncated_cnmp.json
//            DIR/vocabulary_unknown_kind.json  DIR/vocabulary_nan_outline.json
// The corpus in native_tests/fuzz/corpus/model_file/ is this program's output: regenerate it
// (make_model_seeds native_tests/fuzz/corpus/model_file) rather than editing it by hand.
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "gancnmp.hpp"

int main(int argc, char** argv) {
  using namespace gancnmp;
  using nlohmann::json;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_model_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name, std::ios::binary) << text;
  };
  const Vocabulary builtin = builtin_vocabulary();
  Vocabulary vocabulary;
  for (const char* name : {"square", "triangle", "line", "arrow"})
    if (builtin.find(name) >= 0) vocabulary.shapes.push_back(builtin.shapes[builtin.find(name)]);

  for (const char* mode : {"gan", "cnmp"}) {
    ModelConfig config;
    config.timesteps = 8;
    config.max_obs = 4;
    config.half_window = 1;
    config.cnmp.hidden = 2;
    TrainingInfo info;
    info.mode = mode;
    info.steps = 2;
    info.batch = 2;
    info.pool_per_class = 1;
    Trainer t(config, info, vocabulary);
    t.step();
    const std::string file = model_to_json(t.snapshot());
    write(std::string("tiny_") + mode + ".json", file);
    if (std::string(mode) == "gan") {
      write("tiny_gan_checkpoint.json", model_to_json(t.snapshot(), &t.optimizer_state()));
      continue;
    }
    // Mangled copies of the plain CNMP.
    const auto variant = [&](const std::string& name, auto&& change) {
      json j = json::parse(file);
      change(j);
      write(name, j.dump());
    };
    variant("tiny_cnmp_v1.json", [](json& j) {
      j["version"] = 1;
      j.erase("vocabulary");
    });
    variant("hidden_mismatch.json", [](json& j) { j["architecture"]["hidden"] = 3; });
    variant("many_timesteps.json", [](json& j) { j["architecture"]["timesteps"] = 1000; });
    variant("wrong_version.json", [](json& j) { j["version"] = kModelFormatVersion + 1; });
    variant("vocabulary_unknown_kind.json", [](json& j) { j["vocabulary"][0]["kind"] = "squiggle"; });
    variant("vocabulary_nan_outline.json", [](json& j) { j["vocabulary"][2]["outlines"][0][1][0] = nullptr; });
    write("truncated_cnmp.json", file.substr(0, file.size() / 2));
  }
  return 0;
}
