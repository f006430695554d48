#include <cstdio>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"

namespace bccspline::cli {
namespace {

int run_devices(const std::vector<std::string>& args) {
  Arguments a(args, devices_command().options);
  if (!a.positional().empty()) throw Error("devices takes no arguments");
  std::vector<DeviceInfo> devices = list_devices();
  std::printf("| platform | index | device | OpenCL | compute units | global memory |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const DeviceInfo& d : devices)
    std::printf("| %s | %zu | %s | %s | %u | %.1f GiB |\n", d.platform.c_str(), d.device_index, d.device.c_str(),
                d.opencl_version.c_str(), d.compute_units, d.global_memory / double(1ull << 30));
  return 0;
}

}  // namespace

const Command& devices_command() {
  static const Command command{"devices", run_devices, "devices", "list every OpenCL platform and device", {}, ""};
  return command;
}

}  // namespace bccspline::cli
