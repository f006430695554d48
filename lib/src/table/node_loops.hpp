#pragma once
#include <algorithm>
#include <cstddef>

#include "bccspline/derivative_layout.hpp"
#include "bccspline/table_layout.hpp"
#include "core/parallel_for.hpp"

namespace bccspline::detail {

// Calls fn(i, j, k, index) for every stored node of a value table's wedge i ≥ j ≥ k (row i
// holds about i²/2 nodes), rows shared over all cores.
template <class Fn>
void for_each_wedge_node(const TableLayout& layout, Fn fn) {
  parallel_for(layout.octant_nodes(), [&](int i) {
    for (int j = 0; j <= i + 1; ++j)
      for (int k = 0; k <= j + 1; ++k) fn(i, j, k, TableLayout::index(i, j, k));
  });
}

// Calls fn(i, j, k, index) for every node of a derivative table inside the box (i, j, k ≤ R/2);
// the rest (padding and the nodes one beyond the box) lie outside the support and stay 0.
template <class Fn>
void for_each_derivative_node(const DerivativeLayout& layout, Fn fn) {
  const int half = layout.resolution() / 2;
  parallel_for(half + 1, [&](int i) {
    for (int j = 0; j <= half; ++j)
      for (int k = 0; k <= std::min(j + 1, half); ++k) fn(i, j, k, layout.index(i, j, k));
  });
}

}  // namespace bccspline::detail
