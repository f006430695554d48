#pragma once
// out(p) = Σ_t w_t v(p + o_t) over a lattice volume read through the mirror extension
// (core/mirror_index.hpp), accumulated in double on the host. With the quasi-interpolation taps
// it is that prefilter in double; with the kernel's lattice values φ(o_t) (φ is even, so the
// sign of o_t does not matter) it is f̃ at every lattice point, which the interpolation's
// refinement and the precise mode compare with the samples.
#include <array>
#include <vector>

#include "bccspline/prefilter.hpp"

namespace bccspline::detail {

std::vector<double> convolve_lattice(Lattice lattice, const std::array<int, 3>& dims, const std::vector<float>& v,
                                     const std::vector<LatticeTap>& taps);
std::vector<double> convolve_lattice(Lattice lattice, const std::array<int, 3>& dims, const std::vector<double>& v,
                                     const std::vector<LatticeTap>& taps);

}  // namespace bccspline::detail
