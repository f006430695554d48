#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <vector>

#include "bccspline/derivative_layout.hpp"
#include "bccspline/filter.hpp"
#include "bccspline/table.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

// A tabulated partial derivative ∂φ/∂y₀ of a reconstruction filter (single precision, the
// layout of DerivativeLayout). By the filters' symmetry the one table serves all three axes.
//   fft    iω₀·φ̂(ω) sampled on the device, inverse 3D FFT (clFFT), real part
//   exact  the exact derivative of the spatial form (Filter::exact_gradient), for a filter with
//          one (Filter::has_exact_spatial_form)
// The piecewise-constant filters (bcc0, cc0) have no derivative table: their derivative is
// zero almost everywhere.
struct DerivativeTable {
  Filter filter;
  TableMethod method;  // never automatic
  DerivativeLayout layout;
  std::vector<float> values;
  double seconds = 0.0;  // wall time of the tabulation (programs already built)

  std::size_t bytes() const { return values.size() * sizeof(float); }
  // ∂φ/∂y₀ at y by trilinear interpolation (double arithmetic); zero outside the box.
  double lookup(const std::array<double, 3>& y) const;
  // ∇φ(y): the table at y and at its two permutations.
  std::array<double, 3> gradient(const std::array<double, 3>& y) const;
};

// The method tabulate_derivative uses: automatic is exact where the filter has an exact
// derivative, fft otherwise. Throws Error for a piecewise-constant filter, for exact without an
// exact form, and for a bad resolution.
TableMethod resolve_derivative_method(const Filter& filter, const TableOptions& options);

// Tabulates ∂φ/∂y₀ on the same grid as tabulate() (options.resolution), on the context's device
// for the FFT path and on the host (all cores) for the exact one. Not cached on disk.
DerivativeTable tabulate_derivative(Context& context, const Filter& filter, const TableOptions& options = {});

}  // namespace bccspline
