#pragma once
#include <array>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bccspline/context.hpp"
#include "device/fft_plan.hpp"
#include "device/opencl.hpp"

namespace bccspline {

// The OpenCL objects behind a Context, visible to the library's routines only.
struct Context::Impl {
  DeviceInfo info;
  cl::Platform platform;
  cl::Device device;
  cl::Context context;
  cl::CommandQueue queue;

  // A program built from the shared header, then `headers` in order (the exact method's
  // filter headers, cl/exact/), then one kernel source, with these build options; built on
  // first use and kept for the life of the context.
  const cl::Program& program(const KernelSource& source, const std::string& options,
                             const std::vector<const KernelSource*>& headers = {});
  // A program built from `sources` (concatenated in order) with `options`, cached under `key`
  // and the options; `name` names it in messages. Context::native_program and program() share it.
  const cl::Program& build(const std::string& key, const std::string& name, const std::vector<std::string>& sources,
                           const std::string& options);
  // A kernel from such a program (a fresh cl::Kernel, so callers may set arguments freely).
  cl::Kernel kernel(const KernelSource& source, const std::string& options, const char* kernel_name,
                    const std::vector<const KernelSource*>& headers = {});

  // A device buffer of `bytes`, refusing clearly what the device cannot hold.
  cl::Buffer buffer(cl_mem_flags flags, std::size_t bytes, const std::string& what,
                    const void* host = nullptr);

  // The clFFT plan for dims[0]×dims[1]×dims[2] transforms (see fft_plan.hpp), baked on first use.
  detail::FftPlan& fft_plan(std::array<int, 3> dims);
  // The plan for `count` 1D Hermitian-to-real transforms of `length` (FftPlan::RealLines), baked on first use.
  detail::FftPlan& fft_line_plan(int length, int count);

  // Seconds spent building programs and baking FFT plans so far (reported apart from the work itself).
  double build_seconds = 0.0;
  // Context::set_build_listener's listener, and the call that tells it (never throws).
  std::function<void(const BuildEvent&)> build_listener;
  void announce_build(const std::string& what, bool finished, double seconds) noexcept;

  ~Impl();

 private:
  std::map<std::string, cl::Program> programs_;
  std::map<std::array<int, 3>, std::unique_ptr<detail::FftPlan>> fft_plans_;  // released before the context
  std::map<std::pair<int, int>, std::unique_ptr<detail::FftPlan>> fft_line_plans_;
};

namespace detail {

// The one door from a Context to its OpenCL objects; Context befriends it, so the public class
// needs no accessor.
struct ContextAccess {
  static Context::Impl& impl(const Context& context) { return *context.impl_; }
};
inline Context::Impl& impl_of(const Context& context) { return ContextAccess::impl(context); }

}  // namespace detail
}  // namespace bccspline
