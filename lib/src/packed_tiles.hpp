#pragma once
#include <vector>

namespace bccspline::detail {

// The truncated octahedron's tiling as the spectrum kernels of cl/spectrum.cl read it: the six
// generators (18 floats), then per tile the signs σ_l of its centre, its edge mask and its
// volume (13 floats). Defined in tabulate.cpp.
std::vector<float> packed_tiles();

}  // namespace bccspline::detail
