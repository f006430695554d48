// bccspline-bench: the benchmark harness of bccspline (bench/README.md).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "bccspline/version.hpp"
#include "options.hpp"
#include "report.hpp"
#include "suites.hpp"

using namespace bccspline;
using namespace bccspline::bench;

namespace {

// The selectors of the devices to measure: "<platform>:<index>" for every device, or the one
// --device (or the default) picks.
std::vector<std::string> selectors(const Options& o) {
  if (!o.all_devices) return {o.device};
  std::vector<std::string> all;
  for (const DeviceInfo& d : list_devices()) all.push_back(d.platform + ":" + std::to_string(d.device_index));
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  Report report;
  std::string out;
  Options o;
  int status = 0;
  try {
    if (argc == 4 && std::strcmp(argv[1], "--startup-probe") == 0) return startup_probe(argv[2], std::stoi(argv[3]));
    o = parse_options(argc, argv);
    for (const std::string& selector : selectors(o)) {
      Context context(selector);
      const DeviceInfo& info = context.device();
      std::fprintf(stderr, "bccspline-bench %s on %s (%s), %u compute units%s\n", version().c_str(),
                   info.device.c_str(), info.platform.c_str(), info.compute_units, o.smoke ? ", smoke run" : "");
      Run run{context, o, report, info.device, selector};
      tabulate_rows(run);
      lookup_rows(run);
      const auto closed = closed_form_rows(run);
      reconstruct_rows(run, closed);
      exact_rows(run, closed);
      render_rows(run);
      startup_rows(run);
      out += "## " + info.device + " (" + info.platform + ", " + std::to_string(info.compute_units) +
             " compute units)\n\n" + report.markdown(info.device) + "\n";
    }
  } catch (const std::exception& e) {
    // The rows measured so far are still printed and written: a long run is not lost to a late failure.
    std::fprintf(stderr, "bccspline-bench: %s\n", e.what());
    if (out.empty() && !report.rows().empty()) out = report.markdown(report.rows().front().device);
    status = 1;
  }
  std::fputs(out.c_str(), stdout);
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    f << report.json();
    if (!f) {
      std::fprintf(stderr, "bccspline-bench: cannot write %s\n", o.json.c_str());
      status = 1;
    }
  }
  return status;
}
