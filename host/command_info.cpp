#include <cstdio>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {
namespace {

int run_info(const std::vector<std::string>& args) {
  Arguments a(args, info_command().options);
  if (a.positional().size() != 1) throw Error("info needs exactly one input file");
  const std::string& path = a.positional()[0];
  // Read piece by piece: memory does not grow with the file.
  VolumeSummary v = summarize_volume(path, a);
  std::printf("file: %s\n", path.c_str());
  std::printf("lattice: %s\n", to_string(v.lattice).c_str());
  std::printf("dims: %d %d %d%s\n", v.dims[0], v.dims[1], v.dims[2], v.lattice == Lattice::bcc ? " x 2" : "");
  std::printf("spacing: %.9g\n", v.spacing);
  std::printf("origin: %.9g %.9g %.9g\n", v.origin[0], v.origin[1], v.origin[2]);
  std::printf("samples: %zu\n", v.samples);
  std::printf("min: %.9g\n", v.min);
  std::printf("max: %.9g\n", v.max);
  std::printf("mean: %.9g\n", v.mean);
  return 0;
}

}  // namespace

const Command& info_command() {
  static const Command command{"info", run_info, "info FILE [raw options]",
                               "lattice, dims, spacing, origin, sample count, min, max, mean", {raw_volume_options()}, ""};
  return command;
}

}  // namespace bccspline::cli
