// Volumes: numpy arrays in and out, files, the analytic signals' samples, downsampling.
#include "bindings.hpp"

#include "bccspline/advanced/fft_length.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

namespace bccspline::python {
namespace {

// The numpy shape of a volume's samples: (2, Z, Y, X) for BCC (sub-lattice, then z, y, x) and
// (Z, Y, X) for CC, the order of Volume::samples (x fastest).
std::vector<py::ssize_t> array_shape(const Volume& v) {
  std::vector<py::ssize_t> shape;
  if (v.lattice == Lattice::bcc) shape.push_back(2);
  for (int axis = 2; axis >= 0; --axis) shape.push_back(v.dims[axis]);
  return shape;
}

// A Volume from samples in that shape. One copy: the library's Volume owns its samples.
SharedVolume from_samples(const std::string& lattice_name, const py::array_t<float, py::array::c_style>& samples,
                          double spacing, std::array<double, 3> origin, const std::string& signal) {
  auto handle = std::make_shared<VolumeHandle>();
  if (!signal.empty()) handle->signal = Signal::parse(signal).name();  // checked: render() measures against it
  Volume& v = handle->volume;
  v.lattice = parse_lattice(lattice_name);
  const py::ssize_t axes = v.lattice == Lattice::bcc ? 4 : 3;
  if (samples.ndim() != axes || (v.lattice == Lattice::bcc && samples.shape(0) != 2))
    throw InvalidArgument(v.lattice == Lattice::bcc
                              ? "a BCC volume's array has the shape (2, Z, Y, X): sub-lattice, then z, y, x"
                              : "a CC volume's array has the shape (Z, Y, X)");
  for (int axis = 0; axis < 3; ++axis) {
    py::ssize_t n = samples.shape(axes - 1 - axis);
    if (n < 1 || n > 4096)
      throw InvalidArgument("a volume has 1 … 4096 samples per axis, got " + std::to_string(n) + " along " +
                            std::string(1, "xyz"[axis]));
    v.dims[axis] = static_cast<int>(n);
  }
  for (double o : origin)
    if (!std::isfinite(o)) throw InvalidArgument("the volume's origin must be finite");
  v.spacing = spacing;
  v.origin = origin;
  const float* data = samples.data();
  v.samples.assign(data, data + samples.size());
  if (!std::all_of(v.samples.begin(), v.samples.end(), [](float s) { return std::isfinite(s); }))
    throw InvalidArgument("the volume's samples must be finite (NaN or infinite values found)");
  v.validate();
  return handle;
}

SharedVolume wrap(Volume&& v, std::string signal = {}) {
  auto handle = std::make_shared<VolumeHandle>();
  handle->volume = std::move(v);
  handle->signal = std::move(signal);
  return handle;
}

}  // namespace

void bind_volume(py::module_& m) {
  py::class_<VolumeHandle, SharedVolume>(m, "Volume")
      .def_static("_from_samples", &from_samples, py::arg("lattice"), py::arg("samples").noconvert(),
                  py::arg("spacing"), py::arg("origin"), py::arg("signal") = std::string())
      .def_property_readonly("lattice", [](const VolumeHandle& h) { return to_string(h.volume.lattice); })
      .def_property_readonly("dims", [](const VolumeHandle& h) { return h.volume.dims; })
      .def_property_readonly("spacing", [](const VolumeHandle& h) { return h.volume.spacing; })
      .def_property_readonly("origin", [](const VolumeHandle& h) { return h.volume.origin; })
      .def_property_readonly("signal", [](const VolumeHandle& h) -> py::object {
        return h.signal.empty() ? py::none() : py::object(py::str(h.signal));
      })
      .def_property_readonly("shape", [](const VolumeHandle& h) { return py::tuple(py::cast(array_shape(h.volume))); })
      .def_property_readonly("size", [](const VolumeHandle& h) { return h.volume.size(); })
      // A view of the samples (no copy) that keeps the Volume alive.
      .def_property_readonly("array",
                             [](py::object self) {
                               auto& h = self.cast<VolumeHandle&>();
                               return py::array_t<float>(array_shape(h.volume), h.volume.samples.data(), self);
                             })
      .def_property_readonly("box", [](const VolumeHandle& h) {
        Box b = volume_box(h.volume);
        return std::make_pair(b.lo, b.hi);
      })
      .def("position", [](const VolumeHandle& h, int s, int i, int j, int k) { return h.volume.position(s, i, j, k); },
           py::arg("sublattice"), py::arg("i"), py::arg("j"), py::arg("k"));

  m.def("read_volume", [](const std::string& path) {
    Volume v;
    {
      py::gil_scoped_release release;
      v = read_volume(path);
    }
    return wrap(std::move(v));
  });
  m.def("write_volume", [](const VolumeHandle& h, const std::string& path) {
    py::gil_scoped_release release;
    write_volume(h.volume, path);
  });
  m.def("check_volume_output_name", &check_volume_output_name);

  m.def("sample_signal", [](SharedContext context, const std::string& signal_name, py::handle filter, int resolution) {
    const Signal signal = Signal::parse(signal_name);
    const SignalGrid grid = signal_grid(filter_from(filter), resolution);
    Volume v;
    {
      DeviceWork work(*context);
      v = sample_signal(context->context, signal, grid);
    }
    return wrap(std::move(v), signal.name());
  });
  // The lengths the library's FFTs transform as they are: bccspline.dask pads its cuts to them.
  m.def("fft_length_at_least", &fft_length_at_least, py::arg("n"));
  m.def("downsample_to_bcc", [](SharedContext context, const VolumeHandle& h, int factor) {
    Volume v;
    {
      DeviceWork work(*context);
      v = downsample_to_bcc(context->context, h.volume, factor);
    }
    return wrap(std::move(v));
  });
  m.def("downsample_to_cc", [](SharedContext context, const VolumeHandle& h, std::array<int, 3> size) {
    Volume v;
    {
      DeviceWork work(*context);
      v = resample_cc(context->context, h.volume, size);
    }
    return wrap(std::move(v));
  });
}

}  // namespace bccspline::python
