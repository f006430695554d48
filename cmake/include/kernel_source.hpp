#pragma once
// One OpenCL C source embedded at build time (cmake/kernel_sources.cmake): the file's name,
// for build logs and the program cache, and its text.
namespace bccspline {
struct KernelSource {
  const char* name;
  const char* text;
};
}  // namespace bccspline
