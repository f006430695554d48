#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::random_points;
using bccspline::testing::random_volume;
using bccspline::testing::to_double;

namespace {


// The largest |∂φ/∂y₀| over the stored nodes: the scale the tolerances are relative to.
double peak(const DerivativeTable& t) {
  double m = 0.0;
  for (float v : t.values) m = std::max(m, std::abs(static_cast<double>(v)));
  return m;
}

// Random nodes (i, j, k) of the table's grid, any signs, inside the box.
std::vector<std::array<int, 3>> random_nodes(int half, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(-(half - 2), half - 2);
  std::vector<std::array<int, 3>> nodes(count);
  for (auto& n : nodes) n = {u(rng), u(rng), u(rng)};
  return nodes;
}

// ∇f̃ by brute force: every lattice point of the volume within the support (every one at all
// for the order-1 filters, whose table cells just outside the support count, see
// derivative_layout.hpp), the kernel's gradient from `grad` (units of h), no candidate logic
// and no clamping (the points stay inside).
template <class Grad>
Vec3 brute_force_gradient(const Volume& v, const Filter& f, const Vec3& x, Grad grad) {
  Vec3 sum{0, 0, 0};
  for (int s = 0; s < v.sublattices(); ++s)
    for (int k = 0; k < v.dims[2]; ++k)
      for (int j = 0; j < v.dims[1]; ++j)
        for (int i = 0; i < v.dims[0]; ++i) {
          Vec3 p = v.position(s, i, j, k);
          Vec3 y{(x[0] - p[0]) / v.spacing, (x[1] - p[1]) / v.spacing, (x[2] - p[2]) / v.spacing};
          if (f.order() != 1 && !f.in_support(y)) continue;
          Vec3 g = grad(y);
          for (int d = 0; d < 3; ++d) sum[d] += v.samples[v.index(s, i, j, k)] * g[d] / v.spacing;
        }
  return sum;
}

}  // namespace

