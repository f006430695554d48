// bccspline reconstruct: f̃ at the given points, from an analytic signal's samples or a volume file.
#include <cstdio>
#include <optional>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "camera_options.hpp"
#include "commands.hpp"
#include "shared_options.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {
namespace {

int run_reconstruct(const std::vector<std::string>& args) {
  Arguments a(args, reconstruct_command().options);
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
  const Boundary boundary = parse_boundary(a.get("boundary", "mirror"));
  const bool coefficients = prefilter_kind != Prefilter::none || boundary == Boundary::extrapolate;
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
  // The extrapolated coefficients hold f̃ inside the box only.
  const QueryPoints query =
      boundary == Boundary::mirror
          ? mirrored_query_points(a.positional(), lo, hi)
          : boxed_query_points(a.positional(), lo, hi, "--boundary extrapolate holds f̃ inside it only");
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
    if ((filter.has_exact_method() && !filter.has_exact_spatial_form()) || coefficients) context.emplace(a.get("device", ""));
    if (coefficients) samples = prefilter(*context, samples, PreciseKernel(filter), prefilter_kind, boundary);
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
  if (coefficients)
    volume = table ? prefilter(context, volume, *table, prefilter_kind, boundary)
                   : prefilter(context, volume, filter, prefilter_kind, boundary);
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

}  // namespace

const Command& reconstruct_command() {
  static const Command command{
      "reconstruct", run_reconstruct,
      "reconstruct (--signal S --resolution N | --volume FILE [raw options]) --filter F\n"
      "            [--lattice bcc|cc] [--precise] [--method M] [--neighbours table|filter]\n"
      "            [--prefilter none|interp|quasi] [--boundary mirror|extrapolate]\n"
      "            [--gradient analytic | --gradient central [--offset S]] x,y,z [x,y,z ...]",
      "f̃ at each point, from an analytic signal's samples or a volume file: x y z value\n"
      "(beyond the faces the volume is mirrored about its outermost lattice planes, or with\n"
      "--boundary extrapolate extended polynomially, for points inside its box); with\n"
      "--gradient three more columns: analytic: ∇f̃, by either method (the table's from a\n"
      "derivative table; not bcc0, cc0); central: (f̃(x + S·e) − f̃(x − S·e)) / 2S along each\n"
      "axis, S world units (default h/2)",
      {{"options", "",
        {{"signal", "S", "the analytic signal sampled (names below; default ml)"},
         {"resolution", "N", "its samples: BCC N³×2 or CC N³ (2 ... 1024)"},
         {"volume", "FILE", "the samples of a volume file instead (raw options below)"},
         {"filter", "F", "the filter (names below)"},
         lattice_option(),
         {"precise", "", "double precision on the host: the values with 17 significant digits"},
         neighbours_option(),
         prefilter_option(),
         boundary_option(),
         {"gradient", "analytic|central", "three more columns: ∇f̃ (analytic), or the central differences of f̃"},
         {"offset", "S", "the offset of --gradient central, in world units (default h/2)"}}},
       raw_volume_options(),
       common_options(all_common_options())},
      ""};
  return command;
}

}  // namespace bccspline::cli
