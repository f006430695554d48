#pragma once
// The study library's door to a Context's device. The study library links libbccspline, whose
// internals (Context::Impl) are hidden, so it reaches the device through the public native
// handles (context.hpp) and builds its programs with Context::native_program: cached per
// context, with the core's build errors and build time. Header-only, like the helpers it uses.
#include <string>

#include "bccspline/context.hpp"
#include "device/buffer.hpp"
#include "device/launch.hpp"
#include "device/opencl.hpp"
#include "study_kernel_sources.hpp"

namespace bccspline::detail {

struct NativeDevice {
  explicit NativeDevice(Context& c)
      : owner(c),
        context(static_cast<cl_context>(c.native_context()), true),
        queue(static_cast<cl_command_queue>(c.native_queue()), true) {}

  // Kernel `name` of the program built from cl/common.clh, cl/study/signals.clh and `source`
  // (a source of cl/study/), as the core builds its own from common.clh and one source.
  cl::Kernel kernel(const KernelSource& source, const char* name) {
    const std::string program_name = std::string("study/") + source.name;
    cl::Program program(static_cast<cl_program>(owner.native_program(
                            program_name, {study_kernels::common_clh.text, study_kernels::signals_clh.text, source.text})),
                        true);
    cl_int status = CL_SUCCESS;
    cl::Kernel k(program, name, &status);
    check(status, std::string("creating kernel ") + name);
    return k;
  }

  cl::Buffer buffer(cl_mem_flags flags, std::size_t bytes, const std::string& what, const void* host = nullptr) {
    return device_buffer(context, owner.device(), flags, bytes, what, host);
  }

  Context& owner;
  cl::Context context;     // the handles, retained while this object lives
  cl::CommandQueue queue;
};

}  // namespace bccspline::detail
