#include "render/block_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bccspline::detail {

BlockRanges block_ranges(const Volume& volume, const Filter& filter, int size) {
  BlockRanges r;
  r.size = size;
  const double B = filter.half_width();
  float lo_all = std::numeric_limits<float>::infinity(), hi_all = -lo_all;
  for (int a = 0; a < 3; ++a) r.blocks[a] = (volume.dims[a] + size - 1) / size + 1;
  std::size_t n = static_cast<std::size_t>(r.blocks[0]) * r.blocks[1] * r.blocks[2];
  r.min.assign(n, 0.0f);
  r.max.assign(n, 0.0f);

  // Per axis, the sample indices that can carry weight anywhere in a block: sub-lattice s sits
  // at u = i + s/2, so |u − i − s/2| < B for u in the block gives i ∈ (b·size − B − s/2,
  // (b+1)·size + B). A slack of δ = 0.01 lattice units covers the closed supports of the
  // indicators and points just outside the block (the march assumes a block's sign up to 1e-3 of
  // a step past its exit).
  const double slack = 0.01;
  auto index_range = [&](int b, int axis) {
    int lo = static_cast<int>(std::floor(b * size - B - 0.5 - slack)) + 1;
    int hi = static_cast<int>(std::ceil((b + 1) * size + B + slack)) - 1;
    return std::array<int, 2>{std::clamp(lo, 0, volume.dims[axis] - 1), std::clamp(hi, 0, volume.dims[axis] - 1)};
  };
  for (int bz = 0; bz < r.blocks[2]; ++bz)
    for (int by = 0; by < r.blocks[1]; ++by)
      for (int bx = 0; bx < r.blocks[0]; ++bx) {
        auto X = index_range(bx, 0), Y = index_range(by, 1), Z = index_range(bz, 2);
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (int s = 0; s < volume.sublattices(); ++s)
          for (int k = Z[0]; k <= Z[1]; ++k)
            for (int j = Y[0]; j <= Y[1]; ++j) {
              const float* row = volume.samples.data() + volume.index(s, 0, j, k);
              for (int i = X[0]; i <= X[1]; ++i) {
                lo = std::min(lo, row[i]);
                hi = std::max(hi, row[i]);
              }
            }
        std::size_t b = (static_cast<std::size_t>(bz) * r.blocks[1] + by) * r.blocks[0] + bx;
        r.min[b] = lo;
        r.max[b] = hi;
        lo_all = std::min(lo_all, lo);
        hi_all = std::max(hi_all, hi);
      }
  // The tables keep the partition of unity to about 2e-3 (bcc1, box-linear;
  // docs/known-limits.md) and the FFT tables ring below zero by about 1e-6 of the peak: f̃ may leave
  // [min, max] by that fraction of the values' magnitude. 1 % of the largest magnitude is ample.
  r.margin = 0.01f * std::max(std::fabs(lo_all), std::fabs(hi_all)) + 1e-6f;
  return r;
}

}  // namespace bccspline::detail
