// libFuzzer target: read_raw. The first 4 bytes choose the format (each of the three dims
// 1…16 from one byte, then type and byte order from the fourth); the rest is the file.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  bccspline::RawFormat format;
  for (int d = 0; d < 3; ++d) format.dims[d] = 1 + data[d] % 16;
  format.type = static_cast<bccspline::VoxelType>(data[3] % 4);
  format.big_endian = (data[3] & 4) != 0;
  format.spacing = 1.0 + (data[3] >> 3);
  static const std::string path = fuzz::scratch_path(".raw");
  fuzz::read_and_check(path, data + 4, size - 4,
                       [&](const std::string& p) { return bccspline::read_raw(p, format); });
  return 0;
}
