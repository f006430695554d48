#pragma once
#include <vector>

#include "bccspline/reconstruct.hpp"
#include "bccspline/volume.hpp"

namespace bccspline::bench {

// What a user with a cubic grid runs instead of this library: a plain C++ loop over a CC volume
// with the closed-form weights of the trilinear (cc1) or the tricubic B-spline (cc3)
// interpolant, float arithmetic, indices clamped to the volume, on all cores with OpenMP,
// compiled -O3 -march=native. It reconstructs the same f̃ as the library's cc1 and cc3.
void closed_trilinear(const Volume& volume, const std::vector<Point>& points, std::vector<float>& values);
void closed_tricubic(const Volume& volume, const std::vector<Point>& points, std::vector<float>& values);

}  // namespace bccspline::bench
