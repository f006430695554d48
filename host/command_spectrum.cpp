#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "shared_options.hpp"

namespace bccspline::cli {
namespace {

// --profile 100|110|111 → the direction.
Frequency parse_direction(const std::string& text) {
  if (text == "100") return {1.0, 0.0, 0.0};
  if (text == "110") return {1.0, 1.0, 0.0};
  if (text == "111") return {1.0, 1.0, 1.0};
  throw Error("unknown direction '" + text + "' for --profile (expected 100, 110 or 111)");
}

double parse_extent(const Arguments& a) {
  if (!a.has("extent")) return 3.0;
  const std::string text = a.get("extent", "");
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v <= 0.0 || v > 100.0)
    throw Error("--extent expects a number greater than 0 and at most 100, got '" + text + "'");
  return v;
}

int parse_samples(const Arguments& a, int fallback, int most) {
  int n = a.get_int("samples", fallback);
  if (n < 2 || n > most) throw Error("--samples must be between 2 and " + std::to_string(most));
  return n;
}

// H along the direction from 0 to extent × the pass band's edge: r/edge, |ω|, H.
void print_profile(const Filter& filter, const std::string& name, double extent, int samples) {
  const Frequency u0 = parse_direction(name);
  const double norm = std::sqrt(u0[0] * u0[0] + u0[1] * u0[1] + u0[2] * u0[2]);
  const double edge = passband_edge(filter.lattice(), u0);
  std::printf("# %s along [%s]: pass band edge at |omega| = %.17g\n# r/edge |omega| H\n", filter.name().c_str(),
              name.c_str(), edge);
  for (int i = 0; i < samples; ++i) {
    const double s = extent * i / (samples - 1), r = s * edge;
    const double h = normalised_response(filter, {r * u0[0] / norm, r * u0[1] / norm, r * u0[2] / norm});
    std::printf("%.9g %.9g %.9g\n", s, r, h);
  }
}

// H on ω_z = 0 over [−extent, extent]² in units of the [100] edge, one row per ω_y (gnuplot's
// grid format: a blank line after each row).
void print_plane(const Filter& filter, double extent, int samples) {
  const double edge = passband_edge(filter.lattice(), {1.0, 0.0, 0.0});
  std::printf("# %s on omega_z = 0, omega in units of the [100] edge %.17g\n# omega_x/edge omega_y/edge H\n",
              filter.name().c_str(), edge);
  for (int j = 0; j < samples; ++j) {
    const double v = extent * (2.0 * j / (samples - 1) - 1.0);
    for (int i = 0; i < samples; ++i) {
      const double u = extent * (2.0 * i / (samples - 1) - 1.0);
      std::printf("%.6g %.6g %.9g\n", u, v, normalised_response(filter, {u * edge, v * edge, 0.0}));
    }
    std::printf("\n");
  }
}

int run_spectrum(const std::vector<std::string>& args) {
  Arguments a(args, spectrum_command().options);
  if (!a.positional().empty()) throw Error("spectrum takes no positional arguments (got '" + a.positional()[0] + "')");
  const bool curve = a.has("profile") || a.has("plane");
  if (a.has("table")) {
    if (a.has("filter")) throw Error("--table covers every filter; drop --filter");
    if (curve) throw Error("--profile and --plane need one --filter F, not --table");
  } else {
    if (!a.has("filter")) throw Error("spectrum needs --filter F (or --table)");
    if (a.has("no-error") || a.has("device")) throw Error("--no-error and --device apply to --table only");
  }
  if (a.has("profile") && a.has("plane")) throw Error("give --profile or --plane, not both");
  if (curve && a.has("json")) throw Error("--json applies to the numbers; --profile and --plane print columns");
  if (!curve && (a.has("extent") || a.has("samples"))) throw Error("--extent and --samples apply to --profile and --plane");

  if (a.has("table")) {
    std::vector<SpectrumTableRow> rows;
    if (a.has("no-error")) {
      rows = spectrum_table();
    } else {
      Context context(a.get("device", ""));
      Progress progress(static_cast<int>(Filter::all().size() + paper_error_series().size()), a.has("quiet"));
      rows = spectrum_table(context, [&progress](int, int, const std::string& what) { progress.step(what); });
    }
    std::fputs((a.has("json") ? to_json(rows) + "\n" : to_markdown(rows)).c_str(), stdout);
    return 0;
  }

  const Filter filter = Filter::parse(a.get("filter", ""));
  if (a.has("profile")) {
    print_profile(filter, a.get("profile", ""), parse_extent(a), parse_samples(a, 601, 1000001));
    return 0;
  }
  if (a.has("plane")) {
    print_plane(filter, parse_extent(a), parse_samples(a, 241, 4001));
    return 0;
  }
  const FrequencyResponse response = frequency_response(filter);
  if (a.has("json")) {
    std::printf("%s\n", to_json(response).c_str());
  } else {
    std::fputs(to_markdown({{response, std::nullopt, 0, 0}}).c_str(), stdout);
  }
  return 0;
}

}  // namespace

const Command& spectrum_command() {
  static const Command command{
      "spectrum", run_spectrum,
      "spectrum --filter F [--json]\n"
      "spectrum --table [--json] [--no-error]\n"
      "spectrum --filter F --profile 100|110|111 | --plane [--extent X] [--samples N]",
      "smoothing S and postaliasing P of the filter's frequency response H = d·φ̂\n"
      "(docs/frequency-response.md); with --table every filter, with the ML rms error of the\n"
      "error table's filters at its middle resolution; --profile and --plane print H along a\n"
      "direction to X (default 3) times the pass band's edge, or on ω_z = 0, as columns for plotting",
      {{"options", "",
        {{"filter", "F", "the filter (names below)"},
         {"table", "", "every filter"},
         {"no-error", "", "--table without the ML rms column (no OpenCL device)"},
         json_option(),
         {"profile", "100|110|111", "H along the direction [100], [110] or [111], as columns"},
         {"plane", "", "H on ω_z = 0 as columns, a row of them per ω_y"},
         {"extent", "X", "how far --profile and --plane reach, in pass band edges (default 3)"},
         {"samples", "N", "the points of --profile (default 601) or along each axis of --plane (default 241)"}}},
       common_options({device_option(), quiet_option()})},
      ""};
  return command;
}

}  // namespace bccspline::cli
