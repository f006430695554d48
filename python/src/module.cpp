// bccspline._core: the compiled half of the Python package. The public names and the checks and
// conversions of Python arguments are in python/bccspline/; this module binds the library.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  using namespace bccspline::python;
  m.doc() = "The compiled part of bccspline: bindings of libbccspline (use the package bccspline).";
  m.attr("__version__") = bccspline::version();
  register_errors(m);
  bind_devices(m);
  bind_filters(m);
  bind_volume(m);
  bind_reconstruct(m);
  bind_render(m);
  bind_study(m);
}
