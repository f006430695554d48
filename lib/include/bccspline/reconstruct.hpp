#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "bccspline/derivative_table.hpp"
#include "bccspline/kernel_method.hpp"
#include "bccspline/neighbours.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

using Point = std::array<float, 3>;

// f̃(x) = Σ_p f(p) φ((x − p)/h) and its gradient ∇f̃ at arbitrary points, by one of two methods
// (kernel_method.hpp):
//   table  trilinear lookups in a kernel table, visiting only the lattice points with a non-zero
//          weight (see Neighbours): inside the support 8 for bcc1, 64 for bcc3, 4 for box-linear,
//          32 for box-cubic, plus by default the few in the table's band. gradients() sums
//          Σ_p f(p) ∇φ((x − p)/h)/h from a derivative table (derivative_table.hpp).
//   exact  the exact piecewise-polynomial kernel (docs/exact.md), exactly the lattice points of
//          the open support (Filter::neighbours() at a generic point); gradients() is the
//          analytic ∇f̃ = Σ_p f(p) ∇φ((x − p)/h)/h, from the same pass over the points as f̃.
// Both methods' gradients() are ∇f̃, each to its kernel's accuracy, so that what a call returns
// does not depend on the method `automatic` picks on a device. Central differences of f̃ (what
// the error figures measure, docs/mathematics.md) are central_differences(points, offset).
// Beyond the faces the volume is mirrored about its outermost lattice planes, by either method
// (docs/mathematics.md, "Beyond the faces"), as the prefilters extend it.
class Reconstructor {
 public:
  // The table method with this table.
  Reconstructor(Context& context, const KernelTable& table, const Volume& volume,
                Neighbours neighbours = Neighbours::table);
  // By `method`, resolved for the filter on the context's device (resolve_kernel_method(context,
  // filter, method): automatic picks exact where it is the faster there; exact for a filter
  // without an exact method is an InvalidArgument). The table method tabulates with
  // `table_options` (the on-disk cache applies) and visits Neighbours::table.
  Reconstructor(Context& context, const Filter& filter, const Volume& volume,
                KernelMethod method = KernelMethod::automatic, const TableOptions& table_options = {});
  ~Reconstructor();
  Reconstructor(Reconstructor&&) noexcept;
  Reconstructor& operator=(Reconstructor&&) noexcept;

  // The method in use: exact or table.
  KernelMethod method() const;

  // Each call also takes `count` points from an array of the caller's (`points`), read in
  // place: no copy on the host (the Python package passes numpy arrays so).
  std::vector<float> values(const std::vector<Point>& points);
  std::vector<float> values(const Point* points, std::size_t count);
  // ∇f̃ at the points, by either method (InvalidArgument for the piecewise-constant bcc0 and cc0,
  // whose gradient is zero wherever it exists). The table method tabulates ∂φ/∂y₀ at the kernel
  // table's resolution on its first call (tabulate_derivative, method automatic; not cached on
  // disk): exact up to that table's accuracy.
  std::vector<Point> gradients(const std::vector<Point>& points);
  std::vector<Point> gradients(const Point* points, std::size_t count);
  // Serves gradients() from `table` instead of tabulating ∂φ/∂y₀ on the first call, so that
  // reconstructors of many volumes (the chunks of one) share one tabulation. The table method
  // only; the table must be of the reconstructor's filter at its kernel table's resolution
  // (InvalidArgument otherwise).
  void use_derivative_table(const DerivativeTable& table);
  // f̃ and ∇f̃ together: by the exact method from one pass (one kernel launch), by the table
  // values() and gradients().
  std::pair<std::vector<float>, std::vector<Point>> values_and_gradients(const std::vector<Point>& points);
  std::pair<std::vector<float>, std::vector<Point>> values_and_gradients(const Point* points, std::size_t count);
  // Central differences of f̃ with offset s (world units) along each axis:
  // ((f̃(x + s·e_d) − f̃(x − s·e_d)) / 2s) for d = 0, 1, 2; every filter, bcc0 and cc0 included.
  // s = h/2 gives the error figures' gradients. InvalidArgument unless s is positive and finite.
  std::vector<Point> central_differences(const std::vector<Point>& points, double offset);
  std::vector<Point> central_differences(const Point* points, std::size_t count, double offset);
  // Number of lattice points whose weight was evaluated at each point.
  std::vector<int> neighbour_counts(const std::vector<Point>& points);

 private:
  struct BCCSPLINE_NO_EXPORT Impl;
  std::unique_ptr<Impl> impl_;
};

// Values of a kernel table at arbitrary points y (units of h), looked up on the device
// (exact evaluation for the piecewise-constant filters, as in reconstruction).
std::vector<float> lookup_table(Context& context, const KernelTable& table,
                                const std::vector<Point>& points);

// The kernel φ(y) at points y (units of h) on the device, by `method`: exact from its exact
// form, table by a lookup in tabulate(context, filter, table_options) (as lookup_table).
std::vector<float> evaluate_kernel(Context& context, const Filter& filter, const std::vector<Point>& points,
                                   KernelMethod method = KernelMethod::automatic,
                                   const TableOptions& table_options = {});
// ∇φ(y) at points y (units of h) from the exact form, on the device; InvalidArgument for a
// filter without an exact method and for bcc0, cc0. At a kink, the derivative of the piece the
// point falls in (for cc<n> the mean of the one-sided values, as Filter::exact_gradient).
std::vector<Point> evaluate_kernel_gradients(Context& context, const Filter& filter, const std::vector<Point>& points);

}  // namespace bccspline
