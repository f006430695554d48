#pragma once
#include "bccspline/export.hpp"
#include "bccspline/lattice.hpp"
#include <array>
#include <vector>

namespace bccspline BCCSPLINE_EXPORT {

// The Voronoi cell of the origin in the BCC lattice with h = 1:
//   TO = {|x|, |y|, |z| ≤ ½ and |x| + |y| + |z| ≤ ¾},  volume Ω = ½.
// TO is a zonotope, the Minkowski sum of the six segments [0, g_k] − ½Σg, with
//   g = ¼(1,±1,0), ¼(1,0,±1), ¼(0,1,±1).
// It therefore splits into parallelepipeds spanned by triples of generators (a zonotopal
// tiling); each has a Fourier transform that is a product of sincs with a phase, so
//   χ̂(ω) = Σ_tiles vol · cos(ω·centre) · Π_{b} sinc(ω·g_b / 2)
// exactly, with no singular planes. (TO is centrally symmetric, so χ̂ is real.)
namespace truncated_octahedron {


struct Tile {
  Vec3 centre;
  std::array<Vec3, 3> edges;  // the three generators spanning the parallelepiped
  double volume;              // |det(edges)|
};

const std::array<Vec3, 6>& generators();
// The tiling, computed once from a generic lifting of the generators to 4D (the projection of
// the lower faces of the lifted zonotope). 16 tiles of volume 1/32 each.
const std::vector<Tile>& tiling();

// χ(x): 1 inside, 1/m on the boundary where m cells meet (m = 1 + active constraints), 0 outside.
double indicator(const Vec3& x);
// χ̂(ω), the exact Fourier transform (docs/mathematics.md sign convention), χ̂(0) = ½.
double fourier(const Vec3& omega);
// vol(TO ∩ (TO + x)), exactly (convex clipping in double precision).
double overlap_volume(const Vec3& x);

}  // namespace truncated_octahedron
}  // namespace bccspline
