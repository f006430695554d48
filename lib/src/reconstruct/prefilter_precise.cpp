// Prefilters for precise mode (precise.hpp): coefficients in double precision.
//   quasi   the FIR of quasi_taps() on the host, in double.
//   interp  mixed-precision iterative refinement: the device's single-precision solve
//           (prefilter_interpolate.cpp) gives c; the residual r = f − Σ_p c(p) φ(· − p) is taken
//           in double on the host with the precise kernel's lattice values, solved again on the
//           device and added. Each step multiplies the error by about the single-precision
//           rounding of the solve (~1e-6), so two steps reach double-precision accuracy.
// Both read samples beyond the faces through the same mirror extension as the device kernels.
#include <algorithm>
#include <cmath>

#include "bccspline/error.hpp"
#include "filter/lattice_check.hpp"
#include "bccspline/prefilter.hpp"
#include "reconstruct/prefilter_detail.hpp"

namespace bccspline {
namespace {

// The sample index a half position q reads (cl/prefilter.cl, folded_index).
int folded(int q, int top, int length) {
  if (q < 0) q = -q;
  if (q > top) q = 2 * top - q;
  return std::clamp(q >> 1, 0, length - 1);
}

// out(p) = Σ_t w_t v(p + o_t) over the mirror-extended volume, in double.
std::vector<double> apply_taps(const PreciseVolume& v, const std::vector<LatticeTap>& taps) {
  std::vector<std::array<int, 3>> offsets;
  for (const LatticeTap& t : taps)
    offsets.push_back({static_cast<int>(std::lround(2 * t.offset[0])), static_cast<int>(std::lround(2 * t.offset[1])),
                       static_cast<int>(std::lround(2 * t.offset[2]))});
  const auto& d = v.dims;
  const std::size_t sub = static_cast<std::size_t>(d[0]) * d[1] * d[2];
  std::array<int, 3> top{detail::mirror_top(v.lattice, d[0]), detail::mirror_top(v.lattice, d[1]),
                         detail::mirror_top(v.lattice, d[2])};
  std::vector<double> out(v.samples.size());
  for (int s = 0; s < v.sublattices(); ++s)
    for (int k = 0; k < d[2]; ++k)
      for (int j = 0; j < d[1]; ++j)
        for (int i = 0; i < d[0]; ++i) {
          double sum = 0.0;
          for (std::size_t t = 0; t < taps.size(); ++t) {
            int qx = 2 * i + s + offsets[t][0], qy = 2 * j + s + offsets[t][1], qz = 2 * k + s + offsets[t][2];
            int target = qx & 1;
            std::size_t at = target * sub + (static_cast<std::size_t>(folded(qz, top[2], d[2])) * d[1] +
                                             folded(qy, top[1], d[1])) * d[0] + folded(qx, top[0], d[0]);
            sum += taps[t].weight * v.samples[at];
          }
          out[s * sub + (static_cast<std::size_t>(k) * d[1] + j) * d[0] + i] = sum;
        }
  return out;
}

Volume to_float(const PreciseVolume& v, const std::vector<double>& values) {
  Volume f;
  f.lattice = v.lattice;
  f.dims = v.dims;
  f.spacing = v.spacing;
  f.origin = v.origin;
  f.samples.assign(values.begin(), values.end());
  return f;
}

}  // namespace

PreciseVolume prefilter(Context& context, const PreciseVolume& samples, const PreciseKernel& kernel, Prefilter prefilter) {
  const Filter& filter = kernel.filter();
  detail::require_lattice(filter, samples.lattice, "prefilter: ");
  for (int n : samples.dims)
    if (n < 2) throw InvalidArgument("prefilter: the mirror extension needs at least 2 samples along each axis");
  PreciseVolume out = samples;
  if (prefilter == Prefilter::none) return out;
  if (prefilter == Prefilter::quasi) {
    out.samples = apply_taps(samples, quasi_taps(filter));
    return out;
  }
  std::vector<LatticeTap> values;
  for (const auto& p : detail::lattice_points_in_support(filter)) {
    double v = filter.piecewise_constant() ? (p == std::array<double, 3>{0.0, 0.0, 0.0} ? 1.0 : 0.0) : kernel.value(p);
    if (v != 0.0) values.push_back({p, v});
  }
  DtftRange range = lattice_dtft_range(values, filter.lattice());
  if (range.min <= kMinimumLatticeDtft)
    throw InvalidArgument("interpolation with " + filter.name() + " is refused: the DTFT of its lattice samples has a zero");
  Volume c = detail::interpolate(context, to_float(samples, samples.samples), filter, values);
  out.samples.assign(c.samples.begin(), c.samples.end());
  for (int step = 0; step < 2; ++step) {
    std::vector<double> fitted = apply_taps(out, values);
    std::vector<double> residual(fitted.size());
    for (std::size_t n = 0; n < fitted.size(); ++n) residual[n] = samples.samples[n] - fitted[n];
    Volume correction = detail::interpolate(context, to_float(samples, residual), filter, values);
    for (std::size_t n = 0; n < fitted.size(); ++n) out.samples[n] += correction.samples[n];
  }
  return out;
}

}  // namespace bccspline
