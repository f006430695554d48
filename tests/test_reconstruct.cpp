#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "filter/filter_program.hpp"
#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::random_points;
using bccspline::testing::random_volume;
using bccspline::testing::to_double;

namespace {

// Central differences of r's values at offset s, computed here from values() at x ± s·e_d,
// each divided by the step the float points actually take (`exact_step`) or by 2s.
std::vector<Vec3> differences_of_values(Reconstructor& r, const std::vector<Point>& points, double s,
                                        bool exact_step) {
  std::vector<Point> shifted;
  for (const Point& p : points)
    for (int d = 0; d < 3; ++d)
      for (double sign : {1.0, -1.0}) {
        Point q = p;
        q[d] = static_cast<float>(q[d] + sign * s);
        shifted.push_back(q);
      }
  const std::vector<float> w = r.values(shifted);
  std::vector<Vec3> g(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      const double step = exact_step ? double(shifted[6 * i + 2 * d][d]) - shifted[6 * i + 2 * d + 1][d] : 2.0 * s;
      g[i][d] = (double(w[6 * i + 2 * d]) - w[6 * i + 2 * d + 1]) / step;
    }
  return g;
}

std::vector<Vec3> widened(const std::vector<Point>& g) {
  std::vector<Vec3> w(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) w[i] = to_double(g[i]);
  return w;
}

// The median over the points of |a − b| / |b|, where |b| > 0.5 (as the error figures' angles,
// which leave out the flat places where a direction means little).
double median_relative_error(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::vector<double> e;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double norm = std::sqrt(b[i][0] * b[i][0] + b[i][1] * b[i][1] + b[i][2] * b[i][2]);
    if (norm <= 0.5) continue;
    const Vec3 d{a[i][0] - b[i][0], a[i][1] - b[i][1], a[i][2] - b[i][2]};
    e.push_back(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / norm);
  }
  REQUIRE(e.size() > a.size() / 2);
  std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
  return e[e.size() / 2];
}

}  // namespace

TEST_CASE("OpenCL reconstruction matches the plain C++ reference", "[reconstruct][reference]") {
  // Points inside the volume and beyond its faces (the mirror extension).
  std::vector<Point> points = random_points(1500, -1.6f, 2.0f, 21);
  for (const char* name : {"bcc0", "bcc1", "bcc2", "bcc3", "box-linear", "box-cubic", "cc0", "cc1", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    TableOptions options{64, TableMethod::automatic};
    KernelTable table = tabulate(context(), f, options);
    reference::Table ref = reference::tabulate(f, options);
    Volume volume = random_volume(f.lattice(), 4);
    Reconstructor r(context(), table, volume);
    std::vector<float> values = r.values(points);
    std::vector<Point> gradients = r.central_differences(points, 0.5 * volume.spacing);
    double worst = 0.0, worst_gradient = 0.0, gradient_scale = 0.0;
    int compared = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      auto x = to_double(points[i]);
      if (f.piecewise_constant()) {
        // Skip points so close to a cell boundary that float and double disagree on the side.
        bool near_boundary = false;
        for (double dx : {-1e-4, 1e-4})
          for (int d = 0; d < 3; ++d) {
            auto y = x;
            y[d] += dx;
            near_boundary |= reference::reconstruct(ref, volume, y) != reference::reconstruct(ref, volume, x);
          }
        if (near_boundary) continue;
      }
      ++compared;
      worst = std::max(worst, std::abs(values[i] - reference::reconstruct(ref, volume, x)));
      if (!f.piecewise_constant()) {
        auto g = reference::gradient(ref, volume, x);
        for (int d = 0; d < 3; ++d) {
          worst_gradient = std::max(worst_gradient, std::abs(gradients[i][d] - g[d]));
          gradient_scale = std::max(gradient_scale, std::abs(g[d]));
        }
      }
    }
    CHECK(compared > 1000);
    CHECK(worst <= 1e-5);  // values are O(1)
    if (!f.piecewise_constant()) CHECK(worst_gradient <= 1e-5 * std::max(1.0, gradient_scale) / 0.25 * 4);
  }
}

