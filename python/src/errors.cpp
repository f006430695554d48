// The library's typed errors as Python exceptions. The three kinds derive from the Python
// exceptions a caller expects and from bccspline.Error, so both `except ValueError` and
// `except bccspline.Error` catch an InvalidArgument:
//   bccspline::InvalidArgument → bccspline.InvalidArgument(bccspline.Error, ValueError)
//   bccspline::FileError       → bccspline.FileError(bccspline.Error, OSError)
//   bccspline::OutOfMemory     → bccspline.OutOfMemory(bccspline.Error, MemoryError)
//   bccspline::DeviceError     → bccspline.DeviceError(bccspline.Error), with .status, .build_log
//   bccspline::Error (other)   → bccspline.Error(RuntimeError)
// The message is the library's, its advice in Python's words (python_words).
#include "bindings.hpp"

#include <cstring>
#include <string>
#include <utility>

namespace bccspline::python {
namespace {

PyObject* new_exception(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  std::string qualified = std::string("bccspline.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module keeps the reference
  return type;
}

// The library's messages name its options as the command line spells them; a Python caller
// gives them as keyword arguments, so the advice is put in those words.
std::string python_words(std::string message) {
  static const std::pair<const char*, const char*> words[] = {
      {"--method table", "method=\"table\""},
      {"--method exact", "method=\"exact\""},
      {"--prefilter quasi or none", "prefilter=\"quasi\" or \"none\""},
  };
  for (const auto& [cli, python] : words)
    for (std::size_t at = message.find(cli); at != std::string::npos; at = message.find(cli, at + std::strlen(python)))
      message.replace(at, std::strlen(cli), python);
  return message;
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
  static PyObject* memory =
      new_exception(m, "OutOfMemory", py::make_tuple(py::handle(error), py::handle(PyExc_MemoryError)),
                    "Host or device memory ran out; the message says how much was needed and for what.");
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
      PyErr_SetString(invalid, python_words(e.what()).c_str());
    } catch (const FileError& e) {
      PyErr_SetString(file, e.what());
    } catch (const OutOfMemory& e) {
      PyErr_SetString(memory, e.what());
    } catch (const Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
}

}  // namespace bccspline::python
