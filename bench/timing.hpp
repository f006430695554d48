#pragma once
#include <algorithm>
#include <chrono>
#include <vector>

namespace bccspline::bench {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median wall time of `repeats` calls of fn (after one untimed call when warm_up is set, so
// that first-touch page faults and lazy compilation stay out of the figure).
template <class Fn>
double median_seconds(int repeats, Fn&& fn, bool warm_up = true) {
  if (warm_up) fn();
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    auto start = std::chrono::steady_clock::now();
    fn();
    t.push_back(seconds_since(start));
  }
  return median(t);
}

}  // namespace bccspline::bench
