// NIfTI-1 single-file volumes (.nii, .nii.gz). niftilib parses and byte-swaps the header; the
// voxel data are read here through zlib (which reads uncompressed files as they are), in
// chunks, so that memory grows only with the data actually present and a truncated or corrupt
// gzip stream is reported with zlib's own diagnosis.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

extern "C" {
#include <nifti1_io.h>
}

#include "io/volume_io_internal.hpp"

namespace bccspline::io {
namespace {

// niftilib keeps its options in globals and reports through stderr; serialise the calls and
// keep it quiet (every problem is reported through Error instead).
std::mutex nifti_mutex;

struct GzCloser {
  void operator()(gzFile_s* f) const { gzclose(f); }
};
using GzFile = std::unique_ptr<gzFile_s, GzCloser>;

std::string gz_problem(gzFile f) {
  int code = 0;
  const char* message = gzerror(f, &code);
  if (code == Z_OK || code == Z_STREAM_END) return "";
  return message && *message ? message : "zlib error " + std::to_string(code);
}

std::string compression_word(const std::string& path) {
  return has_suffix(path, ".gz") ? "gzip stream" : "file";
}

// Reads bytes [from, to) of a part of `total` bytes into out[0, to − from), or throws naming how
// far it got and why (zlib's message for a corrupt stream, "truncated" when the data end).
void read_exactly(gzFile f, const std::string& path, unsigned char* out, std::size_t from, std::size_t to,
                  std::size_t total, const std::string& what) {
  std::size_t done = from;
  while (done < to) {
    unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(to - done, std::size_t(1) << 24));
    int got = gzread(f, out + (done - from), chunk);
    if (got < 0) {
      throw file_error(path, "corrupt " + compression_word(path) + " in the " + what + " after " + std::to_string(done) +
                                 " of " + std::to_string(total) + " bytes: " + gz_problem(f));
    }
    if (got == 0) {
      std::string problem = gz_problem(f);
      throw file_error(path, "truncated " + compression_word(path) + ": the " + what + " needs " +
                                 std::to_string(total) + " bytes, only " + std::to_string(done) + " present" +
                                 (problem.empty() ? "" : " (" + problem + ")"));
    }
    done += static_cast<std::size_t>(got);
  }
}

// Datatypes that become float; everything else (complex, RGB, RGBA, binary, 128-bit float)
// is refused.
bool supported(int datatype) {
  switch (datatype) {
    case DT_UINT8: case DT_INT8: case DT_UINT16: case DT_INT16: case DT_UINT32: case DT_INT32:
    case DT_UINT64: case DT_INT64: case DT_FLOAT32: case DT_FLOAT64:
      return true;
    default:
      return false;
  }
}

template <typename T>
double value_at(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<double>(v);
}

double convert(int datatype, const unsigned char* p) {
  switch (datatype) {
    case DT_UINT8: return value_at<std::uint8_t>(p);
    case DT_INT8: return value_at<std::int8_t>(p);
    case DT_UINT16: return value_at<std::uint16_t>(p);
    case DT_INT16: return value_at<std::int16_t>(p);
    case DT_UINT32: return value_at<std::uint32_t>(p);
    case DT_INT32: return value_at<std::int32_t>(p);
    case DT_UINT64: return value_at<std::uint64_t>(p);
    case DT_INT64: return value_at<std::int64_t>(p);
    case DT_FLOAT32: return value_at<float>(p);
    case DT_FLOAT64: return value_at<double>(p);
  }
  return 0.0;
}

struct NiftiHeader {
  int datatype = 0;
  std::array<std::int64_t, 3> dims{};
  double spacing = 1.0;
  double slope = 0.0, inter = 0.0;
  std::size_t offset = 0;
  int nbyper = 0, swapsize = 0;
  bool swap = false;
};

NiftiHeader read_header(const std::string& path, const unsigned char (&bytes)[348]) {
  nifti_1_header raw;
  static_assert(sizeof raw == 348, "nifti_1_header is the 348-byte NIfTI-1 header");
  std::memcpy(&raw, bytes, sizeof raw);
  std::int32_t size = raw.sizeof_hdr, swapped_size = size;
  nifti_swap_4bytes(1, &swapped_size);
  if (size != 348 && swapped_size != 348)
    throw file_error(path, "not a NIfTI-1 file (sizeof_hdr is " + std::to_string(size) + ", not 348)");
  if (!(raw.magic[0] == 'n' && (raw.magic[1] == '+' || raw.magic[1] == 'i') && raw.magic[2] == '1' && raw.magic[3] == 0))
    throw file_error(path, "not a NIfTI-1 file (no 'n+1' magic; ANALYZE 7.5 is not supported)");
  if (raw.magic[1] == 'i')
    throw file_error(path, "is a NIfTI-1 header with a separate image file (.hdr/.img pairs are not supported)");

  // Dimensions and voxel size are checked on the header as stored (in this machine's byte
  // order), before niftilib sees it: niftilib prints its own complaints about bad dims and
  // silently replaces a zero pixdim by 1.
  nifti_1_header native = raw;
  if (size != 348) swap_nifti_header(&native, 1);
  int ndim = native.dim[0];
  if (ndim < 1 || ndim > 7) throw file_error(path, "bad dimension count dim[0] = " + std::to_string(ndim));
  for (int d = 4; d <= ndim; ++d)
    if (native.dim[d] != 1)
      throw file_error(path, "has " + std::to_string(ndim) + " dimensions with dim[" + std::to_string(d) + "] = " +
                                 std::to_string(native.dim[d]) + "; only one 3D volume is supported");
  NiftiHeader out;
  for (int d = 0; d < 3; ++d) out.dims[d] = d < ndim ? native.dim[d + 1] : 1;
  check_dims(path, out.dims, 1);
  char pixdims[128];
  std::snprintf(pixdims, sizeof pixdims, "%g, %g, %g", native.pixdim[1], native.pixdim[2], native.pixdim[3]);
  double p[3] = {native.pixdim[1], native.pixdim[2], native.pixdim[3]};
  for (int d = 0; d < std::min(ndim, 3); ++d)
    if (!(p[d] > 0.0 && std::isfinite(p[d])))
      throw file_error(path, std::string("voxel size (pixdim ") + pixdims + ") is not positive and finite");
  // The Volume type has one scalar spacing. Allow float rounding, nothing more.
  for (int d = 1; d < std::min(ndim, 3); ++d)
    if (std::fabs(p[d] - p[0]) > 1e-6 * p[0])
      throw file_error(path, std::string("anisotropic voxels (pixdim ") + pixdims +
                                 "); only isotropic voxels fit a lattice with one spacing");

  // The voxel type, its size, the scaling and the data offset are checked here too: niftilib
  // prints its own "** ERROR" line for an unknown datatype, replaces a non-finite scl_slope by 0
  // and converts vox_offset to int without a range check.
  if (!supported(native.datatype)) {
    const char* name = nifti_datatype_string(native.datatype);
    throw file_error(path, std::string("unsupported voxel type ") + (std::strcmp(name, "**ILLEGAL**") ? name : "unknown") +
                               " (code " + std::to_string(native.datatype) +
                               "); supported: integers of 8 to 64 bits, float32, float64");
  }
  {
    int bytes = 0, swap_size = 0;
    nifti_datatype_sizes(native.datatype, &bytes, &swap_size);
    if (native.bitpix != 8 * bytes)
      throw file_error(path, "bitpix " + std::to_string(native.bitpix) + " does not match the voxel type " +
                                 nifti_datatype_string(native.datatype) + " (" + std::to_string(8 * bytes) + " bits)");
  }
  if (!std::isfinite(native.scl_slope) || (native.scl_slope != 0.0f && !std::isfinite(native.scl_inter)))
    throw file_error(path, "scl_slope/scl_inter are not finite");
  {
    const double offset = native.vox_offset;
    // niftilib keeps the offset in an int; no real file's extensions come near 2^31 bytes.
    if (!(std::isfinite(offset) && offset >= 348.0 && offset < 2147483648.0 && offset == std::floor(offset))) {
      char text[64];
      std::snprintf(text, sizeof text, "%.6g", offset);
      throw file_error(path, std::string("vox_offset ") + text +
                                 (offset < 348.0 ? " lies inside the 348-byte header"
                                                 : " is not a whole number of bytes below 2^31"));
    }
  }

  std::lock_guard<std::mutex> lock(nifti_mutex);
  nifti_set_debug_level(0);
  // nifti_convert_nhdr2nim works on the header alone (no extensions, no data), detects the
  // byte order from dim[0] and records it in byteorder for the data.
  std::unique_ptr<nifti_image, void (*)(nifti_image*)> nim(nifti_convert_nhdr2nim(raw, path.c_str()), &nifti_image_free);
  if (!nim) throw file_error(path, "niftilib could not interpret the NIfTI-1 header");

  out.datatype = nim->datatype;
  double unit = 1.0;  // to millimetres; unknown units are taken as millimetres
  switch (XYZT_TO_SPACE(nim->xyz_units)) {
    case NIFTI_UNITS_METER: unit = 1000.0; break;
    case NIFTI_UNITS_MICRON: unit = 0.001; break;
    default: break;
  }
  out.spacing = p[0] * unit;

  out.slope = nim->scl_slope;
  out.inter = nim->scl_inter;
  // The datatype, the scaling and the offset were checked on the header above.
  out.offset = static_cast<std::size_t>(nim->iname_offset);
  out.nbyper = nim->nbyper;
  out.swapsize = nim->swapsize;
  out.swap = nim->byteorder != nifti_short_order();
  return out;
}

}  // namespace

