#include "bccspline/reconstruct.hpp"

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "context_impl.hpp"
#include "filter_program.hpp"

namespace bccspline {
namespace {

void check_lattice(const KernelTable& table, const Volume& volume) {
  if (table.filter.lattice() != volume.lattice)
    throw Error("filter " + table.filter.name() + " reconstructs " + to_string(table.filter.lattice()) +
                " data, but the volume is " + to_string(volume.lattice));
}

void check_points(const std::vector<Point>& points) {
  if (points.size() > 0xffffffffu) throw Error("too many points for one reconstruction call");
}

// Rounds a global size up to a multiple of the work-group size PoCL would pick by itself:
// PoCL cannot run non-uniform work-groups, and kernels guard against g ≥ count.
cl::NDRange padded(std::size_t n) {
  const std::size_t group = 64;
  return cl::NDRange(std::max<std::size_t>(group, (n + group - 1) / group * group));
}

}  // namespace

struct Reconstructor::Impl {
  explicit Impl(const Filter& f) : filter(f) {}
  Context::Impl* cl = nullptr;
  Filter filter;
  std::string options;
  cl::Buffer volume;
  cl::Buffer table;
  cl_int4 dims{};
  cl_float4 origin_h{};
  float inv_spacing = 0.0f;
  int half_res = 0;

  // Runs `kernel_name` over the points, writing `components` values of type T per point.
  template <class T>
  std::vector<T> run(const char* kernel_name, const std::vector<Point>& points, int components) {
    check_points(points);
    std::vector<T> out(points.size() * components);
    if (points.empty()) return out;
    cl::Kernel k = cl->kernel("reconstruct.cl", kernels::reconstruct_cl, options, kernel_name);
    cl::Buffer in = cl->buffer(CL_MEM_READ_ONLY, points.size() * sizeof(Point), "the query points", points.data());
    cl::Buffer result = cl->buffer(CL_MEM_WRITE_ONLY, out.size() * sizeof(T), "the reconstruction results");
    k.setArg(0, volume);
    k.setArg(1, dims);
    k.setArg(2, origin_h);
    k.setArg(3, table);
    k.setArg(4, inv_spacing);
    k.setArg(5, half_res);
    k.setArg(6, in);
    k.setArg(7, result);
    k.setArg(8, static_cast<cl_uint>(points.size()));
    detail::check(cl->queue.enqueueNDRangeKernel(k, cl::NullRange, padded(points.size())),
                  std::string("running ") + kernel_name);
    detail::check(cl->queue.enqueueReadBuffer(result, CL_TRUE, 0, out.size() * sizeof(T), out.data()),
                  "reading the reconstruction results");
    return out;
  }
};

Reconstructor::Reconstructor(Context& context, const KernelTable& table, const Volume& volume)
    : impl_(std::make_unique<Impl>(table.filter)) {
  volume.validate();
  check_lattice(table, volume);
  Impl& m = *impl_;
  m.cl = &context.impl();
  m.options = detail::filter_build_options(table.filter);
  m.volume = m.cl->buffer(CL_MEM_READ_ONLY, volume.samples.size() * sizeof(float), "the volume samples",
                          volume.samples.data());
  m.table = m.cl->buffer(CL_MEM_READ_ONLY, table.values.size() * sizeof(float),
                         "the kernel table of " + table.filter.name(), table.values.data());
  m.dims = {{volume.dims[0], volume.dims[1], volume.dims[2], 0}};
  m.origin_h = {{static_cast<float>(volume.origin[0]), static_cast<float>(volume.origin[1]),
                 static_cast<float>(volume.origin[2]), static_cast<float>(volume.spacing)}};
  m.inv_spacing = static_cast<float>(1.0 / table.layout.spacing());
  m.half_res = table.layout.resolution() / 2;
}

Reconstructor::~Reconstructor() = default;
Reconstructor::Reconstructor(Reconstructor&&) noexcept = default;
Reconstructor& Reconstructor::operator=(Reconstructor&&) noexcept = default;

std::vector<float> Reconstructor::values(const std::vector<Point>& points) {
  return impl_->run<float>("reconstruct_values", points, 1);
}

std::vector<Point> Reconstructor::gradients(const std::vector<Point>& points) {
  std::vector<float> flat = impl_->run<float>("reconstruct_gradients", points, 3);
  std::vector<Point> g(points.size());
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return g;
}

std::vector<int> Reconstructor::neighbour_counts(const std::vector<Point>& points) {
  return impl_->run<int>("count_neighbours", points, 1);
}

std::vector<float> lookup_table(Context& context, const KernelTable& table, const std::vector<Point>& points) {
  check_points(points);
  std::vector<float> out(points.size());
  if (points.empty()) return out;
  Context::Impl& cl = context.impl();
  cl::Kernel k = cl.kernel("table_lookup.cl", kernels::table_lookup_cl,
                           detail::filter_build_options(table.filter), "lookup_table");
  cl::Buffer t = cl.buffer(CL_MEM_READ_ONLY, table.values.size() * sizeof(float),
                           "the kernel table of " + table.filter.name(), table.values.data());
  cl::Buffer in = cl.buffer(CL_MEM_READ_ONLY, points.size() * sizeof(Point), "the query points", points.data());
  cl::Buffer result = cl.buffer(CL_MEM_WRITE_ONLY, out.size() * sizeof(float), "the lookup results");
  k.setArg(0, t);
  k.setArg(1, static_cast<float>(1.0 / table.layout.spacing()));
  k.setArg(2, table.layout.resolution() / 2);
  k.setArg(3, in);
  k.setArg(4, result);
  k.setArg(5, static_cast<cl_uint>(points.size()));
  detail::check(cl.queue.enqueueNDRangeKernel(k, cl::NullRange, padded(points.size())), "running lookup_table");
  detail::check(cl.queue.enqueueReadBuffer(result, CL_TRUE, 0, out.size() * sizeof(float), out.data()),
                "reading the lookup results");
  return out;
}

}  // namespace bccspline
