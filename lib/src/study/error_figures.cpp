#include "bccspline/study/error_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "bccspline/error.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/precise.hpp"

namespace bccspline {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;
// Gradients are compared only where the signal's own gradient is this large (docs/mathematics.md).
constexpr double kGradientThreshold = 0.5;

// The angle between two vectors in degrees; atan2 of |a×b| and a·b keeps small angles accurate
// (acos of the cosine loses them). A zero reconstructed gradient counts as 90°.
double angle_degrees(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  std::array<double, 3> c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  double cross = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  if (cross == 0.0 && dot == 0.0) return 90.0;
  return std::atan2(cross, dot) * kDegrees;
}

double norm(const std::array<double, 3>& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// The nearest-rank percentile: the smallest value with at least p·n values at or below it.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::size_t rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  std::size_t k = std::min(v.size() - 1, rank == 0 ? 0 : rank - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

nlohmann::ordered_json json_of(const ErrorFigures& f) {
  nlohmann::ordered_json j;
  j["signal"] = f.signal;
  j["lattice"] = to_string(f.lattice);
  j["filter"] = f.filter;
  j["resolution"] = f.resolution;
  j["samples"] = f.samples;
  j["rms"] = f.rms;
  j["max"] = f.max;
  j["grad_mean_deg"] = f.grad_mean_deg;
  j["grad_p95_deg"] = f.grad_p95_deg;
  if (f.order) j["order"] = *f.order;
  // Only where they differ from the defaults, so that the default output keeps its keys.
  if (f.analytic_gradient) j["gradient"] = "analytic";
  if (f.precise) j["precise"] = true;
  if (f.precise) j["precise_path"] = f.precise_path;
  if (f.prefilter != Prefilter::none) j["prefilter"] = to_string(f.prefilter);
  if (f.neighbours != Neighbours::table) j["neighbours"] = to_string(f.neighbours);
  if (f.method != KernelMethod::table) j["method"] = to_string(f.method);
  return j;
}

std::string format(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

// The six points x ± offset·e_d of each point, in the order (+x, −x, +y, −y, +z, −z), for
// central differences: the gradient's component d at point i is (w[6i + 2d] − w[6i + 2d + 1]) / (2·offset).
std::vector<Point> central_difference_points(const std::vector<Point>& points, double offset) {
  const float s = static_cast<float>(offset);
  std::vector<Point> shifted;
  shifted.reserve(6 * points.size());
  for (const Point& p : points)
    for (int d = 0; d < 3; ++d)
      for (float sign : {1.0f, -1.0f}) {
        Point q = p;
        q[d] += sign * s;
        shifted.push_back(q);
      }
  return shifted;
}

// f̃ and ∇f̃ at the points on the device: ∇f̃ analytic (by the table method from the derivative
// table at the kernel table's resolution, by the exact method from the same pass as f̃) or, as
// the paper measures it, by central differences with offset h/2.
void reconstruct_on_device(Context& context, const KernelTable& table, const Volume& volume,
                           const std::vector<Point>& points, bool analytic, Neighbours neighbours,
                           KernelMethod method, std::vector<double>& values,
                           std::vector<std::array<double, 3>>& gradients) {
  std::vector<float> v;
  std::vector<Point> g;
  Reconstructor reconstructor = method == KernelMethod::exact
                                    ? Reconstructor(context, table.filter, volume, KernelMethod::exact)
                                    : Reconstructor(context, table, volume, neighbours);
  if (analytic) {
    std::tie(v, g) = reconstructor.values_and_gradients(points);
  } else {
    v = reconstructor.values(points);
    g = reconstructor.central_differences(points, 0.5 * volume.spacing);
  }
  values.assign(v.begin(), v.end());
  gradients.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) gradients[i] = {g[i][0], g[i][1], g[i][2]};
}

// The same in precise mode: the signal sampled in double and f̃, ∇f̃ in double. On the device
// from the exact piecewise polynomials where device_precise_filter() and nothing is prefiltered
// (the prefilters' precise path takes PreciseKernel); otherwise on the host (precise.hpp), with
// double tables at the kernel table's resolution for the filters without an exact form. Returns
// the path taken (ErrorFigures::precise_path).
std::string reconstruct_precisely(Context& context, const Signal& signal, const KernelTable& table,
                                  const SignalGrid& grid, const std::vector<Point>& points, bool analytic,
                                  Prefilter prefiltering, std::vector<double>& values,
                                  std::vector<std::array<double, 3>>& gradients) {
  if (prefiltering == Prefilter::none && device_precise_filter(context, table.filter)) {
    PreciseVolume samples = sample_signal_precise(signal, grid);
    PreciseDeviceReconstructor reconstructor(context, table.filter, samples);
    if (analytic) {
      std::tie(values, gradients) = reconstructor.values_and_gradients(points);
      return "device exact";
    }
    values = reconstructor.values(points);
    // Central differences with offset h/2, as PreciseReconstructor::gradients.
    const std::vector<double> w = reconstructor.values(central_difference_points(points, 0.5 * samples.spacing));
    gradients.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      for (int d = 0; d < 3; ++d) gradients[i][d] = (w[6 * i + 2 * d] - w[6 * i + 2 * d + 1]) / samples.spacing;
    return "device exact";
  }
  PreciseKernel kernel(table.filter, {table.layout.resolution(), analytic});
  PreciseReconstructor reconstructor(kernel, prefilter(context, sample_signal_precise(signal, grid), kernel, prefiltering));
  values = reconstructor.values(points);
  gradients = analytic ? reconstructor.analytic_gradients(points) : reconstructor.gradients(points);
  return kernel.exact() ? "host exact" : "host tables";
}

}  // namespace

std::vector<Point> error_points(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto coordinate = [&rng] { return static_cast<float>(-1.0 + 2.0 * static_cast<double>(rng() >> 11) * 0x1p-53); };
  std::vector<Point> points(count);
  for (Point& p : points) {
    p[0] = coordinate();
    p[1] = coordinate();
    p[2] = coordinate();
  }
  return points;
}

ErrorFigures measure_error(Context& context, const Signal& signal, const KernelTable& table, int resolution,
                           const ErrorOptions& options) {
  if (options.points == 0) throw InvalidArgument("the error figures need at least one point");
  // The precise path evaluates exact forms or double tables on the host whatever the method.
  const KernelMethod method =
      options.precise ? KernelMethod::table : resolve_kernel_method(context, table.filter, options.method);
  SignalGrid grid = signal_grid(table.filter, resolution);
  // Prefiltering mirrors the volume about its faces; the wider margin keeps the extension's
  // effect on the coefficients below single precision inside the cube.
  grid.margin += prefilter_margin(table.filter, options.prefilter);
  std::vector<Point> points = error_points(options.points, options.seed);
  std::vector<double> values;
  std::vector<std::array<double, 3>> gradients;
  std::string precise_path;
  if (options.precise) {
    precise_path = reconstruct_precisely(context, signal, table, grid, points, options.analytic_gradient,
                                         options.prefilter, values, gradients);
  } else {
    Volume volume = sample_signal(context, signal, grid);
    if (options.prefilter != Prefilter::none) volume = prefilter(context, volume, table, options.prefilter);
    reconstruct_on_device(context, table, volume, points, options.analytic_gradient, options.neighbours, method,
                          values, gradients);
  }

  ErrorFigures f;
  f.signal = signal.name();
  f.lattice = grid.lattice;
  f.filter = table.filter.name();
  f.resolution = resolution;
  f.analytic_gradient = options.analytic_gradient;
  f.precise = options.precise;
  f.precise_path = precise_path;
  f.prefilter = options.prefilter;
  if (!options.precise && method == KernelMethod::table) f.neighbours = options.neighbours;
  f.method = method;
  f.samples = grid.nominal_samples();
  double sum_squares = 0.0;
  std::vector<double> angles;
  angles.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::array<double, 3> x{points[i][0], points[i][1], points[i][2]};
    double e = static_cast<double>(values[i]) - signal.value(x);
    sum_squares += e * e;
    f.max = std::max(f.max, std::fabs(e));
    std::array<double, 3> g = signal.gradient(x);
    if (norm(g) > kGradientThreshold)
      angles.push_back(angle_degrees({gradients[i][0], gradients[i][1], gradients[i][2]}, g));
  }
  f.rms = std::sqrt(sum_squares / static_cast<double>(points.size()));
  f.gradient_points = angles.size();
  if (!angles.empty()) {
    double total = 0.0;
    for (double a : angles) total += a;
    f.grad_mean_deg = total / static_cast<double>(angles.size());
    f.grad_p95_deg = percentile(std::move(angles), 0.95);
  }
  return f;
}

