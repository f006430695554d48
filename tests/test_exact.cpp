// The exact method (KernelMethod::exact, docs/exact.md): the kernels of cl/exact/ on the device,
// against independent computations.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::mirrored;
using bccspline::testing::random_points;
using bccspline::testing::random_volume;
using bccspline::testing::Says;
using bccspline::testing::to_double;

namespace {

std::vector<Filter> exact_filters() { return exact_method_filters(); }

// A volume of `lattice` with spacing h covering [−1, 1]³ with a margin of 4 spacings, sampled from f.
Volume covering_volume(Lattice lattice, double h, const std::function<double(double, double, double)>& f) {
  const int margin = 4;
  const int n = static_cast<int>(std::lround(2.0 / h)) + 1 + 2 * margin;
  const double o = -1.0 - margin * h;
  return Volume::sample(lattice, {n, n, n}, h, {o, o, o}, f);
}

// The 48 signed permutations of p.
std::vector<std::pair<std::array<int, 3>, std::array<float, 3>>> signed_permutations() {
  std::vector<std::pair<std::array<int, 3>, std::array<float, 3>>> all;
  std::array<int, 3> order{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs)
      all.push_back({order, {signs & 1 ? -1.0f : 1.0f, signs & 2 ? -1.0f : 1.0f, signs & 4 ? -1.0f : 1.0f}});
  } while (std::next_permutation(order.begin(), order.end()));
  return all;
}

}  // namespace

TEST_CASE("exact method: which filters have one, and the method names", "[exact]") {
  std::vector<std::string> names;
  for (const Filter& f : exact_filters()) names.push_back(f.name());
  CHECK(names ==
        std::vector<std::string>{"bcc0", "bcc1", "bcc2", "bcc3", "box-linear", "box-cubic", "cc0", "cc1", "cc2", "cc3"});
  for (const char* name : {"bcc4", "bcc5"}) CHECK_FALSE(Filter::parse(name).has_exact_method());

  for (KernelMethod m : {KernelMethod::automatic, KernelMethod::exact, KernelMethod::table})
    CHECK(parse_kernel_method(to_string(m)) == m);
  CHECK_THROWS_MATCHES(parse_kernel_method("fast"), InvalidArgument,
                       Says(Catch::Contains("unknown kernel method 'fast'") &&
                            Catch::Contains("expected automatic, exact or table")));
  CHECK_THROWS_MATCHES(resolve_kernel_method(Filter::parse("bcc4"), KernelMethod::exact), InvalidArgument,
                       Says(Catch::Contains("bcc4 has no exact method") &&
                            Catch::Contains("bcc0, bcc1, bcc2, bcc3, box-linear, box-cubic, cc0, cc1, cc2 and cc3")));
  for (const Filter& f : Filter::all()) {
    INFO(f.name());
    KernelMethod m = resolve_kernel_method(f, KernelMethod::automatic);
    CHECK(m != KernelMethod::automatic);
    if (!f.has_exact_method()) CHECK(m == KernelMethod::table);
    CHECK(resolve_kernel_method(f, KernelMethod::table) == KernelMethod::table);
  }
  // No device work for bad input.
  Volume v = random_volume(Lattice::bcc, 1);
  CHECK_THROWS_AS(Reconstructor(context(), Filter::parse("bcc4"), v, KernelMethod::exact), InvalidArgument);
  CHECK_THROWS_AS(evaluate_kernel(context(), Filter::parse("bcc5"), {{0, 0, 0}}, KernelMethod::exact), InvalidArgument);
  CHECK(Reconstructor(context(), Filter::parse("bcc1"), v, KernelMethod::exact).method() == KernelMethod::exact);
  CHECK(Reconstructor(context(), Filter::parse("bcc1"), v, KernelMethod::table, {32}).method() == KernelMethod::table);
}

