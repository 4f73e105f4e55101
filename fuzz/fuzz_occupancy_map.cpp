// libFuzzer entry point: see targets.hpp.
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)tmprl::fuzz::occupancyMap(data, size);
  return 0;
}
