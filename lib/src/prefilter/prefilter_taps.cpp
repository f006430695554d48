// The discrete filters behind prefilter(): the quasi-interpolation taps, the lattice samples of
// a kernel (what interpolation divides by), their DTFT, and the margins a measurement needs.
//
// Quasi-interpolation, derivation. With coefficients c = q * f the reconstruction maps
// e^{iω·x} to Q(ω)·d·Σ_k φ̂(ω + k) e^{i(ω+k)·x}, k over the reciprocal lattice (Poisson
// summation; d = 2 for BCC, 1 for CC; Q the DTFT of the taps). Every filter here satisfies the
// Strang–Fix conditions of its order L (φ̂ has zeros of order L at k ≠ 0), so f̃ reproduces every
// polynomial of degree < L exactly iff Q(ω)·d·φ̂(ω) = 1 + O(|ω|^L). All functions involved are
// even and invariant under the 48 signed permutations, so up to degree 4 they are spanned by
//   P2 = Σ ω_i²,  P4 = Σ ω_i⁴,  P22 = Σ_{i<j} ω_i² ω_j²   (P2² = P4 + 2·P22).
// Write log(d·φ̂) = a·P2 + b·P4 + c·P22 + O(|ω|⁶); then
//   1/(d·φ̂) = 1 − a·P2 + (a²/2 − b)·P4 + (a² − c)·P22 + O(|ω|⁶).
// The coefficients, from log sinc t = −t²/6 − t⁴/180 + O(t⁶):
//   cc<n>:  d·φ̂ = Π_i sinc^{n+1}(ω_i/2):   a = −(n+1)/24, b = −(n+1)/2880, c = 0
//   box, each direction r times (linear r = 1, cubic r = 2), d·φ̂ = Π_k sinc^r(d_k·ω/2), with
//           Σ_k (d_k·ω)² = P2 and Σ_k (d_k·ω)⁴ = (P4 + 6·P22)/4:
//           a = −r/24, b = −r/11520, c = −r/1920
//   bcc<n>: d·φ̂ = (χ̂/Ω)^{n+1}, χ̂/Ω = 1 − m₂P2/2 + (m₄P4 + 6m₂₂P22)/24 + …, with the moments of
//           the uniform distribution on the truncated octahedron (exact, by integrating the
//           monomials over TO = cube minus its eight corners x + y + z > ¾):
//           m₂ = E[x²] = 19/384, m₄ = E[x⁴] = 89/15360, m₂₂ = E[x²y²] = 71/46080; so
//           a = −(n+1)m₂/2, b = (n+1)(m₄/24 − m₂²/8), c = (n+1)(m₂₂ − m₂²)/4.
// The taps are a centre plus shells S of lattice neighbours, all of one weight w_S; each shell
// contributes w_S·C_S(ω), C_S = Σ_{p∈S} (cos ω·p − 1), and the centre makes Q(0) = 1:
//   BCC S1 = (±½, ±½, ±½) (8):  C = −P2 + (P4 + 6·P22)/48
//   BCC S2 = ±e_i (6), CC S1 = ±e_i (6):  C = −P2 + P4/12
//   BCC S3 = ±e_i ± e_j (12):  C = −4·P2 + P4/3 + P22
// L ≤ 2 (bcc0, bcc1, box-linear, cc0, cc1): Q = 1. L = 3, 4 (bcc2, bcc3, box-cubic, cc2, cc3):
// only the P2 term matters (odd terms vanish), so one shell of nearest neighbours with w = a:
// the centre is 1 − 8a (BCC) or 1 − 6a (CC). L = 5, 6 (bcc4, bcc5): P2, P4 and P22 must all
// match; three BCC shells, weights from the 3×3 system in bcc_three_shells().
#include <algorithm>
#include <cmath>
#include <string>

#include "bccspline/error.hpp"
#include "bccspline/prefilter.hpp"
#include "prefilter/prefilter_detail.hpp"

