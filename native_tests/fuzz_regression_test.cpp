// Replays every seed and every saved crash input of the libFuzzer targets (native_tests/fuzz/)
// through the same target bodies, in the ordinary (and the asan) build: a bug a fuzzer once
// found stays fixed. Add a crash input by copying it into native_tests/fuzz/regressions/<target>/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/targets.hpp"

namespace gancnmp::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> files;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(GANCNMP_SOURCE_DIR) / "native_tests" / "fuzz" / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
  }
  return files;
}

void replay(const std::string& target, std::size_t at_least) {
  const Target run = target_by_name(target);
  ASSERT_NE(run, nullptr);
  const std::vector<fs::path> files = inputs(target);
  EXPECT_GE(files.size(), at_least) << "seed corpus of " << target << " is missing";
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(f.string());
    EXPECT_NO_THROW(run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
}

TEST(FuzzRegressions, StrokeJson) { replay("stroke_json", 3); }
TEST(FuzzRegressions, StrokeFloats) { replay("stroke_floats", 3); }
TEST(FuzzRegressions, ModelFile) { replay("model_file", 3); }

}  // namespace
}  // namespace gancnmp::fuzz