TEST_CASE("exact method: the known exact rationals", "[exact]") {
  struct Known {
    const char* filter;
    Point y;
    double value;
  };
  const Known known[] = {
      {"bcc1", {0.3f, 0.2f, 0.1f}, 23.0 / 50},          {"bcc1", {0.25f, 0.25f, 0.25f}, 49.0 / 128},
      {"bcc1", {0, 0, 0}, 1.0},                          {"box-cubic", {0, 0, 0}, 2.0 / 5},
      {"box-cubic", {0.3f, 0.2f, 0.1f}, 415951.0 / 1500000}, {"box-linear", {0.3f, 0.2f, 0.1f}, 0.5},
      {"box-linear", {0, 0, 0}, 1.0},
      // bcc3 = 2 (bcc1 * bcc1): at the origin and at (½, 0, 0) exactly (scripts/exact/check.py).
      {"bcc3", {0, 0, 0}, 34949.0 / 110592},          {"bcc3", {0.5f, 0, 0}, 815287.0 / 4423680},
  };
  for (const Known& k : known) {
    INFO(k.filter << " at " << k.y[0] << "," << k.y[1] << "," << k.y[2]);
    // The point and its mirror images: the value does not depend on the wedge.
    std::vector<Point> points{k.y, {-k.y[1], k.y[2], -k.y[0]}, {k.y[2], -k.y[0], k.y[1]}};
    for (float v : evaluate_kernel(context(), Filter::parse(k.filter), points, KernelMethod::exact))
      CHECK(std::abs(v - k.value) <= 1e-6);
  }
}

TEST_CASE("exact method: kernel values and gradients equal the host's exact forms", "[exact]") {
  for (const char* name : {"bcc0", "bcc1", "box-linear", "cc0", "cc1", "cc2", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    const float reach = static_cast<float>(f.half_width()) + 0.2f;
    std::vector<Point> points = random_points(3000, -reach, reach, 11);
    std::vector<float> values = evaluate_kernel(context(), f, points, KernelMethod::exact);
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i)
      worst = std::max(worst, std::abs(values[i] - f.exact_value(to_double(points[i]))));
    CHECK(worst <= 1e-6);
    if (f.piecewise_constant()) {
      CHECK_THROWS_MATCHES(evaluate_kernel_gradients(context(), f, points), InvalidArgument,
                           Says(Catch::Contains("piecewise constant")));
      continue;
    }
    // Host gradients: exact for box-linear and cc<n>; bcc1's is a difference quotient with step
    // 1e-5, good to about 1e-9 away from its kinks, so points near a kink (where the one-sided
    // device gradient and the host's mean differ) are skipped for all.
    std::vector<Point> gradients = evaluate_kernel_gradients(context(), f, points);
    double worst_gradient = 0.0;
    int compared = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      auto y = to_double(points[i]);
      auto g = f.exact_gradient(y);
      bool near_kink = false;
      for (int d = 0; d < 3 && !near_kink; ++d)
        for (double e : {-1e-4, 1e-4}) {
          auto z = y;
          z[d] += e;
          auto h = f.exact_gradient(z);
          near_kink |= std::abs(h[0] - g[0]) + std::abs(h[1] - g[1]) + std::abs(h[2] - g[2]) > 1e-2;
        }
      if (near_kink) continue;
      ++compared;
      for (int d = 0; d < 3; ++d) worst_gradient = std::max(worst_gradient, std::abs(gradients[i][d] - g[d]));
    }
    CHECK(compared > 2000);
    CHECK(worst_gradient <= 1e-5);
  }
}

