// The library's typed errors as Python exceptions. The three kinds derive from the Python
// exceptions a caller expects and from bccspline.Error, so both `except ValueError` and
// `except bccspline.Error` catch an InvalidArgument:
//   bccspline::InvalidArgument → bccspline.InvalidArgument(bccspline.Error, ValueError)
//   bccspline::FileError       → bccspline.FileError(bccspline.Error, OSError)
//   bccspline::DeviceError     → bccspline.DeviceError(bccspline.Error), with .status, .build_log
//   bccspline::Error (other)   → bccspline.Error(RuntimeError)
// The message is the library's, unchanged.
#include "bindings.hpp"

namespace bccspline::python {
namespace {

PyObject* new_exception(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  std::string qualified = std::string("bccspline.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module keeps the reference
  return type;
}

}  // namespace

void register_errors(py::module_& m) {
  static PyObject* error = new_exception(m, "Error", py::make_tuple(py::handle(PyExc_RuntimeError)),
                                         "Every failure libbccspline reports; the message names the problem.");
  static PyObject* invalid =
      new_exception(m, "InvalidArgument", py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)),
                    "Bad input: an unknown name, a value out of range, a lattice the filter does not reconstruct.");
  static PyObject* file =
      new_exception(m, "FileError", py::make_tuple(py::handle(error), py::handle(PyExc_OSError)),
                    "A file that cannot be read or written, or whose contents are not what its format promises.");
  static PyObject* device = new_exception(
      m, "DeviceError", py::make_tuple(py::handle(error)),
      "An OpenCL or clFFT failure. status: the OpenCL status code (0 if none); build_log: a kernel build's log.");

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const DeviceError& e) {
      py::object instance = py::reinterpret_steal<py::object>(PyObject_CallFunction(device, "s", e.what()));
      if (!instance) throw py::error_already_set();
      instance.attr("status") = e.status();
      instance.attr("build_log") = e.build_log();
      PyErr_SetObject(device, instance.ptr());
    } catch (const InvalidArgument& e) {
      PyErr_SetString(invalid, e.what());
    } catch (const FileError& e) {
      PyErr_SetString(file, e.what());
    } catch (const Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
}

}  // namespace bccspline::python
