#include "bccspline/reconstruct.hpp"

#include <cmath>

#include "bccspline/context.hpp"
#include "bccspline/derivative_table.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
#include "device/launch.hpp"
#include "filter/filter_program.hpp"
#include "filter/gradient_program.hpp"
#include "exact/exact_program.hpp"

namespace bccspline {
namespace {

std::vector<Point> to_points(const std::vector<float>& flat, std::size_t stride, std::size_t first) {
  std::vector<Point> p(flat.size() / stride);
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = {flat[stride * i + first], flat[stride * i + first + 1], flat[stride * i + first + 2]};
  return p;
}

void require_gradient(const Filter& filter) {
  if (filter.piecewise_constant())
    throw InvalidArgument("filter " + filter.name() +
                          " is piecewise constant: its gradient is zero wherever it exists, so neither method has "
                          "one; central_differences(points, offset) measures its steps");
}

void require_offset(double offset) {
  if (!(std::isfinite(offset) && offset > 0.0))
    throw InvalidArgument("the central differences' offset must be positive and finite (got " +
                          std::to_string(offset) + ")");
}

}  // namespace

struct Reconstructor::Impl {
  explicit Impl(const Filter& f) : filter(f) {}
  Context* context = nullptr;
  Context::Impl* cl = nullptr;
  Filter filter;
  KernelMethod method = KernelMethod::table;
  std::string options;
  detail::ExactProgram exact;  // the exact method's headers and data (exact_program)
  detail::DeviceVolume volume;
  double spacing = 0.0;  // h in double: offset h/2 is then exactly ½ in lattice units
  cl::Buffer table;
  float inv_spacing = 0.0f;
  int half_res = 0;
  // The table method's ∇f̃: ∂φ/∂y₀ tabulated at the kernel table's resolution, made on the first
  // gradients() call (a values-only caller does not pay for it).
  int table_resolution = 0;
  bool has_derivative = false;
  std::string derivative_options;
  cl::Buffer derivative;
  float derivative_inv_spacing = 0.0f;
  int derivative_half_res = 0;
  int derivative_plane_size = 0;

  void use_table(const KernelTable& t, Neighbours neighbours) {
    method = KernelMethod::table;
    options = detail::filter_build_options(t.filter) +
              (neighbours == Neighbours::table ? " -DTABLE_SUPPORT=1" : " -DTABLE_SUPPORT=0");
    table = cl->buffer(CL_MEM_READ_ONLY, t.values.size() * sizeof(float), "the kernel table of " + t.filter.name(),
                       t.values.data());
    inv_spacing = static_cast<float>(1.0 / t.layout.spacing());
    half_res = t.layout.resolution() / 2;
    table_resolution = t.layout.resolution();
  }

  void make_derivative() {
    if (has_derivative) return;
    // automatic: the exact derivative where the filter has one on the host, FFT otherwise; the
    // error figures' analytic gradients (error_figures.cpp) use the same table.
    use_derivative(tabulate_derivative(*context, filter, {table_resolution, TableMethod::automatic}));
  }

  void use_derivative(const DerivativeTable& d) {
    derivative_options = detail::gradient_build_options(filter);
    derivative = cl->buffer(CL_MEM_READ_ONLY, d.bytes(), "the derivative table of " + filter.name(), d.values.data());
    derivative_inv_spacing = static_cast<float>(1.0 / d.layout.spacing());
    derivative_half_res = d.layout.resolution() / 2;
    derivative_plane_size = static_cast<int>(d.layout.plane_size());
    has_derivative = true;
  }

