#pragma once
// Shared by the volume readers and writer (volume_io_*.cpp); not installed.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "bccspline/error.hpp"
#include "bccspline/volume.hpp"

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

// Lower-case file name ends with suffix.
bool has_suffix(const std::string& path, const std::string& suffix);

// The private readers behind read_volume.
Volume read_nifti(const std::string& path);
Volume read_nrrd(const std::string& path);

}  // namespace bccspline::io
