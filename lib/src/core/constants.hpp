#pragma once

namespace bccspline::detail {

// π in double precision, for the host code (the kernels use OpenCL's M_PI_F).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace bccspline::detail
