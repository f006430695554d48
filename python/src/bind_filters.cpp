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

namespace {

// Filter.value: one point or an (n, 3) array of them. The filters without a closed form are
// evaluated on the device, which Filter knows nothing of: the message says where to go.
py::object filter_value(const Filter& f, const py::object& y) {
  if (!f.has_exact_spatial_form())
    throw InvalidArgument("Filter('" + f.name() + "').value: " + f.name() +
                          " has no closed form on the host (bcc0, bcc1, box-linear and cc0 … cc3 have one); " +
                          (f.has_exact_method() ? "Reconstructor(..., method=\"exact\") evaluates its exact pieces"
                                                : "Reconstructor(..., method=\"table\") reconstructs with its table") +
                          " on the device");
  const auto points = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(y);
  if (!points) throw py::type_error("Filter.value takes a point (x, y, z) or an (n, 3) array of points");
  if (points.ndim() == 1 && points.shape(0) == 3) {
    const double* p = points.data();
    return py::float_(f.exact_value({p[0], p[1], p[2]}));
  }
  if (points.ndim() != 2 || points.shape(1) != 3)
    throw InvalidArgument("Filter.value takes a point (x, y, z) or an (n, 3) array of points; got an array of shape (" +
                          [&] {
                            std::string text;
                            for (py::ssize_t a = 0; a < points.ndim(); ++a)
                              text += (a ? ", " : "") + std::to_string(points.shape(a));
                            return text + (points.ndim() == 1 ? ",)" : ")");
                          }());
  const py::ssize_t n = points.shape(0);
  py::array_t<double> out(n);
  const double* p = points.data();
  double* v = out.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) v[i] = f.exact_value({p[3 * i], p[3 * i + 1], p[3 * i + 2]});
  return std::move(out);
}

}  // namespace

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
      .def("prefilter_margin",
           [](const Filter& f, const std::string& prefilter) { return prefilter_margin(f, parse_prefilter(prefilter)); },
           py::arg("prefilter"),
           "How far (in spacings) a prefilter's coefficient at a lattice point depends on the samples: 0 for "
           "'none', 2 for 'quasi', and for 'interp' the distance over which the inverse filter's response decays "
           "below 1e-7 of its peak, plus 2. A volume cut that far beyond a region gives the same coefficients in it.")
      .def_property_readonly("interpolating", &Filter::interpolating)
      .def_property_readonly("piecewise_constant", &Filter::piecewise_constant)
      .def_property_readonly("has_exact_method", &Filter::has_exact_method,
                             "Whether method='exact' (no table) reconstructs with it.")
      .def("value", &filter_value, py::arg("y"),
           "The exact φ(y) in double precision on the host, for the filters with a closed form (bcc0, bcc1, "
           "box-linear, cc0 … cc3): y a point (x, y, z) gives a float, an (n, 3) array of points an (n,) array.")
      .def("spectrum", [](const Filter& f, std::array<double, 3> w) { return f.spectrum(w); }, py::arg("omega"),
           "The Fourier transform φ̂(ω), exact, in double precision.")
      .def("__eq__", [](const Filter& a, const Filter& b) { return a == b; })
      // By name: the other side parses it again (pickle, copy.deepcopy, process pools).
      .def(py::pickle([](const Filter& f) { return py::make_tuple(f.name()); },
                      [](const py::tuple& t) {
                        if (t.size() != 1) throw InvalidArgument("a pickled Filter holds its name only");
                        return Filter::parse(t[0].cast<std::string>());
                      }))
      .def("__hash__", [](const Filter& f) { return std::hash<std::string>()(f.name()); })
      .def("__repr__", [](const Filter& f) { return "Filter('" + f.name() + "')"; })
      .def_static("all", &Filter::all, "Every filter the library knows, in a fixed order.");
}

}  // namespace bccspline::python
