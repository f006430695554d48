#pragma once
#include <filesystem>
#include <optional>

// The library's cache folder, shared by the kernel tables (table/table_cache.hpp) and the
// measurements each device's method choice rests on (device/device_measurements.hpp):
// $BCCSPLINE_CACHE_DIR, else $XDG_CACHE_HOME/bccspline, else $HOME/.cache/bccspline.
// BCCSPLINE_CACHE_DIR=off (also "none" or "0") disables it.
namespace bccspline::detail {

// The folder from the environment, or nothing when the cache is disabled.
std::optional<std::filesystem::path> cache_directory();

}  // namespace bccspline::detail
