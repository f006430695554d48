// BCC and CC volumes in NRRD through teem. Layout (also in docs/volume-files.md):
//   type: float, encoding: raw, this machine's byte order (teem swaps on read when needed)
//   BCC: dimension 4, sizes X Y Z 2 (axis 0 fastest; the sub-lattice is the slowest axis, so
//        the data are exactly Volume::samples, [sublattice][z][y][x]); kinds space space space list
//   CC:  dimension 3, sizes X Y Z; kinds space space space
//   space dimension 3, space directions (h,0,0) (0,h,0) (0,0,h) [none], space origin = origin
//   key/value pairs (authoritative when reading):
//     bccspline_lattice:=bcc|cc
//     bccspline_spacing:=h            (%.17g: the double comes back bit for bit)
//     bccspline_origin:=ox oy oz      (%.17g each)
// Sub-lattice s sample (i,j,k) sits at origin + h·(i + s/2, j + s/2, k + s/2); a comment line in
// the header says so for readers of other tools.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include <teem/nrrd.h>

#include "io/atomic_file.hpp"
#include "bccspline/volume_io.hpp"
#include "io/volume_io_internal.hpp"

namespace bccspline {
namespace io {
namespace {

// teem reports errors through a global message store (biff): serialise all teem calls.
std::mutex teem_mutex;

const char* const kLatticeKey = "bccspline_lattice";
const char* const kSpacingKey = "bccspline_spacing";
const char* const kOriginKey = "bccspline_origin";

std::string teem_error() {
  char* message = biffGetDone(NRRD);
  std::string text = message ? message : "unknown teem error";
  std::free(message);
  // biff stacks one line per function; keep them on one line for a one-line Error.
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text)
    if (c == '\n') c = ';';
  return text;
}

struct NrrdDeleter {
  void operator()(Nrrd* n) const { nrrdNuke(n); }
};
struct IoDeleter {
  void operator()(NrrdIoState* n) const { nrrdIoStateNix(n); }
};

std::string key_value(const Nrrd* nrrd, const char* key) {
  char* value = nrrdKeyValueGet(nrrd, key);
  if (!value) return "";
  std::string text = value;
  std::free(value);
  return text;
}

bool parse_double(const std::string& text, double& out) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  out = std::strtod(begin, &end);
  return end != begin && *end == '\0' && errno != ERANGE && std::isfinite(out);
}

std::string folder_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash == 0 ? 1 : slash);
}

// Where attached data begin: the byte after the header's first empty line ("\n\n", also with
// "\r\n"); 0 when the first `limit` bytes hold no empty line.
std::uint64_t attached_data_offset(const std::string& path, std::uint64_t limit) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) return 0;
  bool line_start = false;  // the first line (the magic) is never empty
  std::uint64_t at = 0;
  for (int c; at < limit && (c = std::getc(f.get())) != EOF; ++at) {
    if (c == '\n') {
      if (line_start) return at + 1;
      line_start = true;
    } else if (c != '\r') {
      line_start = false;
    }
  }
  return 0;
}

}  // namespace

