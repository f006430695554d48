#pragma once
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/table_layout.hpp"

namespace bccspline::detail {

// Sets every wedge node outside the filter's open support to 0 (padding nodes included).
// An FFT table rings there; an exact table is 0 there already. With these nodes at 0 the
// trilinear interpolant vanishes outside the band that reconstruction visits (in_table_support
// in cl/common.clh), so the neighbour sum is the whole lattice sum.
template <class T>
void zero_outside_support(const Filter& filter, const TableLayout& layout, std::vector<T>& values) {
  const long long rows = layout.octant_nodes(), per_unit = layout.nodes_per_unit();
  for (long long i = 0; i < rows; ++i)
    for (long long j = 0; j <= i + 1; ++j)
      for (long long k = 0; k <= j + 1; ++k)
        if (!filter.node_in_support({i, j, k}, per_unit)) values[TableLayout::index(i, j, k)] = T(0);
}

}  // namespace bccspline::detail
