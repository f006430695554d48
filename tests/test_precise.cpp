#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::random_points;
using bccspline::testing::to_double;

namespace {


// f̃(x) by brute force from the exact spatial form: every lattice point of the volume whose
// kernel is non-zero at x, no candidate logic (the points stay inside the volume).
double brute_force_value(const PreciseVolume& v, const Filter& f, const Vec3& x) {
  double sum = 0.0;
  const int n = v.dims[0];
  for (int s = 0; s < v.sublattices(); ++s)
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          Vec3 y{(x[0] - v.origin[0]) / v.spacing - i - 0.5 * s, (x[1] - v.origin[1]) / v.spacing - j - 0.5 * s,
                 (x[2] - v.origin[2]) / v.spacing - k - 0.5 * s};
          if (!f.in_support(y)) continue;
          sum += v.samples[((static_cast<std::size_t>(s) * n + k) * n + j) * n + i] * f.exact_value(y);
        }
  return sum;
}

}  // namespace

TEST_CASE("precise reconstruction with an exact filter equals a brute-force sum", "[precise]") {
  Signal gauss = Signal::parse("gauss");
  std::vector<Point> points = random_points(50, -0.8f, 0.8f, 4);
  for (const char* name : {"bcc1", "box-linear", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    PreciseVolume volume = sample_signal_precise(gauss, signal_grid(f, 8));
    PreciseReconstructor r(PreciseKernel(f), volume);
    CHECK(PreciseKernel(f).exact());
    std::vector<double> v = r.values(points);
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i)
      worst = std::max(worst, std::abs(v[i] - brute_force_value(volume, f, to_double(points[i]))));
    CHECK(worst <= 1e-13);
  }
}

TEST_CASE("precise tables converge at fourth order under refinement", "[precise]") {
  // The tricubic interpolation of the double FFT table against a 4× finer one: halving Δ
  // should cut the difference by about 2⁴ (the FFT's own truncation error falls faster).
  std::vector<Point> points = random_points(3000, -1.9f, 1.9f, 8);
  // box-cubic's third derivative jumps across more planes, and its spectrum decays slowly on
  // planes: its max-norm convergence is slower (measured ratio 5.6, 4.7e-5 at R = 64).
  const std::vector<std::tuple<const char*, double, double>> cases{{"bcc3", 8.0, 1e-5}, {"box-cubic", 4.0, 1e-4}};
  for (const auto& [name, min_ratio, max_e64] : cases) {
    INFO(name);
    Filter f = Filter::parse(name);
    PreciseKernel k32(f, {32}), k64(f, {64}), k128(f, {128});
    CHECK_FALSE(k64.exact());
    double e32 = 0.0, e64 = 0.0;
    for (const Point& p : points) {
      Vec3 y = to_double(p);
      double fine = k128.value(y);
      e32 = std::max(e32, std::abs(k32.value(y) - fine));
      e64 = std::max(e64, std::abs(k64.value(y) - fine));
    }
    INFO("max difference to R = 128: " << e32 << " at R = 32, " << e64 << " at R = 64");
    CHECK(e32 / e64 > min_ratio);
    CHECK(e64 < max_e64);
  }
}

TEST_CASE("precise kernels stay a partition of unity and reproduce linear signals", "[precise]") {
  Signal linear = Signal::parse("linear");
  std::vector<Point> points = random_points(300, -0.9f, 0.9f, 2);
  // What is left at R = 64 is the tables' node error (the Fourier series' tail): bcc3 measured
  // 1.1e-9 (gradient 3.5e-7), box-cubic 2.6e-8 (1.7e-5): box-cubic's spectrum decays slowly.
  const std::vector<std::tuple<const char*, double, double>> cases{{"bcc3", 3e-9, 1e-6}, {"box-cubic", 1e-7, 4e-5}};
  for (const auto& [name, tolerance, gradient_tolerance] : cases) {
    INFO(name);
    Filter f = Filter::parse(name);
    PreciseReconstructor r(PreciseKernel(f, {64, true}), sample_signal_precise(linear, signal_grid(f, 16)));
    std::vector<double> v = r.values(points);
    std::vector<Vec3> g = r.analytic_gradients(points);
    double worst = 0.0, worst_gradient = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      worst = std::max(worst, std::abs(v[i] - linear.value(to_double(points[i]))));
      worst_gradient = std::max({worst_gradient, std::abs(g[i][0] - 0.2), std::abs(g[i][1] + 0.3), std::abs(g[i][2] - 0.4)});
    }
    INFO("value " << worst << ", gradient " << worst_gradient);
    CHECK(worst <= tolerance);
    CHECK(worst_gradient <= gradient_tolerance);
  }
}

