#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <cstddef>
#include <string>

#include "bccspline/volume.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// Voxel types of headerless raw files.
enum class VoxelType { uint8, uint16, int16, float32 };
// "uint8", "uint16", "int16" or "float32"; throws Error naming the text otherwise.
VoxelType parse_voxel_type(const std::string& name);

// What a headerless raw file holds: dims[0] × dims[1] × dims[2] voxels of one type, x fastest,
// then y, then z, in the given byte order, on a CC lattice of the given spacing.
struct RawFormat {
  std::array<int, 3> dims{0, 0, 0};
  VoxelType type = VoxelType::uint8;
  bool big_endian = false;
  double spacing = 1.0;
};

// Reads a volume, choosing the reader by the file name's extension (case-insensitive):
//   .nii, .nii.gz   NIfTI-1 (a CC volume; voxels become float after scl_slope/scl_inter;
//                   isotropic voxels only; origin 0, spacing in millimetres)
//   .nrrd, .nhdr    NRRD as written by write_volume (BCC or CC, bit for bit)
// The samples are read piece by piece and converted as they come: a volume costs its float
// samples, not also a copy of the file's bytes; a volume too large for the memory at hand
// throws OutOfMemory naming the bytes it needs.
// Every failure (missing or unreadable file, truncated or corrupt data, dimensions that do not
// match the data, dimensions out of range, unsupported voxel types, NaN or infinite voxels,
// missing lattice keys) throws Error naming the file and the problem.
// Limits: 1…4096 samples per axis and at most 2^31 samples in all.
Volume read_volume(const std::string& path);

// Reads a headerless raw file as a CC volume with origin 0. The file size must be exactly
// dims × bytes per voxel.
Volume read_raw(const std::string& path, const RawFormat& format);

// What `bccspline info` prints of a volume file: its shape and the minimum, maximum and mean
// of its samples (as float, after any scaling the file prescribes; the mean summed in double).
struct VolumeSummary {
  Lattice lattice = Lattice::cc;
  std::array<int, 3> dims{0, 0, 0};
  double spacing = 1.0;
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  std::size_t samples = 0;
  double min = 0.0, max = 0.0, mean = 0.0;
};

// The summary of the volume read_volume / read_raw would return, with the same checks and the
// same errors, computed while the file is read piece by piece: memory stays a few MiB whatever
// the file's size (a 2 GiB raw file is summarized under a limit of a few hundred MB).
VolumeSummary summarize_volume(const std::string& path);
VolumeSummary summarize_raw(const std::string& path, const RawFormat& format);

// Writes a volume as NRRD (float, raw encoding, this machine's byte order) with the lattice,
// spacing and origin in the header. The data go to a temporary file in the target's folder,
// which is renamed onto `path` only once it is complete: `path` is never left half-written,
// and the temporary file is removed on failure.
void write_volume(const Volume& volume, const std::string& path);

// Throws InvalidArgument unless `path` ends in .nrrd (any case), the one format write_volume
// writes; write_volume checks it first, and a caller with long work before the write can check
// it before the work.
void check_volume_output_name(const std::string& path);

}  // namespace bccspline
