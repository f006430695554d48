#include "device_runs.hpp"

#include <chrono>

#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/launch.hpp"
#include "filter/filter_program.hpp"
#include "reconstruct/exact_program.hpp"
#include "bench_kernel_sources.hpp"
#include "timing.hpp"


namespace bccspline::bench {
namespace {

constexpr int lookups_per_item = 8;  // LOOKUPS in lookup_raw.cl
constexpr std::size_t group = 64;

cl::NDRange padded(std::size_t n) { return cl::NDRange((n + group - 1) / group * group); }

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
  cl::Kernel kernel;
  // Kept alive while the kernel may run: setting a kernel argument does not retain the buffer.
  cl::Buffer volume, table, points, result;
  detail::ExactProgram exact;  // the exact method's options, headers and data array
  std::size_t count = 0;
};

DeviceReconstruction::DeviceReconstruction(Context& context, const KernelTable& table, const Volume& volume,
                                           const std::vector<Point>& points, bool box_loop)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.cl = &detail::impl_of(context);
  m.count = points.size();
  // The arguments of reconstruct_values in cl/reconstruct.cl, as Reconstructor sets them.
  const std::string options = detail::filter_build_options(table.filter);
  m.kernel = box_loop ? m.cl->kernel(bench_kernels::box_loop_cl, options, "reconstruct_values_box_loop")
                      : m.cl->kernel(kernels::reconstruct_cl, options, "reconstruct_values");
  m.volume = m.cl->buffer(CL_MEM_READ_ONLY, volume.samples.size() * sizeof(float), "the volume",
                              volume.samples.data());
  m.table = m.cl->buffer(CL_MEM_READ_ONLY, table.bytes(), "the kernel table", table.values.data());
  m.points = m.cl->buffer(CL_MEM_READ_ONLY, points.size() * sizeof(Point), "the points", points.data());
  m.result = m.cl->buffer(CL_MEM_WRITE_ONLY, points.size() * sizeof(float), "the values");
  detail::set_args(m.kernel, m.volume, cl_int4{{volume.dims[0], volume.dims[1], volume.dims[2], 0}},
                   cl_float4{{static_cast<float>(volume.origin[0]), static_cast<float>(volume.origin[1]),
                              static_cast<float>(volume.origin[2]), static_cast<float>(volume.spacing)}},
                   m.table, static_cast<float>(1.0 / table.layout.spacing()), table.layout.resolution() / 2, m.points,
                   m.result, static_cast<cl_uint>(points.size()));
}

DeviceReconstruction::DeviceReconstruction(Context& context, const Filter& filter, const Volume& volume,
                                           const std::vector<Point>& points, bool data_form)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.cl = &detail::impl_of(context);
  m.count = points.size();
  const detail::ExactData* data = data_form ? detail::exact_data_of(filter.name()) : nullptr;
  if (data_form && !data) throw Error("filter " + filter.name() + " has no data form");
  m.exact = detail::exact_program(*m.cl, filter, false, data);
  m.kernel = m.cl->kernel(kernels::reconstruct_exact_cl, m.exact.options, "exact_values", m.exact.headers);
  m.volume = m.cl->buffer(CL_MEM_READ_ONLY, volume.samples.size() * sizeof(float), "the volume",
                          volume.samples.data());
  m.points = m.cl->buffer(CL_MEM_READ_ONLY, points.size() * sizeof(Point), "the points", points.data());
  m.result = m.cl->buffer(CL_MEM_WRITE_ONLY, points.size() * sizeof(float), "the values");
  detail::set_args(m.kernel, m.volume, cl_int4{{volume.dims[0], volume.dims[1], volume.dims[2], 0}},
                   cl_float4{{static_cast<float>(volume.origin[0]), static_cast<float>(volume.origin[1]),
                              static_cast<float>(volume.origin[2]), static_cast<float>(volume.spacing)}},
                   m.exact.data, m.points, m.result, static_cast<cl_uint>(points.size()));
}

DeviceReconstruction::~DeviceReconstruction() = default;

double DeviceReconstruction::seconds(int repeats) {
  return run_seconds(*impl_->cl, impl_->kernel, padded(impl_->count), repeats, "reconstruct_values");
}

double DeviceReconstruction::seconds_once() {
  return run_seconds(*impl_->cl, impl_->kernel, padded(impl_->count), 1, "reconstruct_values", false);
}

std::vector<float> DeviceReconstruction::values() {
  std::vector<float> v(impl_->count);
  detail::read(*impl_->cl, impl_->result, v, "the values");
  return v;
}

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
