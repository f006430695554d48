#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The Marschner–Lobb formula of docs/mathematics.md written out again, independently of Signal.
double marschner_lobb(double x, double y, double z) {
  double rho = std::cos(2 * kPi * 6 * std::cos(kPi * std::hypot(x, y) / 2));
  return (1 - std::sin(kPi * z / 2) + 0.25 * (1 + rho)) / (2 * 1.25);
}

}  // namespace

TEST_CASE("Signals have the values of docs/mathematics.md", "[signals]") {
  Signal ml = Signal::parse("ml");
  CHECK(ml.value({0, 0, 0}) == Approx(0.6).margin(1e-15));  // (1 + 0.25·2)/2.5
  for (auto p : std::vector<std::array<double, 3>>{{0.3, -0.2, 0.7}, {-0.9, 0.1, -0.4}, {1, 1, 1}})
    CHECK(ml.value(p) == Approx(marschner_lobb(p[0], p[1], p[2])).margin(1e-15));
  CHECK(Signal::parse("gauss").value({0.5, 0, 0}) == Approx(std::exp(-1.0)).epsilon(1e-15));
  CHECK(Signal::parse("sphere").value({0.3, 0.4, 0}) == Approx(0.5).epsilon(1e-15));
  CHECK(Signal::parse("linear").value({1, 1, 1}) == Approx(0.8).epsilon(1e-15));
  CHECK_THROWS_MATCHES(Signal::parse("ml2"), InvalidArgument, testing::Says(Catch::Contains("unknown signal 'ml2'")));
}

