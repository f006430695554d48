#pragma once
#include "bccspline/export.hpp"
#include <array>

#include "bccspline/context.hpp"
#include "bccspline/volume.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// Resampling of CC volumes by ideal low-pass filters applied in the frequency domain, on the
// device. The input is treated as one period of a periodic signal (the discrete Fourier
// transform's view). A length clFFT cannot transform (a prime factor above 13, e.g. 181 or 217)
// is first padded to the next length it can by mirroring about the last sample, so the period
// is the padded length; lengths clFFT transforms are not padded.

// CC volume of spacing H → BCC volume of spacing h = factor·H (factor even, default 2): forward
// FFT, multiply by the indicator of the FCC Voronoi cell for BCC spacing h (the rhombic
// dodecahedron |ω_i| + |ω_j| ≤ 2π/h, closed: bins on its boundary are kept with weight 1),
// inverse FFT, keep the BCC sub-lattice points. Sub-lattice 0 is the CC samples
// factor·(i, j, k), sub-lattice 1 those at factor·(i, j, k) + factor/2; the output has
// ⌊X/factor⌋ × ⌊Y/factor⌋ × ⌊Z/factor⌋ × 2 samples (odd remainders are rounded down, so both
// sub-lattices have the same size), the input's origin and spacing factor·H.
// From 256×256×166 at factor 2: 128×128×83×2. Throws Error for a BCC input, a factor that is odd
// or below 2, a factor leaving fewer than 2 samples along an axis, or a device allocation the
// device refuses.
Volume downsample_to_bcc(Context& context, const Volume& cc, int factor = 2);

// CC volume X×Y×Z of spacing H → CC volume X'×Y'×Z' over the same extent: the spectrum is cropped
// to the cube |ω_i| ≤ π/H' (closed; where that reaches the Nyquist bin of an even length, i.e.
// the target is not coarser than the source along that axis, the bin is split evenly between
// ±π/H), and the resulting trigonometric polynomial is evaluated at the target points.
// One spacing serves all three axes: H' = r·H with r the mean of X/X', Y/Y', Z/Z', and each
// X/r, Y/r, Z/r must round to X', Y', Z' (the ratios agree to half a target sample over the
// extent), else Error. The output keeps the input's origin: sample (i, j, k) is at
// origin + H'·(i, j, k). Throws Error for a BCC input, a target size below 1, an input with fewer
// than 2 samples along an axis, sizes without one spacing, or a refused allocation.
Volume resample_cc(Context& context, const Volume& cc, std::array<int, 3> size);

}  // namespace bccspline
