#include "shared_options.hpp"

#include <string>
#include <utility>

#include "bccspline/kernel_method.hpp"

namespace bccspline::cli {
namespace {

// The filters with an exact method, from the library (so that the help cannot fall behind it).
std::string exact_method_names() {
  std::string text;
  for (const Filter& f : exact_method_filters()) text += (text.empty() ? "" : ", ") + f.name();
  return text;
}

}  // namespace

Option device_option() {
  return {"device", "SEL",
          "<platform substring>[:<device index or name substring>] (default: $BCCSPLINE_DEVICE, else PoCL's "
          "CPU device, else the first)"};
}

Option quiet_option() { return {"quiet", "", "no progress display"}; }

Option table_size_option() { return {"table-size", "N", "kernel table resolution (even, 16 ... 512; default 256)"}; }

Option table_method_option() { return {"table-method", "M", "how a table is made: automatic (default), exact or fft"}; }

Option method_option() {
  return {"method", "M",
          "how the kernel is evaluated: automatic (the default; figures, error --table: table): the faster, "
          "measured per filter; table: the kernel table; exact: its exact piecewise-polynomial form, no table, "
          "for " + exact_method_names()};
}

std::vector<Option> all_common_options() {
  return {device_option(), quiet_option(), table_size_option(), table_method_option(), method_option()};
}

OptionGroup common_options(std::vector<Option> options) { return {"common options", "", std::move(options)}; }

Option lattice_option() {
  return {"lattice", "bcc|cc", "the lattice the filter must reconstruct (every filter belongs to one)"};
}

Option prefilter_option() {
  return {"prefilter", "none|interp|quasi", "plain (default), interpolating or quasi-interpolating reconstruction"};
}

Option boundary_option() {
  return {"boundary", "mirror|extrapolate",
          "beyond the faces: the mirrored volume (default), or the samples extended by polynomial extrapolation "
          "before the prefilter, which keeps its order up to the faces (inside the volume's box only)"};
}

Option neighbours_option() {
  return {"neighbours", "table|filter",
          "visit every lattice point with a non-zero table weight (default) or only those in the support (the "
          "table method)"};
}

Option json_option() { return {"json", "", "JSON instead of a Markdown table"}; }

}  // namespace bccspline::cli
