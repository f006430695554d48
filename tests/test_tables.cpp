#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <map>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::random_points;
using bccspline::testing::to_double;

namespace {

// Tables are tabulated once per process and shared by the test cases.
const KernelTable& device_table(const std::string& name, int resolution = 256, TableMethod m = TableMethod::automatic) {
  static std::map<std::string, KernelTable> cache;
  std::string key = name + "/" + std::to_string(resolution) + "/" + to_string(m);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, tabulate(context(), Filter::parse(name), {resolution, m})).first;
  return it->second;
}

// ∫ of the trilinear interpolant: Σ over every node of the full grid of value × Δ³, computed
// here from the symmetric index rather than from the wedge multiplicities.
double integral(const KernelTable& t) {
  const int half = t.layout.resolution() / 2;
  double sum = 0.0;
  for (int k = -half; k <= half; ++k)
    for (int j = -half; j <= half; ++j)
      for (int i = -half; i <= half; ++i) {
        double w = (std::abs(i) == half ? 0.5 : 1.0) * (std::abs(j) == half ? 0.5 : 1.0) * (std::abs(k) == half ? 0.5 : 1.0);
        sum += w * t.values[t.layout.symmetric_index(i, j, k)];
      }
  return sum * std::pow(t.layout.spacing(), 3);
}

// Σ_p φ(x − p) over the lattice points reconstruction visits, on the device (a volume of ones).
std::vector<float> partition_sums(const KernelTable& table, const std::vector<Point>& points,
                                  Neighbours neighbours = Neighbours::table) {
  Volume ones = Volume::sample(table.filter.lattice(), {16, 16, 16}, 1.0, {0, 0, 0}, [](double, double, double) { return 1.0; });
  Reconstructor r(context(), table, ones, neighbours);
  return r.values(points);
}

}  // namespace

TEST_CASE("every continuous filter's table integrates to ½ (1 for cc<n>)", "[table]") {
  for (const Filter& f : Filter::all()) {
    if (f.piecewise_constant()) continue;  // evaluated exactly, never interpolated
    INFO(f.name());
    CHECK(integral(device_table(f.name())) == Approx(f.integral()).margin(2e-6));
  }
}

TEST_CASE("partition of unity at random points with 256³ tables", "[table][partition]") {
  std::vector<Point> points = random_points(10000, 6.0f, 8.0f, 11);
  for (const Filter& f : Filter::all()) {
    INFO(f.name());
    double worst = 0.0, worst_support_only = 0.0;
    for (float s : partition_sums(device_table(f.name()), points)) worst = std::max(worst, std::abs(s - 1.0));
    for (float s : partition_sums(device_table(f.name()), points, Neighbours::filter))
      worst_support_only = std::max(worst_support_only, std::abs(s - 1.0));
    CHECK(worst <= 1e-4);
    // Visiting the support alone drops the band of the table's interpolant: bcc1 and box-linear
    // vanish linearly at faces that cut table cells obliquely, so a cell straddling a face
    // interpolates a non-zero value just outside; the smoother filters lose next to nothing.
    bool straddles = f == Filter::parse("bcc1") || f == Filter::parse("box-linear");
    CHECK(worst_support_only <= (straddles ? 4e-3 : 1e-4));
    if (straddles) CHECK(worst_support_only > 1e-4);
  }
}

TEST_CASE("the tabulated kernel sums to one over all lattice points, support or not", "[table][partition]") {
  for (const char* name : {"bcc1", "box-linear", "bcc2", "cc1"}) {
    const KernelTable& t = device_table(name);
    INFO(name);
    const double B = t.layout.half_width();
    const int reach = static_cast<int>(std::ceil(B)) + 1;
    double worst = 0.0;
    for (const Point& p : random_points(300, -0.5f, 0.5f, 5)) {
      double sum = 0.0;
      for (int s = 0; s < (t.filter.lattice() == Lattice::bcc ? 2 : 1); ++s)
        for (int k = -reach; k <= reach; ++k)
          for (int j = -reach; j <= reach; ++j)
            for (int i = -reach; i <= reach; ++i)
              sum += t.lookup({p[0] - i - 0.5 * s, p[1] - j - 0.5 * s, p[2] - k - 0.5 * s});
      worst = std::max(worst, std::abs(sum - 1.0));
    }
    CHECK(worst < 2e-6);
  }
}

TEST_CASE("bcc1 and box-linear interpolate, from their exact tables", "[table][interpolation]") {
  std::vector<Point> lattice{{0, 0, 0},   {0.5f, 0.5f, 0.5f}, {-0.5f, 0.5f, 0.5f}, {1, 0, 0},
                             {0, -1, 0},  {1, 1, 0},           {0.5f, -0.5f, -0.5f}, {1.5f, 0.5f, 0.5f}};
  for (const char* name : {"bcc1", "box-linear", "bcc0"}) {
    INFO(name);
    const KernelTable& t = device_table(name);
    CHECK(t.method == TableMethod::exact);
    std::vector<float> v = lookup_table(context(), t, lattice);
    CHECK(v[0] == Approx(1.0).margin(1e-7));
    for (std::size_t i = 1; i < v.size(); ++i) CHECK(std::abs(v[i]) < 1e-4);
  }
}

