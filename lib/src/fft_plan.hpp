#pragma once
// clFFT.h includes CL/cl.h; say which OpenCL API it should declare.
#ifndef CL_TARGET_OPENCL_VERSION
#define CL_TARGET_OPENCL_VERSION 300
#endif
#include <clFFT.h>

#include "opencl.hpp"

namespace bccspline::detail {

// An in-place, single-precision, complex-interleaved 3D clFFT plan of size n³ whose backward
// transform is the raw sum (clFFT scales it by 1/N unless told otherwise).
// Plans are baked once per context and size (baking compiles kernels) and released with it.
class FftPlan {
 public:
  FftPlan(cl::Context& context, cl::CommandQueue& queue, int n);
  ~FftPlan();
  FftPlan(const FftPlan&) = delete;
  FftPlan& operator=(const FftPlan&) = delete;

  void backward(cl::CommandQueue& queue, cl::Buffer& data);

 private:
  clfftPlanHandle plan_ = 0;
  cl::Buffer scratch_;
};

}  // namespace bccspline::detail
