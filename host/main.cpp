// bccspline: the command-line program of libbccspline.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bccspline/bccspline.hpp"
#include "commands.hpp"

namespace {

const char* const kUsage =
    "usage: bccspline <command> [options]\n"
    "\n"
    "commands:\n"
    "  devices                         list every OpenCL platform and device\n"
    "  filters [--table N]             every filter: support, neighbours, table bytes and time,\n"
    "                                  integral, partition of unity, table accuracy\n"
    "  kernel --filter F [--table N] [--method automatic|exact|fft] x,y,z [x,y,z ...]\n"
    "                                  the filter's value at each point, from its table\n"
    "  version                         print the library version\n"
    "\n"
    "common options:\n"
    "  --device SEL   <platform substring>[:<device index or name substring>]\n"
    "                 (default: $BCCSPLINE_DEVICE, else PoCL's CPU device, else the first)\n"
    "  --quiet        no progress display\n"
    "\n"
    "filters: bcc0 ... bcc5, box-linear, box-cubic, cc0 ... cc3\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  std::string command = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "devices") return bccspline::cli::run_devices(args);
    if (command == "filters") return bccspline::cli::run_filters(args);
    if (command == "kernel") return bccspline::cli::run_kernel(args);
    if (command == "version" || command == "--version") {
      std::printf("bccspline %s\n", bccspline::version().c_str());
      return 0;
    }
    std::fprintf(stderr, "bccspline: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const bccspline::Error& e) {
    std::fprintf(stderr, "bccspline %s: error: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bccspline %s: unexpected error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
