#pragma once
// Pieces of resample.cpp that the tests check on their own.
#include <array>
#include <vector>

#include "bccspline/context.hpp"

namespace bccspline::detail {

// The transform size used for a volume of these dims: each length, or the next one clFFT
// transforms (the samples are mirrored into the difference).
std::array<int, 3> padded_dims(const std::array<int, 3>& dims);

// The FCC pass-band weights on a grid of size `padded` for BCC spacing factor·H, as the device
// applies them (1 inside the closed rhombic dodecahedron, 0 outside), grid order.
std::vector<float> fcc_passband(Context& context, std::array<int, 3> padded, int factor);

}  // namespace bccspline::detail
