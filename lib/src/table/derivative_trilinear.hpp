#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "bccspline/derivative_layout.hpp"

namespace bccspline::detail {

// Host trilinear lookup of ∂φ/∂y₀ in a derivative table (the cell logic of derivative_lookup in
// cl/common.clh, in double arithmetic); zero outside the table's box.
template <class T>
double derivative_trilinear(const DerivativeLayout& layout, const std::vector<T>& values,
                            const std::array<double, 3>& y) {
  const double inv = 1.0 / layout.spacing();
  const double x0 = std::abs(y[0]) * inv;
  const double x1 = std::max(std::abs(y[1]), std::abs(y[2])) * inv;
  const double x2 = std::min(std::abs(y[1]), std::abs(y[2])) * inv;
  const int half = layout.resolution() / 2;
  if (x0 >= half + 1 || x1 >= half + 1) return 0.0;  // the table ends one node beyond the box
  long i = static_cast<long>(x0), j = static_cast<long>(x1), k = static_cast<long>(x2);
  double fx = x0 - i, fy = x1 - j, fz = x2 - k;
  auto v = [&](long di, long dj, long dk) {
    return static_cast<double>(values[layout.index(i + di, j + dj, k + dk)]);
  };
  auto lerp = [](double p, double q, double t) { return p + (q - p) * t; };
  double v00 = lerp(v(0, 0, 0), v(0, 0, 1), fz), v01 = lerp(v(0, 1, 0), v(0, 1, 1), fz);
  double v10 = lerp(v(1, 0, 0), v(1, 0, 1), fz), v11 = lerp(v(1, 1, 0), v(1, 1, 1), fz);
  double r = lerp(lerp(v00, v01, fy), lerp(v10, v11, fy), fx);
  return y[0] < 0 ? -r : r;
}

}  // namespace bccspline::detail
