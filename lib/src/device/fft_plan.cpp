#include "device/fft_plan.hpp"

#include <chrono>
#include <cstdlib>
#include <mutex>
#include <set>
#include <string>

#include "bccspline/advanced/fft_length.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/quiet_stderr.hpp"

namespace bccspline::detail {
namespace {

void check_fft(clfftStatus status, const std::string& what) {
  if (status != CLFFT_SUCCESS)
    throw DeviceError("clFFT failed " + what + ": status " + std::to_string(static_cast<int>(status)) +
                          (static_cast<int>(status) < 0 ? std::string(" (") + status_name(status) + ")" : ""),
                      static_cast<int>(status));
}

// clFFT keeps static state of its own that is destroyed at exit, possibly before a Context
// that is itself a static object. So the library is set up on the first plan, and an exit
// handler registered right after the setup (hence run before clFFT's own static destructors)
// destroys every plan still alive and tears clFFT down; plans destroyed later do nothing.
struct PlanRegistry {
  std::mutex mutex;
  std::set<clfftPlanHandle*> live;
  bool set_up = false;
  bool torn_down = false;
};

PlanRegistry& registry() {
  static PlanRegistry r;
  return r;
}

void tear_down_at_exit() {
  PlanRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (clfftPlanHandle* plan : r.live) {
    clfftDestroyPlan(plan);
    *plan = 0;
  }
  r.live.clear();
  clfftTeardown();
  r.torn_down = true;
}

void register_plan(clfftPlanHandle* plan) {
  PlanRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (r.torn_down) throw DeviceError("clFFT was already torn down (the process is exiting)");
  if (!r.set_up) {
    clfftSetupData setup;
    check_fft(clfftInitSetupData(&setup), "initialising its setup data");
    check_fft(clfftSetup(&setup), "setting up");
    std::atexit(tear_down_at_exit);
    r.set_up = true;
  }
  r.live.insert(plan);
}

void release_plan(clfftPlanHandle* plan) {
  PlanRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (r.live.erase(plan) && *plan) clfftDestroyPlan(plan);
  *plan = 0;
}

}  // namespace

bool fft_length_supported(int n) {
  if (n < 1) return false;
  for (int radix : {2, 3, 5, 7, 11, 13})
    while (n % radix == 0) n /= radix;
  return n == 1;
}

int fft_length_at_least(int n) { return bccspline::fft_length_at_least(n); }

FftPlan::FftPlan(cl::Context& context, cl::CommandQueue& queue, std::array<int, 3> dims)
    : FftPlan(context, queue, dims, false) {}

FftPlan::FftPlan(cl::Context& context, cl::CommandQueue& queue, RealLines lines)
    : FftPlan(context, queue, {lines.length, lines.count, 1}, true) {}

FftPlan::FftPlan(cl::Context& context, cl::CommandQueue& queue, std::array<int, 3> dims, bool real_lines)
    : dims_(dims) {
  if (real_lines && (dims[1] < 1 || dims[0] % 2 != 0))
    throw InvalidArgument("a batch of real lines needs at least one line of even length");
  for (int n : real_lines ? std::array<int, 3>{dims[0], 1, 1} : dims)
    if (!fft_length_supported(n))
      throw InvalidArgument("clFFT cannot transform length " + std::to_string(n) +
                  " (lengths must be products of 2, 3, 5, 7, 11 and 13)");
  const std::string size = real_lines
                               ? std::to_string(dims[1]) + " real lines of " + std::to_string(dims[0])
                               : std::to_string(dims[0]) + "×" + std::to_string(dims[1]) + "×" + std::to_string(dims[2]);
  register_plan(&plan_);
  std::size_t lengths[3] = {static_cast<std::size_t>(dims[0]), static_cast<std::size_t>(dims[1]),
                            static_cast<std::size_t>(dims[2])};
  clfftStatus created = clfftCreateDefaultPlan(&plan_, context(), real_lines ? CLFFT_1D : CLFFT_3D, lengths);
  if (created != CLFFT_SUCCESS) release_plan(&plan_);
  check_fft(created, "creating a " + size + " plan");
  check_fft(clfftSetPlanPrecision(plan_, CLFFT_SINGLE), "setting the precision");
  if (real_lines) {
    std::size_t unit = 1;
    check_fft(clfftSetLayout(plan_, CLFFT_HERMITIAN_INTERLEAVED, CLFFT_REAL), "setting the layout");
    check_fft(clfftSetResultLocation(plan_, CLFFT_OUTOFPLACE), "setting out-of-place");
    check_fft(clfftSetPlanBatchSize(plan_, lengths[1]), "setting the batch size");
    check_fft(clfftSetPlanInStride(plan_, CLFFT_1D, &unit), "setting the input stride");
    check_fft(clfftSetPlanOutStride(plan_, CLFFT_1D, &unit), "setting the output stride");
    check_fft(clfftSetPlanDistance(plan_, lengths[0] / 2 + 1, lengths[0]), "setting the line distances");
  } else {
    check_fft(clfftSetLayout(plan_, CLFFT_COMPLEX_INTERLEAVED, CLFFT_COMPLEX_INTERLEAVED), "setting the layout");
    check_fft(clfftSetResultLocation(plan_, CLFFT_INPLACE), "setting in-place");
  }
  // Raw sums both ways: callers apply the one normalisation their mathematics needs.
  check_fft(clfftSetPlanScale(plan_, CLFFT_FORWARD, 1.0f), "setting the forward scale");
  check_fft(clfftSetPlanScale(plan_, CLFFT_BACKWARD, 1.0f), "setting the backward scale");
  cl_command_queue q = queue();
  {
    // clFFT builds its generated kernels here; their compiler notes reach the user only if
    // the bake fails.
    QuietStderr quiet;
    const clfftStatus baked = clfftBakePlan(plan_, 1, &q, nullptr, nullptr);
    if (baked != CLFFT_SUCCESS) quiet.release();
    check_fft(baked, "baking the " + size + " plan");
  }
  std::size_t scratch_bytes = 0;
  check_fft(clfftGetTmpBufSize(plan_, &scratch_bytes), "querying the scratch size");
  if (scratch_bytes > 0) {
    cl_int status = CL_SUCCESS;
    scratch_ = cl::Buffer(context, CL_MEM_READ_WRITE, scratch_bytes, nullptr, &status);
    check(status, "allocating the FFT scratch buffer");
  }
}

FftPlan::~FftPlan() { release_plan(&plan_); }

void FftPlan::forward(cl::CommandQueue& queue, cl::Buffer& data) {
  transform(queue, data, nullptr, CLFFT_FORWARD, "running the forward transform");
}

void FftPlan::backward(cl::CommandQueue& queue, cl::Buffer& data) {
  transform(queue, data, nullptr, CLFFT_BACKWARD, "running the inverse transform");
}

void FftPlan::backward(cl::CommandQueue& queue, cl::Buffer& half_spectra, cl::Buffer& real_lines) {
  transform(queue, half_spectra, &real_lines, CLFFT_BACKWARD, "running the inverse transforms of the lines");
}

void FftPlan::transform(cl::CommandQueue& queue, cl::Buffer& data, cl::Buffer* out, clfftDirection direction,
                        const char* what) {
  cl_command_queue q = queue();
  cl_mem buffer = data();
  cl_mem output = out ? (*out)() : nullptr;
  cl_mem scratch = scratch_() ? scratch_() : nullptr;
  check_fft(clfftEnqueueTransform(plan_, direction, 1, &q, 0, nullptr, nullptr, &buffer, out ? &output : nullptr,
                                  scratch),
            what);
}

}  // namespace bccspline::detail