TEST_CASE("reconstruction visits exactly the lattice points in the support, or where the table is non-zero",
          "[reconstruct][neighbours]") {
  std::vector<Point> points = random_points(3000, -0.5f, 1.5f, 8);
  for (const Filter& f : Filter::all()) {
    INFO(f.name());
    KernelTable table = tabulate(context(), f, {32, TableMethod::automatic});
    reference::Table ref = reference::tabulate(f, {32, TableMethod::automatic});
    Volume volume = random_volume(f.lattice(), 2);
    std::vector<int> support = Reconstructor(context(), table, volume, Neighbours::filter).neighbour_counts(points);
    std::vector<int> band = Reconstructor(context(), table, volume, Neighbours::table).neighbour_counts(points);
    int wrong = 0, reference_wrong = 0, band_wrong = 0, reference_band_wrong = 0, band_extra = 0;
    const int reach = static_cast<int>(std::ceil(f.half_width())) + 1;
    for (std::size_t i = 0; i < points.size(); ++i) {
      auto x = to_double(points[i]);
      wrong += support[i] != f.neighbours();
      reference_wrong += reference::neighbour_count(ref, volume, x, Neighbours::filter) != f.neighbours();
      // Independently: the lattice points around x where the table's interpolant (the host
      // lookup, which knows nothing of supports) is non-zero; the indicators are exact.
      int non_zero = 0;
      for (int s = 0; s < volume.sublattices(); ++s) {
        auto p0 = volume.position(s, 0, 0, 0);
        std::array<double, 3> u{};
        for (int d = 0; d < 3; ++d) u[d] = std::floor((x[d] - p0[d]) / volume.spacing);
        for (int k = -reach; k <= reach; ++k)
          for (int j = -reach; j <= reach; ++j)
            for (int l = -reach; l <= reach; ++l) {
              std::array<double, 3> y{(x[0] - p0[0]) / volume.spacing - (u[0] + l),
                                      (x[1] - p0[1]) / volume.spacing - (u[1] + j),
                                      (x[2] - p0[2]) / volume.spacing - (u[2] + k)};
              non_zero += f.piecewise_constant() ? f.in_support(y) : table.lookup(y) != 0.0;
            }
      }
      band_wrong += band[i] != non_zero;
      reference_band_wrong += reference::neighbour_count(ref, volume, x, Neighbours::table) != non_zero;
      band_extra += band[i] - support[i];
    }
    CHECK(wrong == 0);
    CHECK(reference_wrong == 0);
    CHECK(band_wrong == 0);
    CHECK(reference_band_wrong == 0);
    // Only the filters whose support has faces oblique to the table grid have a band.
    if (f.family() == Filter::Family::tensor_bspline || f.piecewise_constant())
      CHECK(band_extra == 0);
    else
      CHECK(band_extra > 0);
  }
}

