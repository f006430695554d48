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
//              the device (KernelMethodTimings below), the table otherwise. The exact method is
//              never the less accurate of the two, so the faster one is chosen at equal or
//              better accuracy.
enum class KernelMethod { automatic, exact, table };
std::string to_string(KernelMethod method);
// "automatic", "exact" or "table"; InvalidArgument naming the choices otherwise.
KernelMethod parse_kernel_method(const std::string& name);

// The filters with an exact method, in the order of Filter::all().
std::vector<Filter> exact_method_filters();
// The method `filter` is reconstructed with on a device whose figures are the reference ones
// (never automatic; automatic by KernelMethodTimings::reference). InvalidArgument for exact on a
// filter without an exact method (bcc4, bcc5), naming the filters that have one. Checks a
// request before any device exists; the library's classes resolve with the overload below.
KernelMethod resolve_kernel_method(const Filter& filter, KernelMethod method);

// What `automatic` chooses by, for one filter on one device: the exact method's samples/s over
// the table path's (R = 256), on random points and on points along rays, each from the same
// resident points in alternating passes; automatic takes exact where both are ≥ 1.
struct KernelMethodTimings {
  enum class Source {
    reference,  // the figures built into the library, measured on PoCL's CPU device (2 cores)
    recorded,   // measured on this device before, by this process or an earlier one (the cache)
    measured,   // measured on this device just now (and recorded)
  };
  double random = 0.0;
  double ray = 0.0;
  Source source = Source::reference;
  bool exact_is_faster() const { return random >= 1.0 && ray >= 1.0; }
  // The reference figures of a filter with an exact method (InvalidArgument otherwise).
  static KernelMethodTimings reference(const Filter& filter);
};
std::string to_string(KernelMethodTimings::Source source);

// The figures automatic chooses by on `context`'s device, for a filter with an exact method:
//   the figures recorded for this device, if any (see measure_kernel_methods);
//   else, on PoCL's CPU device, the reference figures;
//   else measured now (measure_kernel_methods: passes of at least 20 ms each) and recorded.
// BCCSPLINE_METHOD_CHOICE=reference takes the reference figures on every device; =measure
// measures where nothing is recorded on every device, PoCL's CPU device too. bcc0 and cc0 run
// the same indicator loop by either method (the exact method only skips the table): their
// figures are 1, never measured. InvalidArgument for a filter without an exact method, and for
// another value of BCCSPLINE_METHOD_CHOICE.
KernelMethodTimings kernel_method_timings(Context& context, const Filter& filter);
// Measures the figures on `context`'s device now and records them: in memory for this process
// and, with the table cache enabled, in a small file of the cache folder per device, which later
// processes read (`bccspline calibrate` runs this for every filter).
KernelMethodTimings measure_kernel_methods(Context& context, const Filter& filter);
// The file of the cache folder the figures of `context`'s device are recorded in; empty when the
// cache is disabled (BCCSPLINE_CACHE_DIR=off), where they last as long as the process.
std::string recorded_figures_file(const Context& context);
// Why the figures measured on `context`'s device in this process did not reach
// recorded_figures_file (the message of the last write's failure: a folder that cannot be
// written, a folder under the file's name); empty when the last write succeeded, none was made or
// the cache is disabled. Recording is best effort: the figures hold for this process either way.
std::string figure_recording_failure(const Context& context);
// Throws InvalidArgument unless BCCSPLINE_METHOD_CHOICE is unset, empty, automatic, reference or
// measure: what kernel_method_timings would throw at its first choice, for a program that checks
// its environment before any work.
void check_method_choice_setting();
// resolve_kernel_method for `context`'s device: automatic by kernel_method_timings.
KernelMethod resolve_kernel_method(Context& context, const Filter& filter, KernelMethod method);

}  // namespace bccspline
