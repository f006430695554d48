#pragma once
#include "bccspline/export.hpp"
#include <string>

namespace bccspline BCCSPLINE_EXPORT {

// Which lattice points a reconstruction visits (cl/common.clh, in_table_support).
//   table   every point whose weight, the trilinear interpolant of the kernel table, is
//           non-zero: the support plus a band up to one table cell wide where a face of the
//           support cuts table cells obliquely. Σ_p φ(x − p) = 1 to rounding. The default.
//   filter  only the points inside the filter's support: exactly Filter::neighbours() lookups,
//           the paper's cost, but the band's weights are lost: a partition-of-unity error,
//           largest for the filters that vanish only linearly at the support's faces (measured
//           in docs/tables.md, "The filter report"). cc<n> and the indicators visit the same
//           points either way.
enum class Neighbours { table, filter };

std::string to_string(Neighbours neighbours);
Neighbours parse_neighbours(const std::string& name);  // "table" or "filter"; throws Error otherwise

}  // namespace bccspline
