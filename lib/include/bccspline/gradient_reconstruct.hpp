#pragma once
#include "bccspline/export.hpp"
#include <memory>
#include <vector>

#include "bccspline/derivative_table.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/volume.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

// The analytic gradient ∇f̃(x) = Σ_p f(p) ∇φ((x − p)/h) / h, by trilinear lookups in a
// derivative table (three per lattice point, all from the one ∂φ/∂y₀ table), over the same
// lattice points in the support as Reconstructor. Exact up to the table's accuracy. The table
// method's Reconstructor::gradients sums the same, from a table it makes itself; this class takes
// the caller's (another resolution or method).
class GradientReconstructor {
 public:
  GradientReconstructor(Context& context, const DerivativeTable& derivative, const Volume& volume);
  ~GradientReconstructor();
  GradientReconstructor(GradientReconstructor&&) noexcept;
  GradientReconstructor& operator=(GradientReconstructor&&) noexcept;

  std::vector<Point> gradients(const std::vector<Point>& points);

 private:
  struct BCCSPLINE_NO_EXPORT Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bccspline
