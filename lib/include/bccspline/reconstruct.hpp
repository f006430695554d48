#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <memory>
#include <vector>

#include "bccspline/neighbours.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

using Point = std::array<float, 3>;

// f̃(x) = Σ_p f(p) φ((x − p)/h), by trilinear lookups in a kernel table, visiting only the
// lattice points with a non-zero weight (see Neighbours): inside the support 8 for bcc1, 64 for
// bcc3, 4 for box-linear, 32 for box-cubic, plus by default the few in the table's band.
// Samples outside the volume are clamped to the edge.
// The gradient is taken by central differences on f̃ with offset h/2 (docs/mathematics.md).
class Reconstructor {
 public:
  Reconstructor(Context& context, const KernelTable& table, const Volume& volume,
                Neighbours neighbours = Neighbours::table);
  ~Reconstructor();
  Reconstructor(Reconstructor&&) noexcept;
  Reconstructor& operator=(Reconstructor&&) noexcept;

  std::vector<float> values(const std::vector<Point>& points);
  // Central-difference gradients of f̃ at the points.
  std::vector<Point> gradients(const std::vector<Point>& points);
  // Number of lattice points whose weight was looked up at each point.
  std::vector<int> neighbour_counts(const std::vector<Point>& points);

 private:
  struct BCCSPLINE_NO_EXPORT Impl;
  std::unique_ptr<Impl> impl_;
};

// Values of a kernel table at arbitrary points y (units of h), looked up on the device
// (exact evaluation for the piecewise-constant filters, as in reconstruction).
std::vector<float> lookup_table(Context& context, const KernelTable& table,
                                const std::vector<Point>& points);

}  // namespace bccspline
