#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "filter/filter_program.hpp"
#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::random_points;
using bccspline::testing::to_double;

namespace {

Volume random_volume(Lattice lattice, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Volume::sample(lattice, {12, 10, 11}, 0.25, {-1.2, -1.0, -0.8}, [&](double, double, double) { return u(rng); });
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
    std::vector<Point> gradients = r.gradients(points);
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

TEST_CASE("the central-difference gradient of a linear function is exact", "[reconstruct][gradient]") {
  // Every filter but the indicators reproduces linear functions (symmetric, partition of unity).
  for (const char* name : {"bcc1", "bcc3", "box-cubic", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    Volume volume = Volume::sample(f.lattice(), {16, 16, 16}, 0.125, {-1, -1, -1},
                                   [](double x, double y, double z) { return 0.3 * x - 0.7 * y + 0.2 * z + 0.5; });
    std::vector<Point> points = random_points(2000, -0.4f, 0.4f, 3);
    Reconstructor r(context(), tabulate(context(), f), volume);
    std::vector<float> v = r.values(points);
    std::vector<Point> g = r.gradients(points);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point& p = points[i];
      double tolerance = (f == Filter::parse("bcc1")) ? 4e-3 : 1e-4;
      CHECK(v[i] == Approx(0.3 * p[0] - 0.7 * p[1] + 0.2 * p[2] + 0.5).margin(tolerance));
      CHECK(g[i][0] == Approx(0.3).margin(tolerance * 16));
      CHECK(g[i][1] == Approx(-0.7).margin(tolerance * 16));
      CHECK(g[i][2] == Approx(0.2).margin(tolerance * 16));
    }
  }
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
