#include <cstdio>
#include <optional>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "shared_options.hpp"

namespace bccspline::cli {
namespace {

ErrorOptions error_options(const Arguments& a) {
  ErrorOptions o;
  int points = a.get_int("points", static_cast<int>(o.points));
  if (points < 1 || points > 50000000) throw Error("--points must be between 1 and 50000000");
  o.points = static_cast<std::size_t>(points);
  if (a.has("seed")) o.seed = parse_unsigned(a.get("seed", ""), "--seed");
  std::string gradient = a.get("gradient", "central");
  if (gradient != "central" && gradient != "analytic")
    throw Error("unknown gradient '" + gradient + "' (expected central or analytic)");
  o.analytic_gradient = gradient == "analytic";
  o.precise = a.has("precise");
  o.prefilter = parse_prefilter(a.get("prefilter", "none"));
  o.neighbours = parse_neighbours(a.get("neighbours", "table"));
  if (o.precise && o.neighbours != Neighbours::table)
    throw Error("--neighbours applies to the device path; --precise always sums every point with a non-zero weight");
  // --neighbours and --precise choose the table's own paths, so without --method they mean it.
  o.method = kernel_method(a, a.has("neighbours") || o.precise ? KernelMethod::table : KernelMethod::automatic);
  if (o.precise && o.method == KernelMethod::exact)
    throw Error("--method exact applies to the device path; --precise evaluates the kernel in double on the host");
  if (o.method == KernelMethod::exact && a.has("neighbours"))
    throw Error("--neighbours applies to the table method; --method exact visits exactly the support's lattice points");
  return o;
}

// --filter F1,F2,… and/or --resolution N1,N2,…: every filter at every resolution, orders between
// successive ones. The resolutions are BCC N; CC filters are measured at M = round(2^{1/3} N),
// the equal sample count.
std::vector<ErrorSeries> list_series(const Arguments& a) {
  std::vector<int> bcc;
  for (const std::string& n : split_list(a.get("resolution", ""))) bcc.push_back(parse_int(n, "--resolution"));
  std::vector<ErrorSeries> series;
  for (const std::string& name : split_list(a.get("filter", ""))) {
    Filter filter = Filter::parse(name);
    check_lattice(a, filter);
    ErrorSeries s{filter.name(), {}};
    for (int n : bcc) s.resolutions.push_back(filter.lattice() == Lattice::cc ? equal_sample_count_resolution(n) : n);
    series.push_back(s);
  }
  return series;
}

int run_error(const std::vector<std::string>& args) {
  Arguments a(args, error_command().options);
  if (!a.positional().empty()) throw Error("error takes no positional arguments (got '" + a.positional()[0] + "')");
  Signal signal = Signal::parse(a.get("signal", "ml"));
  TableOptions table_options{a.get_int("table-size", 256), table_method(a)};
  validate(table_options);
  ErrorOptions options = error_options(a);

  bool listed = a.get("filter", "").find(',') != std::string::npos ||
                a.get("resolution", "").find(',') != std::string::npos;
  if (a.has("table") || listed) {
    if (a.has("table") && (a.has("filter") || a.has("resolution") || a.has("lattice")))
      throw Error("--table measures its own filters and resolutions; drop --filter, --resolution and --lattice");
    if (listed && (!a.has("filter") || !a.has("resolution")))
      throw Error("a series needs both --filter F1,F2,… and --resolution N1,N2,…");
    std::vector<ErrorSeries> series = a.has("table") ? paper_error_series() : list_series(a);
    // The paper's comparison is made with tables, as figures' table.md: --method changes that.
    if (a.has("table") && !a.has("method") && !options.precise) options.method = KernelMethod::table;
    if (!options.precise)
      for (const ErrorSeries& s : series) resolve_kernel_method(Filter::parse(s.filter), options.method);
    int total = 0;
    for (const ErrorSeries& s : series) total += 1 + static_cast<int>(s.resolutions.size());
    Context context(a.get("device", ""));
    Progress progress(total, a.has("quiet"));
    std::vector<ErrorFigures> rows = measure_error_series(
        context, signal, series, table_options, options,
        [&progress](int, int, const std::string& what) { progress.step(what); });
    std::fputs((a.has("json") ? to_json(rows) + "\n" : to_markdown(rows)).c_str(), stdout);
    return 0;
  }

  if (!a.has("filter")) throw Error("error needs --filter F (or --table)");
  if (!a.has("resolution")) throw Error("error needs --resolution N");
  Filter filter = Filter::parse(a.get("filter", ""));
  check_lattice(a, filter);
  resolve_table_method(filter, table_options);
  if (!options.precise) resolve_kernel_method(filter, options.method);
  int resolution = a.get_int("resolution", 0);
  Context context(a.get("device", ""));
  KernelTable table = tabulate(context, filter, table_options);
  ErrorFigures f = measure_error(context, signal, table, resolution, options);
  if (a.has("json")) {
    std::printf("%s\n", to_json(f).c_str());
  } else {
    std::fputs(to_markdown({f}).c_str(), stdout);
  }
  return 0;
}

}  // namespace

const Command& error_command() {
  static const Command command{
      "error", run_error,
      "error --signal S --filter F --resolution N [--lattice bcc|cc] [--method M] [--json]\n"
      "error --table [--signal S] [--json]\n"
      "error --filter F1,F2,... --resolution N1,N2,... [--json]",
      "error figures of one reconstruction (docs/mathematics.md); with --table the paper's\n"
      "comparison: bcc1, box-linear, bcc3, box-cubic at N = 32, 64, 96 and cc1, cc3 at equal\n"
      "sample count; with lists a convergence series: every filter at every N, with orders\n"
      "(CC filters at M = round(2^(1/3) N), the equal sample count)",
      {{"options", "",
        {{"signal", "S", "the signal sampled (names below; default ml)"},
         {"filter", "F", "the filter (names below), or a list F1,F2,... for a series"},
         {"resolution", "N", "BCC N³×2 samples, or a list N1,N2,... for a series"},
         lattice_option(),
         {"table", "", "the paper's comparison, its own filters and resolutions"},
         {"points", "P", "the random points (default 200000)"},
         {"seed", "S", "the random points' seed, from 0 to 2^64 - 1 (default 20081)"},
         {"gradient", "central|analytic",
          "∇f̃ by central differences (default) or analytic: from the derivative table, or with --method exact the "
          "exact gradient from the same pass as f̃"},
         {"precise", "", "double precision on the host, kernel error < 1e-8"},
         prefilter_option(),
         neighbours_option(),
         json_option()}},
       common_options(all_common_options())},
      ""};
  return command;
}

}  // namespace bccspline::cli
