// One libFuzzer executable per target: GANCNMP_FUZZ_TARGET names the body in targets.cpp.
#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gancnmp::fuzz::GANCNMP_FUZZ_TARGET(data, size);
  return 0;
}