TEST_CASE("the ranked candidates hold every lattice point with a weight", "[reconstruct][candidates]") {
  // Independently of the kernel: for random offsets t in the unit cell, every candidate m whose
  // y = t − m lies in the support, or in a table cell (R = 256) whose node nearest the origin
  // does, must have its per-axis distance ranks among the triples ranked_candidates keeps.
  const long long nodes_per_unit = 128;  // 1/Δ at R = 256 for a support of half-width 1 … 3
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const char* name : {"bcc1", "bcc2", "bcc3", "bcc5", "box-linear", "box-cubic", "cc1", "cc2", "cc3"}) {
    INFO(name);
    const Filter f = Filter::parse(name);
    const auto ranks = detail::ranked_candidates(f);
    const int n = detail::candidates_per_axis(f);
    const int lo = static_cast<int>(std::floor(-f.half_width())) + 1;
    // Rank r along an axis is the r-th nearest integer to t: k = 0, 1, −1, 2, … for t < ½, 1 − k for t ≥ ½.
    auto rank_of = [&](double t, int m) {
      for (int r = 0; r < n; ++r) {
        const int k = (r & 1) ? (r + 1) / 2 : -(r / 2);
        if ((t >= 0.5 ? 1 - k : k) == m) return r;
      }
      return -1;
    };
    long long checked = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      const std::array<double, 3> t{u(rng), u(rng), u(rng)};
      for (int mz = lo; mz < lo + n; ++mz)
        for (int my = lo; my < lo + n; ++my)
          for (int mx = lo; mx < lo + n; ++mx) {
            const std::array<double, 3> y{t[0] - mx, t[1] - my, t[2] - mz};
            std::array<long long, 3> cell;
            for (int i = 0; i < 3; ++i) cell[i] = static_cast<long long>(std::abs(y[i]) * nodes_per_unit);
            if (!f.in_support(y) && !f.node_in_support(cell, nodes_per_unit)) continue;
            const std::array<int, 3> triple{rank_of(t[0], mx), rank_of(t[1], my), rank_of(t[2], mz)};
            ++checked;
            if (std::find(ranks.begin(), ranks.end(), triple) == ranks.end()) {
              FAIL_CHECK("ranks " << triple[0] << "," << triple[1] << "," << triple[2] << " left out at m = " << mx
                                  << "," << my << "," << mz);
              return;
            }
          }
    }
    CHECK(checked > 0);
  }
  // The counts the kernel comments and docs/tables.md quote.
  CHECK(detail::ranked_candidates(Filter::parse("bcc1")).size() == 7);
  CHECK(detail::ranked_candidates(Filter::parse("box-linear")).size() == 4);
  CHECK(detail::ranked_candidates(Filter::parse("bcc3")).size() == 44);
  CHECK(detail::ranked_candidates(Filter::parse("box-cubic")).size() == 23);
  CHECK(detail::ranked_candidates(Filter::parse("cc3")).size() == 64);
}

TEST_CASE("interpolating filters reproduce the samples at the lattice points", "[reconstruct][interpolation]") {
  for (const char* name : {"bcc1", "box-linear", "cc1"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    Volume volume = random_volume(f.lattice(), 6);
    KernelTable table = tabulate(context(), f);
    std::vector<Point> nodes;
    std::vector<float> expected;
    for (int s = 0; s < volume.sublattices(); ++s)
      for (int k = 2; k < 8; ++k)
        for (int j = 2; j < 8; ++j)
          for (int i = 2; i < 8; ++i) {
            auto p = volume.position(s, i, j, k);
            nodes.push_back({float(p[0]), float(p[1]), float(p[2])});
            expected.push_back(volume.samples[volume.index(s, i, j, k)]);
          }
    std::vector<float> v = Reconstructor(context(), table, volume).values(nodes);
    for (std::size_t i = 0; i < v.size(); ++i) CHECK(v[i] == Approx(expected[i]).margin(2e-5));
  }
}

TEST_CASE("the central differences and the gradient of a linear function are exact", "[reconstruct][gradient]") {
  // Every filter but the indicators reproduces linear functions (symmetric, partition of unity),
  // so central differences of f̃ are exact at any offset, and so is ∇f̃ up to the derivative
  // table's accuracy (FFT tables at R = 256 for bcc3 and box-cubic: 4.8e-6 and 1.8e-4, see
  // test_derivatives.cpp).
  const std::vector<std::pair<const char*, double>> cases{{"bcc1", 1e-5}, {"bcc3", 2e-5}, {"box-cubic", 3e-4},
                                                          {"cc3", 1e-5}};
  for (const auto& [name, gradient_tolerance] : cases) {
    INFO(name);
    Filter f = Filter::parse(name);
    Volume volume = Volume::sample(f.lattice(), {16, 16, 16}, 0.125, {-1, -1, -1},
                                   [](double x, double y, double z) { return 0.3 * x - 0.7 * y + 0.2 * z + 0.5; });
    std::vector<Point> points = random_points(2000, -0.4f, 0.4f, 3);
    Reconstructor r(context(), tabulate(context(), f), volume);
    std::vector<float> v = r.values(points);
    std::vector<Point> half = r.central_differences(points, 0.5 * volume.spacing);
    std::vector<Point> fifth = r.central_differences(points, 0.2 * volume.spacing);
    std::vector<Point> g = r.gradients(points);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point& p = points[i];
      double tolerance = (f == Filter::parse("bcc1")) ? 4e-3 : 1e-4;
      CHECK(v[i] == Approx(0.3 * p[0] - 0.7 * p[1] + 0.2 * p[2] + 0.5).margin(tolerance));
      // The differences divide the values' error by 2s: 1/(2·h/2) = 8 and 1/(2·h/5) = 20.
      for (const auto& [d, scale] : {std::pair{&half, 8.0}, std::pair{&fifth, 20.0}}) {
        CHECK((*d)[i][0] == Approx(0.3).margin(tolerance * 2 * scale));
        CHECK((*d)[i][1] == Approx(-0.7).margin(tolerance * 2 * scale));
        CHECK((*d)[i][2] == Approx(0.2).margin(tolerance * 2 * scale));
      }
      CHECK(g[i][0] == Approx(0.3).margin(gradient_tolerance));
      CHECK(g[i][1] == Approx(-0.7).margin(gradient_tolerance));
      CHECK(g[i][2] == Approx(0.2).margin(gradient_tolerance));
    }
  }
}

