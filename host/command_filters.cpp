#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "arguments.hpp"
#include "bccspline/advanced/method_figures.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "shared_options.hpp"

namespace bccspline::cli {
namespace {

constexpr int kSamplePoints = 10000;
constexpr unsigned kSeed = 20081;  // fixed, so the report is reproducible

// ∫ of the trilinear interpolant of the table: Σ over the full grid of node value × Δ³, each
// wedge node standing for its distinct signed permutations (half weight on the box faces).
double table_integral(const KernelTable& t) {
  const int half = t.layout.resolution() / 2;
  const double d3 = std::pow(t.layout.spacing(), 3);
  double sum = 0.0;
  for (int i = 0; i <= half; ++i)
    for (int j = 0; j <= i; ++j)
      for (int k = 0; k <= j; ++k) {
        int perms = (i == j && j == k) ? 1 : (i == j || j == k) ? 3 : 6;
        double weight = perms;
        for (int c : {i, j, k}) weight *= c == 0 ? 1.0 : (c == half ? 1.0 : 2.0);
        sum += weight * t.values[TableLayout::index(i, j, k)];
      }
  return sum * d3;
}

// Points uniform in [lo, hi)³.
std::vector<Point> random_points(float lo, float hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<Point> p(kSamplePoints);
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

// Largest |Σ_p φ(x − p) − 1| over random points, reconstructing a volume of ones on the device
// (points kept away from the edges, so no clamped sample enters), and the neighbour counts.
struct PartitionCheck {
  double max_deviation;
  double mean_neighbours;
  int min_neighbours, max_neighbours;
};
PartitionCheck partition_of_unity(Context& context, const KernelTable& table, Neighbours neighbours) {
  const int n = 16;
  Volume ones = Volume::sample(table.filter.lattice(), {n, n, n}, 1.0, {0, 0, 0},
                               [](double, double, double) { return 1.0; });
  Reconstructor r(context, table, ones, neighbours);
  std::vector<Point> points = random_points(6.0f, 8.0f, kSeed);
  std::vector<float> v = r.values(points);
  std::vector<int> counts = r.neighbour_counts(points);
  double total = 0.0;
  for (int c : counts) total += c;
  PartitionCheck c{0.0, total / counts.size(), *std::min_element(counts.begin(), counts.end()),
                   *std::max_element(counts.begin(), counts.end())};
  for (float x : v) c.max_deviation = std::max(c.max_deviation, std::abs(double(x) - 1.0));
  return c;
}

// Largest |lookup − exact| over random points of the bounding box, looked up on the device.
double lookup_error(Context& context, const KernelTable& table) {
  float B = static_cast<float>(table.filter.half_width());
  std::vector<Point> points = random_points(-B, B, kSeed + 1);
  std::vector<float> v = lookup_table(context, table, points);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    worst = std::max(worst, std::abs(v[i] - table.filter.exact_value({p[0], p[1], p[2]})));
  }
  return worst;
}

// The kernel methods of one filter side by side: how fast each reconstructs (points per second
// over a volume of random samples, after a first call that builds the programs) and how far each
// one's kernel lies from the double-precision exact value (Filter::exact_value) at random points
// of the support box. For box-cubic and bcc2, which have no closed form on the host, the table
// is compared with the exact method's piecewise polynomials instead.
struct MethodReport {
  double table_rate = 0.0, exact_rate = 0.0;  // points per second
  double table_deviation = NAN, exact_deviation = NAN;
  bool table_against_exact_method = false;
};

double points_per_second(Reconstructor& r, const std::vector<Point>& points) {
  r.values({points.begin(), points.begin() + 64});  // builds the program
  auto start = std::chrono::steady_clock::now();
  r.values(points);
  return points.size() / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

MethodReport compare_methods(Context& context, const KernelTable& table) {
  const Filter& f = table.filter;
  MethodReport m;
  const int n = 24;
  std::mt19937 rng(kSeed + 2);
  std::uniform_real_distribution<double> sample(0.0, 1.0);
  Volume volume = Volume::sample(f.lattice(), {n, n, n}, 1.0, {0, 0, 0}, [&](double, double, double) { return sample(rng); });
  std::vector<Point> points = random_points(4.0f, n - 5.0f, kSeed + 3);
  for (int copies = 0; copies < 4; ++copies) points.insert(points.end(), points.begin(), points.begin() + kSamplePoints);
  Reconstructor by_table(context, table, volume);
  m.table_rate = points_per_second(by_table, points);

  const float B = static_cast<float>(f.half_width());
  const std::vector<Point> ys = random_points(-B, B, kSeed + 1);
  const std::vector<float> looked_up = lookup_table(context, table, ys);
  std::vector<float> exact;
  if (f.has_exact_method()) {
    Reconstructor by_exact(context, f, volume, KernelMethod::exact);
    m.exact_rate = points_per_second(by_exact, points);
    exact = evaluate_kernel(context, f, ys, KernelMethod::exact);
  }
  if (f.has_exact_spatial_form()) {
    m.table_deviation = m.exact_deviation = 0.0;
    for (std::size_t i = 0; i < ys.size(); ++i) {
      const double reference = f.exact_value({ys[i][0], ys[i][1], ys[i][2]});
      m.table_deviation = std::max(m.table_deviation, std::abs(looked_up[i] - reference));
      if (!exact.empty()) m.exact_deviation = std::max(m.exact_deviation, std::abs(exact[i] - reference));
    }
  } else if (!exact.empty()) {
    m.table_against_exact_method = true;
    m.table_deviation = 0.0;
    for (std::size_t i = 0; i < ys.size(); ++i)
      m.table_deviation = std::max(m.table_deviation, double(std::abs(looked_up[i] - exact[i])));
  }
  return m;
}

std::string deviation_text(double d) {
  if (std::isnan(d)) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", d);
  return text;
}

std::string bytes_text(std::size_t b) {
  char text[32];
  if (b >= (1u << 20))
    std::snprintf(text, sizeof text, "%.2f MiB", b / double(1u << 20));
  else
    std::snprintf(text, sizeof text, "%.1f KiB", b / 1024.0);
  return text;
}

int run_filters(const std::vector<std::string>& args) {
  Arguments a(args, filters_command().options);
  if (!a.positional().empty()) throw Error("filters takes no positional arguments");
  TableOptions options{table_size(a), TableMethod::automatic};
  // The report times the tabulation itself: a table read back from the disk cache would time the read.
  options.use_cache = false;
  validate(options);
  Context context(a.get("device", ""));
  std::vector<Filter> filters = Filter::all();

  struct Row {
    Filter filter;
    KernelTable table;
    PartitionCheck pou, pou_support_only;
    double integral;
    MethodReport methods;
  };
  std::vector<Row> rows;
  struct Comparison {
    std::string filter;
    double exact_error, fft_error, fft_origin;
  };
  std::vector<Comparison> comparisons;
  Progress progress(2 * static_cast<int>(filters.size()) + 2, a.has("quiet"));
  for (const Filter& f : filters) {
    progress.step("tabulating " + f.name());
    KernelTable t = tabulate(context, f, options);
    rows.push_back({f, t, partition_of_unity(context, t, Neighbours::table),
                    partition_of_unity(context, t, Neighbours::filter), table_integral(t), {}});
  }
  for (Row& r : rows) {
    progress.step("timing the kernel methods of " + r.filter.name());
    r.methods = compare_methods(context, r.table);
  }
  for (const char* name : {"bcc1", "box-linear"}) {
    progress.step(std::string("comparing the exact and FFT tables of ") + name);
    Filter f = Filter::parse(name);
    const KernelTable& exact = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.filter == f; })->table;
    KernelTable fft = tabulate(context, f, {options.resolution, TableMethod::fft});
    comparisons.push_back({name, lookup_error(context, exact), lookup_error(context, fft), fft.lookup({0, 0, 0})});
  }

