#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <cstddef>
#include <cstdint>

namespace bccspline BCCSPLINE_EXPORT {

// Where each sample of a kernel table lives.
//
// A table of resolution R samples φ on a regular grid of R nodes per axis over the box
// [−B', B']³ that just contains the support's bounding box [−B, B]³: the spacing is
// Δ = 1/(2q) with q = ⌊R/(4B)⌋, so Δ divides ½ and every BCC (and CC) lattice point falls on a
// node. With the lattice on the nodes, Σ_p T(x − p) of the trilinear interpolant T is the
// trilinear interpolant of Σ_p φ(node − p) = 1: the partition of unity survives tabulation.
// B' = RΔ/2 ≥ B (equal when 4B divides R, e.g. B = 1, 2 at R = 256).
//
// Every filter is invariant under the 48 signed permutations of the axes, so only the
// fundamental wedge B' ≥ x ≥ y ≥ z ≥ 0 is stored: node (i, j, k) with
// i ≥ j ≥ k ≥ 0, i ≤ R/2. Each row is padded by one node (j ≤ i + 1, k ≤ j + 1, holding the
// mirrored value) so that every trilinear cell of a point inside the wedge is stored whole:
// the lookup sorts |y| once and then reads 8 nodes with no further symmetry logic.
// About (R/2)³/6 floats: 383 173 (1.5 MiB) at R = 256 instead of 16.7 M for the whole box.
class TableLayout {
 public:
  TableLayout() = default;
  // support_half_width: B of the filter; the layout widens it to B' as described above.
  TableLayout(int resolution, double support_half_width);

  int resolution() const { return resolution_; }
  // B', the half-width of the tabulated box.
  double half_width() const { return half_width_; }
  double spacing() const { return 2.0 * half_width_ / resolution_; }
  // 1/Δ = 2q, an integer.
  long long nodes_per_unit() const { return nodes_per_unit_; }
  // Nodes per axis of the stored octant, 0 … R/2 (rows i ≤ R/2; a padding node past R/2 holds 0).
  int octant_nodes() const { return resolution_ / 2 + 1; }
  // Number of stored values.
  std::size_t size() const { return row_start(octant_nodes()); }

  // Linear index of wedge node (i, j, k), i ≥ j ≥ k ≥ 0 (j ≤ i + 1, k ≤ j + 1 for padding).
  static std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) {
    return row_start(i) + static_cast<std::size_t>(j * (j + 3) / 2 + k);
  }
  // Index of any node of the full grid (signed, any order), by symmetry.
  std::size_t symmetric_index(std::int64_t i, std::int64_t j, std::int64_t k) const;

  // First index of x-row i: Σ_{i'<i} (i'+2)(i'+5)/2.
  static std::size_t row_start(std::int64_t i) {
    return static_cast<std::size_t>((i * (i - 1) * (2 * i - 1) / 6 + 7 * i * (i - 1) / 2 + 10 * i) / 2);
  }

 private:
  int resolution_ = 0;
  double half_width_ = 0.0;
  long long nodes_per_unit_ = 0;
};

}  // namespace bccspline
