#pragma once
// clFFT.h includes CL/cl.h; say which OpenCL API it should declare.
#ifndef CL_TARGET_OPENCL_VERSION
#define CL_TARGET_OPENCL_VERSION 300
#endif
#include <clFFT.h>

#include <array>

#include "device/opencl.hpp"

namespace bccspline::detail {

// Whether clFFT transforms length n: n ≥ 1 and its prime factors are among 2, 3, 5, 7, 11, 13.
bool fft_length_supported(int n);
// The smallest length ≥ n that clFFT transforms (n ≥ 1). It is below 2n: a power of two is.
int fft_length_at_least(int n);

// An in-place, single-precision, complex-interleaved 3D clFFT plan of size dims[0]×dims[1]×dims[2]
// (dims[0] fastest in memory, as in Volume). Both directions are raw sums,
//   forward:  F(m) = Σ_n f(n) e^{−2πi m·n/N},   backward: f(n) = Σ_m F(m) e^{+2πi m·n/N},
// so backward(forward(f)) = N_x N_y N_z · f (clFFT scales the backward one by 1/N unless told).
// Plans are baked once per context and size (baking compiles kernels) and released with it.
class FftPlan {
 public:
  // Throws Error when a length is not supported (see fft_length_supported) or clFFT refuses.
  FftPlan(cl::Context& context, cl::CommandQueue& queue, std::array<int, 3> dims);
  // A batch of `count` 1D inverse transforms from Hermitian half-spectra (length/2 + 1 complex
  // values per line, lines one after another) to `length` real values per line (one after
  // another), out of place: one axis of a separable transform of real data. dims() is
  // {length, count, 1}; run it with backward(queue, half_spectra, real_lines).
  struct RealLines {
    int length, count;
  };
  FftPlan(cl::Context& context, cl::CommandQueue& queue, RealLines lines);
  ~FftPlan();
  FftPlan(const FftPlan&) = delete;
  FftPlan& operator=(const FftPlan&) = delete;

  const std::array<int, 3>& dims() const { return dims_; }
  void forward(cl::CommandQueue& queue, cl::Buffer& data);
  void backward(cl::CommandQueue& queue, cl::Buffer& data);
  void backward(cl::CommandQueue& queue, cl::Buffer& half_spectra, cl::Buffer& real_lines);  // RealLines plans

 private:
  FftPlan(cl::Context& context, cl::CommandQueue& queue, std::array<int, 3> dims, bool real_lines);
  void transform(cl::CommandQueue& queue, cl::Buffer& data, cl::Buffer* out, clfftDirection direction,
                 const char* what);

  std::array<int, 3> dims_;
  clfftPlanHandle plan_ = 0;
  cl::Buffer scratch_;
};

}  // namespace bccspline::detail
