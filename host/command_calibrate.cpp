// bccspline calibrate: measures on one device what `automatic` chooses the kernel method by, and
// records it in the cache folder, where every later process on this device reads it
// (method_speed_ratios, dvr_speed_ratio).
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "bccspline/advanced/method_figures.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "shared_options.hpp"

namespace bccspline::cli {
namespace {

std::string ratio_text(const std::optional<double>& r) {
  if (!r) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", *r);
  return text;
}

// Throws unless the figures can be recorded in `file`: checked before a minute of measuring,
// since the library's recording is best effort and would only keep them for this run.
void check_recordable(const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path path(file), folder = path.parent_path();
  const std::string fallback = " (BCCSPLINE_CACHE_DIR=off measures for this run only)";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
    throw Error("cannot record the figures in " + file + ": the cache folder " + folder.string() +
                (fs::exists(folder) ? " is not a folder" : " cannot be created: " + ec.message()) + fallback);
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw Error("cannot record the figures in " + file + ": something other than a file has that name" + fallback);
  if (::access(folder.c_str(), W_OK) != 0)
    throw Error("cannot record the figures in " + file + ": the cache folder is not writable: " +
                std::strerror(errno) + fallback);
}

int run_calibrate(const std::vector<std::string>& args) {
  Arguments a(args, calibrate_command().options);
  if (!a.positional().empty()) throw Error("calibrate takes no positional arguments");
  std::vector<Filter> filters;
  if (a.has("filter")) {
    for (const std::string& name : split_list(a.get("filter", ""))) {
      Filter f = Filter::parse(name);
      if (!f.has_exact_method())
        throw Error("--filter " + name + ": it has no exact method, so the table is its only method (nothing to measure)");
      filters.push_back(f);
    }
  } else {
    filters = exact_method_filters();
  }
  Context context(a.get("device", ""));
  const std::string file = recorded_figures_file(context);
  if (!file.empty()) check_recordable(file);
  Progress progress(2 * static_cast<int>(filters.size()), a.has("quiet"));
  struct Row {
    Filter filter;
    MethodSpeedRatios values;
    std::optional<DvrSpeedRatio> dvr;
  };
  std::vector<Row> rows;
  for (const Filter& f : filters) {
    progress.step("timing the kernel methods of " + f.name());
    Row row{f, measure_kernel_methods(context, f), std::nullopt};
    progress.step("timing DVR frames of " + f.name());
    if (analytic_shading(f, ShadingGradient::automatic)) row.dvr = measure_dvr_methods(context, f);  // exact: checked above
    rows.push_back(row);
  }

  const DeviceInfo& d = context.device();
  std::printf("Kernel methods on %s (%s): the exact method's samples/s over the table's (R = 256, resident "
              "points, alternating passes), and DVR frame seconds by the table (shaded from its gradient volume) "
              "over those by the exact method\n\n",
              d.device.c_str(), d.platform.c_str());
  std::printf("| filter | exact / table, random | exact / table, ray | automatic picks | DVR table / exact | "
              "automatic picks in DVR |\n|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::string dvr_pick = "as for values";
    if (r.dvr && r.dvr->table_over_exact) dvr_pick = *r.dvr->table_over_exact > 1.0 ? "exact" : "table";
    std::printf("| %s | %.3f | %.3f | %s | %s | %s |\n", r.filter.name().c_str(), r.values.random, r.values.ray,
                to_string(resolve_kernel_method(context, r.filter, KernelMethod::automatic)).c_str(),
                ratio_text(r.dvr ? r.dvr->table_over_exact : std::nullopt).c_str(), dvr_pick.c_str());
  }
  // bcc0 and cc0 run one loop by either method: their 1 is never measured, so never recorded.
  std::string constant, measured;
  for (const Row& r : rows) (r.filter.piecewise_constant() ? constant : measured) += (", " + r.filter.name());
  if (!constant.empty())
    std::printf("\n%s: the same indicator loop by either method (1 by construction), so nothing was measured "
                "or recorded for %s.\n",
                constant.substr(2).c_str(), constant.find(',', 2) == std::string::npos ? "it" : "them");
  if (measured.empty()) return 0;
  if (file.empty()) {
    std::printf("\nThe cache is disabled (BCCSPLINE_CACHE_DIR=off): these figures held for this run only.\n");
    return 0;
  }
  if (const std::string failure = figure_recording_failure(context); !failure.empty()) {
    std::fflush(stdout);
    std::fprintf(stderr, "bccspline calibrate: error: the figures of %s were not recorded (%s); they held for "
                 "this run only\n", measured.substr(2).c_str(), failure.c_str());
    return 1;
  }
  std::printf("\nRecorded in %s: `automatic` on this device chooses by the figures of %s from now on.\n",
              file.c_str(), measured.substr(2).c_str());
  return 0;
}

}  // namespace

const Command& calibrate_command() {
  static const Command command{
      "calibrate", run_calibrate, "calibrate [--filter F1,F2,...] [--device SEL]",
      "measure on the device which kernel method is faster for each filter (and in DVR), and\n"
      "record it in the cache folder: --method automatic then chooses by it on this device",
      {{"options", "", {{"filter", "F1,F2,...", "the filters measured (default: every filter with an exact method)"}}},
       common_options({device_option(), quiet_option()})},
      "without it, PoCL's CPU device chooses by the figures built into the library and any other device "
      "measures a filter the first time automatic needs it (and records it); BCCSPLINE_METHOD_CHOICE=reference "
      "uses the built-in figures everywhere (docs/exact.md)"};
  return command;
}

}  // namespace bccspline::cli