  const DeviceInfo& d = context.device();
  std::printf("Filters on %s (%s), %d³ tables, %d random points (seed %u)\n\n", d.device.c_str(), d.platform.c_str(),
              options.resolution, kSamplePoints, kSeed);
  std::printf("| filter | lattice | support box | neighbours in the support | with the table's band: mean, range "
              "| table | table bytes | tabulation s | integral | partition of unity max dev | the same, support only |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    char band[64];
    std::snprintf(band, sizeof band, "%.2f, %d–%d", r.pou.mean_neighbours, r.pou.min_neighbours, r.pou.max_neighbours);
    std::string support = std::to_string(r.pou_support_only.min_neighbours);
    if (r.pou_support_only.max_neighbours != r.pou_support_only.min_neighbours)
      support += "–" + std::to_string(r.pou_support_only.max_neighbours);
    double B = r.filter.half_width();
    std::printf("| %s | %s | [−%g, %g]³ | %s | %s | %s | %s | %.3f | %.7f | %.2e | %.2e |\n", r.filter.name().c_str(),
                to_string(r.filter.lattice()).c_str(), B, B, support.c_str(), band, to_string(r.table.method).c_str(),
                bytes_text(r.table.bytes()).c_str(), r.table.seconds, r.integral, r.pou.max_deviation,
                r.pou_support_only.max_deviation);
  }
  std::printf("\nLargest deviation of the table lookup from the exact kernel (%d random points in the support box):\n\n",
              kSamplePoints);
  std::printf("| filter | exact table | FFT table | FFT table at the origin (exact: 1) |\n|---|---|---|---|\n");
  for (const Comparison& c : comparisons)
    std::printf("| %s | %.2e | %.2e | %.6f |\n", c.filter.c_str(), c.exact_error, c.fft_error, c.fft_origin);
  std::printf("\nThe kernel methods (--method): reconstruction speed over a 24³ volume of random samples, %d points "
              "(one run: only the ratios mean much on a busy machine), and the kernel's largest deviation from its "
              "exact value in double at the %d points above:\n\n",
              5 * kSamplePoints, kSamplePoints);
  std::printf("| filter | automatic picks | table M points/s | exact M points/s | exact / table | table deviation | "
              "exact deviation |\n|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    const MethodReport& m = r.methods;
    const bool exact = r.filter.has_exact_method();
    char rates[96];
    if (exact)
      std::snprintf(rates, sizeof rates, "%.2f | %.2f | %.2f", m.table_rate / 1e6, m.exact_rate / 1e6, m.exact_rate / m.table_rate);
    else
      std::snprintf(rates, sizeof rates, "%.2f | — | —", m.table_rate / 1e6);
    // automatic's choice on this device, and the figures it rests on (method_speed_ratios).
    std::string picks = to_string(resolve_kernel_method(context, r.filter, KernelMethod::automatic));
    if (exact) picks += " (" + to_string(method_speed_ratios(context, r.filter).source) + " figures)";
    std::printf("| %s | %s | %s | %s%s | %s |\n", r.filter.name().c_str(), picks.c_str(), rates,
                deviation_text(m.table_deviation).c_str(), m.table_against_exact_method ? " (from the exact method)" : "",
                deviation_text(m.exact_deviation).c_str());
  }
  std::printf("\nProgram builds and FFT plan baking: %.2f s (not included in the tabulation times).\n",
              context.build_seconds());
  return 0;
}

}  // namespace

const Command& filters_command() {
  static const Command command{
      "filters", run_filters, "filters [--table-size N]",
      "every filter: support, neighbours, table bytes and time, integral, partition of unity,\n"
      "table accuracy",
      {{"options", "", {{"table", "N", "the same as --table-size N"}}},
       common_options({device_option(), quiet_option(), table_size_option()})},
      ""};
  return command;
}

}  // namespace bccspline::cli
