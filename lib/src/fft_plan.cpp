#include "fft_plan.hpp"

#include <chrono>
#include <string>

#include "bccspline/error.hpp"
#include "context_impl.hpp"

namespace bccspline::detail {
namespace {

void check_fft(clfftStatus status, const std::string& what) {
  if (status != CLFFT_SUCCESS)
    throw Error("clFFT failed " + what + ": status " + std::to_string(static_cast<int>(status)) +
                (static_cast<int>(status) < 0 ? std::string(" (") + status_name(status) + ")" : ""));
}

// clFFT needs one process-wide setup before its first plan, and a teardown at exit.
struct ClfftLibrary {
  ClfftLibrary() {
    clfftSetupData setup;
    check_fft(clfftInitSetupData(&setup), "initialising its setup data");
    check_fft(clfftSetup(&setup), "setting up");
  }
  ~ClfftLibrary() { clfftTeardown(); }
};

void ensure_clfft_setup() { static ClfftLibrary library; }

}  // namespace

FftPlan::FftPlan(cl::Context& context, cl::CommandQueue& queue, int n) {
  ensure_clfft_setup();
  std::size_t lengths[3] = {static_cast<std::size_t>(n), static_cast<std::size_t>(n),
                            static_cast<std::size_t>(n)};
  check_fft(clfftCreateDefaultPlan(&plan_, context(), CLFFT_3D, lengths), "creating a 3D plan");
  check_fft(clfftSetPlanPrecision(plan_, CLFFT_SINGLE), "setting the precision");
  check_fft(clfftSetLayout(plan_, CLFFT_COMPLEX_INTERLEAVED, CLFFT_COMPLEX_INTERLEAVED), "setting the layout");
  check_fft(clfftSetResultLocation(plan_, CLFFT_INPLACE), "setting in-place");
  check_fft(clfftSetPlanScale(plan_, CLFFT_BACKWARD, 1.0f), "setting the backward scale");
  cl_command_queue q = queue();
  check_fft(clfftBakePlan(plan_, 1, &q, nullptr, nullptr), "baking the plan");
  std::size_t scratch_bytes = 0;
  check_fft(clfftGetTmpBufSize(plan_, &scratch_bytes), "querying the scratch size");
  if (scratch_bytes > 0) {
    cl_int status = CL_SUCCESS;
    scratch_ = cl::Buffer(context, CL_MEM_READ_WRITE, scratch_bytes, nullptr, &status);
    check(status, "allocating the FFT scratch buffer");
  }
}

FftPlan::~FftPlan() {
  if (plan_) clfftDestroyPlan(&plan_);
}

void FftPlan::backward(cl::CommandQueue& queue, cl::Buffer& data) {
  cl_command_queue q = queue();
  cl_mem buffer = data();
  cl_mem scratch = scratch_() ? scratch_() : nullptr;
  check_fft(clfftEnqueueTransform(plan_, CLFFT_BACKWARD, 1, &q, 0, nullptr, nullptr, &buffer, nullptr,
                                  scratch),
            "running the inverse transform");
}

}  // namespace bccspline::detail

namespace bccspline {

detail::FftPlan& Context::Impl::fft_plan(int n) {
  auto it = fft_plans_.find(n);
  if (it != fft_plans_.end()) return *it->second;
  auto start = std::chrono::steady_clock::now();
  auto plan = std::make_unique<detail::FftPlan>(context, queue, n);
  build_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return *fft_plans_.emplace(n, std::move(plan)).first->second;
}

}  // namespace bccspline
