#include "render/block_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/mirror_index.hpp"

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

  // Per axis and sub-lattice, the sample indices that can carry weight anywhere in a block:
  // sub-lattice s sits at u = i + s/2, so |u − i − s/2| < B for u in the block gives
  // i ∈ (b·size − B − s/2, (b+1)·size + B). A slack of δ = 0.01 lattice units covers the closed
  // supports of the indicators and points just outside the block (the march assumes a block's
  // sign up to 1e-3 of a step past its exit). Indices beyond the faces are read through the
  // mirror extension; the hull of the indices they read bounds the samples (a block beyond a
  // face reads samples further inside than the face's own).
  const double slack = 0.01;
  using Span = std::array<int, 2>;
  std::array<std::array<std::vector<Span>, 2>, 3> spans;  // [axis][sub-lattice][block]
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < volume.sublattices(); ++s) {
      const int length = volume.dims[a];
      for (int b = 0; b < r.blocks[a]; ++b) {
        const int lo = static_cast<int>(std::floor(b * size - B - 0.5 * s - slack)) + 1;
        const int hi = static_cast<int>(std::ceil((b + 1) * size + B - 0.5 * s + slack)) - 1;
        Span m{length - 1, 0};
        for (int i = lo; i <= hi; ++i) {
          const int k = mirror_index(i, s, length, volume.lattice);
          m[0] = std::min(m[0], k);
          m[1] = std::max(m[1], k);
        }
        spans[a][s].push_back(m);
      }
    }
  for (int bz = 0; bz < r.blocks[2]; ++bz)
    for (int by = 0; by < r.blocks[1]; ++by)
      for (int bx = 0; bx < r.blocks[0]; ++bx) {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (int s = 0; s < volume.sublattices(); ++s) {
          const Span X = spans[0][s][bx], Y = spans[1][s][by], Z = spans[2][s][bz];
          for (int k = Z[0]; k <= Z[1]; ++k)
            for (int j = Y[0]; j <= Y[1]; ++j) {
              const float* row = volume.samples.data() + volume.index(s, 0, j, k);
              for (int i = X[0]; i <= X[1]; ++i) {
                lo = std::min(lo, row[i]);
                hi = std::max(hi, row[i]);
              }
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

CoarseBlocks coarse_blocks(const std::vector<std::int8_t>& states, const BlockRanges& ranges, int factor) {
  CoarseBlocks c;
  c.size = factor * ranges.size;
  for (int a = 0; a < 3; ++a) c.blocks[a] = (ranges.blocks[a] + factor - 1) / factor;
  c.states.assign(static_cast<std::size_t>(c.blocks[0]) * c.blocks[1] * c.blocks[2], 0);
  auto fine = [&](int x, int y, int z) {
    return states[(static_cast<std::size_t>(z) * ranges.blocks[1] + y) * ranges.blocks[0] + x];
  };
  for (int cz = 0; cz < c.blocks[2]; ++cz)
    for (int cy = 0; cy < c.blocks[1]; ++cy)
      for (int cx = 0; cx < c.blocks[0]; ++cx) {
        // A coarse block reaching past the fine grid keeps 0: the fine test there says evaluate.
        const bool whole = (cx + 1) * factor <= ranges.blocks[0] && (cy + 1) * factor <= ranges.blocks[1] &&
                           (cz + 1) * factor <= ranges.blocks[2];
        std::int8_t state = whole ? fine(cx * factor, cy * factor, cz * factor) : 0;
        for (int z = 0; z < factor && state != 0; ++z)
          for (int y = 0; y < factor && state != 0; ++y)
            for (int x = 0; x < factor && state != 0; ++x)
              if (fine(cx * factor + x, cy * factor + y, cz * factor + z) != state) state = 0;
        c.states[(static_cast<std::size_t>(cz) * c.blocks[1] + cy) * c.blocks[0] + cx] = state;
      }
  return c;
}

}  // namespace bccspline::detail
