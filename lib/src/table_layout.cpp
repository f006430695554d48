#include "bccspline/table_layout.hpp"

#include <algorithm>
#include <cstdlib>

#include "bccspline/error.hpp"

namespace bccspline {

TableLayout::TableLayout(int resolution, double half_width)
    : resolution_(resolution), half_width_(half_width) {
  if (resolution < 16 || resolution > 512 || resolution % 2 != 0)
    throw Error("table resolution " + std::to_string(resolution) +
                " is out of range (expected an even number from 16 to 512)");
  if (!(half_width > 0.0)) throw Error("table half-width must be positive");
}

std::size_t TableLayout::symmetric_index(std::int64_t i, std::int64_t j, std::int64_t k) const {
  std::int64_t a[3] = {std::llabs(i), std::llabs(j), std::llabs(k)};
  std::sort(a, a + 3, [](std::int64_t x, std::int64_t y) { return x > y; });
  return index(a[0], a[1], a[2]);
}

}  // namespace bccspline
