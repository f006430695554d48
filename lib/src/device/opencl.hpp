#pragma once
// The one place that includes the OpenCL C++ bindings, with the version pair that compiles
// with Debian's 2023.02.06 headers (TARGET 300 with MINIMUM 120 does not).
#define CL_HPP_TARGET_OPENCL_VERSION 300
#define CL_HPP_MINIMUM_OPENCL_VERSION 110
#include <CL/opencl.hpp>

#include <sstream>
#include <string>

#include "bccspline/error.hpp"

// Header-only, so that the study library, which reaches a Context's OpenCL objects through its
// native handles only (context.hpp), reports OpenCL failures as the core does.
namespace bccspline::detail {

// Name of an OpenCL status code ("CL_OUT_OF_RESOURCES").
inline const char* status_name(cl_int status) {
  switch (status) {
#define BCCSPLINE_STATUS(name) \
  case name:                   \
    return #name;
    BCCSPLINE_STATUS(CL_SUCCESS)
    BCCSPLINE_STATUS(CL_DEVICE_NOT_FOUND)
    BCCSPLINE_STATUS(CL_DEVICE_NOT_AVAILABLE)
    BCCSPLINE_STATUS(CL_COMPILER_NOT_AVAILABLE)
    BCCSPLINE_STATUS(CL_MEM_OBJECT_ALLOCATION_FAILURE)
    BCCSPLINE_STATUS(CL_OUT_OF_RESOURCES)
    BCCSPLINE_STATUS(CL_OUT_OF_HOST_MEMORY)
    BCCSPLINE_STATUS(CL_BUILD_PROGRAM_FAILURE)
    BCCSPLINE_STATUS(CL_INVALID_VALUE)
    BCCSPLINE_STATUS(CL_INVALID_PLATFORM)
    BCCSPLINE_STATUS(CL_INVALID_DEVICE)
    BCCSPLINE_STATUS(CL_INVALID_CONTEXT)
    BCCSPLINE_STATUS(CL_INVALID_COMMAND_QUEUE)
    BCCSPLINE_STATUS(CL_INVALID_MEM_OBJECT)
    BCCSPLINE_STATUS(CL_INVALID_BUILD_OPTIONS)
    BCCSPLINE_STATUS(CL_INVALID_PROGRAM)
    BCCSPLINE_STATUS(CL_INVALID_PROGRAM_EXECUTABLE)
    BCCSPLINE_STATUS(CL_INVALID_KERNEL_NAME)
    BCCSPLINE_STATUS(CL_INVALID_KERNEL)
    BCCSPLINE_STATUS(CL_INVALID_ARG_INDEX)
    BCCSPLINE_STATUS(CL_INVALID_ARG_VALUE)
    BCCSPLINE_STATUS(CL_INVALID_ARG_SIZE)
    BCCSPLINE_STATUS(CL_INVALID_KERNEL_ARGS)
    BCCSPLINE_STATUS(CL_INVALID_WORK_DIMENSION)
    BCCSPLINE_STATUS(CL_INVALID_WORK_GROUP_SIZE)
    BCCSPLINE_STATUS(CL_INVALID_WORK_ITEM_SIZE)
    BCCSPLINE_STATUS(CL_INVALID_GLOBAL_OFFSET)
    BCCSPLINE_STATUS(CL_INVALID_BUFFER_SIZE)
    BCCSPLINE_STATUS(CL_INVALID_GLOBAL_WORK_SIZE)
#undef BCCSPLINE_STATUS
    default:
      return "unknown OpenCL status";
  }
}

// Throws DeviceError("<what>: <status name> (<code>)") unless status is CL_SUCCESS; the statuses
// that mean the driver ran out of memory say so in words.
inline void check(cl_int status, const std::string& what) {
  if (status == CL_SUCCESS) return;
  std::ostringstream message;
  message << what << ": " << status_name(status) << " (" << status << ")";
  if (status == CL_OUT_OF_HOST_MEMORY) message << ": the OpenCL driver ran out of memory";
  throw DeviceError(message.str(), status);
}

}  // namespace bccspline::detail

// Every kernel source of cl/, embedded at build time (cl/CMakeLists.txt): kernels::<name>.
#include "kernel_sources.hpp"
