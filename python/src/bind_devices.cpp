// OpenCL devices and contexts.
#include "bindings.hpp"

#include <pybind11/stl.h>

namespace bccspline::python {

void bind_devices(py::module_& m) {
  py::class_<DeviceInfo>(m, "DeviceInfo", "One OpenCL device, as bccspline devices lists it.")
      .def_property_readonly("name", [](const DeviceInfo& d) { return d.device; }, "The device's name.")
      .def_readonly("platform", &DeviceInfo::platform, "The name of the device's OpenCL platform.")
      .def_readonly("platform_index", &DeviceInfo::platform_index)
      .def_readonly("device_index", &DeviceInfo::device_index, "The index within its platform.")
      .def_readonly("opencl_version", &DeviceInfo::opencl_version, "CL_DEVICE_VERSION.")
      .def_readonly("driver_version", &DeviceInfo::driver_version, "CL_DRIVER_VERSION.")
      .def_readonly("cpu", &DeviceInfo::cpu, "Whether the device is a CPU (CL_DEVICE_TYPE_CPU).")
      .def_readonly("compute_units", &DeviceInfo::compute_units)
      .def_readonly("global_memory", &DeviceInfo::global_memory, "Bytes.")
      .def_readonly("max_allocation", &DeviceInfo::max_allocation, "Bytes.")
      .def_readonly("double_precision", &DeviceInfo::double_precision)
      .def_property_readonly("selector",
                             [](const DeviceInfo& d) { return d.platform + ":" + std::to_string(d.device_index); },
                             "A device selector for Context() that picks this device.")
      .def("__repr__", [](const DeviceInfo& d) {
        return "DeviceInfo(name='" + d.device + "', platform='" + d.platform + "', device_index=" +
               std::to_string(d.device_index) + ")";
      });

  m.def("list_devices", [] {
    py::gil_scoped_release release;
    return list_devices();
  });

  py::class_<ContextHandle, SharedContext>(m, "Context")
      .def(py::init([](const std::string& selector) {
             py::gil_scoped_release release;
             return std::make_shared<ContextHandle>(selector);
           }),
           py::arg("selector"))
      .def_property_readonly("device", [](const ContextHandle& c) { return c.context.device(); })
      .def_property_readonly("build_seconds", [](ContextHandle& c) {
        std::lock_guard<std::mutex> lock(c.mutex);
        return c.context.build_seconds();
      });
}

}  // namespace bccspline::python
