#pragma once
// Device buffers with clear refusals. Header-only, so that the study library allocates on a
// Context it reaches through its native handles (context.hpp) as Context::Impl::buffer does.
#include <cstddef>
#include <string>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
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