namespace bccspline {
namespace {

// The moments of the uniform distribution on TO (see the derivation above).
constexpr double kTruncatedOctahedronM2 = 19.0 / 384.0;
constexpr double kTruncatedOctahedronM4 = 89.0 / 15360.0;
constexpr double kTruncatedOctahedronM22 = 71.0 / 46080.0;

struct LogSpectrum {
  double a, b, c;  // log(d·φ̂) = a·P2 + b·P4 + c·P22 + O(|ω|⁶)
};

LogSpectrum log_spectrum(const Filter& filter) {
  switch (filter.family()) {
    case Filter::Family::tensor_bspline: {
      double k = filter.order() + 1;
      return {-k / 24.0, -k / 2880.0, 0.0};
    }
    case Filter::Family::box_spline: {
      double r = filter.order();
      return {-r / 24.0, -r / 11520.0, -r / 1920.0};
    }
    case Filter::Family::bcc_spline: {
      double k = filter.order() + 1, m2 = kTruncatedOctahedronM2;
      return {-k * m2 / 2.0, k * (kTruncatedOctahedronM4 / 24.0 - m2 * m2 / 8.0),
              k * (kTruncatedOctahedronM22 - m2 * m2) / 4.0};
    }
  }
  throw InvalidArgument("internal: unknown filter family");
}

// The points of one shell (offsets in units of h).
std::vector<std::array<double, 3>> shell(int which, Lattice lattice) {
  std::vector<std::array<double, 3>> points;
  bool half_diagonals = lattice == Lattice::bcc && which == 1;
  bool axes = (lattice == Lattice::bcc && which == 2) || (lattice == Lattice::cc && which == 1);
  if (half_diagonals) {
    for (double x : {-0.5, 0.5})
      for (double y : {-0.5, 0.5})
        for (double z : {-0.5, 0.5}) points.push_back({x, y, z});
  } else if (axes) {
    for (int a = 0; a < 3; ++a)
      for (double s : {-1.0, 1.0}) {
        std::array<double, 3> p{0.0, 0.0, 0.0};
        p[a] = s;
        points.push_back(p);
      }
  } else {  // BCC S3: the 12 edge midpoints ±e_i ± e_j
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        for (double s : {-1.0, 1.0})
          for (double t : {-1.0, 1.0}) {
            std::array<double, 3> p{0.0, 0.0, 0.0};
            p[a] = s;
            p[b] = t;
            points.push_back(p);
          }
  }
  return points;
}

// Weights (w1, w2, w3) of the BCC shells S1, S2, S3 with Σ w_S C_S = −a·P2 + t4·P4 + t22·P22:
//   P2:  −w1 −  w2   − 4·w3 = −a
//   P4:   w1/48 + w2/12 + w3/3 = t4
//   P22:  w1/8         +   w3 = t22
std::array<double, 3> bcc_three_shells(double a, double t4, double t22) {
  double m[3][4] = {{-1.0, -1.0, -4.0, -a}, {1.0 / 48.0, 1.0 / 12.0, 1.0 / 3.0, t4}, {1.0 / 8.0, 0.0, 1.0, t22}};
  for (int col = 0; col < 3; ++col) {  // Gaussian elimination with partial pivoting
    int pivot = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    for (int c = 0; c < 4; ++c) std::swap(m[col][c], m[pivot][c]);
    for (int r = 0; r < 3; ++r) {
      if (r == col) continue;
      double f = m[r][col] / m[col][col];
      for (int c = 0; c < 4; ++c) m[r][c] -= f * m[col][c];
    }
  }
  return {m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]};
}

}  // namespace

Prefilter parse_prefilter(const std::string& name) {
  if (name == "none") return Prefilter::none;
  if (name == "interp") return Prefilter::interpolate;
  if (name == "quasi") return Prefilter::quasi;
  throw InvalidArgument("unknown prefilter '" + name + "' (expected none, interp or quasi)");
}

std::string to_string(Prefilter prefilter) {
  switch (prefilter) {
    case Prefilter::none: return "none";
    case Prefilter::interpolate: return "interp";
    case Prefilter::quasi: return "quasi";
  }
  return "?";
}

int approximation_order(const Filter& filter) {
  if (filter.family() == Filter::Family::box_spline) return 2 * filter.order();
  return filter.order() + 1;
}

std::vector<LatticeTap> quasi_taps(const Filter& filter) {
  int order = approximation_order(filter);
  if (order <= 2) return {{{0.0, 0.0, 0.0}, 1.0}};
  if (order > 6) throw InvalidArgument("internal: no quasi-interpolation taps for approximation order " + std::to_string(order));
  LogSpectrum s = log_spectrum(filter);
  std::vector<std::pair<int, double>> shells;  // (shell, weight)
  if (order <= 4) {
    shells.push_back({1, s.a});
  } else {
    if (filter.lattice() != Lattice::bcc) throw InvalidArgument("internal: order above 4 on the CC lattice");
    std::array<double, 3> w = bcc_three_shells(s.a, s.a * s.a / 2.0 - s.b, s.a * s.a - s.c);
    shells = {{1, w[0]}, {2, w[1]}, {3, w[2]}};
  }
  std::vector<LatticeTap> taps{{{0.0, 0.0, 0.0}, 1.0}};
  for (auto [which, weight] : shells)
    for (const auto& p : shell(which, filter.lattice())) {
      taps.push_back({p, weight});
      taps[0].weight -= weight;
    }
  return taps;
}

