#pragma once
// Kernel arguments set by name, for kernels with long argument lists (the ray casters): the
// names and types come from the kernel itself (clGetKernelArgInfo, so its program is built with
// -cl-kernel-arg-info, kKernelArgInfoOption), and every argument is checked against them as it is
// set: a name the kernel does not declare, a value whose type is not the declared one, an
// argument set twice or never set is an Error naming the kernel and the argument. A kernel's
// parameter list and the host's calls can then change apart without silently shifting.
#include <string>
#include <unordered_map>
#include <vector>

#include "bccspline/error.hpp"
#include "device/launch.hpp"
#include "device/opencl.hpp"

namespace bccspline::detail {

// The build option that makes a program's argument names and types queryable.
inline constexpr const char* kKernelArgInfoOption = " -cl-kernel-arg-info";

// The OpenCL C type name of an argument value, as CL_KERNEL_ARG_TYPE_NAME spells it; a buffer
// matches any pointer type (its element type is the kernel's business).
template <class T> struct ArgumentType;
template <> struct ArgumentType<cl_int> { static constexpr const char* name = "int"; };
template <> struct ArgumentType<cl_uint> { static constexpr const char* name = "uint"; };
template <> struct ArgumentType<float> { static constexpr const char* name = "float"; };
template <> struct ArgumentType<cl_float2> { static constexpr const char* name = "float2"; };
template <> struct ArgumentType<cl_float4> { static constexpr const char* name = "float4"; };
template <> struct ArgumentType<cl_int4> { static constexpr const char* name = "int4"; };
template <> struct ArgumentType<cl::Buffer> { static constexpr const char* name = "*"; };

class KernelArguments {
 public:
  explicit KernelArguments(cl::Kernel& kernel) : kernel_(kernel), function_(kernel_name(kernel)) {
    const cl_uint count = kernel.getInfo<CL_KERNEL_NUM_ARGS>();
    for (cl_uint i = 0; i < count; ++i) {
      Declared d;
      d.index = i;
      d.name = source_name(trimmed(kernel.getArgInfo<CL_KERNEL_ARG_NAME>(i)));
      d.type = trimmed(kernel.getArgInfo<CL_KERNEL_ARG_TYPE_NAME>(i));
      if (d.name.empty())
        throw Error(function_ + ": its program was built without " + std::string(kKernelArgInfoOption + 1) +
                    ", so its arguments cannot be set by name");
      names_.push_back(d.name);
      declared_.emplace(d.name, d);
    }
  }

  template <class T>
  KernelArguments& set(const std::string& name, const T& value) {
    auto it = declared_.find(name);
    if (it == declared_.end()) {
      std::string all;
      for (const std::string& n : names_) all += (all.empty() ? "" : ", ") + n;
      throw Error(function_ + " has no argument '" + name + "' (it takes " + all + ")");
    }
    Declared& d = it->second;
    if (d.set) throw Error(function_ + ": argument '" + name + "' is set twice");
    const std::string expected = ArgumentType<T>::name;
    const bool matches = expected == "*" ? !d.type.empty() && d.type.back() == '*' : d.type == expected;
    if (!matches)
      throw Error(function_ + ": argument '" + name + "' is declared " + d.type + ", the host passes " +
                  (expected == "*" ? "a buffer" : expected));
    set_arg(kernel_, d.index, value);
    d.set = true;
    return *this;
  }

  // Throws naming every argument not set yet; call it before the launch.
  void check_complete() const {
    std::string missing;
    for (const std::string& n : names_)
      if (!declared_.at(n).set) missing += (missing.empty() ? "" : ", ") + n;
    if (!missing.empty()) throw Error(function_ + ": arguments not set: " + missing);
  }

 private:
  struct Declared {
    cl_uint index = 0;
    std::string name, type;
    bool set = false;
  };
  // The runtime's strings may carry their terminating NUL (and some, qualifiers' spaces).
  static std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
    return s;
  }
  // PoCL's compiler reports a parameter named like a built-in function (step) as _cl_step.
  static std::string source_name(std::string s) {
    return s.rfind("_cl_", 0) == 0 ? s.substr(4) : s;
  }
  cl::Kernel& kernel_;
  std::string function_;
  std::vector<std::string> names_;  // in the kernel's order, for the message of check_complete
  std::unordered_map<std::string, Declared> declared_;
};

}  // namespace bccspline::detail
