// libFuzzer target: read_volume on NRRD input (attached header and data, .nrrd).
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::scratch_path(".nrrd");
  fuzz::write_bytes(path, data, size);
  try {
    fuzz::check_round_trip(bccspline::read_volume(path));
  } catch (const bccspline::Error&) {
  }
  std::remove(path.c_str());
  return 0;
}