std::vector<ErrorSeries> paper_error_series() {
  std::vector<int> bcc{32, 64, 96}, cc;
  for (int n : bcc) cc.push_back(equal_sample_count_resolution(n));
  return {{"bcc1", bcc}, {"box-linear", bcc}, {"bcc3", bcc}, {"box-cubic", bcc}, {"cc1", cc}, {"cc3", cc}};
}

std::vector<ErrorFigures> measure_error_series(Context& context, const Signal& signal,
                                               const std::vector<ErrorSeries>& series,
                                               const TableOptions& table_options, const ErrorOptions& options,
                                               const std::function<void(int, int, const std::string&)>& progress) {
  int total = 0, step = 0;
  for (const ErrorSeries& s : series) total += 1 + static_cast<int>(s.resolutions.size());
  std::vector<ErrorFigures> rows;
  for (const ErrorSeries& s : series) {
    Filter filter = Filter::parse(s.filter);
    if (progress) progress(++step, total, "tabulating " + filter.name());
    KernelTable table = tabulate(context, filter, table_options);
    const std::size_t first = rows.size();  // an index: push_back may move the rows
    for (int n : s.resolutions) {
      if (progress) progress(++step, total, filter.name() + " at " + std::to_string(n));
      ErrorFigures row = measure_error(context, signal, table, n, options);
      if (rows.size() > first) {
        const ErrorFigures& previous = rows.back();
        if (previous.resolution < n && row.rms > 0.0)
          row.order = std::log(previous.rms / row.rms) / std::log(static_cast<double>(n) / previous.resolution);
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::string to_json(const ErrorFigures& figures) { return json_of(figures).dump(); }

std::string to_json(const std::vector<ErrorFigures>& rows) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const ErrorFigures& f : rows) a.push_back(json_of(f));
  return a.dump(2);
}

std::string to_markdown(const std::vector<ErrorFigures>& rows) {
  bool prefiltered = std::any_of(rows.begin(), rows.end(), [](const ErrorFigures& f) { return f.prefilter != Prefilter::none; });
  bool exact = std::any_of(rows.begin(), rows.end(), [](const ErrorFigures& f) { return f.method == KernelMethod::exact; });
  std::ostringstream o;
  o << "| signal | lattice | filter | " << (exact ? "method | " : "") << (prefiltered ? "prefilter | " : "")
    << "resolution | samples | rms | max | grad mean ° | grad p95 ° | order |\n"
    << "|---|---|---|" << (exact ? "---|" : "") << (prefiltered ? "---|" : "") << "---|---|---|---|---|---|---|\n";
  for (const ErrorFigures& f : rows) {
    std::string res = f.lattice == Lattice::bcc ? std::to_string(f.resolution) + "³×2" : std::to_string(f.resolution) + "³";
    o << "| " << f.signal << " | " << to_string(f.lattice) << " | " << f.filter << " | "
      << (exact ? to_string(f.method) + " | " : "") << (prefiltered ? to_string(f.prefilter) + " | " : "") << res << " | "
      << f.samples << " | " << format("%.4e", f.rms) << " | " << format("%.4e", f.max) << " | "
      << format("%.3f", f.grad_mean_deg) << " | " << format("%.3f", f.grad_p95_deg) << " | "
      << (f.order ? format("%.2f", *f.order) : std::string("")) << " |\n";
  }
  return o.str();
}

}  // namespace bccspline
