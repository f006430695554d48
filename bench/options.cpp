#include "options.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bccspline/error.hpp"

namespace bccspline::bench {
namespace {

const char* usage =
    "usage: bccspline-bench [--device SEL | --all-devices] [--json FILE] [--repeats N] [--smoke]\n"
    "                       [--only PREFIX] [--points N]\n"
    "  --device SEL    <platform substring>[:<device index or name substring>] (default: as bccspline)\n"
    "  --all-devices   every OpenCL device present, one section each\n"
    "  --json FILE     also write the rows as a JSON array\n"
    "  --repeats N     repetitions per measurement, the median is reported (default 3)\n"
    "  --smoke         every row family at toy sizes, a few filters each, one repetition (for CI)\n"
    "  --only PREFIX   only rows whose name starts with PREFIX (e.g. reconstruct/bcc3);\n"
    "                  several prefixes separated by commas (tabulate/bcc3,render/); a prefix\n"
    "                  ending in $ is a whole row name (render-brain/cc1/dvr$)\n"
    "  --points N      reconstruction points per measurement (default 4194304)\n";

int whole_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v < 1) throw Error(option + " expects a positive whole number, not '" + text + "'");
  return v;
}

}  // namespace

Options parse_options(int argc, char** argv) {
  Options o;
  bool repeats_given = false;
  long long points = 0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Error(a + " expects a value");
      return argv[++i];
    };
    if (a == "--device") {
      o.device = value();
    } else if (a == "--all-devices") {
      o.all_devices = true;
    } else if (a == "--json") {
      o.json = value();
    } else if (a == "--repeats") {
      o.repeats = whole_number(a, value());
      repeats_given = true;
    } else if (a == "--smoke") {
      o.smoke = true;
    } else if (a == "--points") {
      points = whole_number(a, value());
    } else if (a == "--only") {
      o.only = value();
    } else if (a == "--help" || a == "-h") {
      std::fputs(usage, stdout);
      std::exit(0);
    } else {
      throw Error("unknown option " + a + "\n" + usage);
    }
  }
  if (!o.device.empty() && o.all_devices) throw Error("--device and --all-devices exclude each other");
  if (points > 0) o.points = points;
  if (o.smoke) {
    o.table_size = 32;
    o.tabulate_sizes[0] = 32;
    o.tabulate_sizes[1] = 64;
    o.volume_size = 16;
    if (points == 0) o.points = 1 << 16;
    o.raw_lookups = 1 << 18;
    if (!repeats_given) o.repeats = 1;
  }
  return o;
}

}  // namespace bccspline::bench