void stream_nrrd(const std::string& path, SampleSink& sink) {
  std::uint64_t file_size = readable_file_size(path);
  // teem guesses the format from the content and would read PNM, VTK, PNG or plain text
  // numbers under any name; only real NRRD is ours.
  {
    char magic[9] = {};
    std::FILE* f = std::fopen(path.c_str(), "rb");
    std::size_t got = f ? std::fread(magic, 1, sizeof magic, f) : 0;
    if (f) std::fclose(f);
    if (got < 9 || std::memcmp(magic, "NRRD000", 7) != 0 || magic[7] < '1' || magic[7] > '5' ||
        (magic[8] != '\n' && magic[8] != '\r'))
      throw file_error(path, "not an NRRD file (its first line is not NRRD0001 … NRRD0005)");
  }
  std::unique_lock<std::mutex> lock(teem_mutex);

  // Pass 1, header only: everything that decides how much memory the data take is checked
  // before teem allocates it.
  std::unique_ptr<Nrrd, NrrdDeleter> header(nrrdNew());
  std::unique_ptr<NrrdIoState, IoDeleter> nio(nrrdIoStateNew());
  nio->skipData = AIR_TRUE;
  if (nrrdLoad(header.get(), path.c_str(), nio.get()))
    throw file_error(path, "not a readable NRRD header: " + teem_error());

  std::string lattice_text = key_value(header.get(), kLatticeKey);
  std::string spacing_text = key_value(header.get(), kSpacingKey);
  std::string origin_text = key_value(header.get(), kOriginKey);
  if (lattice_text.empty() || spacing_text.empty() || origin_text.empty())
    throw file_error(path, std::string("not a bccspline NRRD: the header lacks the key/value pairs ") + kLatticeKey +
                               ", " + kSpacingKey + " and " + kOriginKey + " (bccspline convert writes them)");
  Lattice lattice;
  if (lattice_text == "bcc") lattice = Lattice::bcc;
  else if (lattice_text == "cc") lattice = Lattice::cc;
  else throw file_error(path, std::string(kLatticeKey) + " is '" + lattice_text + "', expected bcc or cc");
  double spacing = 0.0;
  if (!parse_double(spacing_text, spacing) || !(spacing > 0.0))
    throw file_error(path, std::string(kSpacingKey) + " is '" + spacing_text + "', expected a positive finite number");
  std::array<double, 3> origin{};
  {
    std::istringstream in(origin_text);
    std::string part, rest;
    for (double& o : origin)
      if (!(in >> part) || !parse_double(part, o))
        throw file_error(path, std::string(kOriginKey) + " is '" + origin_text + "', expected three finite numbers");
    if (in >> rest)
      throw file_error(path, std::string(kOriginKey) + " is '" + origin_text + "', expected three finite numbers");
  }

  unsigned expected_dim = lattice == Lattice::bcc ? 4 : 3;
  if (header->dim != expected_dim)
    throw file_error(path, "a " + lattice_text + " volume needs dimension " + std::to_string(expected_dim) +
                               ", the header has " + std::to_string(header->dim));
  if (lattice == Lattice::bcc && header->axis[3].size != 2)
    throw file_error(path, "a bcc volume needs 2 sub-lattices on axis 3, the header has " +
                               std::to_string(header->axis[3].size));
  std::array<std::int64_t, 3> dims{};
  for (int d = 0; d < 3; ++d)
    dims[d] = header->axis[d].size > std::size_t(kMaxAxis) ? kMaxAxis + 1 : std::int64_t(header->axis[d].size);
  check_dims(path, dims, lattice == Lattice::bcc ? 2 : 1);
  if (header->type != nrrdTypeFloat)
    throw file_error(path, std::string("unsupported NRRD type '") + airEnumStr(nrrdType, header->type) +
                               "', expected float");
  if (nio->encoding != nrrdEncodingRaw)
    throw file_error(path, std::string("unsupported NRRD encoding '") + nio->encoding->name +
                               "', expected raw (the only one write_volume produces)");

  // Upper bound on what the data can hold: the header file plus a detached data file.
  std::uint64_t available = file_size;
  unsigned data_files = nio->dataFNArr ? nio->dataFNArr->len : 0;
  if (data_files > 1 || nio->dataFNFormat)
    throw file_error(path, "multiple detached data files are not supported");
  if (data_files == 1) {
    std::string name = nio->dataFN[0];
    if (name == "-") throw file_error(path, "data from standard input are not supported");
    std::string data_path = name.front() == '/' ? name : folder_of(path) + "/" + name;
    available = readable_file_size(data_path);
  }
  std::uint64_t needed = static_cast<std::uint64_t>(dims[0] * dims[1] * dims[2]) * (lattice == Lattice::bcc ? 2 : 1) * 4;
  if (available < needed)
    throw file_error(path, "truncated: the header announces " + std::to_string(needed) + " bytes of data, the " +
                               (data_files ? "data file holds " : "file holds ") + std::to_string(available) +
                               " bytes in all");

  Volume shape;
  shape.lattice = lattice;
  shape.dims = {static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])};
  shape.spacing = spacing;
  shape.origin = origin;
  const std::size_t count = shape.size();

  // Pass 2, the data: read directly, piece by piece, where they are one plain run of floats
  // (attached after the header, or the whole of one detached file: what write_volume writes);
  // anything else (skipped lines or bytes) through teem, all at once.
  std::string data_path = path;
  std::uint64_t offset = 0;
  if (data_files == 1) {
    std::string name = nio->dataFN[0];
    data_path = name.front() == '/' ? name : folder_of(path) + "/" + name;
  } else {
    offset = attached_data_offset(path, file_size);
  }
  const bool direct = nio->lineSkip == 0 && nio->byteSkip == 0 && (data_files == 1 || offset > 0) &&
                      (nio->endian == airEndianLittle || nio->endian == airEndianBig);
  if (!direct) {
    std::unique_ptr<Nrrd, NrrdDeleter> full(nrrdNew());
    if (nrrdLoad(full.get(), path.c_str(), nullptr)) throw file_error(path, "cannot read the NRRD data: " + teem_error());
    lock.unlock();
    if (full->type != nrrdTypeFloat || nrrdElementNumber(full.get()) * 4 != needed || !full->data)
      throw file_error(path, "changed while being read");
    sink.begin(shape, count);
    const float* data = static_cast<const float*>(full->data);
    for (std::size_t first = 0; first < count; first += kChunkSamples) {
      std::size_t n = std::min(kChunkSamples, count - first);
      check_finite(path, shape, first, data + first, n);
      sink.take(data + first, n);
    }
    return;
  }
  const bool swap = nio->endian != airMyEndian();
  lock.unlock();
  if (offset + needed > (data_files == 1 ? available : file_size))
    throw file_error(path, "truncated: the header announces " + std::to_string(needed) + " bytes of data after its " +
                               std::to_string(offset) + " bytes, the file holds " + std::to_string(file_size) + " bytes");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(data_path.c_str(), "rb"), &std::fclose);
  if (!f || std::fseek(f.get(), static_cast<long>(offset), SEEK_SET) != 0)
    throw file_error(data_path, std::string("cannot open: ") + std::strerror(errno));
  sink.begin(shape, count);  // the file's size was checked
  std::vector<float> values(std::min(count, kChunkSamples));
  for (std::size_t first = 0; first < count; first += kChunkSamples) {
    std::size_t n = std::min(kChunkSamples, count - first);
    if (std::fread(values.data(), sizeof(float), n, f.get()) != n)
      throw file_error(path, "changed while being read (the data end after " + std::to_string(first * 4) + " of " +
                                 std::to_string(needed) + " bytes)");
    if (swap)
      for (std::size_t i = 0; i < n; ++i) {
        unsigned char* b = reinterpret_cast<unsigned char*>(&values[i]);
        std::swap(b[0], b[3]);
        std::swap(b[1], b[2]);
      }
    check_finite(path, shape, first, values.data(), n);
    sink.take(values.data(), n);
  }
}

}  // namespace io

