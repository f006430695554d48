#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "bccspline/volume_io.hpp"
#include "io/volume_io_internal.hpp"

namespace bccspline {
namespace io {

FileError file_error(const std::string& path, const std::string& what) {
  return FileError("'" + path + "': " + what);
}

std::uint64_t readable_file_size(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw file_error(path, std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw file_error(path, "cannot open: it is a directory");
  if (!S_ISREG(st.st_mode)) throw file_error(path, "cannot open: not a regular file");
  // stat succeeds on files we may not read; fopen tells us for sure.
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw file_error(path, std::string("cannot open: ") + std::strerror(errno));
  std::fclose(f);
  return static_cast<std::uint64_t>(st.st_size);
}

void check_dims(const std::string& path, const std::array<std::int64_t, 3>& dims, int sublattices) {
  std::string text = std::to_string(dims[0]) + "×" + std::to_string(dims[1]) + "×" + std::to_string(dims[2]) +
                     (sublattices == 2 ? "×2" : "");
  for (std::int64_t d : dims) {
    if (d < 1) throw file_error(path, "dimensions " + text + " are not all positive");
    if (d > kMaxAxis)
      throw file_error(path, "dimensions " + text + " exceed the limit of " + std::to_string(kMaxAxis) + " per axis");
  }
  std::int64_t n = dims[0] * dims[1] * dims[2] * sublattices;  // ≤ 2·4096³ = 2^37: no overflow
  if (n > kMaxSamples)
    throw file_error(path, "dimensions " + text + " give " + std::to_string(n) + " samples, more than the limit of 2^31");
}

void check_finite(const std::string& path, const Volume& volume) {
  const auto& s = volume.samples;
  auto bad = std::find_if(s.begin(), s.end(), [](float v) { return !std::isfinite(v); });
  if (bad == s.end()) return;
  std::size_t index = static_cast<std::size_t>(bad - s.begin());
  std::size_t rest = index;
  std::size_t x = rest % volume.dims[0];
  rest /= volume.dims[0];
  std::size_t y = rest % volume.dims[1];
  rest /= volume.dims[1];
  std::size_t z = rest % volume.dims[2];
  std::size_t sub = rest / volume.dims[2];
  std::string where = "sample " + std::to_string(index) + " (x " + std::to_string(x) + ", y " + std::to_string(y) +
                      ", z " + std::to_string(z) +
                      (volume.lattice == Lattice::bcc ? ", sub-lattice " + std::to_string(sub) : std::string()) + ")";
  throw file_error(path, where + " is " + (std::isnan(*bad) ? "NaN" : "infinite") +
                             "; NaN and infinite samples are not accepted");
}

bool has_suffix(const std::string& path, const std::string& suffix) {
  if (path.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), path.rbegin(), [](char a, char b) {
    return a == std::tolower(static_cast<unsigned char>(b));
  });
}

}  // namespace io

VoxelType parse_voxel_type(const std::string& name) {
  if (name == "uint8") return VoxelType::uint8;
  if (name == "uint16") return VoxelType::uint16;
  if (name == "int16") return VoxelType::int16;
  if (name == "float32") return VoxelType::float32;
  throw InvalidArgument("unknown voxel type '" + name + "' (expected uint8, uint16, int16 or float32)");
}

Volume read_volume(const std::string& path) {
  if (io::has_suffix(path, ".nii") || io::has_suffix(path, ".nii.gz")) return io::read_nifti(path);
  if (io::has_suffix(path, ".nrrd") || io::has_suffix(path, ".nhdr")) return io::read_nrrd(path);
  throw io::file_error(path, "unknown file type (expected .nii, .nii.gz, .nrrd or .nhdr; raw data needs its dimensions and type)");
}

}  // namespace bccspline
