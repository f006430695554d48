#pragma once
// Shared by the volume readers and writer (volume_io_*.cpp); not installed.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "bccspline/error.hpp"
#include "bccspline/volume.hpp"
#include "bccspline/volume_io.hpp"

namespace bccspline::io {

// Largest accepted extent per axis and sample count: far above any real data set, low enough
// that a corrupt header cannot make a reader allocate without bound.
constexpr std::int64_t kMaxAxis = 4096;
constexpr std::int64_t kMaxSamples = std::int64_t(1) << 31;

// "'path': what".
FileError file_error(const std::string& path, const std::string& what);

// Throws file_error unless `path` names a readable regular file; returns its size in bytes.
std::uint64_t readable_file_size(const std::string& path);

// Checks 1 ≤ dims[i] ≤ kMaxAxis and dims product × sublattices ≤ kMaxSamples.
void check_dims(const std::string& path, const std::array<std::int64_t, 3>& dims, int sublattices);

// Throws file_error naming the first NaN or infinite sample (its storage index and its
// sub-lattice and x, y, z indices).
void check_finite(const std::string& path, const Volume& volume);
// The same for `count` samples that start at storage index `first` of a volume of `shape`'s
// lattice and dims (its samples are not used).
void check_finite(const std::string& path, const Volume& shape, std::size_t first, const float* values,
                  std::size_t count);

// Samples per piece a reader hands on: memory in use stays a few MiB whatever the file's size.
constexpr std::size_t kChunkSamples = std::size_t(1) << 20;

// Receives a volume from a reader: its shape, then every sample in storage order, in pieces of
// at most kChunkSamples. The readers check the samples (finite, complete) before passing them.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // `shape` has lattice, dims, spacing and origin, no samples; `certain` of its samples are
  // known to be in the file (all of them unless the file may be shorter than its header says).
  virtual void begin(const Volume& shape, std::size_t certain) = 0;
  virtual void take(const float* values, std::size_t count) = 0;
};

// Collects a whole Volume; allocation failures become OutOfMemory naming the file.
class VolumeCollector : public SampleSink {
 public:
  explicit VolumeCollector(const std::string& path) : path_(path) {}
  void begin(const Volume& shape, std::size_t certain) override;
  void take(const float* values, std::size_t count) override;
  Volume volume;

 private:
  std::string path_;
};

// Lower-case file name ends with suffix.
bool has_suffix(const std::string& path, const std::string& suffix);

// The private readers behind read_volume, summarize_volume and their raw twins.
void stream_nifti(const std::string& path, SampleSink& sink);
void stream_nrrd(const std::string& path, SampleSink& sink);
void stream_raw(const std::string& path, const RawFormat& format, SampleSink& sink);

}  // namespace bccspline::io
