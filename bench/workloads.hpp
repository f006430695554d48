#pragma once
#include <string>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/volume.hpp"

namespace bccspline::bench {

// The Marschner–Lobb signal sampled over [−1, 1]³ (docs/mathematics.md): BCC N³×2 with h = 2/N, or,
// for a CC filter, CC M³ at equal sample count, M = round(2^{1/3} N) (81 for N = 64).
Volume marschner_lobb_volume(Lattice lattice, int bcc_resolution);

// Reconstruction points inside the volume, in one of the two access patterns:
//   random  uniform in [−0.95, 0.95]³
//   ray     parallel rays (an oblique view direction) through the middle of the volume, at
//           steps of h/2 along each ray; the points of one ray are consecutive and rays follow
//           each other in image order, which is how a ray caster's work-item reads them
std::vector<Point> reconstruction_points(const std::string& pattern, long long count, int bcc_resolution);

}  // namespace bccspline::bench
