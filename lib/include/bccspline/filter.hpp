#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <string>
#include <vector>

#include "bccspline/lattice.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// A reconstruction filter, defined for h = 1 (applied as φ((x − p)/h)).
//   bcc<n>      BCC-spline of order n (0…5): χ convolved with itself n times, normalised by Ω = ½
//   box-linear  Entezari's linear BCC box spline (4 directions)
//   box-cubic   its self-convolution (the "cubic", in fact quintic, box spline)
//   cc<n>       tensor-product B-spline of order n (0…3) on the CC lattice
class Filter {
 public:
  enum class Family { bcc_spline, box_spline, tensor_bspline };

  // Parses a filter name; unknown names and orders out of range throw Error.
  static Filter parse(const std::string& name);
  // Every filter the library knows, in a fixed order.
  static std::vector<Filter> all();

  Family family() const { return family_; }
  // bcc<n>, cc<n>: n. Box splines: 1 for linear, 2 for cubic (the number of times each
  // direction is repeated).
  int order() const { return order_; }
  std::string name() const;
  Lattice lattice() const;

  // Half-width B of the support's axis-aligned bounding box [−B, B]³.
  double half_width() const;
  // Lattice points with a non-zero weight at a generic point: support volume × lattice density.
  int neighbours() const;
  // ∫φ: ½ (the volume of one BCC cell) for the BCC filters, 1 for cc<n>.
  double integral() const;
  // Lattice density (points per unit volume): 2 for BCC, 1 for CC.
  double density() const;
  bool interpolating() const;
  // bcc0 and cc0 are indicators of a lattice cell: reconstruction evaluates them exactly
  // (value 1/m on a boundary shared by m cells), since interpolating a table of a
  // discontinuous function breaks the partition of unity in a band around the boundary.
  bool piecewise_constant() const;
  // Whether φ has a closed spatial form (exact_value), tabulated directly by default. Which
  // filters have which form: the filter registry (lib/src/filter/filter_registry.cpp) and docs/exact.md.
  bool has_exact_spatial_form() const;
  // Whether the device can evaluate the kernel exactly, without a table (KernelMethod::exact,
  // kernel_method.hpp), from an exact piecewise-polynomial form of cl/exact/ (a generated header
  // or the pieces as data). bcc4 and bcc5 have none: their pieces (degree 12 and 15) are not
  // derived.
  bool has_exact_method() const;

  // True when y (in units of h) lies in the interior of the support (closed support for the
  // piecewise-constant filters).
  bool in_support(const std::array<double, 3>& y) const;
  // The same test for the grid point n / nodes_per_unit (a table node, nodes_per_unit = 1/Δ),
  // in exact integer arithmetic: nodes on a face of the support are outside.
  bool node_in_support(const std::array<long long, 3>& n, long long nodes_per_unit) const;
  // The Fourier transform φ̂(ω) of docs/mathematics.md, exact, in double precision.
  double spectrum(const std::array<double, 3>& omega) const;
  // The exact spatial value φ(y); only for has_exact_spatial_form() filters (Error otherwise).
  double exact_value(const std::array<double, 3>& y) const;
  // The exact gradient ∇φ(y) for bcc1, box-linear and cc<n> (Error otherwise, and for the
  // piecewise-constant bcc0 and cc0). cc<n>: products of exact B-spline derivatives;
  // box-linear: the constant gradient of each linear piece; bcc1 (a piecewise cubic whose
  // derivative has no closed form here): the symmetric difference quotient of the exact overlap
  // volume with step 1e-5, within about 1e-9 except within 1e-5 of a kink. Where the gradient
  // jumps (on a kink), the mean of the one-sided values.
  std::array<double, 3> exact_gradient(const std::array<double, 3>& y) const;

  bool operator==(const Filter& o) const { return family_ == o.family_ && order_ == o.order_; }
  bool operator!=(const Filter& o) const { return !(*this == o); }

 private:
  Filter(Family family, int order) : family_(family), order_(order) {}
  Family family_;
  int order_;
};

}  // namespace bccspline
