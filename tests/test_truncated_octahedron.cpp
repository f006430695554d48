#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "bccspline/truncated_octahedron.hpp"

namespace to = bccspline::truncated_octahedron;
using bccspline::Vec3;

namespace {

const double kPi = 3.14159265358979323846;

// Distance-like margin of x to the boundary of TO: positive inside, negative outside.
double margin(const Vec3& x) {
  const double ax = std::fabs(x[0]), ay = std::fabs(x[1]), az = std::fabs(x[2]);
  return std::min({0.5 - ax, 0.5 - ay, 0.5 - az, (0.75 - ax - ay - az) / std::sqrt(3.0)});
}

double det3(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Whether x lies in the open parallelepiped corner + Σ λ_b e_b, λ ∈ (0, 1)³ (Cramer's rule).
bool in_tile(const to::Tile& tile, const Vec3& x) {
  const auto& e = tile.edges;
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = x[i] - tile.centre[i] + 0.5 * (e[0][i] + e[1][i] + e[2][i]);
  const double det = det3(e[0], e[1], e[2]);
  const double l0 = det3(r, e[1], e[2]) / det;
  const double l1 = det3(e[0], r, e[2]) / det;
  const double l2 = det3(e[0], e[1], r) / det;
  return l0 > 0.0 && l0 < 1.0 && l1 > 0.0 && l1 < 1.0 && l2 > 0.0 && l2 < 1.0;
}

// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the three-term recurrence).
struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n) : x(n), w(n) {
    for (int i = 0; i < n; ++i) {
      double t = std::cos(kPi * (i + 0.75) / (n + 0.5));
      double dp = 0.0;
      for (int iter = 0; iter < 100; ++iter) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double step = p1 / dp;
        t -= step;
        if (std::fabs(step) < 1e-16) break;
      }
      x[i] = t;
      w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
  }
};

// ∫_lo^hi f by composite Gauss–Legendre on `pieces` equal sub-intervals.
template <class F>
double integrate(const GaussLegendre& gl, double lo, double hi, int pieces, F f) {
  double sum = 0.0;
  const double h = (hi - lo) / pieces;
  for (int p = 0; p < pieces; ++p) {
    const double mid = lo + (p + 0.5) * h;
    for (std::size_t i = 0; i < gl.x.size(); ++i) sum += gl.w[i] * f(mid + 0.5 * h * gl.x[i]);
  }
  return 0.5 * h * sum;
}

// χ̂(ω) by quadrature, from the slab description of TO: over (x, y) the z-extent is
// [−a, a] with a = min(½, ¾ − |x| − |y|). By symmetry the integral is 4 ∫∫ over the positive
// quadrant of cos(ωx x) cos(ωy y) · 2 sin(ωz a)/ωz. For fixed x the integrand in y is smooth
// between the kinks y = ¼ − x (a stops being ½) and y = ¾ − x (a reaches 0); in x the only kink
// is x = ¼, so splitting there makes every piece smooth.
double fourier_by_quadrature(const Vec3& w, int pieces) {
  const GaussLegendre gl(16);
  auto column = [&](double a) { return w[2] == 0.0 ? 2.0 * a : 2.0 * std::sin(w[2] * a) / w[2]; };
  auto inner = [&](double x) {
    const double y1 = std::max(0.0, 0.25 - x);
    const double y2 = std::min(0.5, 0.75 - x);
    auto f_flat = [&](double y) { return std::cos(w[1] * y) * column(0.5); };
    auto f_slope = [&](double y) { return std::cos(w[1] * y) * column(0.75 - x - y); };
    double sum = integrate(gl, y1, y2, pieces, f_slope);
    if (y1 > 0.0) sum += integrate(gl, 0.0, y1, pieces, f_flat);
    return std::cos(w[0] * x) * sum;
  };
  return 4.0 * (integrate(gl, 0.0, 0.25, pieces, inner) + integrate(gl, 0.25, 0.5, pieces, inner));
}

// --- An independent overlap volume: slices in z, each a 2D polygon clipped from a rectangle.

using Vec2 = std::array<double, 2>;

// Clips a convex polygon to {p : n·p ≤ c}.
std::vector<Vec2> clip2(const std::vector<Vec2>& poly, const Vec2& n, double c) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    const double dp = n[0] * p[0] + n[1] * p[1] - c;
    const double dq = n[0] * q[0] + n[1] * q[1] - c;
    if (dp <= 0.0) out.push_back(p);
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
      const double t = dp / (dp - dq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  return out;
}

double shoelace(const std::vector<Vec2>& poly) {
  double sum = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    sum += p[0] * q[1] - p[1] * q[0];
  }
  return 0.5 * std::fabs(sum);
}

