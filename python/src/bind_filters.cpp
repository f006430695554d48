// The reconstruction filters as data: names and properties.
#include "bindings.hpp"

#include <pybind11/stl.h>

namespace bccspline::python {

Filter filter_from(const py::handle& filter) {
  if (py::isinstance<Filter>(filter)) return filter.cast<Filter>();
  if (py::isinstance<py::str>(filter)) return Filter::parse(filter.cast<std::string>());
  throw py::type_error("a filter is a name such as 'bcc3' or a bccspline.Filter, got " +
                       std::string(py::str(py::type::handle_of(filter).attr("__name__"))));
}

void check_lattice(const Filter& filter, const Volume& volume) {
  if (volume.lattice != filter.lattice())
    throw InvalidArgument("filter " + filter.name() + " reconstructs " + to_string(filter.lattice()) +
                          " data, but the volume is " + to_string(volume.lattice) +
                          (volume.lattice == Lattice::cc ? " (downsample_to_bcc puts CC data on a BCC lattice)" : ""));
}

TableOptions table_options_of(int table_size) {
  TableOptions options;
  options.resolution = table_size;
  validate(options);
  return options;
}

void bind_filters(py::module_& m) {
  py::class_<Filter>(m, "Filter", "A reconstruction filter (docs/mathematics.md), defined for spacing h = 1.")
      .def(py::init([](const std::string& name) { return Filter::parse(name); }), py::arg("name"))
      .def_property_readonly("name", &Filter::name)
      .def_property_readonly("lattice", [](const Filter& f) { return to_string(f.lattice()); },
                             "'bcc' or 'cc': the lattice the filter reconstructs.")
      .def_property_readonly("family", [](const Filter& f) {
        switch (f.family()) {
          case Filter::Family::bcc_spline: return "bcc-spline";
          case Filter::Family::box_spline: return "box-spline";
          default: return "tensor-b-spline";
        }
      })
      .def_property_readonly("order", &Filter::order,
                             "bcc<n>, cc<n>: n; the box splines: 1 (linear), 2 (cubic).")
      .def_property_readonly("support", &Filter::half_width,
                             "Half-width B of the support's bounding box [−B, B]³, in units of h.")
      .def_property_readonly("neighbours", &Filter::neighbours,
                             "Lattice points with a non-zero weight at a generic point.")
      .def_property_readonly("integral", &Filter::integral, "∫φ: 1/2 for the BCC filters, 1 for cc<n>.")
      .def_property_readonly("approximation_order", [](const Filter& f) { return approximation_order(f); },
                             "L: the prefiltered error falls as h^L.")
      .def_property_readonly("interpolating", &Filter::interpolating)
      .def_property_readonly("piecewise_constant", &Filter::piecewise_constant)
      .def_property_readonly("has_exact_method", &Filter::has_exact_method,
                             "Whether method='exact' (no table) reconstructs with it.")
      .def("value", [](const Filter& f, std::array<double, 3> y) { return f.exact_value(y); }, py::arg("y"),
           "The exact φ(y) (bcc0, bcc1, box-linear, cc<n> only), in double precision on the host.")
      .def("spectrum", [](const Filter& f, std::array<double, 3> w) { return f.spectrum(w); }, py::arg("omega"),
           "The Fourier transform φ̂(ω), exact, in double precision.")
      .def("__eq__", [](const Filter& a, const Filter& b) { return a == b; })
      .def("__hash__", [](const Filter& f) { return std::hash<std::string>()(f.name()); })
      .def("__repr__", [](const Filter& f) { return "Filter('" + f.name() + "')"; })
      .def_static("all", &Filter::all, "Every filter the library knows, in a fixed order.");
}

}  // namespace bccspline::python
