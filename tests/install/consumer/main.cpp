// Uses an installed libbccspline; built both through find_package(bccspline) and through
// pkg-config by ../run_consumer.sh. It has to run on machines without an OpenCL device, so it
// only calls functions that need no Context.
#include <bccspline/bccspline.hpp>

#include <exception>
#include <iostream>

int main() {
  // Never called (it would need an OpenCL platform), but referencing it links in the part of
  // the library that uses OpenCL and clFFT: against a static libbccspline this build then
  // fails unless those dependencies come along through the CMake package or pkg-config.
  auto* volatile list_devices = &bccspline::list_devices;
  if (list_devices == nullptr) return 1;

  try {
    std::cout << "bccspline " << bccspline::version() << '\n';
    const int neighbours = bccspline::Filter::parse("bcc3").neighbours();
    std::cout << "bcc3 neighbours: " << neighbours << '\n';
    if (neighbours != 64) {
      std::cerr << "expected 64 neighbours for bcc3\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
