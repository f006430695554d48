#pragma once
#include "bccspline/export.hpp"
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace bccspline BCCSPLINE_EXPORT {
namespace detail {
struct BCCSPLINE_NO_EXPORT ContextAccess;
}

struct DeviceInfo {
  std::size_t platform_index = 0;
  std::size_t device_index = 0;  // within its platform
  std::string platform;
  std::string device;
  std::string opencl_version;    // the device's CL_DEVICE_VERSION
  std::string driver_version;    // CL_DRIVER_VERSION
  bool cpu = false;              // CL_DEVICE_TYPE_CPU
  unsigned compute_units = 0;
  unsigned long long global_memory = 0;  // bytes
  unsigned long long max_allocation = 0; // bytes
  bool double_precision = false;
};

// Every OpenCL device of every platform present. Throws Error when there is no platform.
std::vector<DeviceInfo> list_devices();

// One OpenCL device with its context and in-order queue, and the programs built for it.
// Programs are built once per context (keyed by source and options) and reused.
//
// Selection: "<platform substring>[:<device index or device-name substring>]" (case-insensitive);
// empty means the BCCSPLINE_DEVICE environment variable, else PoCL's CPU device, else the
// first device found.
class Context {
 public:
  explicit Context(const std::string& selector = "");
  ~Context();
  Context(Context&&) noexcept;
  Context& operator=(Context&&) noexcept;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const DeviceInfo& device() const;
  // Seconds this context has spent building programs and baking FFT plans (work that the
  // timings of tabulation and reconstruction leave out).
  double build_seconds() const;

  // Compilation a call may wait on: the programs a call needs are built on their first use in a
  // context (the largest exact forms take longest: docs/api.md) and clFFT plans are baked. A
  // listener, when set, hears of each such build as it starts and again when it has ended, in
  // the thread that waits for it; an exception it throws is ignored.
  struct BuildEvent {
    std::string what;   // "OpenCL program <its sources>" or "clFFT plan 256x256x256"
    bool finished;      // false: it starts now; true: it has ended
    double seconds;     // when finished: how long it took
  };
  void set_build_listener(std::function<void(const BuildEvent&)> listener);

  // Interop, for OpenCL code of your own on this context's device (docs/api.md). The OpenCL
  // objects themselves, as opaque pointers so that this header includes no OpenCL: cast them to
  // cl_context, cl_device_id and cl_command_queue. They belong to the Context and live as long
  // as it does (clRetain… them to keep them longer). The queue is in order, and the library
  // enqueues all its work for this context on it, so commands enqueued after a call of the
  // library run after that call's work.
  void* native_context() const;
  void* native_device() const;
  void* native_queue() const;
  // A program of your own, built for this device from `sources` (concatenated in order) with
  // "-cl-std=CL1.2 " + `options`, and kept by the context under `name` and the options: a
  // later call with both the same returns the same program without building it again, so
  // `name` must identify the sources. Returns the cl_program, which belongs to the Context
  // (retain it to keep it longer). Throws DeviceError with the compiler's log (build_log()) when
  // the build fails. The build time counts in build_seconds().
  void* native_program(const std::string& name, const std::vector<std::string>& sources,
                       const std::string& options = "");

  struct BCCSPLINE_NO_EXPORT Impl;

 private:
  friend struct detail::ContextAccess;  // the library's routines reach Impl through it
  std::unique_ptr<Impl> impl_;
};

}  // namespace bccspline