TEST_CASE("precise and device reconstructions agree to the float table's accuracy", "[precise][reference]") {
  Signal ml = Signal::parse("ml");
  std::vector<Point> points = random_points(500, -0.9f, 0.9f, 14);
  for (const char* name : {"bcc3", "cc3", "box-linear"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    SignalGrid grid = signal_grid(f, 16);
    KernelTable table = tabulate(context(), f, {64, TableMethod::automatic, false});
    std::vector<float> device = Reconstructor(context(), table, sample_signal(context(), ml, grid)).values(points);
    std::vector<double> precise = PreciseReconstructor(PreciseKernel(f, {64}), sample_signal_precise(ml, grid)).values(points);
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) worst = std::max(worst, std::abs(device[i] - precise[i]));
    CHECK(worst < 1e-2);  // trilinear at Δ = 1/16 (box-linear: Δ/4 across its kinks) against exact
    CHECK(worst > 0.0);
  }
}

TEST_CASE("precise error figures", "[precise]") {
  Filter f = Filter::parse("bcc3");
  KernelTable table = tabulate(context(), f, {64, TableMethod::automatic, false});
  ErrorOptions options;
  options.points = 2000;
  ErrorFigures plain = measure_error(context(), Signal::parse("gauss"), table, 16, options);
  options.precise = true;
  ErrorFigures precise = measure_error(context(), Signal::parse("gauss"), table, 16, options);
  CHECK(precise.precise);
  // Plain bcc3 has an O(h²) error far above both tables' perturbations.
  CHECK(precise.rms == Approx(plain.rms).epsilon(1e-2));
  CHECK(to_json(precise).find("\"precise\":true") != std::string::npos);
  options.analytic_gradient = true;
  ErrorFigures analytic = measure_error(context(), Signal::parse("gauss"), table, 16, options);
  CHECK(analytic.rms == precise.rms);
  CHECK(analytic.grad_mean_deg < precise.grad_mean_deg);
}

TEST_CASE("precise mode refuses what it cannot do", "[precise][errors]") {
  CHECK_THROWS_MATCHES(PreciseKernel(Filter::parse("bcc3"), {7}), InvalidArgument, testing::Says(Catch::Contains("out of range")));
  CHECK_THROWS_MATCHES(PreciseKernel(Filter::parse("bcc3"), {64, false, 0}), InvalidArgument, testing::Says(Catch::Contains("oversampling")));
  CHECK_THROWS_MATCHES(PreciseKernel(Filter::parse("bcc0"), {64, true}), InvalidArgument, testing::Says(Catch::Contains("piecewise constant")));
  CHECK_THROWS_MATCHES(PreciseKernel(Filter::parse("cc3")).gradient({0, 0, 0}), InvalidArgument, testing::Says(Catch::Contains("without derivatives")));
  PreciseVolume v = sample_signal_precise(Signal::parse("gauss"), signal_grid(Filter::parse("cc1"), 4));
  CHECK_THROWS_MATCHES(PreciseReconstructor(PreciseKernel(Filter::parse("bcc1")), v), InvalidArgument, testing::Says(Catch::Contains("reconstructs bcc data")));
  v.samples.pop_back();
  CHECK_THROWS_MATCHES(PreciseReconstructor(PreciseKernel(Filter::parse("cc1")), v), InvalidArgument, testing::Says(Catch::Contains("samples, not")));
}

