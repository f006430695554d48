#include <algorithm>
#include <cstdio>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {

// Usage: kCommands in host/main.cpp.
int run_info(const std::vector<std::string>& args) {
  Arguments a(args, volume_value_options(), {});
  if (a.positional().size() != 1) throw Error("info needs exactly one input file");
  const std::string& path = a.positional()[0];
  Volume v = load_volume(path, a);
  // Sums in double: a float accumulator loses digits long before 2^31 samples.
  double lo = v.samples[0], hi = v.samples[0], sum = 0.0;
  for (float x : v.samples) {
    lo = std::min<double>(lo, x);
    hi = std::max<double>(hi, x);
    sum += x;
  }
  std::printf("file: %s\n", path.c_str());
  std::printf("lattice: %s\n", to_string(v.lattice).c_str());
  std::printf("dims: %d %d %d%s\n", v.dims[0], v.dims[1], v.dims[2], v.lattice == Lattice::bcc ? " x 2" : "");
  std::printf("spacing: %.9g\n", v.spacing);
  std::printf("origin: %.9g %.9g %.9g\n", v.origin[0], v.origin[1], v.origin[2]);
  std::printf("samples: %zu\n", v.size());
  std::printf("min: %.9g\n", lo);
  std::printf("max: %.9g\n", hi);
  std::printf("mean: %.9g\n", sum / static_cast<double>(v.size()));
  return 0;
}

}  // namespace bccspline::cli
