// Reconstruction at arbitrary points: f̃ and ∇f̃.
#include "bindings.hpp"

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
  std::optional<Reconstructor> reconstructor;
};

std::shared_ptr<ReconstructorHandle> make_reconstructor(SharedContext context, py::handle filter_arg,
                                                        const VolumeHandle& volume, const std::string& method_name,
                                                        const std::string& prefilter_name, int table_size) {
  const Filter filter = filter_from(filter_arg);
  const KernelMethod method = parse_kernel_method(method_name);
  const Prefilter prefilter_kind = parse_prefilter(prefilter_name);
  auto handle = std::make_shared<ReconstructorHandle>(ReconstructorHandle{context, filter, prefilter_kind, {}});
  if (volume.volume.lattice != filter.lattice())
    throw InvalidArgument("filter " + filter.name() + " reconstructs " + to_string(filter.lattice()) +
                          " data, but the volume is " + to_string(volume.volume.lattice) +
                          (volume.volume.lattice == Lattice::cc ? " (downsample_to_bcc puts CC data on a BCC lattice)" : ""));
  TableOptions table_options;
  table_options.resolution = table_size;
  validate(table_options);
  DeviceWork work(*context);
  Context& c = context->context;
  if (prefilter_kind == Prefilter::none) {
    handle->reconstructor.emplace(c, filter, volume.volume, method, table_options);
  } else {
    // The coefficients from the table the reconstruction will use, so that interpolation meets
    // f̃(q) = f(q) to rounding for the table method too (prefilter.hpp).
    KernelTable table = tabulate(c, filter, table_options);
    Volume coefficients = prefilter(c, volume.volume, table, prefilter_kind);
    if (resolve_kernel_method(filter, method) == KernelMethod::table)
      handle->reconstructor.emplace(c, table, coefficients);
    else
      handle->reconstructor.emplace(c, filter, coefficients, method, table_options);
  }
  return handle;
}

}  // namespace

void bind_reconstruct(py::module_& m) {
  py::class_<ReconstructorHandle, std::shared_ptr<ReconstructorHandle>>(m, "Reconstructor")
      .def(py::init(&make_reconstructor), py::arg("context"), py::arg("filter"), py::arg("volume"),
           py::arg("method"), py::arg("prefilter"), py::arg("table_size"))
      .def_property_readonly("method", [](const ReconstructorHandle& h) { return to_string(h.reconstructor->method()); })
      .def_property_readonly("filter", [](const ReconstructorHandle& h) { return h.filter; })
      .def_property_readonly("prefilter", [](const ReconstructorHandle& h) { return to_string(h.prefilter); })
      .def_property_readonly("context", [](const ReconstructorHandle& h) { return h.context; })
      .def(
          "values",
          [](ReconstructorHandle& h, const py::array_t<float, py::array::c_style>& points) {
            std::vector<Point> list = points_from(points);
            std::vector<float> values;
            {
              DeviceWork work(*h.context);
              values = h.reconstructor->values(list);
            }
            return hand_over(std::move(values), {static_cast<py::ssize_t>(list.size())});
          },
          py::arg("points").noconvert())
      .def(
          "gradients",
          [](ReconstructorHandle& h, const py::array_t<float, py::array::c_style>& points) {
            std::vector<Point> list = points_from(points);
            std::vector<Point> gradients;
            {
              DeviceWork work(*h.context);
              gradients = h.reconstructor->gradients(list);
            }
            return hand_over(std::move(gradients), {static_cast<py::ssize_t>(list.size()), 3});
          },
          py::arg("points").noconvert())
      .def(
          "neighbour_counts",
          [](ReconstructorHandle& h, const py::array_t<float, py::array::c_style>& points) {
            std::vector<Point> list = points_from(points);
            std::vector<int> counts;
            {
              DeviceWork work(*h.context);
              counts = h.reconstructor->neighbour_counts(list);
            }
            return py::array_t<int>(static_cast<py::ssize_t>(counts.size()), counts.data());
          },
          py::arg("points").noconvert());
}

}  // namespace bccspline::python
