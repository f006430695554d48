#pragma once
#include <string>

#include "bccspline/filter.hpp"
#include "filter/filter_program.hpp"

namespace bccspline::detail {

// Build options for a program that calls reconstruct_gradient_at (cl/common.clh): the filter's
// options plus DERIVATIVE_BAND, 1 for the order-1 filters (bcc1, box-linear, cc1), whose
// derivative jumps on the support's boundary, so that the table cells just outside the support
// are summed too (see derivative_layout.hpp).
inline std::string gradient_build_options(const Filter& filter) {
  return filter_build_options(filter) + (filter.order() == 1 ? " -DDERIVATIVE_BAND=1" : " -DDERIVATIVE_BAND=0");
}

}  // namespace bccspline::detail