TEST_CASE("gradients() is the gradient of f̃ by either method", "[reconstruct][gradient]") {
  // Marschner–Lobb at N = 32 (CC at equal sample count), where central differences with offset
  // h/2 are far from ∇f̃: gradients() must not depend on the method automatic picks. The
  // reference is ∇f̃ from fine differences of the exact method's values, extrapolated
  // (Richardson: (4·D(s/2) − D(s))/3 cancels the s² term, which at s = h/64 alone is 2.5e-4 of
  // ∇f̃ on ML).
  const Signal ml = Signal::parse("ml");
  const std::vector<Point> points = random_points(3000, -0.9f, 0.9f, 17);
  for (const char* name : {"bcc1", "bcc3", "box-cubic", "cc3"}) {
    INFO(name);
    const Filter f = Filter::parse(name);
    const Volume volume =
        sample_signal(context(), ml, signal_grid(f, f.lattice() == Lattice::cc ? equal_sample_count_resolution(32) : 32));
    Reconstructor exact(context(), f, volume, KernelMethod::exact);
    Reconstructor table(context(), f, volume, KernelMethod::table);
    REQUIRE(exact.method() == KernelMethod::exact);
    REQUIRE(table.method() == KernelMethod::table);
    const std::vector<Vec3> coarse = differences_of_values(exact, points, volume.spacing / 32, true);
    std::vector<Vec3> fine = differences_of_values(exact, points, volume.spacing / 64, true);
    for (std::size_t i = 0; i < fine.size(); ++i)
      for (int d = 0; d < 3; ++d) fine[i][d] = (4.0 * fine[i][d] - coarse[i][d]) / 3.0;
    const std::vector<Vec3> by_exact = widened(exact.gradients(points));
    const std::vector<Vec3> by_table = widened(table.gradients(points));
    const std::vector<Vec3> half = widened(table.central_differences(points, 0.5 * volume.spacing));
    const double exact_error = median_relative_error(by_exact, fine);
    const double table_error = median_relative_error(by_table, fine);
    const double between = median_relative_error(by_table, by_exact);
    const double half_error = median_relative_error(half, fine);
    UNSCOPED_INFO("median relative error: exact " << exact_error << ", table " << table_error << ", table vs exact "
                                                  << between << ", h/2 differences " << half_error);
    CHECK(exact_error <= 3e-4);  // float rounding of the values over the fine offsets
    CHECK(table_error <= 1e-3);
    CHECK(between <= 1e-3);
    CHECK(half_error >= 0.1);  // what the table's gradients() returned before: the checks tell them apart
  }
}