TEST_CASE("exact method: kernel values agree with the tables within the tables' own error", "[exact]") {
  // bcc2, bcc3 and box-cubic have no host exact form: their FFT tables are the independent value. bcc1
  // and box-linear against their exact tables, whose trilinear interpolation across the kernels'
  // kinks is off by up to 9.3e-4 and 1.9e-3 (docs/tables.md).
  struct Case {
    const char* filter;
    TableMethod method;
    double tolerance;
  };
  for (const Case& c : {Case{"bcc2", TableMethod::fft, 3e-4}, Case{"bcc3", TableMethod::fft, 3e-4},
                        Case{"box-cubic", TableMethod::fft, 3e-4},
                        Case{"bcc1", TableMethod::exact, 1.5e-3}, Case{"box-linear", TableMethod::exact, 2.5e-3}}) {
    INFO(c.filter);
    Filter f = Filter::parse(c.filter);
    const float reach = static_cast<float>(f.half_width());
    std::vector<Point> points = random_points(5000, -reach, reach, 12);
    std::vector<float> exact = evaluate_kernel(context(), f, points, KernelMethod::exact);
    std::vector<float> table = evaluate_kernel(context(), f, points, KernelMethod::table, {256, c.method, false});
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) worst = std::max(worst, std::abs(double(exact[i]) - table[i]));
    CHECK(worst <= c.tolerance);
  }
}

TEST_CASE("exact method: invariant under the 48 signed permutations", "[exact]") {
  const auto group = signed_permutations();
  REQUIRE(group.size() == 48);
  for (const Filter& f : exact_filters()) {
    INFO(f.name());
    const float reach = static_cast<float>(f.half_width());
    std::vector<Point> base = random_points(60, -reach, reach, 13);
    std::vector<Point> images;
    for (const Point& p : base)
      for (const auto& [order, sign] : group)
        images.push_back({sign[0] * p[order[0]], sign[1] * p[order[1]], sign[2] * p[order[2]]});
    std::vector<float> v = evaluate_kernel(context(), f, images, KernelMethod::exact);
    std::vector<Point> g;
    if (!f.piecewise_constant()) g = evaluate_kernel_gradients(context(), f, images);
    double worst = 0.0, worst_gradient = 0.0;
    for (std::size_t i = 0; i < base.size(); ++i)
      for (std::size_t k = 0; k < group.size(); ++k) {
        const std::size_t at = i * group.size() + k;
        worst = std::max(worst, std::abs(double(v[at]) - v[i * group.size()]));
        if (g.empty()) continue;
        // ∇φ(Py) = P ∇φ(y): component d of the image is sign[d] times component order[d].
        const auto& [order, sign] = group[k];
        for (int d = 0; d < 3; ++d)
          worst_gradient = std::max(worst_gradient,
                                    std::abs(double(g[at][d]) - sign[d] * g[i * group.size()][order[d]]));
      }
    CHECK(worst <= 2e-7);  // cc<n>: the same three factors, multiplied in another order
    CHECK(worst_gradient <= 1e-6);
  }
}

TEST_CASE("exact method: partition of unity, and nothing but the open support is visited", "[exact]") {
  std::vector<Point> points = random_points(4000, -0.9f, 0.9f, 14);
  for (const Filter& f : exact_filters()) {
    INFO(f.name());
    Volume ones = covering_volume(f.lattice(), 0.25, [](double, double, double) { return 1.0; });
    Reconstructor r(context(), f, ones, KernelMethod::exact);
    std::vector<float> v = r.values(points);
    double worst = 0.0, worst_gradient = 0.0;
    for (float x : v) worst = std::max(worst, std::abs(x - 1.0));
    CHECK(worst <= 1e-6);
    if (!f.piecewise_constant()) {
      auto [values, gradients] = r.values_and_gradients(points);
      CHECK(values == v);  // the same sum, whether or not the gradient is taken beside it
      // Σ_p ∇φ(u − p) = 0; world units divide by h = 0.25.
      for (const Point& g : gradients)
        for (float c : g) worst_gradient = std::max(worst_gradient, double(std::abs(c)) * 0.25);
      CHECK(worst_gradient <= 1e-5);
    } else {
      CHECK_THROWS_AS(r.gradients(points), InvalidArgument);
    }
    // Exactly the paper's counts: 8 for bcc1, 27 for bcc2, 4 for box-linear, 32 for box-cubic,
    // (n+1)³ for cc<n>, 1 for the indicators; no table band.
    std::vector<int> counts = r.neighbour_counts(points);
    CHECK(std::all_of(counts.begin(), counts.end(), [&](int c) { return c == f.neighbours(); }));
    // The same points as the table path's support-only set.
    KernelTable table = tabulate(context(), f, {32});
    CHECK(Reconstructor(context(), table, ones, Neighbours::filter).neighbour_counts(points) == counts);
  }
  CHECK(Filter::parse("bcc1").neighbours() == 8);
  CHECK(Filter::parse("bcc2").neighbours() == 27);
  CHECK(Filter::parse("box-linear").neighbours() == 4);
  CHECK(Filter::parse("box-cubic").neighbours() == 32);
  CHECK(Filter::parse("cc2").neighbours() == 27);
}

