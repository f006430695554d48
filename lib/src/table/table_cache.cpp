#include "table/table_cache.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>
#include <vector>

#include "device/opencl.hpp"

namespace bccspline::detail {
namespace {

namespace fs = std::filesystem;

// "BCCTABLE" then a format number: bump the number when the layout below changes.
constexpr char magic[8] = {'B', 'C', 'C', 'T', 'A', 'B', 'L', 'E'};
constexpr std::uint32_t format = 1;

// FNV-1a, 64 bit: enough to catch truncation and bit rot; the cache guards against accidents,
// not against an adversary.
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

// FFT tables come from the OpenCL sources, which may change while the version number does not
// (a build from a working tree); the fingerprint keeps a table from older kernels out.
// Exact tables are computed on the host and get 0.
std::uint64_t source_fingerprint(TableMethod method) {
  if (method != TableMethod::fft) return 0;
  std::uint64_t h = 1469598103934665603ull;
  for (const KernelSource* s : {&kernels::common_clh, &kernels::spectrum_cl, &kernels::octant_transform_cl, &kernels::tabulate_cl})
    h = fnv1a(s->text, std::strlen(s->text), h);
  return h;
}

// The header and payload, in the machine's byte order (a file from a machine of the other
// order fails the format check and is simply recomputed).
class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  std::vector<char> bytes;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& b) : bytes(b) {}
  template <class T>
  bool get(T& v) {
    if (bytes.size() - pos < sizeof(T)) return false;
    std::memcpy(&v, bytes.data() + pos, sizeof(T));
    pos += sizeof(T);
    return true;
  }
  bool get_string(std::string& s) {
    std::uint32_t n = 0;
    if (!get(n) || bytes.size() - pos < n) return false;
    s.assign(bytes.data() + pos, n);
    pos += n;
    return true;
  }
  const std::vector<char>& bytes;
  std::size_t pos = 0;
};

void write_header(Writer& w, const Filter& filter, TableMethod method, const TableLayout& layout,
                  const std::string& version) {
  for (char c : magic) w.put(c);
  w.put(format);
  w.put_string(version);
  w.put_string(filter.name());
  w.put_string(to_string(method));
  w.put(static_cast<std::int32_t>(layout.resolution()));
  w.put(layout.half_width());
  w.put(source_fingerprint(method));
  w.put(static_cast<std::uint64_t>(layout.size()));
}

}  // namespace

fs::path table_cache_file(const fs::path& directory, const Filter& filter, TableMethod method, int resolution,
                          const std::string& version) {
  return directory / (filter.name() + "-" + to_string(method) + "-" + std::to_string(resolution) + "-" + version + ".table");
}

std::optional<KernelTable> read_cached_table(const fs::path& file, const Filter& filter, TableMethod method,
                                             const TableLayout& layout, const std::string& version) {
  // A folder (or a device) under the table's name is no table: ignored, as a corrupt file is.
  // Opening a folder succeeds; reading it throws from inside the stream buffer.
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::vector<char> bytes;
  try {
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::ios_base::failure&) {
    return std::nullopt;
  }
  if (bytes.size() < sizeof(std::uint64_t)) return std::nullopt;

  // The checksum covers everything before it; compare first, then trust the fields.
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (stored != fnv1a(bytes.data(), body)) return std::nullopt;

  Writer expected;
  write_header(expected, filter, method, layout, version);
  if (body < expected.bytes.size() || !std::equal(expected.bytes.begin(), expected.bytes.end(), bytes.begin()))
    return std::nullopt;
  const std::size_t payload = body - expected.bytes.size();
  if (payload != layout.size() * sizeof(float)) return std::nullopt;

  KernelTable table{filter, method, layout, std::vector<float>(layout.size()), 0.0};
  std::memcpy(table.values.data(), bytes.data() + expected.bytes.size(), payload);
  table.from_cache = true;
  return table;
}

bool write_cached_table(const fs::path& file, const KernelTable& table, const std::string& version) {
  Writer w;
  write_header(w, table.filter, table.method, table.layout, version);
  const char* values = reinterpret_cast<const char*>(table.values.data());
  w.bytes.insert(w.bytes.end(), values, values + table.values.size() * sizeof(float));
  w.put(fnv1a(w.bytes.data(), w.bytes.size()));

  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) return false;
  // A name no other process or thread picks, in the same folder so that rename is atomic.
  std::random_device entropy;
  fs::path temporary = file;
  temporary += ".tmp" + std::to_string(entropy()) + std::to_string(entropy());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(w.bytes.data(), static_cast<std::streamsize>(w.bytes.size()));
    out.close();
    if (!out) {
      fs::remove(temporary, ec);
      return false;
    }
  }
  fs::rename(temporary, file, ec);
  if (ec) {
    fs::remove(temporary, ec);
    return false;
  }
  return true;
}

}  // namespace bccspline::detail
