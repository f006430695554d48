// Prefilters for precise mode (precise.hpp): coefficients in double precision.
//   quasi   the FIR of quasi_taps() on the host, in double.
//   interp  mixed-precision iterative refinement: the device's single-precision solve
//           (prefilter_interpolate.cpp) gives c; the residual r = f − Σ_p c(p) φ(· − p) is taken
//           in double on the host with the precise kernel's lattice values, solved again on the
//           device and added. Each step multiplies the error by about the single-precision
//           rounding of the solve (~1e-6), so two steps reach double-precision accuracy.
// Both read samples beyond the faces through the same mirror extension as the device kernels,
// or extrapolate them (Boundary::extrapolate, boundary_extrapolate.cpp).
#include <algorithm>
#include <cmath>

#include "bccspline/error.hpp"
#include "filter/lattice_check.hpp"
#include "bccspline/prefilter.hpp"
#include "prefilter/lattice_convolution.hpp"
#include "prefilter/prefilter_detail.hpp"

namespace bccspline {
namespace {

std::vector<double> apply_taps(const PreciseVolume& v, const std::vector<LatticeTap>& taps) {
  return detail::convolve_lattice(v.lattice, v.dims, v.samples, taps);
}

// Every lattice point where the kernel that reconstructs is non-zero: a tabulated precise
// kernel (bcc3 and the others without a closed form) reaches a little past the support, and
// leaving those values out would leave their share (about 1e-8) in f̃ − f at the samples.
std::vector<LatticeTap> precise_lattice_values(const PreciseKernel& kernel, int sublattices) {
  std::vector<LatticeTap> values;
  if (kernel.filter().piecewise_constant()) {
    values.push_back({{0.0, 0.0, 0.0}, 1.0});
    return values;
  }
  const int n = static_cast<int>(std::ceil(kernel.reach()));
  for (int s = 0; s < sublattices; ++s)
    for (int k = -n; k <= n; ++k)
      for (int j = -n; j <= n; ++j)
        for (int i = -n; i <= n; ++i) {
          const std::array<double, 3> p{i + 0.5 * s, j + 0.5 * s, k + 0.5 * s};
          const double v = kernel.value(p);
          if (v != 0.0) values.push_back({p, v});
        }
  return values;
}

}  // namespace

PreciseVolume prefilter(Context& context, const PreciseVolume& samples, const PreciseKernel& kernel, Prefilter prefilter,
                        Boundary boundary) {
  const Filter& filter = kernel.filter();
  detail::require_lattice(filter, samples.lattice, "prefilter: ");
  for (int n : samples.dims)
    if (n < 2) throw InvalidArgument("prefilter: the mirror extension needs at least 2 samples along each axis");
  if (prefilter == Prefilter::none && boundary == Boundary::mirror) return samples;
  if (prefilter == Prefilter::quasi && boundary == Boundary::mirror) {
    PreciseVolume out = samples;
    out.samples = apply_taps(samples, quasi_taps(filter));
    return out;
  }
  std::vector<LatticeTap> values;
  if (prefilter == Prefilter::interpolate) {
    values = precise_lattice_values(kernel, samples.sublattices());
    DtftRange range = lattice_dtft_range(values, filter.lattice());
    if (range.min <= kMinimumLatticeDtft)
      throw InvalidArgument("interpolation with " + filter.name() + " is refused: the DTFT of its lattice samples has a zero");
  }
  if (boundary == Boundary::extrapolate) return detail::extrapolated_coefficients(context, samples, filter, prefilter, values);
  PreciseVolume out = samples;
  Volume c = detail::interpolate(context, detail::single_precision(samples), filter, values);
  out.samples.assign(c.samples.begin(), c.samples.end());
  for (int step = 0; step < 2; ++step) {
    std::vector<double> fitted = apply_taps(out, values);
    std::vector<double> residual(fitted.size());
    for (std::size_t n = 0; n < fitted.size(); ++n) residual[n] = samples.samples[n] - fitted[n];
    Volume correction = detail::interpolate(context, detail::single_precision(samples, residual), filter, values);
    for (std::size_t n = 0; n < fitted.size(); ++n) out.samples[n] += correction.samples[n];
  }
  return out;
}

PreciseVolume prefilter(Context& context, const PreciseVolume& samples, const PreciseKernel& kernel, Prefilter prefilter) {
  return bccspline::prefilter(context, samples, kernel, prefilter, Boundary::mirror);
}

}  // namespace bccspline
