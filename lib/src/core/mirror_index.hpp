#pragma once
// The boundary rule of every reconstruction and prefilter, on the host: the same function as
// cl/common.clh's mirror_index_top (docs/mathematics.md, "Beyond the faces"). Each axis is
// mirrored about the volume's outermost lattice planes, at half positions 0 and top (sample i of
// sub-lattice s sits at q = 2i + s; CC top = 2(X − 1), BCC top = 2X − 1), so the extension is
// symmetric about both and periodic with period 2·top half spacings.
#include <cstdint>

#include "bccspline/volume.hpp"

namespace bccspline::detail {

// The upper mirror plane of an axis of `length` samples, in half spacings.
inline int mirror_top(Lattice lattice, int length) { return lattice == Lattice::bcc ? 2 * length - 1 : 2 * (length - 1); }

// The sample index that index i of sub-lattice s reads, for any i.
inline int mirror_index(std::int64_t i, int s, int length, int top) {
  if (i >= 0 && i < length) return static_cast<int>(i);
  if (top <= 0) return 0;  // a CC axis of one sample
  const std::int64_t period = 2 * static_cast<std::int64_t>(top);
  std::int64_t q = (2 * i + s) % period;
  if (q < 0) q += period;
  if (q > top) q = period - q;
  return static_cast<int>(q >> 1);
}

inline int mirror_index(std::int64_t i, int s, int length, Lattice lattice) {
  return mirror_index(i, s, length, mirror_top(lattice, length));
}

// The sample index a half position q reads (the prefilters' taps are offsets in half spacings).
inline int mirror_half_position(int q, int top, int length) {
  const int s = q & 1;
  return mirror_index((static_cast<std::int64_t>(q) - s) / 2, s, length, top);
}

}  // namespace bccspline::detail
