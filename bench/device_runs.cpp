#include "device_runs.hpp"

#include <chrono>

#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/launch.hpp"
#include "filter/filter_program.hpp"
#include "exact/exact_program.hpp"
#include "reconstruct/resident_reconstruction.hpp"
#include "bench_kernel_sources.hpp"
#include "timing.hpp"


namespace bccspline::bench {
namespace {

constexpr int lookups_per_item = 8;  // LOOKUPS in lookup_raw.cl


double run_seconds(Context::Impl& cl, cl::Kernel& k, cl::NDRange global, int repeats, const char* what,
                   bool warm_up = true) {
  return median_seconds(
      repeats,
      [&] {
        detail::run(cl, k, global);  // names the kernel if it fails
        detail::check(cl.queue.finish(), std::string("finishing ") + what);
      },
      warm_up);
}

}  // namespace

struct RawLookups::Impl {
  Context::Impl* cl = nullptr;
  cl::Kernel kernel;
  cl::Buffer table, out;  // kept alive while the kernel may run
  std::size_t items = 0;
};

RawLookups::RawLookups(Context& context, const KernelTable& table, const std::string& pattern, bool lanes,
                       long long lookups)
    : impl_(std::make_unique<Impl>()) {
  if (pattern != "coherent" && pattern != "random") throw Error("unknown lookup pattern '" + pattern + "'");
  Impl& m = *impl_;
  m.cl = &detail::impl_of(context);
  // Whole layers of the 256 × 256 raster of lookup_coherent.
  const long long layers = std::max(1LL, lookups / lookups_per_item / 65536);
  m.items = static_cast<std::size_t>(layers) * 65536;
  const std::string name = "lookup_" + pattern + (lanes ? "" : "_scalar");
  m.kernel = m.cl->kernel(bench_kernels::lookup_raw_cl, "", name.c_str());
  m.table = m.cl->buffer(CL_MEM_READ_ONLY, table.bytes(), "the kernel table", table.values.data());
  m.out = m.cl->buffer(CL_MEM_WRITE_ONLY, m.items * sizeof(float), "the lookup sums");
  detail::set_args(m.kernel, m.table, static_cast<float>(1.0 / table.layout.spacing()), table.layout.resolution() / 2,
                   static_cast<float>(table.filter.half_width()), static_cast<int>(layers), m.out);
}

RawLookups::~RawLookups() = default;

double RawLookups::seconds_once() {
  return run_seconds(*impl_->cl, impl_->kernel, cl::NDRange(impl_->items), 1, "the raw lookups", false);
}

double RawLookups::rate(int repeats) {
  return lookups_per_pass() /
         run_seconds(*impl_->cl, impl_->kernel, cl::NDRange(impl_->items), repeats, "the raw lookups", true);
}

double RawLookups::lookups_per_pass() const { return static_cast<double>(impl_->items) * lookups_per_item; }

struct DeviceReconstruction::Impl {
  Context::Impl* cl = nullptr;
  std::unique_ptr<detail::ResidentReconstruction> pass;
};

DeviceReconstruction::DeviceReconstruction(Context& context, const KernelTable& table, const Volume& volume,
                                           const std::vector<Point>& points, bool box_loop)
    : impl_(std::make_unique<Impl>()) {
  impl_->cl = &detail::impl_of(context);
  impl_->pass = box_loop ? std::make_unique<detail::ResidentReconstruction>(*impl_->cl, table, volume, points,
                                                                            &bench_kernels::box_loop_cl,
                                                                            "reconstruct_values_box_loop")
                         : std::make_unique<detail::ResidentReconstruction>(*impl_->cl, table, volume, points);
}

DeviceReconstruction::DeviceReconstruction(Context& context, const Filter& filter, const Volume& volume,
                                           const std::vector<Point>& points, bool data_form, bool per_neighbour)
    : impl_(std::make_unique<Impl>()) {
  impl_->cl = &detail::impl_of(context);
  const detail::ExactData* data = data_form ? detail::exact_data_of(filter.name()) : nullptr;
  if (data_form && !data) throw Error("filter " + filter.name() + " has no data form");
  impl_->pass = std::make_unique<detail::ResidentReconstruction>(*impl_->cl, filter, volume, points, data, per_neighbour);
}

DeviceReconstruction::~DeviceReconstruction() = default;

double DeviceReconstruction::seconds(int repeats) {
  return median_seconds(repeats, [&] { impl_->pass->seconds_once(); });
}

double DeviceReconstruction::seconds_once() { return impl_->pass->seconds_once(); }

std::vector<float> DeviceReconstruction::values() { return impl_->pass->values(); }

double clfft_backward_seconds(Context& context, int n, int repeats) {
  Context::Impl& cl = detail::impl_of(context);
  detail::FftPlan& plan = cl.fft_plan({n, n, n});
  const std::size_t bytes = static_cast<std::size_t>(n) * n * n * 2 * sizeof(float);
  std::vector<float> zeros(static_cast<std::size_t>(n) * n * n * 2, 0.0f);
  cl::Buffer grid = cl.buffer(CL_MEM_READ_WRITE, bytes, "the FFT grid", zeros.data());
  return median_seconds(repeats, [&] {
    plan.backward(cl.queue, grid);
    detail::check(cl.queue.finish(), "finishing the FFT");
  });
}

}  // namespace bccspline::bench
