#pragma once
// Shared by the fuzz targets: the readers take paths, so each input is written to a file of
// this process (overwritten every run) with the extension that selects the reader.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bccspline/error.hpp"
#include "bccspline/volume_io.hpp"

namespace fuzz {

inline std::string scratch_path(const std::string& suffix) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/bccspline-fuzz-" + std::to_string(::getpid()) + suffix;
}

inline void write_bytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
}

// Whatever a reader accepts must survive write_volume and read_volume bit for bit.
inline void check_round_trip(const bccspline::Volume& v) {
  std::string path = scratch_path("-round-trip.nrrd");
  bccspline::write_volume(v, path);
  bccspline::Volume back = bccspline::read_volume(path);
  std::remove(path.c_str());
  if (back.lattice != v.lattice || back.dims != v.dims ||
      std::memcmp(&back.spacing, &v.spacing, sizeof v.spacing) != 0 ||
      std::memcmp(back.origin.data(), v.origin.data(), sizeof v.origin) != 0 ||
      back.samples.size() != v.samples.size() ||
      std::memcmp(back.samples.data(), v.samples.data(), v.samples.size() * sizeof(float)) != 0) {
    std::fprintf(stderr, "NRRD round trip changed the volume\n");
    std::abort();
  }
}

// One fuzz input: written to `path`, read back by `read` (a reader of volume_io.hpp bound to its
// arguments) and checked by check_round_trip. bccspline::Error is the expected outcome for bad
// input; anything else escapes to libFuzzer as a finding.
template <class Read>
void read_and_check(const std::string& path, const std::uint8_t* data, std::size_t size, Read&& read) {
  write_bytes(path, data, size);
  try {
    check_round_trip(read(path));
  } catch (const bccspline::Error&) {
  }
  std::remove(path.c_str());
}

}  // namespace fuzz
