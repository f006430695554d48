#include "table/exact_tabulation.hpp"

#include <array>

#include "table/node_loops.hpp"

namespace bccspline::detail {

std::vector<float> exact_value_table(const Filter& filter, const TableLayout& layout) {
  std::vector<float> values(layout.size(), 0.0f);
  const int half = layout.resolution() / 2;
  const double delta = layout.spacing();
  for_each_wedge_node(layout, [&](int i, int j, int k, std::size_t index) {
    if (i > half || j > half || k > half) return;  // beyond the box: outside the support
    values[index] = static_cast<float>(filter.exact_value({i * delta, j * delta, k * delta}));
  });
  return values;
}

// Where ∂φ jumps at a node, what the node must hold is fixed by the lattice sum: with every
// node value taken by one linear functional L of φ that is invariant under the table's
// symmetries and equals ∂/∂y₀ on smooth functions, Σ_p f(p) L[φ(· − p)](m) = L[f̃](m), which is
// exact wherever f̃ is smooth (a linear signal's gradient comes out exact). The symmetric
// quotient (φ(y + s e₀) − φ(y − s e₀))/2s is such an L; cc<n>'s exact B-spline derivative
// (mean of the one-sided values at knots) is its limit, and bcc1's exact_gradient is it. For
// box-linear, piecewise linear, the quotient with a tiny step is exact away from the kinks;
// exact_gradient's pointwise rule would not be consistent where several pieces meet.
std::vector<float> exact_derivative_table(const Filter& filter, const DerivativeLayout& layout) {
  std::vector<float> values(layout.size(), 0.0f);
  const double delta = layout.spacing();
  const bool piecewise_linear = filter.family() == Filter::Family::box_spline;
  const double s = 1e-6;
  for_each_derivative_node(layout, [&](int i, int j, int k, std::size_t index) {
    const std::array<double, 3> y{i * delta, j * delta, k * delta};
    values[index] = static_cast<float>(
        piecewise_linear ? (filter.exact_value({y[0] + s, y[1], y[2]}) - filter.exact_value({y[0] - s, y[1], y[2]})) / (2 * s)
                         : filter.exact_gradient(y)[0]);
  });
  return values;
}

}  // namespace bccspline::detail
