#include "core/cache_directory.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string>

namespace bccspline::detail {
namespace {

bool disabled(std::string value) {
  std::transform(value.begin(), value.end(), value.begin(), [](unsigned char c) { return std::tolower(c); });
  return value == "off" || value == "none" || value == "0";
}

}  // namespace

std::optional<std::filesystem::path> cache_directory() {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("BCCSPLINE_CACHE_DIR"); dir && *dir) {
    if (disabled(dir)) return std::nullopt;
    return fs::path(dir);
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "bccspline";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "bccspline";
  return std::nullopt;
}

}  // namespace bccspline::detail
