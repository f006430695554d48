#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "bccspline/table.hpp"

// The on-disk cache of kernel tables, so that a second process does not tabulate again.
//
// Where: detail::cache_directory() (core/cache_directory.hpp), off when that is disabled.
//
// One file per (filter, method, resolution, library version), named after them. Each file
// repeats its key in a header, together with a fingerprint of the OpenCL sources that produce
// FFT tables, and ends with a checksum; a file that is short, corrupt or whose key, version or
// fingerprint does not match is ignored (and overwritten by the fresh table). Files are written
// to a temporary name in the same folder and renamed, so a reader never sees half a file, and
// processes racing on the same table each write a whole one.
//
// The cache is best effort: a folder that cannot be created or written only costs the
// tabulation, never an error.
namespace bccspline::detail {

// The file that holds (filter, method, resolution) for library version `version`.
std::filesystem::path table_cache_file(const std::filesystem::path& directory, const Filter& filter,
                                       TableMethod method, int resolution, const std::string& version);

// Reads a table written by write_cached_table; nothing if the file is missing, corrupt, or
// holds anything but exactly this key for this version and kernel-source fingerprint.
std::optional<KernelTable> read_cached_table(const std::filesystem::path& file, const Filter& filter,
                                             TableMethod method, const TableLayout& layout,
                                             const std::string& version);

// Writes the table atomically (temporary file + rename); false when that failed.
bool write_cached_table(const std::filesystem::path& file, const KernelTable& table, const std::string& version);

}  // namespace bccspline::detail
