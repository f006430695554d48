#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <utility>

#include "bccspline/volume_io.hpp"
#include "core/allocate.hpp"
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

void check_finite(const std::string& path, const Volume& shape, std::size_t first, const float* values,
                  std::size_t count) {
  const float* bad = std::find_if(values, values + count, [](float v) { return !std::isfinite(v); });
  if (bad == values + count) return;
  std::size_t index = first + static_cast<std::size_t>(bad - values);
  std::size_t rest = index;
  std::size_t x = rest % shape.dims[0];
  rest /= shape.dims[0];
  std::size_t y = rest % shape.dims[1];
  rest /= shape.dims[1];
  std::size_t z = rest % shape.dims[2];
  std::size_t sub = rest / shape.dims[2];
  std::string where = "sample " + std::to_string(index) + " (x " + std::to_string(x) + ", y " + std::to_string(y) +
                      ", z " + std::to_string(z) +
                      (shape.lattice == Lattice::bcc ? ", sub-lattice " + std::to_string(sub) : std::string()) + ")";
  throw file_error(path, where + " is " + (std::isnan(*bad) ? "NaN" : "infinite") +
                             "; NaN and infinite samples are not accepted");
}

void check_finite(const std::string& path, const Volume& volume) {
  check_finite(path, volume, 0, volume.samples.data(), volume.samples.size());
}

std::string dims_text(const Volume& shape) {
  return std::to_string(shape.dims[0]) + "×" + std::to_string(shape.dims[1]) + "×" + std::to_string(shape.dims[2]) +
         (shape.lattice == Lattice::bcc ? "×2" : "");
}

void VolumeCollector::begin(const Volume& shape, std::size_t certain) {
  volume = shape;
  volume.samples.clear();
  // All the samples at once where the file is known to hold them; otherwise growing with what
  // the file holds, so that a header that lies costs no more than the data present.
  try {
    volume.samples.reserve(certain);
  } catch (const std::bad_alloc&) {
    detail::out_of_memory(static_cast<unsigned long long>(shape.size()) * sizeof(float),
                          "the samples of '" + path_ + "' (" + dims_text(shape) + " floats)");
  }
}

void VolumeCollector::take(const float* values, std::size_t count) {
  try {
    volume.samples.insert(volume.samples.end(), values, values + count);
  } catch (const std::bad_alloc&) {
    detail::out_of_memory(static_cast<unsigned long long>(volume.size()) * sizeof(float),
                          "the samples of '" + path_ + "' (" + dims_text(volume) + " floats)");
  }
}

namespace {

// The figures of summarize_volume, accumulated piece by piece.
class Summarizer : public SampleSink {
 public:
  void begin(const Volume& shape, std::size_t) override {
    summary.lattice = shape.lattice;
    summary.dims = shape.dims;
    summary.spacing = shape.spacing;
    summary.origin = shape.origin;
    summary.samples = shape.size();
  }
  void take(const float* values, std::size_t count) override {
    for (std::size_t i = 0; i < count; ++i) {
      double x = values[i];
      if (seen_ == 0 && i == 0) lo_ = hi_ = x;
      lo_ = std::min(lo_, x);
      hi_ = std::max(hi_, x);
      // In double, in storage order: a float accumulator loses digits long before 2^31
      // samples, and the order keeps the mean the same as a sum over a whole Volume's.
      sum_ += x;
    }
    seen_ += count;
  }
  VolumeSummary finish() {
    summary.min = lo_;
    summary.max = hi_;
    summary.mean = seen_ ? sum_ / static_cast<double>(seen_) : 0.0;
    return summary;
  }
  VolumeSummary summary;

 private:
  std::size_t seen_ = 0;
  double lo_ = 0.0, hi_ = 0.0, sum_ = 0.0;
};

}  // namespace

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

namespace {

void stream_volume(const std::string& path, io::SampleSink& sink) {
  if (io::has_suffix(path, ".nii") || io::has_suffix(path, ".nii.gz")) return io::stream_nifti(path, sink);
  if (io::has_suffix(path, ".nrrd") || io::has_suffix(path, ".nhdr")) return io::stream_nrrd(path, sink);
  throw io::file_error(path, "unknown file type (expected .nii, .nii.gz, .nrrd or .nhdr; raw data needs its dimensions and type)");
}

}  // namespace

Volume read_volume(const std::string& path) {
  io::VolumeCollector collector(path);
  stream_volume(path, collector);
  return std::move(collector.volume);
}

Volume read_raw(const std::string& path, const RawFormat& format) {
  io::VolumeCollector collector(path);
  io::stream_raw(path, format, collector);
  return std::move(collector.volume);
}

VolumeSummary summarize_volume(const std::string& path) {
  io::Summarizer summarizer;
  stream_volume(path, summarizer);
  return summarizer.finish();
}

VolumeSummary summarize_raw(const std::string& path, const RawFormat& format) {
  io::Summarizer summarizer;
  io::stream_raw(path, format, summarizer);
  return summarizer.finish();
}

}  // namespace bccspline
