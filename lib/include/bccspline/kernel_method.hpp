#pragma once
#include "bccspline/export.hpp"
#include <string>
#include <vector>

#include "bccspline/filter.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

// How reconstruction evaluates the filter's kernel φ (docs/exact.md).
//   exact      φ and ∇φ from the filter's exact piecewise-polynomial form (cl/exact/): no table,
//              exactly the lattice points of the open support (Filter::neighbours() at a generic
//              point, no table band), and the analytic gradient ∇f̃ = Σ_p f(p) ∇φ((x − p)/h)/h
//              from the same pass as f̃. For the filters with Filter::has_exact_method(): bcc0,
//              bcc1, bcc2, bcc3, box-linear, box-cubic, cc0 … cc3.
//   table      trilinear lookups in a tabulated wedge table (table.hpp, docs/tables.md), for every
//              filter; Reconstructor's ∇f̃ from a derivative table (the ray caster's shading
//              gradient by its own choice, RenderOptions::gradient).
//   automatic  exact where the filter has one and it measured at least as fast as the table on
//              the device (MethodSpeedRatios below), the table otherwise. The exact method is
//              never the less accurate of the two, so the faster one is chosen at equal or
//              better accuracy.
enum class KernelMethod { automatic, exact, table };
std::string to_string(KernelMethod method);
// "automatic", "exact" or "table"; InvalidArgument naming the choices otherwise.
KernelMethod parse_kernel_method(const std::string& name);

// The filters with an exact method, in the order of Filter::all().
std::vector<Filter> exact_method_filters();
// The method `filter` is reconstructed with on a device whose figures are the reference ones
// (never automatic; automatic by MethodSpeedRatios::reference). InvalidArgument for exact on a
// filter without an exact method (bcc4, bcc5), naming the filters that have one. Checks a
// request before any device exists; the library's classes resolve with the overload below.
KernelMethod resolve_kernel_method(const Filter& filter, KernelMethod method);

// resolve_kernel_method for `context`'s device: automatic by method_speed_ratios.
KernelMethod resolve_kernel_method(Context& context, const Filter& filter, KernelMethod method);

}  // namespace bccspline
