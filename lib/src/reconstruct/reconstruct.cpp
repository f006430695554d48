#include "bccspline/reconstruct.hpp"

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
#include "device/launch.hpp"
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
    return detail::run_over_points<T>(*cl, {kernels::reconstruct_cl, options, kernel_name}, points,
                                      static_cast<std::size_t>(components), "the reconstruction results",
                                      volume.samples, volume.dims, volume.origin_h, table, inv_spacing, half_res);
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
  if (points.empty()) return {};  // no table upload for no points
  Context::Impl& cl = detail::impl_of(context);
  cl::Buffer t = cl.buffer(CL_MEM_READ_ONLY, table.values.size() * sizeof(float),
                           "the kernel table of " + table.filter.name(), table.values.data());
  return detail::run_over_points<float>(cl, {kernels::table_lookup_cl, detail::filter_build_options(table.filter),
                                             "lookup_table"},
                                        points, 1, "the lookup results", t,
                                        static_cast<float>(1.0 / table.layout.spacing()),
                                        table.layout.resolution() / 2);
}

}  // namespace bccspline
