#pragma once
// Device buffers with clear refusals. Header-only, so that the study library allocates on a
// Context it reaches through its native handles (context.hpp) as Context::Impl::buffer does.
#include <cstddef>
#include <cstdlib>
#include <string>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "core/allocate.hpp"
#include "device/opencl.hpp"

namespace bccspline::detail {

// A buffer of `bytes` in `context`, whose device `info` describes, refusing clearly what the
// device cannot hold; `what` names the contents for messages. With `host`, the buffer starts
// as a copy of the `bytes` there. An empty buffer is made 4 bytes long (OpenCL forbids empty
// ones; a tiny one keeps callers uniform).
inline cl::Buffer device_buffer(const cl::Context& context, const DeviceInfo& info, cl_mem_flags flags,
                                std::size_t bytes, const std::string& what, const void* host = nullptr) {
  auto mib = [](unsigned long long b) { return std::to_string((b + (1 << 20) - 1) >> 20) + " MiB"; };
  if (bytes == 0) bytes = 4;
  // A CPU device's memory is the host's, and PoCL allocates it only when the buffer is first
  // used, where a failure is an assertion that aborts the program (pocl_util.c, "p->mem_ptr !=
  // NULL"). Asking the host for the bytes first (address space only: the pages are not touched)
  // turns a memory limit into a clear refusal while one can still be given.
  if (bytes >= (std::size_t(64) << 20)) {
    cl_device_type type = 0;
    std::vector<cl::Device> devices = context.getInfo<CL_CONTEXT_DEVICES>();
    if (!devices.empty()) devices[0].getInfo(CL_DEVICE_TYPE, &type);
    if (type & CL_DEVICE_TYPE_CPU) {
      void* probe = std::malloc(bytes);
      if (!probe) out_of_memory(bytes, what + " on " + info.device);
      std::free(probe);
    }
  }
  if (bytes > info.max_allocation)
    throw DeviceError("the device " + info.device + " refuses to allocate " + mib(bytes) + " for " + what +
                          " (its largest single allocation is " + mib(info.max_allocation) + ")",
                      CL_INVALID_BUFFER_SIZE);
  if (host) flags |= CL_MEM_COPY_HOST_PTR;
  cl_int status = CL_SUCCESS;
  cl::Buffer b(context, flags, bytes, const_cast<void*>(host), &status);
  if (status == CL_MEM_OBJECT_ALLOCATION_FAILURE || status == CL_OUT_OF_RESOURCES ||
      status == CL_OUT_OF_HOST_MEMORY || status == CL_INVALID_BUFFER_SIZE)
    throw DeviceError("the device " + info.device + " refused to allocate " + mib(bytes) + " for " + what +
                          ": " + status_name(status),
                      status);
  check(status, "allocating " + what);
  return b;
}

}  // namespace bccspline::detail
