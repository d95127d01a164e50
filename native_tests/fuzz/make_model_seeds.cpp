// make_model_seeds DIR: writes tiny valid model files for the model_file fuzzer's corpus
// (a real model is ~1 MB, too big to mutate quickly; these have hidden width 2, 8 timesteps).
//   DIR/tiny_gan.json  DIR/tiny_cnmp.json  DIR/tiny_gan_checkpoint.json
#include <cstdio>
#include <fstream>
#include <string>

#include "gancnmp.hpp"

int main(int argc, char** argv) {
  using namespace gancnmp;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_model_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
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
    Trainer t(config, info);
    t.step();
    const auto write = [&](const std::string& name, const std::string& text) {
      std::ofstream(dir + "/" + name) << text;
    };
    write(std::string("tiny_") + mode + ".json", model_to_json(t.snapshot()));
    if (std::string(mode) == "gan") write("tiny_gan_checkpoint.json", model_to_json(t.snapshot(), &t.optimizer_state()));
  }
  return 0;
}