TEST_CASE("Analytic gradients agree with finite differences of the values", "[signals]") {
  std::vector<Point> points = testing::random_points(400, -1.0f, 1.0f, 5);
  // On and near the z axis, where the radius √(x²+y²) has no derivative but ML does.
  points.push_back({0.0f, 0.0f, 0.3f});
  points.push_back({1e-6f, -2e-6f, -0.6f});
  for (const Signal& s : Signal::all()) {
    INFO(s.name());
    double worst = 0.0;
    for (const Point& q : points) {
      std::array<double, 3> x{q[0], q[1], q[2]};
      if (s.kind() == Signal::Kind::sphere && std::hypot(x[0], std::hypot(x[1], x[2])) < 1e-3) continue;
      auto g = s.gradient(x);
      for (int d = 0; d < 3; ++d) {
        const double e = 1e-5;
        auto a = x, b = x;
        a[d] += e;
        b[d] -= e;
        worst = std::max(worst, std::abs((s.value(a) - s.value(b)) / (2 * e) - g[d]));
      }
    }
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("Signals are sampled on the device as on the host", "[signals]") {
  for (const Signal& s : Signal::all())
    for (const char* filter : {"bcc3", "cc1"}) {
      INFO(s.name() << " " << filter);
      SignalGrid grid = signal_grid(Filter::parse(filter), 12);
      Volume v = sample_signal(context(), s, grid);
      int n = grid.points_per_axis();
      double o = grid.origin();
      Volume host = Volume::sample(grid.lattice, {n, n, n}, grid.spacing(), {o, o, o},
                                   [&](double x, double y, double z) { return s.value({x, y, z}); });
      REQUIRE(v.samples.size() == host.samples.size());
      double worst = 0.0;
      for (std::size_t i = 0; i < v.samples.size(); ++i) worst = std::max(worst, double(std::abs(v.samples[i] - host.samples[i])));
      CHECK(worst < 2e-6);
    }
}

TEST_CASE("Signal grids cover [-1, 1]^3 with the filter's margin", "[signals]") {
  SignalGrid g = signal_grid(Filter::parse("bcc3"), 32);  // support [−2, 2]³ in units of h
  CHECK(g.spacing() == 2.0 / 32);
  CHECK(g.margin == 3);
  CHECK(g.points_per_axis() == 32 + 1 + 6);
  // Sub-lattice 0 starts `margin` spacings before −1 and reaches `margin` beyond +1.
  CHECK(g.origin() + g.margin * g.spacing() == Approx(-1.0).margin(1e-15));
  CHECK(g.origin() + (g.points_per_axis() - 1 - g.margin) * g.spacing() == Approx(1.0).margin(1e-15));
  CHECK(g.nominal_samples() == 2 * 32 * 32 * 32);
  CHECK(signal_grid(Filter::parse("cc1"), 40).nominal_samples() == 40 * 40 * 40);
  CHECK(equal_sample_count_resolution(32) == 40);
  CHECK(equal_sample_count_resolution(64) == 81);
  CHECK(equal_sample_count_resolution(96) == 121);
  CHECK_THROWS_MATCHES(sample_signal(context(), Signal::parse("ml"), signal_grid(Filter::parse("bcc1"), 1)), InvalidArgument, testing::Says(Catch::Contains("resolution 1 is out of range")));
}

TEST_CASE("Error points are reproducible and uniform in the cube", "[error]") {
  auto a = error_points(20000, 20081), b = error_points(20000, 20081), c = error_points(20000, 7);
  REQUIRE(a.size() == 20000);
  CHECK(a == b);
  CHECK(a != c);
  double mean[3] = {0, 0, 0}, square[3] = {0, 0, 0};
  for (const Point& p : a)
    for (int d = 0; d < 3; ++d) {
      CHECK(p[d] >= -1.0f);
      CHECK(p[d] <= 1.0f);
      mean[d] += p[d] / 20000.0;
      square[d] += p[d] * p[d] / 20000.0;
    }
  for (int d = 0; d < 3; ++d) {
    CHECK(std::abs(mean[d]) < 0.03);             // uniform on [−1, 1]: mean 0 (σ/√n ≈ 0.004)
    CHECK(square[d] == Approx(1.0 / 3).epsilon(0.03));  // and second moment ⅓
  }
}

TEST_CASE("Error figures agree with an independent host computation", "[error]") {
  Signal ml = Signal::parse("ml");
  ErrorOptions options{3000, 11};
  for (const char* name : {"bcc1", "box-cubic", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    TableOptions t{64, TableMethod::automatic};
    KernelTable table = tabulate(context(), f, t);
    ErrorFigures e = measure_error(context(), ml, table, 16, options);
    // The same measurement with the double-precision reference path, host-sampled volume.
    reference::Table ref = reference::tabulate(f, t);
    SignalGrid grid = signal_grid(f, 16);
    int n = grid.points_per_axis();
    Volume v = Volume::sample(grid.lattice, {n, n, n}, grid.spacing(), {grid.origin(), grid.origin(), grid.origin()},
                              [&](double x, double y, double z) { return ml.value({x, y, z}); });
    double sum = 0.0, worst = 0.0;
    for (const Point& p : error_points(options.points, options.seed)) {
      std::array<double, 3> x{p[0], p[1], p[2]};
      double d = reference::reconstruct(ref, v, x) - ml.value(x);
      sum += d * d;
      worst = std::max(worst, std::abs(d));
    }
    CHECK(e.rms == Approx(std::sqrt(sum / options.points)).epsilon(1e-4));
    CHECK(e.max == Approx(worst).epsilon(1e-3));
    CHECK(e.samples == grid.nominal_samples());
    CHECK(e.gradient_points > 0);
    CHECK(e.grad_mean_deg > 0.0);
    CHECK(e.grad_p95_deg >= e.grad_mean_deg);
  }
}

TEST_CASE("A linear signal is reconstructed exactly, gradients included", "[error]") {
  Signal linear = Signal::parse("linear");  // |∇f| = √0.29 > 0.5
  for (const char* name : {"bcc1", "bcc3", "box-linear", "box-cubic", "cc1", "cc3"}) {
    INFO(name);
    KernelTable table = tabulate(context(), Filter::parse(name), {128, TableMethod::automatic});
    ErrorFigures e = measure_error(context(), linear, table, 8, {5000, 3});
    CHECK(e.gradient_points == 5000);
    // Within the partition-of-unity accuracy of the table (docs/known-limits.md).
    CHECK(e.max < 5e-3);
    CHECK(e.grad_mean_deg < 0.5);
  }
}

TEST_CASE("Plain reconstruction of a smooth signal converges with order 2", "[error]") {
  // Away from any kink, plain (non-prefiltered) reconstruction errs by O(h²) for every
  // filter here; gauss at N = 16 and 32 is already close to the asymptote.
  std::vector<ErrorSeries> series{{"bcc1", {16, 32}}, {"box-cubic", {16, 32}}, {"cc3", {16, 32}}};
  auto rows = measure_error_series(context(), Signal::parse("gauss"), series, {256, TableMethod::automatic}, {20000, 1});
  REQUIRE(rows.size() == 6);
  for (std::size_t i = 1; i < rows.size(); i += 2) {
    INFO(rows[i].filter);
    REQUIRE(rows[i].order.has_value());
    CHECK(*rows[i].order > 1.8);
    CHECK(*rows[i].order < 2.3);
    CHECK_FALSE(rows[i - 1].order.has_value());
  }
}

TEST_CASE("Error figures serialise to the documented JSON keys", "[error]") {
  ErrorFigures f;
  f.signal = "ml";
  f.lattice = Lattice::cc;
  f.filter = "cc1";
  f.resolution = 40;
  f.samples = 64000;
  f.rms = 0.25;
  f.order = 1.5;
  auto j = nlohmann::json::parse(to_json(f));
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  std::vector<std::string> expected{"signal", "lattice", "filter", "resolution", "samples", "rms",
                                    "max", "grad_mean_deg", "grad_p95_deg", "order"};
  std::sort(keys.begin(), keys.end());
  std::sort(expected.begin(), expected.end());
  CHECK(keys == expected);
  CHECK(j["lattice"] == "cc");
  CHECK(j["resolution"].is_number_integer());
  CHECK(j["rms"].get<double>() == 0.25);
  f.order.reset();
  CHECK_FALSE(nlohmann::json::parse(to_json(f)).contains("order"));
  auto a = nlohmann::json::parse(to_json(std::vector<ErrorFigures>{f, f}));
  CHECK(a.is_array());
  CHECK(a.size() == 2);
}
