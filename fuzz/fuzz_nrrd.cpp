// libFuzzer target: read_volume on NRRD input (attached header and data, .nrrd).
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::scratch_path(".nrrd");
  fuzz::read_and_check(path, data, size, [](const std::string& p) { return bccspline::read_volume(p); });
  return 0;
}
