// Headerless raw volumes: dims × voxel type × byte order, nothing else in the file.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "bccspline/volume_io.hpp"
#include "io/volume_io_internal.hpp"

namespace bccspline {
namespace {

std::size_t bytes_per_voxel(VoxelType type) {
  switch (type) {
    case VoxelType::uint8: return 1;
    case VoxelType::uint16:
    case VoxelType::int16: return 2;
    case VoxelType::float32: return 4;
  }
  return 0;
}

// Assembles an unsigned value from `n` bytes in the file's byte order, so the result does not
// depend on this machine's order.
std::uint32_t load(const unsigned char* p, std::size_t n, bool big_endian) {
  std::uint32_t v = 0;
  for (std::size_t b = 0; b < n; ++b) {
    std::uint32_t byte = p[big_endian ? b : n - 1 - b];
    v = (v << 8) | byte;
  }
  return v;
}

}  // namespace

namespace io {

void stream_raw(const std::string& path, const RawFormat& format, SampleSink& sink) {
  check_dims(path, {format.dims[0], format.dims[1], format.dims[2]}, 1);
  if (!(format.spacing > 0.0) || !std::isfinite(format.spacing))
    throw file_error(path, "spacing must be a positive finite number");
  std::uint64_t actual = readable_file_size(path);
  std::size_t bpv = bytes_per_voxel(format.type);
  std::size_t count = static_cast<std::size_t>(format.dims[0]) * format.dims[1] * format.dims[2];
  std::uint64_t expected = static_cast<std::uint64_t>(count) * bpv;
  // Checked before anything is allocated: a wrong --dims must not cost gigabytes.
  if (actual != expected)
    throw file_error(path, "file size " + std::to_string(actual) + " bytes does not match " +
                               std::to_string(format.dims[0]) + "×" + std::to_string(format.dims[1]) + "×" +
                               std::to_string(format.dims[2]) + " voxels of " + std::to_string(bpv) +
                               " bytes = " + std::to_string(expected) + " bytes");

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw file_error(path, std::string("cannot open: ") + std::strerror(errno));
  Volume shape;
  shape.lattice = Lattice::cc;
  shape.dims = format.dims;
  shape.spacing = format.spacing;
  shape.origin = {0.0, 0.0, 0.0};
  sink.begin(shape, count);  // the file size is checked: every sample is there

  // One piece at a time: the bytes of the piece, then its floats.
  std::vector<unsigned char> bytes(std::min(count, kChunkSamples) * bpv);
  std::vector<float> values(std::min(count, kChunkSamples));
  for (std::size_t first = 0; first < count; first += kChunkSamples) {
    std::size_t n = std::min(kChunkSamples, count - first);
    if (std::fread(bytes.data(), 1, n * bpv, f.get()) != n * bpv)
      throw file_error(path, "read error after " + std::to_string(first * bpv) + " of " + std::to_string(expected) +
                                 " bytes" + (std::ferror(f.get()) ? std::string(": ") + std::strerror(errno) : ""));
    const unsigned char* p = bytes.data();
    for (std::size_t i = 0; i < n; ++i, p += bpv) {
      std::uint32_t u = load(p, bpv, format.big_endian);
      switch (format.type) {
        case VoxelType::uint8:
        case VoxelType::uint16: values[i] = static_cast<float>(u); break;
        case VoxelType::int16: values[i] = static_cast<float>(static_cast<std::int16_t>(static_cast<std::uint16_t>(u))); break;
        case VoxelType::float32: std::memcpy(&values[i], &u, sizeof(float)); break;
      }
    }
    if (format.type == VoxelType::float32) check_finite(path, shape, first, values.data(), n);
    sink.take(values.data(), n);
  }
}

}  // namespace io
}  // namespace bccspline
