#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "bccspline/filter.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// Samples on a BCC (dims × 2) or CC (dims) lattice with spacing h and origin o.
// CC sample (i,j,k) sits at o + h(i,j,k); BCC sub-lattice s ∈ {0,1} sample (i,j,k) at
// o + h(i + s/2, j + s/2, k + s/2). Storage: sub-lattice major, then z, y, x (x fastest).
struct Volume {
  Lattice lattice = Lattice::bcc;
  std::array<int, 3> dims{0, 0, 0};
  double spacing = 1.0;
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  std::vector<float> samples;

  int sublattices() const { return lattice == Lattice::bcc ? 2 : 1; }
  std::size_t points_per_sublattice() const {
    return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  }
  std::size_t size() const { return points_per_sublattice() * sublattices(); }
  std::size_t index(int s, int i, int j, int k) const {
    return ((static_cast<std::size_t>(s) * dims[2] + k) * dims[1] + j) * dims[0] + i;
  }
  std::array<double, 3> position(int s, int i, int j, int k) const;

  // Samples a function f(x, y, z) on the lattice; throws Error for empty dims or h ≤ 0.
  static Volume sample(Lattice lattice, std::array<int, 3> dims, double spacing,
                       std::array<double, 3> origin,
                       const std::function<double(double, double, double)>& f);
  // Checks dims, spacing and sample count; throws Error naming the problem.
  void validate() const;
};

}  // namespace bccspline