TEST_CASE("tables are symmetric under the 48 signed permutations", "[table][symmetry]") {
  int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const char* name : {"bcc1", "bcc3", "box-cubic", "cc2"}) {
    INFO(name);
    const KernelTable& t = device_table(name, 64);
    std::vector<Point> base = random_points(50, -1.2f, 1.2f, 3), all;
    for (const Point& p : base)
      for (auto& perm : perms)
        for (int signs = 0; signs < 8; ++signs) {
          Point q;
          for (int d = 0; d < 3; ++d) q[d] = ((signs >> d) & 1 ? -1.0f : 1.0f) * p[perm[d]];
          all.push_back(q);
        }
    std::vector<float> v = lookup_table(context(), t, all);
    for (std::size_t i = 0; i < all.size(); ++i) CHECK(v[i] == v[i - i % 48]);
  }
}

TEST_CASE("bcc1: table against the overlap volume vol(TO ∩ (TO + x))/Ω", "[table][exact]") {
  const KernelTable& exact = device_table("bcc1");
  const KernelTable& fft = device_table("bcc1", 256, TableMethod::fft);
  const double d = exact.layout.spacing();
  double worst_exact = 0.0, worst_fft = 0.0;
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> node(-127, 127);
  for (int trial = 0; trial < 3000; ++trial) {
    std::array<double, 3> y{node(rng) * d, node(rng) * d, node(rng) * d};
    double truth = truncated_octahedron::overlap_volume(y) / 0.5;
    worst_exact = std::max(worst_exact, std::abs(exact.lookup(y) - truth));
    worst_fft = std::max(worst_fft, std::abs(fft.lookup(y) - truth));
  }
  CHECK(worst_exact < 1e-6);  // at the nodes the exact table is the overlap volume (float)
  CHECK(worst_fft < 6e-3);    // the FFT path rings at the kinks
  CHECK(worst_fft > 1e-4);    // …and measurably so: it is the reason the exact path exists
}

TEST_CASE("box-linear: tables against the closed form 1 − max(|y_i| + |y_j|)", "[table][exact]") {
  auto closed = [](const Point& p) {
    double a = std::abs(p[0]), b = std::abs(p[1]), c = std::abs(p[2]);
    return std::max(0.0, 1.0 - (a + b + c - std::min({a, b, c})));
  };
  std::vector<Point> points = random_points(20000, -1.0f, 1.0f, 13);
  for (TableMethod m : {TableMethod::exact, TableMethod::fft}) {
    std::vector<float> v = lookup_table(context(), device_table("box-linear", 256, m), points);
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) worst = std::max(worst, std::abs(v[i] - closed(points[i])));
    INFO(to_string(m));
    // Trilinear interpolation across the kinks |y_i| = |y_j| costs at most Δ/4 = 2e-3.
    CHECK(worst < (m == TableMethod::exact ? 2.1e-3 : 4e-3));
  }
}

TEST_CASE("the reference FFT agrees with a direct DFT", "[fft]") {
  const int n = 8;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::complex<double>> a(n * n * n);
  for (auto& x : a) x = {u(rng), u(rng)};
  for (int sign : {+1, -1}) {
    std::vector<std::complex<double>> fast = a;
    reference::fft3d(fast, n, sign);
    double worst = 0.0;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          std::complex<double> sum = 0;
          for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
              for (int x = 0; x < n; ++x)
                sum += a[(z * n + y) * n + x] * std::polar(1.0, sign * 2 * M_PI * (i * x + j * y + k * z) / n);
          worst = std::max(worst, std::abs(sum - fast[(k * n + j) * n + i]));
        }
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("clFFT tables match the double-precision reference tables", "[table][reference]") {
  for (const char* name : {"bcc1", "bcc2", "bcc3", "bcc5", "box-linear", "box-cubic", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    for (int R : {32, 64}) {
      KernelTable device = tabulate(context(), f, {R, TableMethod::fft});
      reference::Table host = reference::tabulate(f, {R, TableMethod::fft});
      REQUIRE(device.values.size() == host.values.size());
      double worst = 0.0, peak = 0.0;
      for (std::size_t i = 0; i < host.values.size(); ++i) {
        worst = std::max(worst, std::abs(device.values[i] - host.values[i]));
        peak = std::max(peak, std::abs(host.values[i]));
      }
      CHECK(worst <= 1e-5 * peak);
    }
  }
}

TEST_CASE("bad table options are refused with a message", "[table][errors]") {
  Filter bcc3 = Filter::parse("bcc3");
  for (int R : {0, 8, 15, 17, 514, 1024, -256}) {
    INFO(R);
    CHECK_THROWS_MATCHES(tabulate(context(), bcc3, {R, TableMethod::fft}), InvalidArgument, testing::Says(Catch::Contains("resolution")));
  }
  CHECK_THROWS_MATCHES(tabulate(context(), bcc3, {64, TableMethod::exact}), InvalidArgument, testing::Says(Catch::Contains("no exact spatial form")));
  CHECK_THROWS_AS(reference::tabulate(bcc3, {48, TableMethod::fft}), Error);  // not a power of two
  CHECK_THROWS_MATCHES(parse_table_method("spline"), InvalidArgument, testing::Says(Catch::Contains("unknown table method")));
}

TEST_CASE("table bytes: the fundamental wedge", "[table]") {
  const KernelTable& t = device_table("bcc3");
  CHECK(t.values.size() == 383173);
  CHECK(t.bytes() == 383173 * 4);
  // A lattice point falls on a node for every filter (Δ divides ½).
  for (const Filter& f : Filter::all()) {
    TableLayout layout(256, f.half_width());
    double q = 0.5 / layout.spacing();
    CHECK(q == Approx(std::round(q)).margin(1e-9));
    CHECK(layout.half_width() >= f.half_width());
  }
}
