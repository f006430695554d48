#pragma once
// Kernel launches: the arguments → enqueue → read-back sequence every launch site shares, with
// errors that say which kernel and which argument failed. Each call is a thin wrapper of the
// OpenCL call it replaces (no copies, no extra synchronisation), so a launch through these
// helpers runs exactly what the hand-written sequence ran.
#include <string>
#include <string_view>
#include <vector>

#include "bccspline/reconstruct.hpp"
#include "device/context_impl.hpp"
#include "device/device_volume.hpp"

namespace bccspline::detail {

// The kernel's function name, for error messages only (a query to the runtime, so it is made
// only once something has failed).
inline std::string kernel_name(const cl::Kernel& k) {
  std::string name;
  if (k.getInfo(CL_KERNEL_FUNCTION_NAME, &name) != CL_SUCCESS || name.empty()) return "a kernel";
  return name;
}

// Sets argument `index` of k. The value goes to cl::Kernel::setArg as it is, so its C++ type
// is the argument's size and bytes on the device: pass cl_int, cl_uint, float, cl_float4, …
// exactly as the kernel declares the parameter (an int where the kernel takes a uint is
// accepted and bit-reinterpreted; a double where it takes a float is refused).
template <class T>
void set_arg(cl::Kernel& k, cl_uint index, const T& value) {
  const cl_int status = k.setArg(index, value);
  if (status != CL_SUCCESS) check(status, "setting argument " + std::to_string(index) + " of " + kernel_name(k));
}

// Sets arguments first, first + 1, … of k to `args` in order, and returns the index after the
// last: for kernels whose argument list has a variable part (set_args, then a loop or a second
// set_args_from with the returned index).
template <class... Args>
cl_uint set_args_from(cl::Kernel& k, cl_uint first, const Args&... args) {
  cl_uint index = first;
  (set_arg(k, index++, args), ...);  // a comma fold runs left to right
  return index;
}

// Sets arguments 0, 1, … of k to `args` in order; returns their count.
template <class... Args>
cl_uint set_args(cl::Kernel& k, const Args&... args) {
  return set_args_from(k, 0, args...);
}

// Enqueues k over `global` in work-groups of `local` (the runtime's choice with NullRange).
// `what` says what the launch does ("packing the samples") and, with the kernel's name, makes
// the error message; without it the message is "running <kernel>". A string_view, so a launch
// in a timed loop builds no message unless it fails.
// On a queue of its own: the study library's launches, on a Context's native queue.
inline void run(const cl::CommandQueue& queue, const cl::Kernel& k, const cl::NDRange& global,
                const cl::NDRange& local, std::string_view what = {}) {
  const cl_int status = queue.enqueueNDRangeKernel(k, cl::NullRange, global, local);
  if (status == CL_SUCCESS) return;
  check(status, what.empty() ? "running " + kernel_name(k) : std::string(what) + " (kernel " + kernel_name(k) + ")");
}
inline void run(const cl::CommandQueue& queue, const cl::Kernel& k, const cl::NDRange& global,
                std::string_view what = {}) {
  run(queue, k, global, cl::NullRange, what);
}
inline void run(Context::Impl& cl, const cl::Kernel& k, const cl::NDRange& global, const cl::NDRange& local,
                std::string_view what = {}) {
  run(cl.queue, k, global, local, what);
}
inline void run(Context::Impl& cl, const cl::Kernel& k, const cl::NDRange& global, std::string_view what = {}) {
  run(cl.queue, k, global, cl::NullRange, what);
}

// Reads out.size() elements of T from the start of b into out, blocking (so the queue's work
// before it is done); `what` names the contents ("the rendered depths").
template <class T>
void read(const cl::CommandQueue& queue, const cl::Buffer& b, std::vector<T>& out, std::string_view what) {
  const cl_int status = queue.enqueueReadBuffer(b, CL_TRUE, 0, out.size() * sizeof(T), out.data());
  if (status != CL_SUCCESS) check(status, "reading " + std::string(what));
}
template <class T>
void read(Context::Impl& cl, const cl::Buffer& b, std::vector<T>& out, std::string_view what) {
  read(cl.queue, b, out, what);
}

// What Context::Impl::kernel needs to make a kernel, for run_over_points, which makes it only
// when there are points (an empty query builds no program).
struct KernelRef {
  const KernelSource& source;
  const std::string& options;
  const char* name;
  // The headers between common.clh and the source (Context::Impl::program); null for none.
  const std::vector<const KernelSource*>* headers = nullptr;
  // Points each work-item takes (the exact method's lane forms take 8).
  std::size_t points_per_item = 1;
};

// The launch the point queries share (reconstruct_values and its kin, the analytic gradients,
// lookup_table): the kernel takes `leading...`, then the points, the results (`components`
// values of T per point) and the point count as a cl_uint, and runs one work-item per point, or
// per kernel.points_per_item points (point_range). Uploads the points, runs, and returns the results; `results` names them for
// messages. Throws InvalidArgument for more points than a uint counts, before any device work.
// The points are `count` of them from `points` (the caller's array: nothing is copied on the host).
template <class T, class... Leading>
std::vector<T> run_over_points(Context::Impl& cl, const KernelRef& kernel, const Point* points, std::size_t count,
                               std::size_t components, const std::string& results, const Leading&... leading) {
  const cl::NDRange range = point_range(count, kernel.points_per_item);
  std::vector<T> out(count * components);
  if (count == 0) return out;
  cl::Kernel k = kernel.headers ? cl.kernel(kernel.source, kernel.options, kernel.name, *kernel.headers)
                                : cl.kernel(kernel.source, kernel.options, kernel.name);
  cl::Buffer in = cl.buffer(CL_MEM_READ_ONLY, count * sizeof(Point), "the query points", points);
  cl::Buffer result = cl.buffer(CL_MEM_WRITE_ONLY, out.size() * sizeof(T), results);
  set_args(k, leading..., in, result, static_cast<cl_uint>(count));
  run(cl, k, range, point_group());
  read(cl, result, out, results);
  return out;
}

template <class T, class... Leading>
std::vector<T> run_over_points(Context::Impl& cl, const KernelRef& kernel, const std::vector<Point>& points,
                               std::size_t components, const std::string& results, const Leading&... leading) {
  return run_over_points<T>(cl, kernel, points.data(), points.size(), components, results, leading...);
}

}  // namespace bccspline::detail
