// libFuzzer target: read_volume on NIfTI-1 input (.nii, or .nii.gz when the input starts with
// the gzip magic). Error is the expected outcome for bad input; anything else is a finding.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  static const std::string plain = fuzz::scratch_path(".nii"), compressed = fuzz::scratch_path(".nii.gz");
  const std::string& path = gz ? compressed : plain;
  fuzz::read_and_check(path, data, size, [](const std::string& p) { return bccspline::read_volume(p); });
  return 0;
}