TEST_CASE("exact method: the linear signal is reproduced exactly, values and gradients", "[exact]") {
  Signal linear = Signal::parse("linear");
  std::vector<Point> points = random_points(4000, -1.0f, 1.0f, 15);
  const double h = 0.125;
  for (const Filter& f : exact_filters()) {
    if (f.piecewise_constant()) continue;  // bcc0 and cc0 reproduce constants only
    INFO(f.name());
    Volume v = covering_volume(f.lattice(), h, [&](double x, double y, double z) { return linear.value({x, y, z}); });
    auto [values, gradients] = Reconstructor(context(), f, v, KernelMethod::exact).values_and_gradients(points);
    double worst = 0.0, worst_gradient = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      auto x = to_double(points[i]);
      worst = std::max(worst, std::abs(values[i] - linear.value(x)));
      auto g = linear.gradient(x);
      for (int d = 0; d < 3; ++d) worst_gradient = std::max(worst_gradient, std::abs(gradients[i][d] - g[d]));
    }
    CHECK(worst <= 2e-6);
    CHECK(worst_gradient <= 1e-4);
  }
}

TEST_CASE("exact method: reconstruction equals a brute-force sum of the host's exact forms", "[exact]") {
  // Σ_p f(p) φ(u − p) and Σ_p f(p) ∇φ(u − p)/h over every lattice point near u, mirrored beyond
  // the faces, with Filter::exact_value and exact_gradient in double precision: the device's choice of
  // points, its sub-lattice addressing and its gradient, independently. Gradients away from the
  // kinks only (where the host's mean of the one-sided values and the device's side differ).
  std::vector<Point> points = random_points(1500, -1.4f, 1.8f, 16);
  for (const char* name : {"bcc1", "box-linear", "cc1", "cc2", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    Volume volume = random_volume(f.lattice(), 6);
    auto [values, gradients] = Reconstructor(context(), f, volume, KernelMethod::exact).values_and_gradients(points);
    auto host = [&](const std::array<double, 3>& x, std::array<double, 3>& gradient) {
      double sum = 0.0;
      gradient = {0.0, 0.0, 0.0};
      const int reach = static_cast<int>(std::ceil(f.half_width())) + 1;
      for (int s = 0; s < volume.sublattices(); ++s) {
        std::array<double, 3> u;
        for (int d = 0; d < 3; ++d) u[d] = (x[d] - volume.origin[d]) / volume.spacing - 0.5 * s;
        const int bx = static_cast<int>(std::floor(u[0])), by = static_cast<int>(std::floor(u[1])),
                  bz = static_cast<int>(std::floor(u[2]));
        for (int k = bz - reach; k <= bz + reach; ++k)
          for (int j = by - reach; j <= by + reach; ++j)
            for (int i = bx - reach; i <= bx + reach; ++i) {
              std::array<double, 3> y{u[0] - i, u[1] - j, u[2] - k};
              if (!f.in_support(y)) continue;
              const double sample = volume.samples[volume.index(s, mirrored(i, s, volume.dims[0], volume.lattice),
                                                                mirrored(j, s, volume.dims[1], volume.lattice),
                                                                mirrored(k, s, volume.dims[2], volume.lattice))];
              sum += sample * f.exact_value(y);
              auto g = f.exact_gradient(y);
              for (int d = 0; d < 3; ++d) gradient[d] += sample * g[d] / volume.spacing;
            }
      }
      return sum;
    };
    double worst = 0.0, worst_gradient = 0.0;
    int compared = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      auto x = to_double(points[i]);
      std::array<double, 3> g, nearby;
      worst = std::max(worst, std::abs(values[i] - host(x, g)));
      bool near_kink = false;
      for (int d = 0; d < 3 && !near_kink; ++d)
        for (double e : {-1e-5, 1e-5}) {
          auto z = x;
          z[d] += e;
          host(z, nearby);
          for (int c = 0; c < 3; ++c) near_kink |= std::abs(nearby[c] - g[c]) > 1e-3;
        }
      if (near_kink) continue;
      ++compared;
      for (int d = 0; d < 3; ++d) worst_gradient = std::max(worst_gradient, std::abs(gradients[i][d] - g[d]));
    }
    CHECK(worst <= 2e-6);
    CHECK(compared > 1000);
    CHECK(worst_gradient <= 2e-5);  // world units, h = 0.25
  }
}