  // Runs `table_kernel` (cl/reconstruct.cl) or `exact_kernel` (cl/reconstruct_exact.cl) over the
  // points, writing `components` values of type T per point.
  template <class T>
  std::vector<T> run(const char* table_kernel, const char* exact_kernel, const Point* points, std::size_t count,
                     int components) {
    const auto n = static_cast<std::size_t>(components);
    if (method == KernelMethod::exact)
      return detail::run_over_points<T>(*cl, {kernels::reconstruct_exact_cl, exact.options, exact_kernel, &exact.headers,
                                                  exact.points_per_item},
                                        points, count, n, "the reconstruction results", volume.samples, volume.dims,
                                        volume.origin_h, exact.data);
    return detail::run_over_points<T>(*cl, {kernels::reconstruct_cl, options, table_kernel}, points, count, n,
                                      "the reconstruction results", volume.samples, volume.dims, volume.origin_h,
                                      table, inv_spacing, half_res);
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
  m.context = &context;
  m.cl = &detail::impl_of(context);
  m.volume = detail::DeviceVolume(*m.cl, volume, table.filter);
  m.spacing = volume.spacing;
  m.use_table(table, neighbours);
}

Reconstructor::Reconstructor(Context& context, const Filter& filter, const Volume& volume, KernelMethod method,
                             const TableOptions& table_options)
    : impl_(std::make_unique<Impl>(filter)) {
  Impl& m = *impl_;
  m.context = &context;
  m.cl = &detail::impl_of(context);
  const KernelMethod resolved = resolve_kernel_method(context, filter, method);  // bad input before any device work
  if (resolved == KernelMethod::table) resolve_table_method(filter, table_options);
  m.volume = detail::DeviceVolume(*m.cl, volume, filter);
  m.spacing = volume.spacing;
  if (resolved == KernelMethod::table) {
    m.use_table(tabulate(context, filter, table_options), Neighbours::table);
  } else {
    m.method = KernelMethod::exact;
    m.exact = detail::exact_program(*m.cl, filter);  // the data of a data-driven filter, uploaded once
  }
}

Reconstructor::~Reconstructor() = default;
Reconstructor::Reconstructor(Reconstructor&&) noexcept = default;
Reconstructor& Reconstructor::operator=(Reconstructor&&) noexcept = default;

KernelMethod Reconstructor::method() const { return impl_->method; }

std::vector<float> Reconstructor::values(const std::vector<Point>& points) { return values(points.data(), points.size()); }

std::vector<float> Reconstructor::values(const Point* points, std::size_t count) {
  return impl_->run<float>("reconstruct_values", "exact_values", points, count, 1);
}

void Reconstructor::use_derivative_table(const DerivativeTable& table) {
  Impl& m = *impl_;
  if (m.method != KernelMethod::table)
    throw InvalidArgument("use_derivative_table: the reconstructor uses the exact method, which needs no derivative table");
  if (!(table.filter == m.filter) || table.layout.resolution() != m.table_resolution)
    throw InvalidArgument("use_derivative_table: a derivative table of " + table.filter.name() + " at resolution " +
                          std::to_string(table.layout.resolution()) + " does not serve a reconstructor of " +
                          m.filter.name() + " at resolution " + std::to_string(m.table_resolution));
  m.use_derivative(table);
}

std::vector<Point> Reconstructor::gradients(const std::vector<Point>& points) {
  return gradients(points.data(), points.size());
}

std::vector<Point> Reconstructor::gradients(const Point* points, std::size_t count) {
  Impl& m = *impl_;
  if (m.method == KernelMethod::exact) return values_and_gradients(points, count).second;
  require_gradient(m.filter);
  if (count == 0) return {};  // no derivative table for no points
  m.make_derivative();
  return to_points(detail::run_over_points<float>(
                       *m.cl, {kernels::gradient_cl, m.derivative_options, "reconstruct_analytic_gradients"}, points,
                       count, 3, "the gradients", m.volume.samples, m.volume.dims, m.volume.origin_h, m.derivative,
                       m.derivative_inv_spacing, m.derivative_half_res, m.derivative_plane_size),
                   3, 0);
}

std::pair<std::vector<float>, std::vector<Point>> Reconstructor::values_and_gradients(const std::vector<Point>& points) {
  return values_and_gradients(points.data(), points.size());
}

std::pair<std::vector<float>, std::vector<Point>> Reconstructor::values_and_gradients(const Point* points,
                                                                                      std::size_t count) {
  Impl& m = *impl_;
  require_gradient(m.filter);
  if (m.method != KernelMethod::exact) return {values(points, count), gradients(points, count)};
  std::vector<float> flat = m.run<float>(nullptr, "exact_values_gradients", points, count, 4);
  std::vector<float> v(count);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = flat[4 * i];
  return {std::move(v), to_points(flat, 4, 1)};
}

std::vector<Point> Reconstructor::central_differences(const std::vector<Point>& points, double offset) {
  return central_differences(points.data(), points.size(), offset);
}

std::vector<Point> Reconstructor::central_differences(const Point* points, std::size_t count, double offset) {
  Impl& m = *impl_;
  require_offset(offset);
  if (m.method == KernelMethod::table) {
    // In the kernel the offset is added to the lattice coordinates (x − o)/h, so that offset h/2
    // shifts them by exactly ½ and the divisor 2·(h/2) is h itself.
    return to_points(detail::run_over_points<float>(*m.cl, {kernels::reconstruct_cl, m.options,
                                                            "reconstruct_central_differences"},
                                                    points, count, 3, "the central differences", m.volume.samples,
                                                    m.volume.dims, m.volume.origin_h, m.table, m.inv_spacing,
                                                    m.half_res, static_cast<float>(offset / m.spacing),
                                                    static_cast<float>(2.0 * offset)),
                     3, 0);
  }
  // The exact method from its values at the six points x ± offset·e_d, in one launch: a
  // kernel of its own would be one more copy of the exact kernel to build.
  std::vector<Point> shifted;
  shifted.reserve(6 * count);
  const auto s = static_cast<float>(offset);
  for (std::size_t i = 0; i < count; ++i)
    for (int d = 0; d < 3; ++d)
      for (float sign : {1.0f, -1.0f}) {
        Point q = points[i];
        q[d] += sign * s;
        shifted.push_back(q);
      }
  const std::vector<float> w = values(shifted);
  std::vector<Point> g(count);
  for (std::size_t i = 0; i < count; ++i)
    for (int d = 0; d < 3; ++d)
      g[i][d] = static_cast<float>((w[6 * i + 2 * d] - w[6 * i + 2 * d + 1]) / (2.0 * offset));
  return g;
}

std::vector<int> Reconstructor::neighbour_counts(const std::vector<Point>& points) {
  return impl_->run<int>("count_neighbours", "exact_neighbour_counts", points.data(), points.size(), 1);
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

std::vector<float> evaluate_kernel(Context& context, const Filter& filter, const std::vector<Point>& points,
                                   KernelMethod method, const TableOptions& table_options) {
  if (resolve_kernel_method(context, filter, method) == KernelMethod::table) {
    resolve_table_method(filter, table_options);
    if (points.empty()) return {};
    return lookup_table(context, tabulate(context, filter, table_options), points);
  }
  if (points.empty()) return {};  // no data upload for no points
  Context::Impl& cl = detail::impl_of(context);
  const detail::ExactProgram p = detail::exact_program(cl, filter);
  return detail::run_over_points<float>(cl, {kernels::reconstruct_exact_cl, p.options, "exact_kernel_values", &p.headers},
                                        points, 1, "the kernel values", p.data);
}

std::vector<Point> evaluate_kernel_gradients(Context& context, const Filter& filter, const std::vector<Point>& points) {
  resolve_kernel_method(filter, KernelMethod::exact);
  require_gradient(filter);
  if (points.empty()) return {};
  Context::Impl& cl = detail::impl_of(context);
  const detail::ExactProgram p = detail::exact_program(cl, filter);
  return to_points(detail::run_over_points<float>(cl, {kernels::reconstruct_exact_cl, p.options, "exact_kernel_gradients",
                                                       &p.headers},
                                                  points, 3, "the kernel gradients", p.data),
                   3, 0);
}

}  // namespace bccspline
