#include <cstdio>
#include <optional>
#include <set>

#include "arguments.hpp"
#include "camera_options.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {
namespace {

// --lattice only confirms what the filter implies (every filter belongs to one lattice).
void check_lattice(const Arguments& a, const Filter& filter) {
  if (!a.has("lattice")) return;
  Lattice wanted = parse_lattice(a.get("lattice", ""));
  if (wanted != filter.lattice())
    throw Error("filter " + filter.name() + " reconstructs " + to_string(filter.lattice()) +
                " data; --lattice " + to_string(wanted) + " needs a " + to_string(wanted) + " filter");
}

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

}  // namespace

// Usage: kCommands in host/main.cpp.
int run_error(const std::vector<std::string>& args) {
  Arguments a(args,
              {"signal", "filter", "resolution", "lattice", "table-size", "method", "table-method", "points", "seed",
               "device", "gradient", "prefilter", "neighbours"},
              {"table", "json", "quiet", "precise"});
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

// Usage: kCommands in host/main.cpp.
int run_reconstruct(const std::vector<std::string>& args) {
  std::set<std::string> values_options{"signal", "filter", "resolution", "lattice", "table-size", "method",
                                       "table-method", "device", "neighbours", "volume", "prefilter", "gradient",
                                       "offset"};
  for (const std::string& o : volume_value_options()) values_options.insert(o);
  Arguments a(args, values_options, {"quiet", "precise"});
  if (!a.has("filter")) throw Error("reconstruct needs --filter F");
  const bool scanned = a.has("volume");
  if (scanned && (a.has("signal") || a.has("resolution")))
    throw Error("reconstruct takes either --volume FILE or --signal S --resolution N, not both");
  if (!scanned && !a.has("resolution")) throw Error("reconstruct needs --resolution N (or --volume FILE)");
  if (a.positional().empty()) throw Error("reconstruct needs at least one point x,y,z");
  Filter filter = Filter::parse(a.get("filter", ""));
  check_lattice(a, filter);
  TableOptions table_options{a.get_int("table-size", 256), table_method(a)};
  resolve_table_method(filter, table_options);
  const Prefilter prefilter_kind = parse_prefilter(a.get("prefilter", "none"));
  std::optional<Signal> signal;
  SignalGrid grid;
  int resolution = 0;
  Volume volume;  // the samples of a --volume; an analytic signal is sampled below
  // Where the samples lie: sub-lattice 0 from the origin, the BCC sub-lattice 1 half a spacing on.
  std::array<double, 3> origin{};
  std::array<int, 3> counts{};
  double h = 0.0;
  if (scanned) {
    volume = load_volume(a.get("volume", ""), a);
    if (volume.lattice != filter.lattice())
      throw Error("--filter " + filter.name() + " reconstructs " + to_string(filter.lattice()) + " data, but '" +
                  a.get("volume", "") + "' is " + to_string(volume.lattice));
    h = volume.spacing;
    origin = volume.origin;
    counts = volume.dims;
  } else {
    signal = Signal::parse(a.get("signal", "ml"));
    resolution = a.get_int("resolution", 0);
    if (resolution < 2 || resolution > 1024)
      throw Error("--resolution " + std::to_string(resolution) + " is out of range (2 … 1024)");
    grid = signal_grid(filter, resolution);
    // The wider margin of prefiltered sampling (sample_coefficients), so that the faces' mirror
    // extension does not reach the sampled cube.
    grid.margin += prefilter_margin(filter, prefilter_kind);
    h = grid.spacing();
    origin = {grid.origin(), grid.origin(), grid.origin()};
    counts = {grid.points_per_axis(), grid.points_per_axis(), grid.points_per_axis()};
  }
  std::array<double, 3> lo{}, hi{};
  for (int i = 0; i < 3; ++i) {
    lo[i] = origin[i];
    hi[i] = origin[i] + h * (counts[i] - 1) + (filter.lattice() == Lattice::bcc ? 0.5 * h : 0.0);
  }
  // Points outside the samples are reflected into them in double (the mirror extension keeps
  // their value) before they become floats, which far out would lose their place within a cell.
  const QueryPoints query = mirrored_query_points(a.positional(), lo, hi);
  const std::vector<Point>& points = query.folded;
  const auto& given = query.given;  // printed as the user wrote them
  Neighbours neighbours = parse_neighbours(a.get("neighbours", "table"));
  // --neighbours and --precise choose the table's own paths, so without --method they mean it.
  const KernelMethod requested =
      kernel_method(a, a.has("neighbours") || a.has("precise") ? KernelMethod::table : KernelMethod::automatic);

  // --gradient adds three columns: ∇f̃ (analytic, by either method) or the central differences
  // of f̃ with --offset (default h/2, the error figures').
  const std::string gradient = a.get("gradient", "");
  if (!gradient.empty() && gradient != "analytic" && gradient != "central")
    throw Error("unknown gradient '" + gradient + "' (expected analytic or central)");
  if (a.has("offset") && gradient != "central") throw Error("--offset is the offset of --gradient central");
  const double offset = a.has("offset") ? parse_number(a.get("offset", ""), "--offset") : 0.5 * h;
  if (!(offset > 0.0)) throw Error("--offset must be positive");
  if (gradient == "analytic" && filter.piecewise_constant())
    throw Error("--gradient analytic: " + filter.name() +
                " is piecewise constant, its gradient zero wherever it exists: use --gradient central");

  if (a.has("precise")) {
    if (!gradient.empty()) throw Error("--gradient applies to the device path; --precise prints values only");
    if (neighbours != Neighbours::table)
      throw Error("--neighbours applies to the device path; --precise always sums every point with a non-zero weight");
    if (requested == KernelMethod::exact)
      throw Error("--method exact applies to the device path; --precise evaluates the kernel in double on the host");
    // Double precision (precise.hpp): 17 significant digits; on the device from the exact
    // piecewise polynomials where it has them (box-cubic, bcc2), on the host otherwise.
    PreciseVolume samples = scanned ? PreciseVolume::from(volume) : sample_signal_precise(*signal, grid);
    std::vector<double> values;
    std::optional<Context> context;
    if ((filter.has_exact_method() && !filter.has_exact_spatial_form()) || prefilter_kind != Prefilter::none)
      context.emplace(a.get("device", ""));
    if (prefilter_kind != Prefilter::none) samples = prefilter(*context, samples, PreciseKernel(filter), prefilter_kind);
    if (context && device_precise_filter(*context, filter))
      values = PreciseDeviceReconstructor(*context, filter, samples).values(points);
    else
      values = PreciseReconstructor(PreciseKernel(filter), std::move(samples)).values(points);
    for (std::size_t i = 0; i < points.size(); ++i)
      std::printf("%.9g %.9g %.9g %.17g\n", given[i][0], given[i][1], given[i][2], values[i]);
    return 0;
  }
  if (resolve_kernel_method(filter, requested) == KernelMethod::exact && a.has("neighbours"))
    throw Error("--neighbours applies to the table method; --method exact visits exactly the support's lattice points");
  Context context(a.get("device", ""));
  const KernelMethod method = resolve_kernel_method(context, filter, requested);  // automatic: on this device
  if (!scanned) volume = sample_signal(context, *signal, grid);
  std::optional<KernelTable> table;
  if (method != KernelMethod::exact) table = tabulate(context, filter, table_options);
  if (prefilter_kind != Prefilter::none)
    volume = table ? prefilter(context, volume, *table, prefilter_kind) : prefilter(context, volume, filter, prefilter_kind);
  Reconstructor reconstructor = table ? Reconstructor(context, *table, volume, neighbours)
                                      : Reconstructor(context, filter, volume, KernelMethod::exact);
  const std::vector<float> values = reconstructor.values(points);
  std::vector<Point> gradients;
  if (gradient == "analytic") gradients = reconstructor.gradients(points);
  if (gradient == "central") gradients = reconstructor.central_differences(points, offset);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::printf("%.9g %.9g %.9g %.9g", given[i][0], given[i][1], given[i][2], values[i]);
    if (!gradients.empty()) std::printf(" %.9g %.9g %.9g", gradients[i][0], gradients[i][1], gradients[i][2]);
    std::printf("\n");
  }
  return 0;
}

}  // namespace bccspline::cli