TEST_CASE("exact method: gradients are the derivatives of the exact values", "[exact]") {
  // The smooth filters (C¹ and up: box-cubic, bcc2, bcc3, cc2, cc3): central differences of the
  // device's own exact values with step δ (lattice units), where steps δ and 2δ agree. The
  // C⁰ filters' gradients are checked against the host's exact gradients above.
  std::vector<Point> points = random_points(1500, -0.9f, 0.9f, 16);
  const double h = 0.25, delta = 1e-2;
  for (const char* name : {"box-cubic", "bcc2", "bcc3", "cc2", "cc3"}) {
    Filter f = Filter::parse(name);
    INFO(f.name());
    Volume v = covering_volume(f.lattice(), h, [](double x, double y, double z) {
      return std::exp(-2.0 * (x * x + y * y + z * z)) + 0.3 * std::sin(3 * x + 2 * y - z);
    });
    Reconstructor r(context(), f, v, KernelMethod::exact);
    std::vector<Point> gradients = r.gradients(points);
    std::vector<Point> shifted;
    for (const Point& p : points)
      for (int d = 0; d < 3; ++d)
        for (double s : {-2.0, -1.0, 1.0, 2.0}) {
          Point q = p;
          q[d] += static_cast<float>(s * delta * h);
          shifted.push_back(q);
        }
    std::vector<float> values = r.values(shifted);
    int compared = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      bool smooth = true;
      std::array<double, 3> central{};
      for (int d = 0; d < 3; ++d) {
        const float* w = &values[(3 * i + d) * 4];
        // The actual float steps, not the nominal ones.
        const double step1 = (double(points[i][d] + static_cast<float>(delta * h)) -
                              double(points[i][d] - static_cast<float>(delta * h)));
        const double step2 = (double(points[i][d] + static_cast<float>(2 * delta * h)) -
                              double(points[i][d] - static_cast<float>(2 * delta * h)));
        const double d1 = (w[2] - w[1]) / step1, d2 = (w[3] - w[0]) / step2;
        smooth &= std::abs(d1 - d2) <= 2e-3;
        central[d] = d1;
      }
      if (!smooth) continue;
      ++compared;
      for (int d = 0; d < 3; ++d) worst = std::max(worst, std::abs(gradients[i][d] - central[d]));
    }
    CHECK(compared > 1000);
    CHECK(worst <= 3e-3);
  }
}