TEST_CASE("central_differences() are the difference quotients of values()", "[reconstruct][gradient]") {
  const std::vector<Point> points = random_points(2000, -0.8f, 1.2f, 29);
  for (const auto& [name, method] : {std::pair{"bcc1", KernelMethod::table}, std::pair{"bcc3", KernelMethod::table},
                                     std::pair{"box-cubic", KernelMethod::exact}, std::pair{"cc3", KernelMethod::exact},
                                     std::pair{"cc3", KernelMethod::table}}) {
    INFO(name << " by " << to_string(method));
    const Filter f = Filter::parse(name);
    const Volume volume = random_volume(f.lattice(), 5);
    Reconstructor r(context(), f, volume, method, {64});
    for (double s : {0.5 * volume.spacing, 0.2 * volume.spacing, 1.5 * volume.spacing}) {
      INFO("offset " << s);
      const std::vector<Vec3> expected = differences_of_values(r, points, s, false);
      const std::vector<Point> d = r.central_differences(points, s);
      // The values' float error (about 1e-7 of samples in [0, 1]) over 2s, with the table method's
      // shift added to the lattice coordinates, not to x (a rounding apart).
      double worst = 0.0;
      for (std::size_t i = 0; i < points.size(); ++i)
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(d[i][k] - expected[i][k]));
      CHECK(worst <= 2e-6 / s);
    }
  }
}

TEST_CASE("gradients refuse the indicators and central differences a bad offset", "[reconstruct][gradient][errors]") {
  const Volume bcc = random_volume(Lattice::bcc, 1);
  const std::vector<Point> points{{0.1f, 0.2f, 0.3f}};
  for (KernelMethod method : {KernelMethod::table, KernelMethod::exact}) {
    Reconstructor r(context(), Filter::parse("bcc0"), bcc, method, {32});
    CHECK_THROWS_MATCHES(r.gradients(points), InvalidArgument, testing::Says(Catch::Contains("piecewise constant")));
    CHECK_THROWS_MATCHES(r.values_and_gradients(points), InvalidArgument, testing::Says(Catch::Contains("central_differences")));
    CHECK(r.central_differences(points, 0.1).size() == 1);
  }
  Reconstructor r(context(), Filter::parse("bcc1"), bcc, KernelMethod::table, {32});
  for (double bad : {0.0, -0.1, std::nan("")})
    CHECK_THROWS_MATCHES(r.central_differences(points, bad), InvalidArgument, testing::Says(Catch::Contains("offset must be positive")));
}

TEST_CASE("reconstruction refuses mismatched or malformed input", "[reconstruct][errors]") {
  KernelTable bcc = tabulate(context(), Filter::parse("bcc1"), {32, TableMethod::automatic});
  Volume cc = random_volume(Lattice::cc, 1);
  CHECK_THROWS_MATCHES(Reconstructor(context(), bcc, cc), InvalidArgument, testing::Says(Catch::Contains("reconstructs bcc data")));
  Volume broken = random_volume(Lattice::bcc, 1);
  broken.samples.pop_back();
  CHECK_THROWS_MATCHES(Reconstructor(context(), bcc, broken), InvalidArgument, testing::Says(Catch::Contains("samples but its dimensions need")));
  CHECK_THROWS_MATCHES(Volume::sample(Lattice::bcc, {0, 4, 4}, 1.0, {0, 0, 0}, [](double, double, double) { return 0.0; }), InvalidArgument, testing::Says(Catch::Contains("dimensions must be positive")));
  broken = random_volume(Lattice::bcc, 1);
  broken.spacing = -1;
  CHECK_THROWS_MATCHES(Reconstructor(context(), bcc, broken), InvalidArgument, testing::Says(Catch::Contains("spacing")));
  CHECK(Reconstructor(context(), bcc, random_volume(Lattice::bcc, 1)).values({}).empty());
}
