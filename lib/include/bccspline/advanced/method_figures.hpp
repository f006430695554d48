#pragma once
// The figures KernelMethod::automatic chooses by, per filter and device, and their calibration:
// what `bccspline calibrate` measures and records (docs/exact.md, "Choosing the method on each
// device"). A program that only reconstructs never needs them: resolve_kernel_method and
// resolve_render_method read them itself.
#include "bccspline/export.hpp"
#include <optional>
#include <string>

#include "bccspline/filter.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

// What `automatic` chooses by, for one filter on one device: the exact method's samples/s over
// the table path's (R = 256), on random points and on points along rays, each from the same
// resident points in alternating passes; automatic takes exact where both are ≥ 1.
struct MethodSpeedRatios {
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
  static MethodSpeedRatios reference(const Filter& filter);
};
std::string to_string(MethodSpeedRatios::Source source);

// The figures automatic chooses by on `context`'s device, for a filter with an exact method:
//   the figures recorded for this device, if any (see measure_kernel_methods);
//   else, on PoCL's CPU device, the reference figures;
//   else measured now (measure_kernel_methods: passes of at least 20 ms each) and recorded.
// BCCSPLINE_METHOD_CHOICE=reference takes the reference figures on every device; =measure
// measures where nothing is recorded on every device, PoCL's CPU device too. bcc0 and cc0 run
// the same indicator loop by either method (the exact method only skips the table): their
// figures are 1, never measured. InvalidArgument for a filter without an exact method, and for
// another value of BCCSPLINE_METHOD_CHOICE.
MethodSpeedRatios method_speed_ratios(Context& context, const Filter& filter);
// Measures the figures on `context`'s device now and records them: in memory for this process
// and, with the table cache enabled, in a small file of the cache folder per device, which later
// processes read (`bccspline calibrate` runs this for every filter).
MethodSpeedRatios measure_kernel_methods(Context& context, const Filter& filter);
// The file of the cache folder the figures of `context`'s device are recorded in; empty when the
// cache is disabled (BCCSPLINE_CACHE_DIR=off), where they last as long as the process.
std::string recorded_figures_file(const Context& context);
// Why the figures measured on `context`'s device in this process did not reach
// recorded_figures_file (the message of the last write's failure: a folder that cannot be
// written, a folder under the file's name); empty when the last write succeeded, none was made or
// the cache is disabled. Recording is best effort: the figures hold for this process either way.
std::string figure_recording_failure(const Context& context);
// Throws InvalidArgument unless BCCSPLINE_METHOD_CHOICE is unset, empty, automatic, reference or
// measure: what method_speed_ratios would throw at its first choice, for a program that checks
// its environment before any work.
void check_method_choice_setting();
// What resolve_render_method's DVR choice rests on for a filter with an exact form shaded
// analytically (order ≥ 2: bcc2, bcc3, box-cubic, cc2, cc3): DVR frame seconds by the table,
// shaded from its gradient volume, over those by the exact method's one pass, with where the
// figure comes from (MethodSpeedRatios::Source). The reference figures (PoCL's CPU device,
// the filter registry) cover some of them; the others have none (nullopt).
struct DvrSpeedRatio {
  std::optional<double> table_over_exact;
  MethodSpeedRatios::Source source = MethodSpeedRatios::Source::reference;
  // InvalidArgument for a filter not shaded so.
  static DvrSpeedRatio reference(const Filter& filter);
};
// As method_speed_ratios: recorded for this device, else the reference figure on PoCL's CPU
// device, else measured now (measure_dvr_methods) and recorded; BCCSPLINE_METHOD_CHOICE as there.
DvrSpeedRatio dvr_speed_ratio(Context& context, const Filter& filter);
// Measures now: small DVR frames of a smooth volume by both methods, alternately; records it.
DvrSpeedRatio measure_dvr_methods(Context& context, const Filter& filter);

}  // namespace bccspline
