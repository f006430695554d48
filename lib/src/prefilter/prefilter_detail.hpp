#pragma once
#include <array>
#include <vector>

#include "bccspline/precise.hpp"
#include "bccspline/prefilter.hpp"
#include "core/mirror_index.hpp"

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


// The two device paths of prefilter(); the volume is validated and matches the filter's lattice.
Volume quasi_interpolate(Context& context, const Volume& samples, const Filter& filter);
Volume interpolate(Context& context, const Volume& samples, const Filter& filter,
                   const std::vector<LatticeTap>& lattice_samples);

// `values` (a double volume's samples, or others of its layout) rounded to float, with the
// volume's lattice, dims, spacing and origin.
Volume single_precision(const PreciseVolume& layout, const std::vector<double>& values);
inline Volume single_precision(const PreciseVolume& volume) { return single_precision(volume, volume.samples); }

// Boundary::extrapolate (boundary_extrapolate.cpp): the samples continued by extrapolation over
// kernel_reach + prefilter_margin spacings, prefiltered in double (the interpolation by float
// solves refined against the double residual with `lattice_values`; unused otherwise), and the
// coefficients of the band of kernel_reach spacings around the volume.
PreciseVolume extrapolated_coefficients(Context& context, const PreciseVolume& samples, const Filter& filter,
                                        Prefilter kind, const std::vector<LatticeTap>& lattice_values);

}  // namespace bccspline::detail
