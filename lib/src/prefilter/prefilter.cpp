// prefilter(): checks, and the choice between the quasi-interpolation FIR
// (prefilter_quasi.cpp) and generalized interpolation in the frequency domain
// (prefilter_interpolate.cpp), beyond the faces mirrored or extrapolated
// (boundary_extrapolate.cpp).
#include "bccspline/prefilter.hpp"

#include <cstdio>

#include "bccspline/error.hpp"
#include "bccspline/reconstruct.hpp"
#include "filter/lattice_check.hpp"
#include "prefilter/prefilter_detail.hpp"

namespace bccspline {
namespace {

void check_volume(const Volume& samples, const Filter& filter) {
  samples.validate();
  detail::require_lattice(filter, samples.lattice, "prefilter: ");
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
    if (samples.dims[a] < 2)
      throw InvalidArgument(std::string("prefilter: the mirror extension needs at least 2 samples along each axis; the volume has ") +
                  std::to_string(samples.dims[a]) + " along " + axes[a]);
}

// Refuses an interpolation whose DTFT comes near zero: the division would amplify rounding
// (or be undefined) at those frequencies.
void check_invertible(const Filter& filter, const std::vector<LatticeTap>& samples) {
  DtftRange range = lattice_dtft_range(samples, filter.lattice());
  if (range.min <= kMinimumLatticeDtft) {
    char text[200];
    std::snprintf(text, sizeof text, "%.3g", range.min);
    throw InvalidArgument("interpolation with " + filter.name() + " is refused: the DTFT of its lattice samples has a zero (its minimum is " +
                text + "), so the interpolation problem has no stable solution; use --prefilter quasi or none");
  }
}

Volume run(Context& context, const Volume& samples, const Filter& filter, Prefilter prefilter,
           const std::vector<LatticeTap>* lattice_values, Boundary boundary) {
  check_volume(samples, filter);
  if (prefilter == Prefilter::interpolate) check_invertible(filter, *lattice_values);
  if (boundary == Boundary::extrapolate) {
    return detail::single_precision(
        detail::extrapolated_coefficients(context, PreciseVolume::from(samples), filter, prefilter, *lattice_values));
  }
  switch (prefilter) {
    case Prefilter::none: return samples;
    case Prefilter::quasi: return detail::quasi_interpolate(context, samples, filter);
    case Prefilter::interpolate: return detail::interpolate(context, samples, filter, *lattice_values);
  }
  throw InvalidArgument("internal: unknown prefilter");
}

}  // namespace

Volume prefilter(Context& context, const Volume& samples, const KernelTable& table, Prefilter prefilter,
                 Boundary boundary) {
  std::vector<LatticeTap> values;
  if (prefilter == Prefilter::interpolate) values = lattice_samples(table);
  return run(context, samples, table.filter, prefilter, &values, boundary);
}

Volume prefilter(Context& context, const Volume& samples, const Filter& filter, Prefilter prefilter, Boundary boundary) {
  std::vector<LatticeTap> values;
  if (prefilter == Prefilter::interpolate) {
    // The closed forms give the lattice values in double; the piecewise polynomials of the exact
    // method (box-cubic, bcc2) on the device, in float as the reconstruction evaluates them; the
    // others come from their table.
    if (filter.has_exact_spatial_form() || filter.piecewise_constant()) {
      values = detail::exact_lattice_samples(filter);
    } else if (filter.has_exact_method()) {
      std::vector<Point> points;
      for (const auto& p : detail::lattice_points_in_support(filter))
        points.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
      const std::vector<float> phi = evaluate_kernel(context, filter, points, KernelMethod::exact);
      for (std::size_t i = 0; i < points.size(); ++i)
        if (phi[i] != 0.0f) values.push_back({{points[i][0], points[i][1], points[i][2]}, phi[i]});
    } else {
      values = lattice_samples(tabulate(context, filter));
    }
  }
  return run(context, samples, filter, prefilter, &values, boundary);
}

Volume prefilter(Context& context, const Volume& samples, const KernelTable& table, Prefilter prefilter) {
  return bccspline::prefilter(context, samples, table, prefilter, Boundary::mirror);
}

Volume prefilter(Context& context, const Volume& samples, const Filter& filter, Prefilter prefilter) {
  return bccspline::prefilter(context, samples, filter, prefilter, Boundary::mirror);
}

}  // namespace bccspline
