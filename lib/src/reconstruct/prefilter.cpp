// prefilter(): checks, and the choice between the quasi-interpolation FIR
// (prefilter_quasi.cpp) and generalized interpolation in the frequency domain
// (prefilter_interpolate.cpp).
#include "bccspline/prefilter.hpp"

#include <cstdio>

#include "bccspline/error.hpp"
#include "filter/lattice_check.hpp"
#include "reconstruct/prefilter_detail.hpp"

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
           const std::vector<LatticeTap>* lattice_values) {
  check_volume(samples, filter);
  switch (prefilter) {
    case Prefilter::none: return samples;
    case Prefilter::quasi: return detail::quasi_interpolate(context, samples, filter);
    case Prefilter::interpolate:
      check_invertible(filter, *lattice_values);
      return detail::interpolate(context, samples, filter, *lattice_values);
  }
  throw InvalidArgument("internal: unknown prefilter");
}

}  // namespace

Volume prefilter(Context& context, const Volume& samples, const KernelTable& table, Prefilter prefilter) {
  std::vector<LatticeTap> values;
  if (prefilter == Prefilter::interpolate) values = lattice_samples(table);
  return run(context, samples, table.filter, prefilter, &values);
}

Volume prefilter(Context& context, const Volume& samples, const Filter& filter, Prefilter prefilter) {
  std::vector<LatticeTap> values;
  if (prefilter == Prefilter::interpolate) {
    // The exact forms give the lattice values directly; the others come from their table.
    if (filter.has_exact_spatial_form() || filter.piecewise_constant())
      values = detail::exact_lattice_samples(filter);
    else
      values = lattice_samples(tabulate(context, filter));
  }
  return run(context, samples, filter, prefilter, &values);
}

}  // namespace bccspline
