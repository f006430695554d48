#pragma once
#include <array>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/volume.hpp"

namespace bccspline::detail {

// The range of sample values that can reach each block of `size`³ lattice cells: block b covers
// u ∈ [b·size, (b+1)·size]³ (lattice units, u = (x − origin)/h), and f̃ there is a combination of
// the samples within the filter's half-width B of it (clamped to the edge as in reconstruction).
// With non-negative weights summing to 1, f̃ lies in [min, max] of those samples; `margin`
// widens the range for the tables' small deviations from both (see block_range.cpp).
struct BlockRanges {
  int size = 4;
  std::array<int, 3> blocks{0, 0, 0};
  std::vector<float> min, max;  // per block, x fastest
  float margin = 0.0f;

  std::size_t count() const { return min.size(); }
};

BlockRanges block_ranges(const Volume& volume, const Filter& filter, int size = 4);

}  // namespace bccspline::detail
