// What the binding files of bccspline._core share: the Python-side holders of a Context and a
// Volume, and the hand-over of result vectors to numpy without a copy.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bccspline/study.hpp"

namespace bccspline::python {

namespace py = pybind11;

// A Context with the lock that serialises the work of several Python threads on it. The GIL is
// released during device work, so two threads may reach the same Context at once; the library
// makes no promise for that (its kernels' arguments are set per call), so each call locks the
// context. Threads with a Context each run side by side.
struct ContextHandle {
  // The context's builds (programs on first use, clFFT plans) go to Python's logging, through
  // bccspline._context._log_build, with the GIL taken for it: the calls that build release it.
  explicit ContextHandle(const std::string& selector) : context(selector) {
    context.set_build_listener([](const Context::BuildEvent& event) {
      py::gil_scoped_acquire gil;
      try {
        py::module_::import("bccspline._context").attr("_log_build")(event.what, event.finished, event.seconds);
      } catch (py::error_already_set& error) {
        error.discard_as_unraisable("bccspline: logging a build");
      }
    });
  }
  Context context;
  std::mutex mutex;
};
using SharedContext = std::shared_ptr<ContextHandle>;

// Releases the GIL, then holds the context's lock, for the scope: the order every binding uses
// (the lock is never waited for while holding the GIL, so no thread can deadlock on the pair).
class DeviceWork {
 public:
  explicit DeviceWork(ContextHandle& handle) : lock_(handle.mutex) {}

 private:
  py::gil_scoped_release release_;  // constructed first: the GIL goes before the lock is taken
  std::lock_guard<std::mutex> lock_;
};

// A Volume as Python holds it: the samples, and the name of the analytic signal they were
// sampled from (empty for data), which render() needs for the angular error and the box [−1, 1]³.
struct VolumeHandle {
  Volume volume;
  std::string signal;
};
using SharedVolume = std::shared_ptr<VolumeHandle>;

// A kernel table, and its derivative table where gradients are wanted, made once and lent to the
// reconstructors and renderers of many volumes: bccspline.dask keeps these per worker process,
// so that the tasks over a volume's chunks do not each tabulate the filter again. Host memory
// only, so one serves every context.
struct TablesHandle {
  Filter filter;
  int table_size;
  KernelTable table;
  std::optional<DerivativeTable> derivative;
};

// The vector's storage, moved (not copied) into a numpy array of the given shape (C order): the
// array owns it through a capsule and frees it when the last view goes.
template <typename T>
py::array_t<float> hand_over(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<float>(shape, reinterpret_cast<float*>(owned->data()), free_when_done);
}

// Points of an (n, 3) float32 C-order array (the Python layer converts other layouts first), as
// the library's point list. One copy: the library's calls take a std::vector<Point>.
std::vector<Point> points_from(const py::array_t<float, py::array::c_style>& points);

// Filter names (or Filter objects) in, Filter out; an unknown name is the library's
// InvalidArgument.
Filter filter_from(const py::handle& filter);
// InvalidArgument unless the filter reconstructs the volume's lattice.
void check_lattice(const Filter& filter, const Volume& volume);
// Tables of table_size³ (checked: even, 16 … 512), the method chosen per filter.
TableOptions table_options_of(int table_size);

void register_errors(py::module_& m);
void bind_devices(py::module_& m);
void bind_filters(py::module_& m);
void bind_volume(py::module_& m);
void bind_reconstruct(py::module_& m);
void bind_render(py::module_& m);
void bind_study(py::module_& m);

}  // namespace bccspline::python
