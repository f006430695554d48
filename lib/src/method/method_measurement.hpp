#pragma once
// The measurement behind `automatic` on a device with no figures recorded (kernel_method.hpp):
// the exact method's samples/s over the table path's, on the device itself.
#include <vector>

#include "bccspline/context.hpp"
#include "bccspline/filter.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/volume.hpp"

namespace bccspline::detail {

// A volume of pseudo-random samples on `filter`'s lattice over [−1, 1]³, the bench's size (64³×2
// BCC, 81³ CC, 2 MB): the speed of either method hardly depends on the values, but it does on
// whether the samples stay in a CPU's cache beside the table, which a smaller volume would
// favour. Fixed, so that the measurement is the same wherever it runs.
Volume measurement_volume(const Filter& filter);
// `count` points in [−0.9, 0.9]³: "random" uniformly, "ray" along parallel rays of steps h/2 (the
// order a ray caster visits them), h = 2/64.
std::vector<Point> measurement_points(const char* pattern, std::size_t count);

struct MethodRatio {
  double random = 0.0, ray = 0.0;  // exact samples/s over table samples/s
};
// Times exact_values against reconstruct_values (the table tabulated with default TableOptions,
// from the disk cache where it is there) over resident points of each pattern, in alternating
// passes (medians of five, after one untimed pass each); the point count grows from 16 384 until
// the faster pass takes 20 ms or the count reaches 4 M, so that a large device is kept busy and a
// small one is not kept long. InvalidArgument for a filter without an exact method.
MethodRatio measure_exact_over_table(Context& context, const Filter& filter);

}  // namespace bccspline::detail
