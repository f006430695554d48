#pragma once
#include <cstdio>
#include <string>

namespace bccspline::detail {

// A number for an error message: %g, so that 1e308 reads as 1e+308 and not as 309 digits.
inline std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace bccspline::detail
