// One libFuzzer executable per parser; KJOSIM_FUZZ_TARGET names the entry point.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return kjosim::fuzz::KJOSIM_FUZZ_TARGET(data, size);
}