TEST_CASE("exact method: the impulse response is the kernel", "[exact]") {
  // One sample 1, the others 0: f̃(x) = φ((x − p)/h) and ∇f̃ = ∇φ((x − p)/h)/h. The reconstruction
  // (lanes for box-linear, bcc1, box-cubic; one point at a time for bcc2; separable for cc<n>)
  // against the one-point kernel functions evaluate_kernel and evaluate_kernel_gradients.
  std::vector<Point> points = random_points(4000, -0.6f, 0.6f, 18);
  for (const Filter& f : exact_filters()) {
    INFO(f.name());
    const double h = 0.25;
    Volume v = covering_volume(f.lattice(), h, [](double, double, double) { return 0.0; });
    // The sample of sub-lattice 1 nearest the origin, at (i + ½)h + origin.
    const int s = f.lattice() == Lattice::bcc ? 1 : 0;
    const int i = static_cast<int>(std::lround(-v.origin[0] / h - 0.5 * s));
    v.samples[v.index(s, i, i, i)] = 1.0f;
    const std::array<double, 3> p = v.position(s, i, i, i);
    std::vector<Point> y(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      for (int d = 0; d < 3; ++d) y[k][d] = static_cast<float>((points[k][d] - p[d]) / h);
    Reconstructor r(context(), f, v, KernelMethod::exact);
    std::vector<float> kernel = evaluate_kernel(context(), f, y, KernelMethod::exact);
    std::vector<float> values = r.values(points);
    double worst = 0.0, worst_gradient = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) worst = std::max(worst, std::abs(double(values[k]) - kernel[k]));
    CHECK(worst <= 1e-6);
    if (f.piecewise_constant()) continue;
    std::vector<Point> kernel_gradients = evaluate_kernel_gradients(context(), f, y);
    std::vector<Point> gradients = r.gradients(points);
    for (std::size_t k = 0; k < points.size(); ++k)
      for (int d = 0; d < 3; ++d)
        worst_gradient = std::max(worst_gradient, std::abs(double(gradients[k][d]) - kernel_gradients[k][d] / h));
    CHECK(worst_gradient <= 1e-5);
  }
}

TEST_CASE("exact method: reconstruction agrees with the table path, beyond the faces included", "[exact]") {
  // Points inside the volume and beyond its faces: both methods read the mirror extension there,
  // so away from the table's interpolation error they agree everywhere.
  std::vector<Point> points = random_points(3000, -1.7f, 2.1f, 17);
  for (const Filter& f : exact_filters()) {
    INFO(f.name());
    Volume volume = random_volume(f.lattice(), 5);
    std::vector<float> exact = Reconstructor(context(), f, volume, KernelMethod::exact).values(points);
    KernelTable table = tabulate(context(), f, {256, TableMethod::automatic, false});
    std::vector<float> by_table = Reconstructor(context(), table, volume).values(points);
    double worst = 0.0;
    int compared = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (f.piecewise_constant() && exact[i] != by_table[i]) continue;  // must be bit-equal: checked below
      ++compared;
      worst = std::max(worst, std::abs(double(exact[i]) - by_table[i]));
    }
    // The indicators: the very same loop, so every point is equal.
    if (f.piecewise_constant()) CHECK(compared == static_cast<int>(points.size()));
    // The table's own error (up to 1.9e-3 for box-linear at its kinks) times the sum of |f| ≤ 1 weights.
    CHECK(worst <= 3e-3);

    // The mirror extension, independently: the same volume padded by its mirror images gives the
    // same values at points that stay inside the padded volume.
    const int pad = 6;
    Volume padded = volume;
    for (int d = 0; d < 3; ++d) {
      padded.dims[d] = volume.dims[d] + 2 * pad;
      padded.origin[d] = volume.origin[d] - pad * volume.spacing;
    }
    padded.samples.assign(padded.size(), 0.0f);
    for (int s = 0; s < padded.sublattices(); ++s)
      for (int k = 0; k < padded.dims[2]; ++k)
        for (int j = 0; j < padded.dims[1]; ++j)
          for (int i = 0; i < padded.dims[0]; ++i)
            padded.samples[padded.index(s, i, j, k)] =
                volume.samples[volume.index(s, mirrored(i - pad, s, volume.dims[0], volume.lattice),
                                            mirrored(j - pad, s, volume.dims[1], volume.lattice),
                                            mirrored(k - pad, s, volume.dims[2], volume.lattice))];
    std::vector<float> from_padded = Reconstructor(context(), f, padded, KernelMethod::exact).values(points);
    double worst_mirror = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i)
      worst_mirror = std::max(worst_mirror, std::abs(double(exact[i]) - from_padded[i]));
    CHECK(worst_mirror <= 1e-5);  // the positions in the two volumes' units round differently
  }
}
