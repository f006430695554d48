// The study library: analytic signals, the error figures and their measurement points.
#include "bindings.hpp"

#include <pybind11/stl.h>

namespace bccspline::python {
namespace {

// The figures as bccspline error --json prints them (to_json): the Python layer parses them, so
// the keys and the numbers are the CLI's by construction.
std::string error_figures_json(SharedContext context, const std::string& signal_name, py::handle filter_arg,
                               int resolution, std::size_t points, std::uint64_t seed, bool analytic_gradient,
                               bool precise, const std::string& prefilter_name, const std::string& neighbours_name,
                               const std::string& method_name, int table_size) {
  const Signal signal = Signal::parse(signal_name);
  const Filter filter = filter_from(filter_arg);
  ErrorOptions options;
  options.points = points;
  options.seed = seed;
  options.analytic_gradient = analytic_gradient;
  options.precise = precise;
  options.prefilter = parse_prefilter(prefilter_name);
  options.neighbours = parse_neighbours(neighbours_name);
  options.method = parse_kernel_method(method_name);
  const TableOptions table_options = table_options_of(table_size);
  resolve_table_method(filter, table_options);
  if (!precise) resolve_kernel_method(filter, options.method);
  DeviceWork work(*context);
  KernelTable table = tabulate(context->context, filter, table_options);
  return to_json(measure_error(context->context, signal, table, resolution, options));
}

py::array_t<double> signal_at(const std::string& signal_name, const py::array_t<float, py::array::c_style>& points,
                             bool gradient) {
  const Signal signal = Signal::parse(signal_name);
  std::vector<Point> list = points_from(points);
  std::vector<double> out(list.size() * (gradient ? 3 : 1));
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::array<double, 3> x{list[i][0], list[i][1], list[i][2]};
      if (gradient) {
        auto g = signal.gradient(x);
        for (int a = 0; a < 3; ++a) out[3 * i + a] = g[a];
      } else {
        out[i] = signal.value(x);
      }
    }
  }
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(list.size())};
  if (gradient) shape.push_back(3);
  py::array_t<double> result(shape);
  std::copy(out.begin(), out.end(), result.mutable_data());
  return result;
}

}  // namespace

void bind_study(py::module_& m) {
  m.def("signals", [] {
    std::vector<std::string> names;
    for (const Signal& s : Signal::all()) names.push_back(s.name());
    return names;
  });
  m.def("sampling_margin", [](py::handle filter) { return sampling_margin(filter_from(filter)); });
  m.def("equal_sample_count_resolution", &equal_sample_count_resolution, py::arg("bcc_resolution"));
  m.def("error_figures", &error_figures_json, py::arg("context"), py::arg("signal"), py::arg("filter"),
        py::arg("resolution"), py::arg("points"), py::arg("seed"), py::arg("analytic_gradient"), py::arg("precise"),
        py::arg("prefilter"), py::arg("neighbours"), py::arg("method"), py::arg("table_size"));
  m.def(
      "error_points",
      [](std::size_t count, std::uint64_t seed) {
        return hand_over(error_points(count, seed), {static_cast<py::ssize_t>(count), 3});
      },
      py::arg("count"), py::arg("seed"));
  // In double precision, at the float32 points given.
  m.def("signal_values", [](const std::string& s, const py::array_t<float, py::array::c_style>& p) {
    return signal_at(s, p, false);
  }, py::arg("signal"), py::arg("points").noconvert());
  m.def("signal_gradients", [](const std::string& s, const py::array_t<float, py::array::c_style>& p) {
    return signal_at(s, p, true);
  }, py::arg("signal"), py::arg("points").noconvert());
}

}  // namespace bccspline::python