TEST_CASE("the precise mode on the device: exact piecewise polynomials in double", "[precise][exact]") {
  REQUIRE(context().device().double_precision);  // PoCL's CPU device has cl_khr_fp64
  Signal gauss = Signal::parse("gauss");
  std::vector<Point> points = random_points(400, -0.8f, 0.8f, 9);
  for (const char* name : {"box-cubic", "bcc2", "bcc3"}) {  // bcc3 from its data form, in double
    INFO(name);
    Filter f = Filter::parse(name);
    CHECK(device_precise_filter(context(), f));
    PreciseVolume volume = sample_signal_precise(gauss, signal_grid(f, 8));
    PreciseDeviceReconstructor device(context(), f, volume);
    auto [values, gradients] = device.values_and_gradients(points);
    CHECK(device.values(points) == values);  // the same sum with or without the gradient
    // Against the host's double tables, an independent evaluation of the same f̃ by tricubic
    // interpolation of φ's Fourier series: they converge towards the exact values as R grows
    // (slowly near the knots, where these kernels are only C¹ or C²).
    auto deviation = [&](int resolution) {
      PreciseReconstructor host(PreciseKernel(f, {resolution, true}), volume);
      std::vector<double> host_values = host.values(points);
      std::vector<std::array<double, 3>> host_gradients = host.analytic_gradients(points);
      std::array<double, 2> worst{0.0, 0.0};
      for (std::size_t i = 0; i < points.size(); ++i) {
        worst[0] = std::max(worst[0], std::abs(values[i] - host_values[i]));
        for (int d = 0; d < 3; ++d) worst[1] = std::max(worst[1], std::abs(gradients[i][d] - host_gradients[i][d]));
      }
      return worst;
    };
    const auto coarse = deviation(64), fine = deviation(128);
    INFO("R = 64: value " << coarse[0] << ", gradient " << coarse[1] << "; R = 128: " << fine[0] << ", " << fine[1]);
    CHECK(fine[0] < 1e-6);
    CHECK(fine[0] < 0.5 * coarse[0]);
    CHECK(fine[1] < 2e-4);
    CHECK(fine[1] < 0.7 * coarse[1]);
    // And the float exact method within float rounding.
    std::vector<float> single = Reconstructor(context(), f, Volume::sample(f.lattice(), volume.dims, volume.spacing,
                                                                           volume.origin, [&](double x, double y, double z) {
                                                                             return gauss.value({x, y, z});
                                                                           }),
                                              KernelMethod::exact)
                                    .values(points);
    for (std::size_t i = 0; i < points.size(); ++i) CHECK(std::abs(single[i] - values[i]) < 2e-6);
  }
  // box-cubic(0) = 2/5 exactly: one sample 1 at a lattice point, read there.
  Filter cubic = Filter::parse("box-cubic");
  PreciseVolume impulse;
  impulse.lattice = Lattice::bcc;
  impulse.dims = {9, 9, 9};
  impulse.samples.assign(2 * 9 * 9 * 9, 0.0);
  impulse.samples[(4 * 9 + 4) * 9 + 4] = 1.0;  // sub-lattice 0, (4, 4, 4): world (4, 4, 4)
  CHECK(PreciseDeviceReconstructor(context(), cubic, impulse).values({{4.0f, 4.0f, 4.0f}})[0] == Approx(0.4).epsilon(1e-15));

  // The precise error figures say which path they took.
  ErrorOptions options;
  options.points = 2000;
  options.precise = true;
  ErrorFigures by_device = measure_error(context(), gauss, tabulate(context(), cubic, {32}), 12, options);
  CHECK(by_device.precise_path == "device exact");
  CHECK(to_json(by_device).find("\"precise_path\":\"device exact\"") != std::string::npos);
  CHECK(measure_error(context(), gauss, tabulate(context(), Filter::parse("bcc1"), {32}), 12, options).precise_path ==
        "host exact");
  CHECK_FALSE(device_precise_filter(context(), Filter::parse("bcc1")));  // closed form on the host
  CHECK(device_precise_filter(context(), Filter::parse("bcc3")));  // its exact pieces as data, in double
  CHECK_FALSE(device_precise_filter(context(), Filter::parse("bcc4")));  // no exact form
  CHECK_THROWS_MATCHES(PreciseDeviceReconstructor(context(), Filter::parse("bcc4"), impulse), InvalidArgument,
                       testing::Says(Catch::Contains("exact piecewise-polynomial form")));
  CHECK_THROWS_MATCHES(PreciseDeviceReconstructor(context(), Filter::parse("cc3"), impulse), InvalidArgument,
                       testing::Says(Catch::Contains("not cc3")));
}
