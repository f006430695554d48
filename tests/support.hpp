#pragma once
#include <array>
#include <random>
#include <vector>

#include "bccspline/bccspline.hpp"

namespace bccspline::testing {

// One context per test process: programs are built once and shared by the test cases.
inline Context& context() {
  static Context c;
  return c;
}

inline std::vector<Point> random_points(std::size_t n, float lo, float hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<Point> p(n);
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

inline std::array<double, 3> to_double(const Point& p) { return {p[0], p[1], p[2]}; }

}  // namespace bccspline::testing
