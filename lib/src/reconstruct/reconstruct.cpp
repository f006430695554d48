#include "bccspline/reconstruct.hpp"

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
#include "filter/filter_program.hpp"

namespace bccspline {

struct Reconstructor::Impl {
  explicit Impl(const Filter& f) : filter(f) {}
  Context::Impl* cl = nullptr;
  Filter filter;
  std::string options;
  detail::DeviceVolume volume;
  cl::Buffer table;
  float inv_spacing = 0.0f;
  int half_res = 0;

  // Runs `kernel_name` over the points, writing `components` values of type T per point.
  template <class T>
  std::vector<T> run(const char* kernel_name, const std::vector<Point>& points, int components) {
    const cl::NDRange range = detail::point_range(points.size());
    std::vector<T> out(points.size() * components);
    if (points.empty()) return out;
    cl::Kernel k = cl->kernel(kernels::reconstruct_cl, options, kernel_name);
    cl::Buffer in = cl->buffer(CL_MEM_READ_ONLY, points.size() * sizeof(Point), "the query points", points.data());
    cl::Buffer result = cl->buffer(CL_MEM_WRITE_ONLY, out.size() * sizeof(T), "the reconstruction results");
    k.setArg(0, volume.samples);
    k.setArg(1, volume.dims);
    k.setArg(2, volume.origin_h);
    k.setArg(3, table);
    k.setArg(4, inv_spacing);
    k.setArg(5, half_res);
    k.setArg(6, in);
    k.setArg(7, result);
    k.setArg(8, static_cast<cl_uint>(points.size()));
    detail::check(cl->queue.enqueueNDRangeKernel(k, cl::NullRange, range),
                  std::string("running ") + kernel_name);
    detail::check(cl->queue.enqueueReadBuffer(result, CL_TRUE, 0, out.size() * sizeof(T), out.data()),
                  "reading the reconstruction results");
    return out;
  }
};

std::string to_string(Neighbours neighbours) { return neighbours == Neighbours::table ? "table" : "filter"; }

Neighbours parse_neighbours(const std::string& name) {
  if (name == "table") return Neighbours::table;
  if (name == "filter") return Neighbours::filter;
  throw InvalidArgument("unknown neighbour set '" + name + "' (expected table or filter)");
}

Reconstructor::Reconstructor(Context& context, const KernelTable& table, const Volume& volume, Neighbours neighbours)
    : impl_(std::make_unique<Impl>(table.filter)) {
  Impl& m = *impl_;
  m.cl = &detail::impl_of(context);
  m.volume = detail::DeviceVolume(*m.cl, volume, table.filter);
  m.options = detail::filter_build_options(table.filter) +
              (neighbours == Neighbours::table ? " -DTABLE_SUPPORT=1" : " -DTABLE_SUPPORT=0");
  m.table = m.cl->buffer(CL_MEM_READ_ONLY, table.values.size() * sizeof(float),
                         "the kernel table of " + table.filter.name(), table.values.data());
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
  const cl::NDRange range = detail::point_range(points.size());
  std::vector<float> out(points.size());
  if (points.empty()) return out;
  Context::Impl& cl = detail::impl_of(context);
  cl::Kernel k = cl.kernel(kernels::table_lookup_cl,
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
  detail::check(cl.queue.enqueueNDRangeKernel(k, cl::NullRange, range), "running lookup_table");
  detail::check(cl.queue.enqueueReadBuffer(result, CL_TRUE, 0, out.size() * sizeof(float), out.data()),
                "reading the lookup results");
  return out;
}

}  // namespace bccspline