TEST_CASE("exact filter gradients match difference quotients of the exact values", "[derivative]") {
  std::vector<Point> points = random_points(400, -2.0f, 2.0f, 5);
  for (const char* name : {"bcc1", "box-linear", "cc1", "cc2", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    const double s = 1e-4;
    double worst = 0.0;
    int compared = 0;
    for (const Point& p : points) {
      Vec3 y = to_double(p);
      Vec3 g = f.exact_gradient(y);
      for (int d = 0; d < 3; ++d) {
        Vec3 a = y, b = y;
        a[d] += s;
        b[d] -= s;
        double fd = (f.exact_value(a) - f.exact_value(b)) / (2 * s);
        // Piecewise-linear pieces make the quotient wrong only within s of a kink: skip those
        // by comparing one-sided quotients first.
        double right = (f.exact_value(a) - f.exact_value(y)) / s, left = (f.exact_value(y) - f.exact_value(b)) / s;
        if (std::abs(right - left) > 1e-3) continue;
        ++compared;
        worst = std::max(worst, std::abs(g[d] - fd));
      }
    }
    CHECK(compared > 200);
    CHECK(worst < 1e-5);
  }
}

TEST_CASE("device FFT derivative tables agree with the double-precision reference", "[derivative][reference]") {
  for (const char* name : {"bcc2", "bcc3", "box-cubic", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    TableOptions options{64, TableMethod::fft, false};
    DerivativeTable table = tabulate_derivative(context(), f, options);
    reference::DerivativeTable ref = reference::tabulate_derivative(f, options);
    REQUIRE(table.values.size() == ref.values.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < ref.values.size(); ++i) worst = std::max(worst, std::abs(table.values[i] - ref.values[i]));
    CHECK(peak(table) > 0.1);
    CHECK(worst <= 1e-5 * peak(table));
  }
}

TEST_CASE("derivative tables match central differences of the value tables", "[derivative]") {
  // At a node n, (T(n + Δe₀) − T(n − Δe₀))/2Δ reads three value-table nodes only; it differs
  // from ∂φ/∂y₀(n) by about Δ²φ'''/6.
  for (const char* name : {"bcc2", "bcc3", "box-cubic", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    TableOptions options{128, TableMethod::automatic, false};
    KernelTable values = tabulate(context(), f, options);
    DerivativeTable derivative = tabulate_derivative(context(), f, options);
    const double delta = values.layout.spacing();
    REQUIRE(delta == derivative.layout.spacing());
    double worst = 0.0;
    for (auto n : random_nodes(options.resolution / 2, 3000, 17)) {
      Vec3 y{n[0] * delta, n[1] * delta, n[2] * delta};
      double fd = (values.lookup({y[0] + delta, y[1], y[2]}) - values.lookup({y[0] - delta, y[1], y[2]})) / (2 * delta);
      worst = std::max(worst, std::abs(derivative.lookup(y) - fd));
    }
    CHECK(worst <= 5e-3 * peak(derivative));
  }
}

TEST_CASE("FFT derivative tables match the exact derivative where there is one", "[derivative]") {
  // cc3 is C², so its FFT table converges fast; the exact table stores exact_gradient itself.
  Filter f = Filter::parse("cc3");
  DerivativeTable fft = tabulate_derivative(context(), f, {64, TableMethod::fft, false});
  DerivativeTable exact = tabulate_derivative(context(), f, {64, TableMethod::automatic, false});
  CHECK(exact.method == TableMethod::exact);
  std::vector<Point> points = random_points(3000, -2.0f, 2.0f, 3);
  double worst_fft = 0.0, worst_exact_nodes = 0.0;
  for (const Point& p : points) {
    Vec3 y = to_double(p);
    // Both interpolated alike, so the difference is the FFT table's error at the nodes.
    Vec3 t = fft.gradient(y), e = exact.gradient(y);
    for (int d = 0; d < 3; ++d) worst_fft = std::max(worst_fft, std::abs(t[d] - e[d]));
  }
  for (auto n : random_nodes(32, 1000, 9)) {
    const double delta = exact.layout.spacing();
    Vec3 y{n[0] * delta, n[1] * delta, n[2] * delta};
    worst_exact_nodes = std::max(worst_exact_nodes, std::abs(exact.lookup(y) - f.exact_gradient(y)[0]));
  }
  CHECK(worst_fft <= 5e-4 * peak(exact));
  CHECK(worst_exact_nodes <= 1e-6);
  // box-linear: the table's nodes are the exact piecewise-constant gradient.
  Filter box = Filter::parse("box-linear");
  DerivativeTable b = tabulate_derivative(context(), box, {32, TableMethod::automatic, false});
  CHECK(b.lookup({0.3, 0.1, 0.05}) == Approx(-1.0));
  CHECK(b.lookup({-0.3, 0.1, 0.05}) == Approx(1.0));
  CHECK(b.lookup({0.2, 0.45, 0.02}) == Approx(-1.0));            // y₀ in the largest pair
  CHECK(b.lookup({0.02, 0.45, 0.2}) == Approx(0.0).margin(1e-6));  // y₀ the smallest
}

TEST_CASE("analytic gradients of a linear signal are exact", "[derivative]") {
  Signal linear = Signal::parse("linear");
  std::vector<Point> points = random_points(2000, -0.9f, 0.9f, 12);
  // Exact tables: float rounding only. FFT tables: their own accuracy at R = 64, which is what
  // differs between the filters (measured 8.9e-3, 1.4e-4, 3.3e-3; at R = 256 1.7e-3, 4.8e-6,
  // 1.8e-4): bcc2's derivative has kinks, and box-cubic's spectrum decays slowly on planes.
  const std::vector<std::pair<const char*, double>> cases{
      {"bcc1", 1e-5}, {"box-linear", 1e-5}, {"cc1", 1e-5}, {"cc3", 1e-5},
      {"bcc2", 1.5e-2}, {"bcc3", 3e-4}, {"box-cubic", 6e-3}};
  for (const auto& [name, tolerance] : cases) {
    INFO(name);
    Filter f = Filter::parse(name);
    DerivativeTable table = tabulate_derivative(context(), f, {64, TableMethod::automatic, false});
    Volume volume = sample_signal(context(), linear, signal_grid(f, 16));
    std::vector<Point> g = GradientReconstructor(context(), table, volume).gradients(points);
    double worst = 0.0;
    for (const Point& v : g)
      worst = std::max({worst, std::abs(v[0] - 0.2), std::abs(v[1] + 0.3), std::abs(v[2] - 0.4)});
    CHECK(table.method == (f.has_exact_spatial_form() ? TableMethod::exact : TableMethod::fft));
    CHECK(worst <= tolerance);
  }
}

TEST_CASE("device analytic gradients match a brute-force sum over the derivative table", "[derivative][reference]") {
  std::vector<Point> points = random_points(200, -0.3f, 0.6f, 31);
  for (const char* name : {"bcc1", "box-linear", "bcc3", "box-cubic", "cc2"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    DerivativeTable table = tabulate_derivative(context(), f, {64, TableMethod::automatic, false});
    Volume volume = random_volume(f.lattice(), 6);
    std::vector<Point> g = GradientReconstructor(context(), table, volume).gradients(points);
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      Vec3 ref = brute_force_gradient(volume, f, to_double(points[i]), [&](const Vec3& y) { return table.gradient(y); });
      for (int d = 0; d < 3; ++d) {
        worst = std::max(worst, std::abs(g[i][d] - ref[d]));
        scale = std::max(scale, std::abs(ref[d]));
      }
    }
    CHECK(scale > 0.5);
    CHECK(worst <= 1e-5 * scale);
  }
}

TEST_CASE("a lent derivative table gives the gradients a reconstructor tabulates itself", "[derivative]") {
  // Reconstructors of the chunks of one volume share one tabulation (the Python package's Dask
  // tasks do): the gradients must be those of a reconstructor that made its own table.
  std::vector<Point> points = random_points(300, -0.3f, 0.6f, 41);
  for (const char* name : {"bcc3", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    Volume volume = random_volume(f.lattice(), 6);
    KernelTable table = tabulate(context(), f, {64, TableMethod::automatic, false});
    Reconstructor own(context(), table, volume);
    Reconstructor lent(context(), table, volume);
    lent.use_derivative_table(tabulate_derivative(context(), f, {64, TableMethod::automatic, false}));
    std::vector<Point> a = own.gradients(points), b = lent.gradients(points);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int d = 0; d < 3; ++d) CHECK(a[i][d] == b[i][d]);
    // Another filter's or another resolution's table is refused, and the exact method needs none.
    CHECK_THROWS_AS(own.use_derivative_table(tabulate_derivative(context(), f, {32, TableMethod::automatic, false})),
                    InvalidArgument);
    Filter other = Filter::parse(f.lattice() == Lattice::bcc ? "bcc1" : "cc1");
    CHECK_THROWS_AS(own.use_derivative_table(tabulate_derivative(context(), other, {64, TableMethod::automatic, false})),
                    InvalidArgument);
    Reconstructor exact(context(), f, volume, KernelMethod::exact);
    CHECK_THROWS_AS(exact.use_derivative_table(tabulate_derivative(context(), f, {64, TableMethod::automatic, false})),
                    InvalidArgument);
  }
}

TEST_CASE("analytic gradients improve the angular error of a smooth filter", "[derivative]") {
  Filter f = Filter::parse("bcc3");
  KernelTable table = tabulate(context(), f, {64, TableMethod::automatic, false});
  ErrorOptions central;
  central.points = 3000;
  ErrorOptions analytic = central;
  analytic.analytic_gradient = true;
  ErrorFigures c = measure_error(context(), Signal::parse("gauss"), table, 16, central);
  ErrorFigures a = measure_error(context(), Signal::parse("gauss"), table, 16, analytic);
  CHECK(a.analytic_gradient);
  CHECK(a.rms == c.rms);  // the values do not change
  CHECK(a.gradient_points == c.gradient_points);
  CHECK(a.grad_mean_deg < c.grad_mean_deg);
  CHECK(to_json(a).find("\"gradient\":\"analytic\"") != std::string::npos);
}

TEST_CASE("derivative tables refuse what they cannot do", "[derivative][errors]") {
  CHECK_THROWS_MATCHES(tabulate_derivative(context(), Filter::parse("bcc0"), {32}), InvalidArgument, testing::Says(Catch::Contains("piecewise constant")));
  CHECK_THROWS_MATCHES(tabulate_derivative(context(), Filter::parse("cc0"), {32}), InvalidArgument, testing::Says(Catch::Contains("piecewise constant")));
  CHECK_THROWS_MATCHES(tabulate_derivative(context(), Filter::parse("bcc3"), {32, TableMethod::exact}), InvalidArgument, testing::Says(Catch::Contains("no exact spatial form")));
  CHECK_THROWS_MATCHES(tabulate_derivative(context(), Filter::parse("bcc3"), {7}), InvalidArgument, testing::Says(Catch::Contains("out of range")));
  CHECK_THROWS_MATCHES(Filter::parse("bcc3").exact_gradient({0, 0, 0}), InvalidArgument, testing::Says(Catch::Contains("no exact derivative")));
  DerivativeTable table = tabulate_derivative(context(), Filter::parse("cc1"), {32});
  Volume bcc = random_volume(Lattice::bcc, 1);
  CHECK_THROWS_MATCHES(GradientReconstructor(context(), table, bcc), InvalidArgument, testing::Says(Catch::Contains("filter cc1 reconstructs cc data")));
}
