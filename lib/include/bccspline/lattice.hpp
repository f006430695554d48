#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <string>

namespace bccspline BCCSPLINE_EXPORT {

// The two lattices of docs/mathematics.md. BCC with spacing h: h(i,j,k) and h(i+½,j+½,k+½);
// CC with spacing h: h(i,j,k).
enum class Lattice { bcc, cc };

std::string to_string(Lattice lattice);
Lattice parse_lattice(const std::string& name);  // "bcc" or "cc"; throws InvalidArgument otherwise

// A point or direction in space, in double precision (world or lattice units as the caller says).
using Vec3 = std::array<double, 3>;

}  // namespace bccspline