// Area of the slice z = const of TO ∩ (TO + x).
double slice_area(const Vec3& x, double z) {
  const double c0 = 0.75 - std::fabs(z);
  const double c1 = 0.75 - std::fabs(z - x[2]);
  if (std::fabs(z) > 0.5 || std::fabs(z - x[2]) > 0.5 || c0 <= 0.0 || c1 <= 0.0) return 0.0;
  const double u0 = std::max(-0.5, x[0] - 0.5), u1 = std::min(0.5, x[0] + 0.5);
  const double v0 = std::max(-0.5, x[1] - 0.5), v1 = std::min(0.5, x[1] + 0.5);
  if (u0 >= u1 || v0 >= v1) return 0.0;
  std::vector<Vec2> poly = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  for (const double su : {1.0, -1.0}) {
    for (const double sv : {1.0, -1.0}) {
      poly = clip2(poly, {su, sv}, c0);
      poly = clip2(poly, {su, sv}, c1 + su * x[0] + sv * x[1]);
      if (poly.size() < 3) return 0.0;
    }
  }
  return shoelace(poly);
}

// Adaptive Simpson. The slice area is piecewise quadratic in z, so Simpson is exact on every
// piece and the refinement only works near the kinks.
template <class F>
double adaptive_simpson(F f, double a, double b, double fa, double fm, double fb, double whole,
                        int depth) {
  const double m = 0.5 * (a + b);
  const double flm = f(0.5 * (a + m)), frm = f(0.5 * (m + b));
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth == 0 || std::fabs(left + right - whole) < 1e-14) return left + right;
  return adaptive_simpson(f, a, m, fa, flm, fm, left, depth - 1) +
         adaptive_simpson(f, m, b, fm, frm, fb, right, depth - 1);
}

double overlap_by_slices(const Vec3& x) {
  const double lo = std::max(-0.5, x[2] - 0.5), hi = std::min(0.5, x[2] + 0.5);
  if (lo >= hi) return 0.0;
  auto f = [&](double z) { return slice_area(x, z); };
  // Many sub-intervals first, so that no kink is missed by a lucky coarse estimate.
  const int pieces = 256;
  const double h = (hi - lo) / pieces;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double a = lo + p * h, b = a + h, m = a + 0.5 * h;
    const double fa = f(a), fm = f(m), fb = f(b);
    sum += adaptive_simpson(f, a, b, fa, fm, fb, h / 6.0 * (fa + 4.0 * fm + fb), 40);
  }
  return sum;
}

