#pragma once
#include <optional>
#include <string>

#include "bccspline/render.hpp"
#include "bccspline/study/export.hpp"
#include "bccspline/study/signal.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

// What `bccspline render` and Python's render() fill in where the user gave nothing, by one rule
// for both. `given_iso` and `given_transfer` say whether the user set options.iso_value and
// options.transfer.
//   An analytic signal: its isovalue (Signal::iso_value), rays cast in [−1, 1]³ (where the
//     signal is defined: options.bounds), DVR through TransferFunction::for_range of its range.
//   Data (`samples`): DVR through TransferFunction::from_histogram of its samples; an isosurface
//     needs an isovalue: InvalidArgument, naming the option as `iso_option` does ("--iso V").
void apply_render_defaults(RenderOptions& options, const Signal* signal, const Volume* samples, bool given_iso,
                           bool given_transfer, const std::string& iso_option);

}  // namespace bccspline