void stream_nifti(const std::string& path, SampleSink& sink) {
  const std::uint64_t file_size = readable_file_size(path);
  // zlib reads the whole file, header included: a damaged gzip stream gets zlib's diagnosis.
  GzFile f(gzopen(path.c_str(), "rb"));
  if (!f) throw file_error(path, "cannot open");
  gzbuffer(f.get(), 1 << 17);
  unsigned char header[348];
  read_exactly(f.get(), path, header, 0, sizeof header, sizeof header, "NIfTI-1 header");
  NiftiHeader h = read_header(path, header);
  // Skip the extensions up to vox_offset by reading, in bounded pieces.
  {
    std::size_t at = sizeof header;
    std::vector<unsigned char> skip(std::min<std::size_t>(h.offset - at, std::size_t(1) << 20));
    while (at < h.offset) {
      std::size_t n = std::min(skip.size(), h.offset - at);
      read_exactly(f.get(), path, skip.data(), 0, n, n, "extensions before vox_offset " + std::to_string(h.offset));
      at += n;
    }
  }

  const std::size_t count = static_cast<std::size_t>(h.dims[0] * h.dims[1] * h.dims[2]);
  const std::size_t bytes = count * static_cast<std::size_t>(h.nbyper);
  Volume shape;
  shape.lattice = Lattice::cc;
  shape.dims = {static_cast<int>(h.dims[0]), static_cast<int>(h.dims[1]), static_cast<int>(h.dims[2])};
  shape.spacing = h.spacing;
  shape.origin = {0.0, 0.0, 0.0};
  // An uncompressed file holds at most what its size allows; of a gzip stream nothing is
  // certain before it is read. A header that claims far more voxels than the file holds thus
  // costs only what the file holds before "truncated" is reported.
  std::size_t present = 0;
  if (!has_suffix(path, ".gz") && file_size > h.offset)
    present = std::min<std::uint64_t>(count, (file_size - h.offset) / static_cast<std::uint64_t>(h.nbyper));
  sink.begin(shape, present);

  // Piece by piece: the bytes, swapped to this machine's order, converted and scaled.
  const std::size_t piece = std::min(count, kChunkSamples);
  std::vector<unsigned char> data(piece * static_cast<std::size_t>(h.nbyper));
  std::vector<float> values(piece);
  const std::string what = "voxel data (" + std::to_string(h.dims[0]) + "×" + std::to_string(h.dims[1]) + "×" +
                           std::to_string(h.dims[2]) + " voxels of " + std::to_string(h.nbyper) + " bytes)";
  for (std::size_t first = 0; first < count; first += piece) {
    const std::size_t n = std::min(piece, count - first);
    const std::size_t done = first * static_cast<std::size_t>(h.nbyper);
    read_exactly(f.get(), path, data.data(), done, done + n * static_cast<std::size_t>(h.nbyper), bytes, what);
    if (h.swap && h.swapsize > 1) nifti_swap_Nbytes(n, h.swapsize, data.data());
    const unsigned char* p = data.data();
    for (std::size_t i = 0; i < n; ++i, p += h.nbyper) {
      double x = convert(h.datatype, p);
      if (h.slope != 0.0) x = x * h.slope + h.inter;
      values[i] = static_cast<float>(x);
    }
    check_finite(path, shape, first, values.data(), n);
    sink.take(values.data(), n);
  }
  // Reading one byte more drives zlib to the end of the stream, where it checks the CRC: a
  // corrupt trailer is reported here. Extra bytes after the data are allowed.
  unsigned char extra;
  if (gzread(f.get(), &extra, 1) < 0)
    throw file_error(path, "corrupt " + compression_word(path) + " after the voxel data: " + gz_problem(f.get()));
}

}  // namespace bccspline::io
