#include "device/device_measurements.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "bccspline/error.hpp"
#include "bccspline/version.hpp"
#include "core/cache_directory.hpp"
#include "io/atomic_file.hpp"

namespace bccspline::detail {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader = "bccspline device measurements 1";

using Figures = std::map<std::string, double>;

// Every figure is a ratio of two speeds: one beyond these bounds (or not positive) comes from a
// damaged file, not from a measurement, and choosing by it would pin a method for good.
constexpr double kLeastPlausible = 1e-6, kMostPlausible = 1e6;

bool plausible(double value) { return value >= kLeastPlausible && value <= kMostPlausible; }

struct Store {
  std::mutex mutex;
  std::map<std::string, Figures> figures;      // by device identity
  std::set<std::string> loaded;                // identities whose file has been read
  std::map<std::string, std::string> failure;  // by identity: why its last write failed
};

Store& store() {
  static Store s;
  return s;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::optional<fs::path> file_of(const std::string& identity) {
  auto directory = cache_directory();
  if (!directory) return std::nullopt;
  char name[64];
  std::snprintf(name, sizeof name, "measurements-%016" PRIx64 ".txt", fnv1a(identity));
  return *directory / name;
}

// The figures of a file written for this identity and library version; nothing otherwise.
Figures read_file(const fs::path& file, const std::string& identity) {
  // Something else under the name (a folder) reads as no file: best effort, as a missing one.
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return {};
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return {};
  if (!std::getline(in, line) || line != "library " + version()) return {};
  if (!std::getline(in, line) || line != "device " + identity) return {};
  Figures figures;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key, rest;
    double value = 0.0;
    if (fields >> key >> value && !(fields >> rest) && plausible(value)) figures[key] = value;
  }
  return figures;
}

// Writes the file; the reason when that failed, else empty.
std::string write_file(const fs::path& file, const std::string& identity, const Figures& figures) {
  try {
    std::error_code ignored;
    fs::create_directories(file.parent_path(), ignored);
    io::AtomicFile out(file.string());
    std::fprintf(out.stream(), "%s\nlibrary %s\ndevice %s\n", kHeader, version().c_str(), identity.c_str());
    for (const auto& [key, value] : figures) std::fprintf(out.stream(), "%s %.17g\n", key.c_str(), value);
    out.commit();
    return {};
  } catch (const Error& e) {
    // Best effort (see the header): the figure stays in memory for this process, and the
    // reason is kept for a caller that asked for the recording (measurement_write_failure).
    return e.what();
  }
}

Figures& figures_of(Store& s, const std::string& identity) {
  if (s.loaded.insert(identity).second)
    if (auto file = file_of(identity)) s.figures[identity] = read_file(*file, identity);
  return s.figures[identity];
}

}  // namespace

std::string device_identity(const DeviceInfo& device) {
  // One line: the file's header holds it, and a name with a line break would forge lines.
  std::string text = device.platform + " | " + device.device + " | " + device.opencl_version + " | " + device.driver_version;
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

std::optional<double> recalled_measurement(const DeviceInfo& device, const std::string& key) {
  Store& s = store();
  std::lock_guard<std::mutex> lock(s.mutex);
  const Figures& figures = figures_of(s, device_identity(device));
  auto it = figures.find(key);
  if (it == figures.end()) return std::nullopt;
  return it->second;
}

void record_measurement(const DeviceInfo& device, const std::string& key, double value) {
  if (key.empty() || key.find_first_of(" \t\r\n") != std::string::npos)
    throw InvalidArgument("measurement key '" + key + "' is empty or holds white space");
  if (!plausible(value))
    throw InvalidArgument("measurement " + key + " = " + std::to_string(value) + " is not a plausible ratio of speeds");
  Store& s = store();
  std::lock_guard<std::mutex> lock(s.mutex);
  const std::string identity = device_identity(device);
  Figures& figures = figures_of(s, identity);
  figures[key] = value;
  if (auto file = file_of(identity)) {
    // Whatever another process recorded since this one read the file, then this process's figures.
    Figures merged = read_file(*file, identity);
    for (const auto& [k, v] : figures) merged[k] = v;
    s.failure[identity] = write_file(*file, identity, merged);
  }
}

std::string measurement_write_failure(const DeviceInfo& device) {
  Store& s = store();
  std::lock_guard<std::mutex> lock(s.mutex);
  auto it = s.failure.find(device_identity(device));
  return it == s.failure.end() ? std::string() : it->second;
}

std::string measurement_file(const DeviceInfo& device) {
  auto file = file_of(device_identity(device));
  return file ? file->string() : std::string();
}

void forget_measurements_in_memory() {
  Store& s = store();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.figures.clear();
  s.loaded.clear();
  s.failure.clear();
}

}  // namespace bccspline::detail
