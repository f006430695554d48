#pragma once
#include <vector>

#include "bccspline/derivative_layout.hpp"
#include "bccspline/filter.hpp"
#include "bccspline/table_layout.hpp"

namespace bccspline::detail {

// Tables of the filters with an exact spatial form (Filter::has_exact_spatial_form), evaluated
// on the host in double precision on all cores and rounded to float: the bcc1 overlap volume
// needs polytope clipping, which has no place in a kernel.
std::vector<float> exact_value_table(const Filter& filter, const TableLayout& layout);
// ∂φ/∂y₀ at the derivative layout's nodes, by the rule explained in exact_tabulation.cpp.
std::vector<float> exact_derivative_table(const Filter& filter, const DerivativeLayout& layout);

}  // namespace bccspline::detail
