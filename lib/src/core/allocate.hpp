#pragma once
// Host allocations of volume-sized arrays that fail with a message: how much, and for what.
// A bare std::bad_alloc says neither, and a user under a memory limit cannot tell what to change.
#include <cstddef>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "bccspline/error.hpp"

namespace bccspline::detail {

// "N MiB" (rounded up), "N KiB" below one MiB.
inline std::string mebibytes(unsigned long long bytes) {
  if (bytes < (1ull << 20)) return std::to_string((bytes + 1023) >> 10) + " KiB";
  return std::to_string((bytes + (1ull << 20) - 1) >> 20) + " MiB";
}

[[noreturn]] inline void out_of_memory(unsigned long long bytes, const std::string& what) {
  throw OutOfMemory("cannot allocate " + mebibytes(bytes) + " for " + what + ": out of memory");
}

// v.resize(n), or OutOfMemory naming n elements' bytes and `what`.
template <class T>
void resize(std::vector<T>& v, std::size_t n, const std::string& what) {
  try {
    v.resize(n);
  } catch (const std::bad_alloc&) {
    out_of_memory(static_cast<unsigned long long>(n) * sizeof(T), what);
  } catch (const std::length_error&) {
    out_of_memory(static_cast<unsigned long long>(n) * sizeof(T), what);
  }
}

}  // namespace bccspline::detail
