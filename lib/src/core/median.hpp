#pragma once
// The median of timings (the upper middle one for an even count), as the method measurements
// take it: a pass disturbed by the machine's load moves it less than a mean.
#include <algorithm>
#include <vector>

namespace bccspline::detail {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace bccspline::detail
