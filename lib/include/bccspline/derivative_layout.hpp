#pragma once
#include "bccspline/export.hpp"
#include <cstddef>
#include <cstdint>

namespace bccspline BCCSPLINE_EXPORT {

// Where each sample of a derivative table lives.
//
// A derivative table holds ∂φ/∂y₀ on the same grid as the filter's value table (TableLayout:
// R nodes per axis over [−B', B']³, spacing Δ, the lattice on the nodes). ∂φ/∂y₀ is odd in y₀,
// even in y₁ and y₂ and symmetric under y₁ ↔ y₂, so only B' ≥ y₀ ≥ 0, B' ≥ y₁ ≥ y₂ ≥ 0 is
// stored: node (i, j, k) with 0 ≤ i, j ≤ R/2 + 1, k ≤ j + 1 (one padding node per (i, j) line
// holding the mirrored value, as in TableLayout, so every trilinear cell of a point in the
// stored region is whole). The other two partials are the same table at a permuted point:
// ∂φ/∂y₁(y) = ∂φ/∂y₀(y₁, y₀, y₂) and ∂φ/∂y₂(y) = ∂φ/∂y₀(y₂, y₀, y₁).
//
// The table reaches one node beyond the box, to B' + Δ (those nodes hold 0, being outside the
// support): where ∂φ jumps on the support's boundary (bcc1, box-linear, cc1) a node on the
// boundary holds the mean of the two sides, and the cells just outside carry the rest of the
// jump. With the lattice on the nodes, Σ_p f(p) T(x − p) over every p is then the trilinear
// interpolant of the exact (mean) ∂f̃ at the nodes, as for the value tables.
//
// Each x-plane i holds the same (j, k) triangle, so plane i starts at i·plane_size():
// (R/2 + 2)(R/2 + 5)/2 nodes. 1 123 850 floats (4.3 MiB) at R = 256.
class DerivativeLayout {
 public:
  DerivativeLayout() = default;
  // The grid of TableLayout(resolution, support_half_width).
  DerivativeLayout(int resolution, double support_half_width);

  int resolution() const { return resolution_; }
  double half_width() const { return half_width_; }
  double spacing() const { return 2.0 * half_width_ / resolution_; }
  // Nodes 0 … R/2 + 1 along each stored axis.
  int half_nodes() const { return resolution_ / 2 + 2; }
  // Stored nodes of one x-plane: the (j, k) triangle with its padding.
  std::size_t plane_size() const { return column(half_nodes()); }
  std::size_t size() const { return plane_size() * static_cast<std::size_t>(half_nodes()); }

  // Linear index of node (i, j, k), 0 ≤ i, j ≤ R/2 + 1, 0 ≤ k ≤ j + 1.
  std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>(i) * plane_size() + column(j) + static_cast<std::size_t>(k);
  }
  // First index of line j within a plane: Σ_{j'<j} (j' + 2) = j(j + 3)/2.
  static std::size_t column(std::int64_t j) { return static_cast<std::size_t>(j * (j + 3) / 2); }

 private:
  int resolution_ = 0;
  double half_width_ = 0.0;
};

}  // namespace bccspline
