#pragma once
#include <array>
#include <vector>

#include "bccspline/prefilter.hpp"

namespace bccspline::detail {

// The lattice points (units of h) where φ may be non-zero: the interior of the support, or the
// closed support of the piecewise-constant filters (as the reconstruction visits them).
std::vector<std::array<double, 3>> lattice_points_in_support(const Filter& filter);
// φ at those points from the filter's exact spatial form (has_exact_spatial_form() or
// piecewise_constant() filters only); zero values left out.
std::vector<LatticeTap> exact_lattice_samples(const Filter& filter);

// Lattice spacings over which the interpolation prefilter's impulse response (the inverse of
// the lattice samples' convolution) falls below 1e-7 of its peak.
int interpolation_decay_length(const Filter& filter);

// The upper mirror plane of an axis of `length` samples, in half spacings (cl/prefilter.cl):
// CC 2(X − 1), the last sample; BCC 2X − 1, sub-lattice 1's last sample.
inline int mirror_top(Lattice lattice, int length) { return lattice == Lattice::bcc ? 2 * length - 1 : 2 * (length - 1); }

// The two device paths of prefilter(); the volume is validated and matches the filter's lattice.
Volume quasi_interpolate(Context& context, const Volume& samples, const Filter& filter);
Volume interpolate(Context& context, const Volume& samples, const Filter& filter,
                   const std::vector<LatticeTap>& lattice_samples);

}  // namespace bccspline::detail
