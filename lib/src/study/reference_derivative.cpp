#include <algorithm>
#include <cmath>
#include <complex>

#include "bccspline/derivative_table.hpp"
#include "bccspline/error.hpp"
#include "bccspline/study/reference.hpp"
#include "table/derivative_trilinear.hpp"
#include "core/parallel_for.hpp"
#include "table/node_loops.hpp"

namespace bccspline::reference {
namespace {

// Where ∂φ jumps at a node, what the node must hold is fixed by the lattice sum: with every
// node value taken by one linear functional L of φ that is invariant under the table's
// symmetries and equals ∂/∂y₀ on smooth functions, Σ_p f(p) L[φ(· − p)](m) = L[f̃](m), which is
// exact wherever f̃ is smooth (a linear signal's gradient comes out exact). The symmetric
// quotient (φ(y + s e₀) − φ(y − s e₀))/2s is such an L; cc<n>'s exact B-spline derivative
// (mean of the one-sided values at knots) is its limit, and bcc1's exact_gradient is it. For
// box-linear, piecewise linear, the quotient with a tiny step is exact away from the kinks;
// exact_gradient's pointwise rule would not be consistent where several pieces meet.
DerivativeTable tabulate_exact(const Filter& filter, const DerivativeLayout& layout) {
  DerivativeTable table{filter, TableMethod::exact, layout, std::vector<double>(layout.size(), 0.0)};
  const double delta = layout.spacing();
  const bool piecewise_linear = filter.family() == Filter::Family::box_spline;
  const double s = 1e-6;
  detail::for_each_derivative_node(layout, [&](int i, int j, int k, std::size_t index) {
    const std::array<double, 3> y{i * delta, j * delta, k * delta};
    table.values[index] = piecewise_linear
                              ? (filter.exact_value({y[0] + s, y[1], y[2]}) - filter.exact_value({y[0] - s, y[1], y[2]})) / (2 * s)
                              : filter.exact_gradient(y)[0];
  });
  return table;
}

// As reference::tabulate's FFT path, with iω_x·φ̂ (odd in ω_x, zero on the Nyquist plane, so the
// inverse transform is real: see filter_derivative_spectrum in cl/spectrum.cl).
DerivativeTable tabulate_fft(const Filter& filter, const DerivativeLayout& layout) {
  const int R = layout.resolution();
  if (R & (R - 1))
    throw InvalidArgument("the reference FFT needs a power-of-two resolution (got " + std::to_string(R) + ")");
  const int half = R / 2;
  const double step = M_PI / layout.half_width();
  std::vector<std::complex<double>> grid(static_cast<std::size_t>(R) * R * R);
  auto at = [&](int i, int j, int k) -> std::complex<double>& {
    return grid[(static_cast<std::size_t>(k) * R + j) * R + i];
  };
  detail::parallel_for(half + 1, [&](int k) {
    for (int j = 0; j <= half; ++j)
      for (int i = 0; i <= half; ++i) {
        double v = i == half ? 0.0 : i * step * filter.spectrum({i * step, j * step, k * step});
        for (int sk : {k, (R - k) % R})
          for (int sj : {j, (R - j) % R}) {
            at(i, sj, sk) = {0.0, v};
            if (i != 0 && i != half) at(R - i, sj, sk) = {0.0, -v};
          }
      }
  });
  fft3d(grid, R, +1);
  DerivativeTable table{filter, TableMethod::fft, layout, std::vector<double>(layout.size(), 0.0)};
  const double scale = 1.0 / std::pow(2.0 * layout.half_width(), 3);
  detail::for_each_derivative_node(layout, [&](int i, int j, int k, std::size_t index) {
    table.values[index] = at(i, j, k).real() * scale;
  });
  return table;
}

}  // namespace

double DerivativeTable::lookup(const std::array<double, 3>& y) const {
  return detail::derivative_trilinear(layout, values, y);
}

DerivativeTable tabulate_derivative(const Filter& filter, const TableOptions& options) {
  TableMethod method = resolve_derivative_method(filter, options);
  DerivativeLayout layout(options.resolution, filter.half_width());
  return method == TableMethod::exact ? tabulate_exact(filter, layout) : tabulate_fft(filter, layout);
}

}  // namespace bccspline::reference
