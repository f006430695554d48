// Reconstruction at arbitrary points: f̃ and ∇f̃.
#include "bindings.hpp"

#include "bccspline/advanced/method_figures.hpp"

#include <pybind11/stl.h>

#include <cstring>
#include <optional>

namespace bccspline::python {

std::vector<Point> points_from(const py::array_t<float, py::array::c_style>& points) {
  if (points.ndim() != 2 || points.shape(1) != 3)
    throw InvalidArgument("points must be an array of shape (n, 3)");
  std::vector<Point> list(static_cast<std::size_t>(points.shape(0)));
  if (!list.empty()) std::memcpy(list.data(), points.data(), list.size() * sizeof(Point));
  return list;
}

namespace {

// A Reconstructor with the context it runs on (kept alive with it) and what it was built from.
struct ReconstructorHandle {
  SharedContext context;
  Filter filter;
  Prefilter prefilter;
  Boundary boundary;
  std::optional<Reconstructor> reconstructor;
};

std::shared_ptr<ReconstructorHandle> make_reconstructor(SharedContext context, py::handle filter_arg,
                                                        const VolumeHandle& volume, const std::string& method_name,
                                                        const std::string& prefilter_name, int table_size,
                                                        const std::string& boundary_name) {
  const Filter filter = filter_from(filter_arg);
  const KernelMethod method = parse_kernel_method(method_name);
  const Prefilter prefilter_kind = parse_prefilter(prefilter_name);
  const Boundary boundary = parse_boundary(boundary_name);
  auto handle = std::make_shared<ReconstructorHandle>(ReconstructorHandle{context, filter, prefilter_kind, boundary, {}});
  check_lattice(filter, volume.volume);
  const TableOptions table_options = table_options_of(table_size);
  DeviceWork work(*context);
  Context& c = context->context;
  if (prefilter_kind == Prefilter::none && boundary == Boundary::mirror) {
    handle->reconstructor.emplace(c, filter, volume.volume, method, table_options);
  } else {
    // The coefficients from the table the reconstruction will use, so that interpolation meets
    // f̃(q) = f(q) to rounding for the table method too (prefilter.hpp).
    // The exact method's coefficients divide by its own lattice values (no table is made).
    if (resolve_kernel_method(c, filter, method) == KernelMethod::table) {
      KernelTable table = tabulate(c, filter, table_options);
      handle->reconstructor.emplace(c, table, prefilter(c, volume.volume, table, prefilter_kind, boundary));
    } else {
      handle->reconstructor.emplace(c, filter, prefilter(c, volume.volume, filter, prefilter_kind, boundary),
                                    KernelMethod::exact);
    }
  }
  return handle;
}

std::shared_ptr<TablesHandle> make_tables(SharedContext context, py::handle filter_arg, int table_size,
                                          bool derivative) {
  const Filter filter = filter_from(filter_arg);
  const TableOptions options = table_options_of(table_size);
  resolve_table_method(filter, options);  // bad input before any device work
  if (derivative && filter.piecewise_constant())
    throw InvalidArgument("filter " + filter.name() + " has no derivative table: its gradient is zero wherever it exists");
  DeviceWork work(*context);
  Context& c = context->context;
  auto handle = std::make_shared<TablesHandle>(TablesHandle{filter, table_size, tabulate(c, filter, options), {}});
  if (derivative) handle->derivative = tabulate_derivative(c, filter, {table_size, TableMethod::automatic});
  return handle;
}

std::shared_ptr<ReconstructorHandle> reconstructor_from_tables(SharedContext context, const TablesHandle& tables,
                                                               const VolumeHandle& volume,
                                                               const std::string& prefilter_name,
                                                               const std::string& boundary_name) {
  const Prefilter prefilter_kind = parse_prefilter(prefilter_name);
  const Boundary boundary = parse_boundary(boundary_name);
  check_lattice(tables.filter, volume.volume);
  auto handle =
      std::make_shared<ReconstructorHandle>(ReconstructorHandle{context, tables.filter, prefilter_kind, boundary, {}});
  DeviceWork work(*context);
  Context& c = context->context;
  if (prefilter_kind == Prefilter::none && boundary == Boundary::mirror)
    handle->reconstructor.emplace(c, tables.table, volume.volume);
  else
    handle->reconstructor.emplace(c, tables.table, prefilter(c, volume.volume, tables.table, prefilter_kind, boundary));
  if (tables.derivative) handle->reconstructor->use_derivative_table(*tables.derivative);
  return handle;
}

// One of the reconstructor's per-point calls on the device (GIL released), the points read in
// place from the numpy array (float32, C order: (n, 3) floats are n Points), the result handed to
// numpy as (n,) or (n, 3) float32 without a copy.
template <typename T, std::vector<T> (Reconstructor::*call)(const Point*, std::size_t), int columns>
py::array_t<float> at_points(ReconstructorHandle& h, const py::array_t<float, py::array::c_style>& points) {
  if (points.ndim() != 2 || points.shape(1) != 3) throw InvalidArgument("points must be an array of shape (n, 3)");
  static_assert(sizeof(Point) == 3 * sizeof(float), "a Point is three packed floats");
  const auto count = static_cast<std::size_t>(points.shape(0));
  const Point* view = reinterpret_cast<const Point*>(points.data());
  std::vector<T> result;
  {
    DeviceWork work(*h.context);
    result = (*h.reconstructor.*call)(view, count);
  }
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count)};
  if (columns > 1) shape.push_back(columns);
  return hand_over(std::move(result), shape);
}