namespace bccspline {

detail::FftPlan& Context::Impl::fft_plan(std::array<int, 3> dims) {
  auto it = fft_plans_.find(dims);
  if (it != fft_plans_.end()) return *it->second;
  const std::string what =
      "clFFT plan " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
  announce_build(what, false, 0.0);
  auto start = std::chrono::steady_clock::now();
  auto plan = std::make_unique<detail::FftPlan>(context, queue, dims);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  build_seconds += seconds;
  announce_build(what, true, seconds);
  return *fft_plans_.emplace(dims, std::move(plan)).first->second;
}

detail::FftPlan& Context::Impl::fft_line_plan(int length, int count) {
  auto it = fft_line_plans_.find({length, count});
  if (it != fft_line_plans_.end()) return *it->second;
  const std::string what = "clFFT plan " + std::to_string(count) + " lines of " + std::to_string(length);
  announce_build(what, false, 0.0);
  auto start = std::chrono::steady_clock::now();
  auto plan = std::make_unique<detail::FftPlan>(context, queue, detail::FftPlan::RealLines{length, count});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  build_seconds += seconds;
  announce_build(what, true, seconds);
  return *fft_line_plans_.emplace(std::make_pair(length, count), std::move(plan)).first->second;
}

}  // namespace bccspline

namespace bccspline {

int fft_length_at_least(int n) {
  if (n < 1) n = 1;
  while (!detail::fft_length_supported(n)) ++n;
  return n;
}

}  // namespace bccspline
