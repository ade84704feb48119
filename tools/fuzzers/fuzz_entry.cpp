// libFuzzer's entry point for one harness; CMake compiles this file once per
// target with CLIMBCOVER_FUZZ_TARGET set to the harness function's name.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return climbcover::fuzz::CLIMBCOVER_FUZZ_TARGET(data, size);
}