namespace detail {

std::vector<std::array<double, 3>> lattice_points_in_support(const Filter& filter) {
  std::vector<std::array<double, 3>> points;
  int reach = static_cast<int>(std::ceil(filter.half_width()));
  int sublattices = filter.lattice() == Lattice::bcc ? 2 : 1;
  for (int s = 0; s < sublattices; ++s)
    for (int k = -reach; k <= reach; ++k)
      for (int j = -reach; j <= reach; ++j)
        for (int i = -reach; i <= reach; ++i) {
          std::array<double, 3> p{i + 0.5 * s, j + 0.5 * s, k + 0.5 * s};
          if (filter.in_support(p)) points.push_back(p);
        }
  return points;
}

std::vector<LatticeTap> exact_lattice_samples(const Filter& filter) {
  std::vector<LatticeTap> taps;
  for (const auto& p : lattice_points_in_support(filter)) {
    // The indicators are 1 at the origin and never reach another lattice point.
    double v = filter.piecewise_constant() ? (p == std::array<double, 3>{0.0, 0.0, 0.0} ? 1.0 : 0.0)
                                           : filter.exact_value(p);
    if (v != 0.0) taps.push_back({p, v});
  }
  return taps;
}

}  // namespace detail

std::vector<LatticeTap> lattice_samples(const KernelTable& table) {
  if (table.filter.piecewise_constant()) return detail::exact_lattice_samples(table.filter);
  // Every lattice point is a table node (node spacing Δ = 1/(2q)), so φ(p) is read, not
  // interpolated: it is exactly what the reconstruction's trilinear lookup returns there.
  double inv = 1.0 / table.layout.spacing();
  std::vector<LatticeTap> taps;
  for (const auto& p : detail::lattice_points_in_support(table.filter)) {
    std::array<std::int64_t, 3> node{};
    for (int a = 0; a < 3; ++a) {
      double n = p[a] * inv;
      node[a] = std::llround(n);
      if (std::abs(n - static_cast<double>(node[a])) > 1e-6)
        throw InvalidArgument("internal: lattice point not on a node of the " + table.filter.name() + " table");
    }
    double v = table.values[table.layout.symmetric_index(node[0], node[1], node[2])];
    if (v != 0.0) taps.push_back({p, v});
  }
  return taps;
}

DtftRange lattice_dtft_range(const std::vector<LatticeTap>& samples, Lattice lattice, int steps) {
  if (steps < 1) throw InvalidArgument("lattice_dtft_range needs at least one step");
  const double pi = 3.14159265358979323846;
  // A is even in each ω_a, so A = Σ_p φ(p) Π_a cos(ω_a p_a); ω over [0, π]³ covers a period of
  // the sub-lattice-0 part A0, and the second BCC frequency class ω + 2π·e_x has A0 − A1.
  DtftRange range{INFINITY, -INFINITY};
  for (int kz = 0; kz <= steps; ++kz)
    for (int ky = 0; ky <= steps; ++ky)
      for (int kx = 0; kx <= steps; ++kx) {
        double w[3] = {pi * kx / steps, pi * ky / steps, pi * kz / steps};
        double a0 = 0.0, a1 = 0.0;
        for (const LatticeTap& t : samples) {
          double term = t.weight * std::cos(w[0] * t.offset[0]) * std::cos(w[1] * t.offset[1]) *
                        std::cos(w[2] * t.offset[2]);
          bool half = std::abs(t.offset[0] - std::round(t.offset[0])) > 0.25;
          (half ? a1 : a0) += term;
        }
        for (double v : lattice == Lattice::bcc ? std::vector<double>{a0 + a1, a0 - a1} : std::vector<double>{a0 + a1}) {
          range.min = std::min(range.min, v);
          range.max = std::max(range.max, v);
        }
      }
  return range;
}

namespace detail {

// Measured: the impulse response of interpolation (the coefficients of a single unit sample in
// a 64³(×2) volume, R = 256 tables) has |c| ≤ 1e-7·c(0) at every lattice point at least this many
// spacings away (L∞) from the impulse; it decays geometrically, by a factor of about 3.5 (cc3),
// 4 (bcc5) to 20 (bcc2) per spacing. tests/test_prefilter.cpp checks it. The interpolating
// filters need no prefilter (their lattice samples are a unit impulse).
int interpolation_decay_length(const Filter& filter) {
  if (filter.interpolating()) return 0;
  switch (filter.family()) {
    case Filter::Family::bcc_spline: {
      constexpr int length[] = {0, 0, 6, 8, 10, 13};  // bcc0 … bcc5
      return length[filter.order()];
    }
    case Filter::Family::box_spline: return 7;  // box-cubic
    case Filter::Family::tensor_bspline: return filter.order() == 2 ? 10 : 13;  // cc2, cc3
  }
  return 0;
}

}  // namespace detail

int prefilter_margin(const Filter& filter, Prefilter prefilter) {
  switch (prefilter) {
    case Prefilter::none: return 0;
    // The FIR reaches one spacing; one more keeps the mirrored samples out of every point
    // the measurement's support reaches.
    case Prefilter::quasi: return 2;
    // The decay length plus 2: the mirror extension differs from the signal over a whole face,
    // whose summed influence is a small multiple of a single impulse's. (An interpolating filter
    // tabulated by FFT, e.g. bcc1 with --table-method fft, has lattice samples close to an impulse:
    // the 2 covers it.)
    case Prefilter::interpolate: return detail::interpolation_decay_length(filter) + 2;
  }
  return 0;
}

}  // namespace bccspline