void check_volume_output_name(const std::string& path) {
  std::string ext = path.size() >= 5 ? path.substr(path.size() - 5) : "";
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".nrrd")
    throw InvalidArgument("cannot write '" + path + "': volumes are written as NRRD, so the name must end in .nrrd");
}

void write_volume(const Volume& volume, const std::string& path) {
  check_volume_output_name(path);
  try {
    volume.validate();
  } catch (const Error& e) {
    throw io::file_error(path, std::string("cannot write: ") + e.what());
  }
  io::check_dims(path, {volume.dims[0], volume.dims[1], volume.dims[2]}, volume.sublattices());
  for (double o : volume.origin)
    if (!std::isfinite(o)) throw io::file_error(path, "cannot write: the origin is not finite");
  // The same policy as the readers: a file we would refuse to read is not written.
  io::check_finite(path, volume);

  std::lock_guard<std::mutex> lock(io::teem_mutex);
  std::unique_ptr<Nrrd, void (*)(Nrrd*)> nrrd(nrrdNew(), [](Nrrd* n) { nrrdNix(n); });  // data not owned
  bool bcc = volume.lattice == Lattice::bcc;
  unsigned dim = bcc ? 4 : 3;
  size_t sizes[4] = {size_t(volume.dims[0]), size_t(volume.dims[1]), size_t(volume.dims[2]), 2};
  char spacing[64], origin[200];
  std::snprintf(spacing, sizeof spacing, "%.17g", volume.spacing);
  std::snprintf(origin, sizeof origin, "%.17g %.17g %.17g", volume.origin[0], volume.origin[1], volume.origin[2]);
  double directions[NRRD_DIM_MAX][NRRD_SPACE_DIM_MAX];
  for (auto& row : directions)
    for (double& x : row) x = AIR_NAN;  // NaN: "none" (the sub-lattice axis has no direction)
  int kinds[NRRD_DIM_MAX];
  for (int& k : kinds) k = nrrdKindUnknown;
  for (int d = 0; d < 3; ++d) {
    for (int e = 0; e < 3; ++e) directions[d][e] = d == e ? volume.spacing : 0.0;
    kinds[d] = nrrdKindSpace;
  }
  kinds[3] = nrrdKindList;
  if (nrrdWrap_nva(nrrd.get(), const_cast<float*>(volume.samples.data()), nrrdTypeFloat, dim, sizes) ||
      nrrdSpaceDimensionSet(nrrd.get(), 3) || nrrdSpaceOriginSet(nrrd.get(), volume.origin.data()) ||
      nrrdKeyValueAdd(nrrd.get(), io::kLatticeKey, bcc ? "bcc" : "cc") ||
      nrrdKeyValueAdd(nrrd.get(), io::kSpacingKey, spacing) || nrrdKeyValueAdd(nrrd.get(), io::kOriginKey, origin) ||
      nrrdCommentAdd(nrrd.get(), bcc ? "bccspline BCC volume: sub-lattice s sample (i,j,k) at "
                                       "origin + spacing*(i + s/2, j + s/2, k + s/2)"
                                     : "bccspline CC volume: sample (i,j,k) at origin + spacing*(i, j, k)"))
    throw io::file_error(path, "cannot write: " + io::teem_error());
  nrrdAxisInfoSet_nva(nrrd.get(), nrrdAxisInfoSpaceDirection, directions);
  nrrdAxisInfoSet_nva(nrrd.get(), nrrdAxisInfoKind, kinds);

  io::AtomicFile out(path);
  std::unique_ptr<NrrdIoState, io::IoDeleter> nio(nrrdIoStateNew());
  nio->encoding = nrrdEncodingRaw;
  nio->skipFormatURL = AIR_TRUE;
  errno = 0;
  if (nrrdWrite(out.stream(), nrrd.get(), nio.get())) {
    // teem names the step; errno says why (a full disk, a file size limit).
    std::string why = errno ? std::string(std::strerror(errno)) + "; " : std::string();
    throw io::file_error(path, "cannot write: " + why + io::teem_error());  // ~AtomicFile removes the temporary file
  }
  out.commit();
}

}  // namespace bccspline
