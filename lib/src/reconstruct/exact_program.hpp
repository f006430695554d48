#pragma once
// The programs of the exact method (cl/reconstruct_exact.cl): which headers of cl/exact/ they are
// built from and with which options.
#include <string>
#include <vector>

#include "bccspline/error.hpp"
#include "bccspline/filter.hpp"
#include "device/opencl.hpp"
#include "filter/filter_program.hpp"

namespace bccspline::detail {

// The filter's name in the functions of its exact header (exact_<ident>, exact_<ident>_value_gradient):
// bcc1, bcc2, box_linear, box_cubic, cc0 … cc3; empty for bcc0, whose indicator common.clh evaluates.
inline std::string exact_ident(const Filter& filter) {
  if (!filter.has_exact_method())
    throw InvalidArgument("filter " + filter.name() + " has no exact method");
  if (filter.family() == Filter::Family::box_spline) return filter.order() == 1 ? "box_linear" : "box_cubic";
  if (filter.family() == Filter::Family::bcc_spline && filter.order() == 0) return "";
  return filter.name();
}

// The headers between common.clh and reconstruct_exact.cl: the filter's exact form (the generated
// cl/exact/exact_<ident>.clh, or the hand-written exact_cc.clh), then exact_reconstruct.clh.
// Only the filter's own header: bcc2's is about 1 MB.
inline std::vector<const KernelSource*> exact_headers(const Filter& filter) {
  const std::string ident = exact_ident(filter);
  std::vector<const KernelSource*> headers;
  if (ident == "bcc1") headers.push_back(&kernels::exact_bcc1_clh);
  else if (ident == "bcc2") headers.push_back(&kernels::exact_bcc2_clh);
  else if (ident == "box_linear") headers.push_back(&kernels::exact_box_linear_clh);
  else if (ident == "box_cubic") headers.push_back(&kernels::exact_box_cubic_clh);
  else if (filter.family() == Filter::Family::tensor_bspline) headers.push_back(&kernels::exact_cc_clh);
  headers.push_back(&kernels::exact_reconstruct_clh);
  return headers;
}

// filter_build_options plus EXACT_IDENT (cl/exact/exact_reconstruct.clh).
inline std::string exact_build_options(const Filter& filter) {
  std::string options = filter_build_options(filter);
  const std::string ident = exact_ident(filter);
  if (!ident.empty()) options += " -DEXACT_IDENT=" + ident;
  return options;
}

}  // namespace bccspline::detail
