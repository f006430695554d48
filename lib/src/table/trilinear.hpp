#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "bccspline/table_layout.hpp"

namespace bccspline::detail {

// Host trilinear lookup in a wedge table (the same cell logic as table_lookup in
// cl/common.clh, in double arithmetic); zero outside the table's box.
template <class T>
double trilinear_lookup(const TableLayout& layout, const std::vector<T>& values,
                        const std::array<double, 3>& y) {
  double inv = 1.0 / layout.spacing();
  double a[3] = {std::abs(y[0]) * inv, std::abs(y[1]) * inv, std::abs(y[2]) * inv};
  std::sort(a, a + 3, [](double p, double q) { return p > q; });
  if (a[0] >= layout.resolution() / 2) return 0.0;
  long i = static_cast<long>(a[0]), j = static_cast<long>(a[1]), k = static_cast<long>(a[2]);
  double fx = a[0] - i, fy = a[1] - j, fz = a[2] - k;
  auto v = [&](long di, long dj, long dk) {
    return static_cast<double>(values[TableLayout::index(i + di, j + dj, k + dk)]);
  };
  auto lerp = [](double p, double q, double t) { return p + (q - p) * t; };
  double v00 = lerp(v(0, 0, 0), v(0, 0, 1), fz), v01 = lerp(v(0, 1, 0), v(0, 1, 1), fz);
  double v10 = lerp(v(1, 0, 0), v(1, 0, 1), fz), v11 = lerp(v(1, 1, 0), v(1, 1, 1), fz);
  return lerp(lerp(v00, v01, fy), lerp(v10, v11, fy), fx);
}

}  // namespace bccspline::detail
