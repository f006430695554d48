#pragma once
// The one place that includes the OpenCL C++ bindings, with the version pair that compiles
// with Debian's 2023.02.06 headers (TARGET 300 with MINIMUM 120 does not).
#define CL_HPP_TARGET_OPENCL_VERSION 300
#define CL_HPP_MINIMUM_OPENCL_VERSION 110
#include <CL/opencl.hpp>

#include <string>

namespace bccspline::detail {

// Name of an OpenCL status code ("CL_OUT_OF_RESOURCES").
const char* status_name(cl_int status);
// Throws Error("<what>: <status name> (<code>)") unless status is CL_SUCCESS.
void check(cl_int status, const std::string& what);

}  // namespace bccspline::detail

// Every kernel source of cl/, embedded at build time (cl/CMakeLists.txt): kernels::<name>.
#include "kernel_sources.hpp"