// The 48 signed permutations of x.
std::vector<Vec3> symmetric_images(const Vec3& x) {
  std::vector<Vec3> images;
  std::array<int, 3> perm = {0, 1, 2};
  do {
    for (int s = 0; s < 8; ++s) {
      images.push_back({(s & 1 ? -1.0 : 1.0) * x[perm[0]], (s & 2 ? -1.0 : 1.0) * x[perm[1]],
                        (s & 4 ? -1.0 : 1.0) * x[perm[2]]});
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return images;
}

}  // namespace

TEST_CASE("truncated octahedron: zonotopal tiling", "[truncated_octahedron]") {
  const auto& tiles = to::tiling();
  REQUIRE(tiles.size() == 16);
  double total = 0.0;
  for (const auto& tile : tiles) {
    CHECK(tile.volume == Approx(1.0 / 32.0).epsilon(1e-14));
    CHECK(std::fabs(det3(tile.edges[0], tile.edges[1], tile.edges[2])) ==
          Approx(tile.volume).epsilon(1e-14));
    total += tile.volume;
  }
  CHECK(total == Approx(0.5).epsilon(1e-14));

  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> coord(-0.5, 0.5);
  int checked = 0, wrong = 0;
  for (int n = 0; n < 200000; ++n) {
    const Vec3 x = {coord(rng), coord(rng), coord(rng)};
    const double m = margin(x);
    if (std::fabs(m) < 1e-9) continue;
    int count = 0;
    for (const auto& tile : tiles) count += in_tile(tile, x) ? 1 : 0;
    wrong += count != (m > 0.0 ? 1 : 0) ? 1 : 0;
    ++checked;
  }
  CHECK(checked > 199000);
  CHECK(wrong == 0);
}

TEST_CASE("truncated octahedron: Fourier transform", "[truncated_octahedron]") {
  CHECK(std::fabs(to::fourier({0.0, 0.0, 0.0}) - 0.5) < 1e-15);
  // Generic frequencies and ones on the planes ω_i = 0 and |ω_i| = |ω_j|.
  const std::vector<Vec3> omegas = {
      {0.0, 0.0, 0.0},  {3.0, 0.0, 0.0},   {5.0, 5.0, 0.0},   {7.0, 7.0, 7.0},
      {2.5, -4.0, 9.0}, {13.0, 13.0, 1.0}, {20.0, 3.0, 3.0},  {4.0 * kPi, 0.0, 4.0 * kPi},
      {0.0, 0.0, 1e-6}, {-6.0, 6.0, -6.0}, {1.0, -17.0, 4.0}, {2.0 * kPi, 2.0 * kPi, 2.0 * kPi}};
  for (const Vec3& w : omegas) {
    const double coarse = fourier_by_quadrature(w, 8);
    const double fine = fourier_by_quadrature(w, 16);
    INFO("omega = (" << w[0] << ", " << w[1] << ", " << w[2] << ")");
    REQUIRE(std::fabs(fine - coarse) < 1e-10);  // the reference itself has converged
    CHECK(std::fabs(to::fourier(w) - fine) < 1e-6);
    // Central symmetry and the cubic symmetry make χ̂ even in each component and symmetric.
    CHECK(to::fourier({-w[0], w[1], w[2]}) == Approx(to::fourier(w)).margin(1e-14));
    CHECK(to::fourier({w[2], w[0], w[1]}) == Approx(to::fourier(w)).margin(1e-14));
  }
  // TO tiles space under the BCC lattice, so χ̂ vanishes on the nonzero points 2πk of its dual
  // lattice (FCC: integer k with an even sum) and not on the other integer points.
  const std::vector<std::array<int, 3>> dual = {
      {1, 1, 0}, {2, 0, 0}, {1, -1, 2}, {3, 1, 0}, {5, 3, 2}};
  for (const auto& k : dual) {
    CHECK(std::fabs(to::fourier({2.0 * kPi * k[0], 2.0 * kPi * k[1], 2.0 * kPi * k[2]})) < 1e-15);
  }
  CHECK(std::fabs(to::fourier({2.0 * kPi, 0.0, 0.0})) > 0.1);
}

TEST_CASE("truncated octahedron: indicator", "[truncated_octahedron]") {
  CHECK(to::indicator({0.0, 0.0, 0.0}) == 1.0);
  CHECK(to::indicator({0.4, 0.1, -0.2}) == 1.0);
  CHECK(to::indicator({0.6, 0.0, 0.0}) == 0.0);
  CHECK(to::indicator({0.3, 0.3, 0.3}) == 0.0);
  CHECK(to::indicator({0.5, 0.0, 0.0}) == 0.5);  // square face centre
  CHECK(to::indicator({0.0, -0.5, 0.0}) == 0.5);
  CHECK(to::indicator({0.25, 0.25, 0.25}) == 0.5);  // hexagonal face centre
  CHECK(to::indicator({-0.25, 0.25, -0.25}) == 0.5);
  CHECK(to::indicator({0.5, 0.25, 0.0}) == 0.25);  // vertex
  CHECK(to::indicator({0.0, -0.25, -0.5}) == 0.25);
  CHECK(to::indicator({0.5, 0.125, 0.125}) == Approx(1.0 / 3.0));  // square–hexagon edge
  CHECK(to::indicator({0.375, 0.375, 0.0}) == Approx(1.0 / 3.0));  // hexagon–hexagon edge
}

TEST_CASE("truncated octahedron: overlap volume", "[truncated_octahedron]") {
  CHECK(to::overlap_volume({0.0, 0.0, 0.0}) == Approx(0.5).epsilon(1e-15));

  // The support: TO − TO = {|x|∞ ≤ 1, |x|₁ ≤ 3/2} (twice TO).
  CHECK(to::overlap_volume({1.0, 0.0, 0.0}) == 0.0);
  CHECK(to::overlap_volume({0.0, -1.0, 0.3}) == 0.0);
  CHECK(to::overlap_volume({0.75, 0.75, 0.0}) == 0.0);
  CHECK(to::overlap_volume({0.5, -0.5, 0.5}) == 0.0);
  CHECK(to::overlap_volume({1.2, 0.1, 0.1}) == 0.0);
  CHECK(to::overlap_volume({0.7, 0.6, 0.4}) == 0.0);
  CHECK(to::overlap_volume({0.9, 0.5, 0.05}) > 0.0);

  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (int n = 0; n < 5; ++n) {
    const Vec3 x = {0.8 * coord(rng), 0.6 * coord(rng), 0.4 * coord(rng)};
    const double v = to::overlap_volume(x);
    for (const Vec3& y : symmetric_images(x))
      CHECK(to::overlap_volume(y) == Approx(v).margin(1e-14));
  }

  // Random shifts within the support, plus degenerate ones where vertices of one copy lie on
  // faces of the other.
  std::vector<Vec3> shifts = {{0.5, 0.0, 0.0},  {0.25, 0.25, 0.25}, {0.5, 0.5, 0.0},
                              {0.5, 0.25, 0.0}, {0.75, 0.25, 0.25}, {0.5, 0.5, 0.5},
                              {1e-9, 0.0, 0.0}, {0.999, 0.25, 0.1}};
  while (shifts.size() < 36) {
    const Vec3 x = {coord(rng), coord(rng), coord(rng)};
    if (std::fabs(x[0]) + std::fabs(x[1]) + std::fabs(x[2]) < 1.5) shifts.push_back(x);
  }
  for (const Vec3& x : shifts) {
    INFO("x = (" << x[0] << ", " << x[1] << ", " << x[2] << ")");
    CHECK(std::fabs(to::overlap_volume(x) - overlap_by_slices(x)) < 1e-7);
  }
}

TEST_CASE("truncated octahedron: overlap volume integrates to vol(TO)²", "[truncated_octahedron]") {
  // A midpoint sum on a 60³ grid over the support [−1, 1]³. By Poisson summation its error is
  // Σ_{k≠0} |χ̂(2π·30k)|² (up to phases), and every 30k is a point of the FCC dual lattice where
  // χ̂ vanishes, so the sum is exact. It also makes as many calls as a table build (216 000).
  const int n = 60;
  const double h = 2.0 / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        sum +=
            to::overlap_volume({-1.0 + (i + 0.5) * h, -1.0 + (j + 0.5) * h, -1.0 + (k + 0.5) * h});
      }
    }
  }
  CHECK(sum * h * h * h == Approx(0.25).epsilon(1e-13));
}