// Reconstructor::central_differences, as at_points (the offset in world units).
py::array_t<float> central_differences(ReconstructorHandle& h, const py::array_t<float, py::array::c_style>& points,
                                       double offset) {
  if (points.ndim() != 2 || points.shape(1) != 3) throw InvalidArgument("points must be an array of shape (n, 3)");
  const auto count = static_cast<std::size_t>(points.shape(0));
  const Point* view = reinterpret_cast<const Point*>(points.data());
  std::vector<Point> result;
  {
    DeviceWork work(*h.context);
    result = h.reconstructor->central_differences(view, count, offset);
  }
  return hand_over(std::move(result), {static_cast<py::ssize_t>(count), 3});
}

py::array_t<int> neighbour_counts(ReconstructorHandle& h, const py::array_t<float, py::array::c_style>& points) {
  std::vector<Point> list = points_from(points);
  std::vector<int> counts;
  {
    DeviceWork work(*h.context);
    counts = h.reconstructor->neighbour_counts(list);
  }
  return py::array_t<int>(static_cast<py::ssize_t>(counts.size()), counts.data());
}

// What `automatic` chooses the kernel method by on the context's device (kernel_method.hpp),
// measured now and recorded when `measure` is set: a dict of the exact method's speed over the
// table's (random, ray), the source of the figures and, for the filters DVR shades analytically,
// DVR frame seconds by the table over the exact method's (None where no figure is known).
py::dict method_timings(SharedContext context, py::handle filter_arg, bool measure) {
  const Filter filter = filter_from(filter_arg);
  MethodSpeedRatios values;
  std::optional<DvrSpeedRatio> dvr;
  {
    DeviceWork work(*context);
    Context& c = context->context;
    values = measure ? measure_kernel_methods(c, filter) : method_speed_ratios(c, filter);
    if (analytic_shading(filter, ShadingGradient::automatic))
      dvr = measure ? measure_dvr_methods(c, filter) : dvr_speed_ratio(c, filter);
  }
  py::dict d;
  d["exact_over_table_random"] = values.random;
  d["exact_over_table_ray"] = values.ray;
  d["source"] = to_string(values.source);
  d["dvr_table_over_exact"] = dvr && dvr->table_over_exact ? py::object(py::float_(*dvr->table_over_exact)) : py::none();
  d["dvr_source"] = dvr ? py::object(py::str(to_string(dvr->source))) : py::none();
  return d;
}

}  // namespace

void bind_reconstruct(py::module_& m) {
  m.def("method_timings", &method_timings, py::arg("context"), py::arg("filter"), py::arg("measure"));
  m.def("resolve_kernel_method", [](SharedContext context, py::handle filter, const std::string& method) {
    return to_string(resolve_kernel_method(context->context, filter_from(filter), parse_kernel_method(method)));
  }, py::arg("context"), py::arg("filter"), py::arg("method"));
  py::class_<TablesHandle, std::shared_ptr<TablesHandle>>(m, "KernelTables")
      .def(py::init(&make_tables), py::arg("context"), py::arg("filter"), py::arg("table_size"), py::arg("derivative"))
      .def_property_readonly("filter", [](const TablesHandle& h) { return h.filter; })
      .def_property_readonly("table_size", [](const TablesHandle& h) { return h.table_size; })
      .def_property_readonly("has_derivative", [](const TablesHandle& h) { return h.derivative.has_value(); })
      .def_property_readonly("bytes", [](const TablesHandle& h) {
        return h.table.bytes() + (h.derivative ? h.derivative->bytes() : 0);
      });
  py::class_<ReconstructorHandle, std::shared_ptr<ReconstructorHandle>>(m, "Reconstructor")
      .def(py::init(&make_reconstructor), py::arg("context"), py::arg("filter"), py::arg("volume"),
           py::arg("method"), py::arg("prefilter"), py::arg("table_size"), py::arg("boundary"))
      .def(py::init(&reconstructor_from_tables), py::arg("context"), py::arg("tables"), py::arg("volume"),
           py::arg("prefilter"), py::arg("boundary"))
      .def_property_readonly("method", [](const ReconstructorHandle& h) { return to_string(h.reconstructor->method()); })
      .def_property_readonly("filter", [](const ReconstructorHandle& h) { return h.filter; })
      .def_property_readonly("prefilter", [](const ReconstructorHandle& h) { return to_string(h.prefilter); })
      .def_property_readonly("boundary", [](const ReconstructorHandle& h) { return to_string(h.boundary); })
      .def_property_readonly("context", [](const ReconstructorHandle& h) { return h.context; })
      .def("values", &at_points<float, &Reconstructor::values, 1>, py::arg("points").noconvert())
      .def("gradients", &at_points<Point, &Reconstructor::gradients, 3>, py::arg("points").noconvert())
      .def("central_differences", &central_differences, py::arg("points").noconvert(), py::arg("offset"))
      .def("neighbour_counts", &neighbour_counts, py::arg("points").noconvert());
}

}  // namespace bccspline::python
