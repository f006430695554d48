#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/volume.hpp"

namespace bccspline::detail {

// The range of sample values that can reach each block of `size`³ lattice cells: block b covers
// u ∈ [b·size, (b+1)·size]³ (lattice units, u = (x − origin)/h), and f̃ there is a combination of
// the samples within the filter's half-width B of it, read through the mirror extension as in
// reconstruction (core/mirror_index.hpp). With non-negative weights summing to 1, f̃ lies in
// [min, max] of those samples; `margin` widens the range for the tables' small deviations from
// both (see block_range.cpp).
struct BlockRanges {
  int size = 4;
  std::array<int, 3> blocks{0, 0, 0};
  std::vector<float> min, max;  // per block, x fastest
  float margin = 0.0f;

  std::size_t count() const { return min.size(); }
};

BlockRanges block_ranges(const Volume& volume, const Filter& filter, int size = 4);

// The coarse level of the ray casters' empty-space skipping (cl/raycast.cl): each coarse block
// gathers `factor`³ blocks, and takes their common state where every one of them lies in the
// grid and has that same non-zero state (the same sign of f̃ − iso, or transparent), 0 (evaluate)
// otherwise. A ray crossing empty space then tests one coarse block where it would test up to
// `factor` blocks along its path.
struct CoarseBlocks {
  std::array<int, 3> blocks{0, 0, 0};
  int size = 0;  // lattice cells a side: factor times the fine blocks' size
  std::vector<std::int8_t> states;  // per coarse block, x fastest
};

CoarseBlocks coarse_blocks(const std::vector<std::int8_t>& states, const BlockRanges& ranges, int factor);

}  // namespace bccspline::detail
