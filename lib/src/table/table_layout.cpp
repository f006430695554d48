#include "bccspline/table_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "bccspline/error.hpp"

namespace bccspline {

TableLayout::TableLayout(int resolution, double support_half_width) : resolution_(resolution) {
  if (resolution < 16 || resolution > 512 || resolution % 2 != 0)
    throw InvalidArgument("table resolution " + std::to_string(resolution) +
                " is out of range (expected an even number from 16 to 512)");
  if (!(support_half_width > 0.0) || support_half_width * 4.0 > resolution)
    throw InvalidArgument("table resolution " + std::to_string(resolution) + " is too small for a support of half-width " +
                std::to_string(support_half_width));
  // Δ = 1/(2q): the largest spacing that puts the lattice on the nodes and still covers [−B, B].
  int q = static_cast<int>(std::floor(resolution / (4.0 * support_half_width) + 1e-9));
  half_width_ = resolution / (4.0 * q);
  nodes_per_unit_ = 2LL * q;
}

std::size_t TableLayout::symmetric_index(std::int64_t i, std::int64_t j, std::int64_t k) const {
  std::int64_t a[3] = {std::llabs(i), std::llabs(j), std::llabs(k)};
  std::sort(a, a + 3, [](std::int64_t x, std::int64_t y) { return x > y; });
  return index(a[0], a[1], a[2]);
}

}  // namespace bccspline
