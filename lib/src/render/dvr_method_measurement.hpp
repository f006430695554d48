#pragma once
// The measurement behind resolve_render_method's DVR choice on a device with no figure recorded
// (render.hpp, dvr_speed_ratio): a DVR frame by the table method, shaded as `automatic` shades
// it (from its gradient volume), against one by the exact method (its one-pass analytic gradient).
#include "bccspline/advanced/method_figures.hpp"
#include "bccspline/context.hpp"
#include "bccspline/filter.hpp"

namespace bccspline::detail {

// Frame seconds by the table method over frame seconds by the exact method: a smooth volume of
// about 65 000 samples on the filter's lattice, DVR through for_range's ramp, the frames rendered
// alternately (medians of three after one untimed frame each, which makes the gradient volume);
// the image grows from 64² until the faster frame takes 50 ms or the image is 512².
// InvalidArgument for a filter without an exact method or with a piecewise-constant kernel.
double measure_dvr_table_over_exact(Context& context, const Filter& filter);

}  // namespace bccspline::detail
