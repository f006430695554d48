#include "bccspline/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bccspline/error.hpp"
#include "bccspline/table.hpp"
#include "core/constants.hpp"
#include "core/parallel_for.hpp"

namespace bccspline {
namespace {

using detail::kPi;

// Gauss–Legendre nodes and weights on [0, 1] (Newton on P_n from the Chebyshev guesses).
struct GaussRule {
  std::vector<double> x, w;
};
GaussRule gauss_legendre(int n) {
  GaussRule r{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = z;  // P_0, P_1; then P_k by the three-term recurrence
      for (int k = 2; k <= n; ++k) {
        double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    double weight = 2.0 / ((1.0 - z * z) * dp * dp);
    r.x[i] = 0.5 * (1.0 - z);
    r.x[n - 1 - i] = 0.5 * (1.0 + z);
    r.w[i] = r.w[n - 1 - i] = 0.5 * weight;
  }
  return r;
}

// The centred 1D B-spline of degree m (support [−(m+1)/2, (m+1)/2]) by the truncated-power
// formula, for m ≥ 1.
double bspline(int m, double t) {
  t = std::abs(t);
  const double half = 0.5 * (m + 1);
  if (t >= half) return 0.0;
  double sum = 0.0, binom = 1.0, factorial = 1.0;
  for (int i = 2; i <= m; ++i) factorial *= i;
  for (int j = 0; j <= m + 1; ++j) {
    double s = t + half - static_cast<double>(j);
    if (s > 0) sum += ((j % 2) ? -1.0 : 1.0) * binom * std::pow(s, m);
    binom = binom * (m + 1 - j) / (j + 1);
  }
  return sum / factorial;
}

// ∫ β_m(t)⁴ dt for odd m (knots at the integers): Gauss–Legendre, exact for the degree-4m
// polynomial on each knot interval.
double bspline_fourth_power_integral(int m) {
  const GaussRule g = gauss_legendre(2 * m + 2);
  const int half = (m + 1) / 2;
  double sum = 0.0;
  for (int a = -half; a < half; ++a)
    for (std::size_t q = 0; q < g.x.size(); ++q) sum += g.w[q] * std::pow(bspline(m, a + g.x[q]), 4);
  return sum;
}

// One box of the unit cube's pieces³ split, mapped onto part of the octant: `piece` 0 is the
// cube [0, π]³, pieces 1–3 the BCC pyramids whose axis a = piece − 1 exceeds π.
Frequency map_point(int piece, double t, double u, double v, double& jacobian) {
  if (piece == 0) {
    jacobian = kPi * kPi * kPi;
    return {kPi * t, kPi * u, kPi * v};
  }
  const int a = piece - 1, b = (a + 1) % 3, c = (a + 2) % 3;
  const double side = kPi * (1.0 - t);
  jacobian = kPi * side * side;
  Frequency w{};
  w[a] = kPi * (1.0 + t);
  w[b] = side * u;
  w[c] = side * v;
  return w;
}

nlohmann::ordered_json json_of(const FrequencyResponse& r) {
  nlohmann::ordered_json j;
  j["filter"] = r.filter;
  j["lattice"] = to_string(r.lattice);
  j["smoothing"] = r.smoothing;
  j["postaliasing"] = r.postaliasing;
  j["energy"] = r.energy;
  j["total"] = r.total;
  j["error"] = r.error;
  return j;
}


}  // namespace

double normalised_response(const Filter& filter, const Frequency& omega) {
  return filter.density() * filter.spectrum(omega);
}

double passband_volume(Lattice lattice) {
  const double cube = 8.0 * kPi * kPi * kPi;
  return lattice == Lattice::bcc ? 2.0 * cube : cube;
}

bool in_passband(Lattice lattice, const Frequency& w) {
  const double a = std::abs(w[0]), b = std::abs(w[1]), c = std::abs(w[2]);
  if (lattice == Lattice::cc) return std::max({a, b, c}) <= kPi;
  return a + b + c - std::min({a, b, c}) <= 2.0 * kPi;
}

double passband_edge(Lattice lattice, const Frequency& direction) {
  const double norm = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
  if (!(norm > 0.0) || !std::isfinite(norm)) throw Error("the pass band's edge needs a non-zero, finite direction");
  const double a = std::abs(direction[0]) / norm, b = std::abs(direction[1]) / norm, c = std::abs(direction[2]) / norm;
  if (lattice == Lattice::cc) return kPi / std::max({a, b, c});
  return 2.0 * kPi / (a + b + c - std::min({a, b, c}));
}

PassbandIntegrals integrate_passband(const Filter& filter, const std::array<int, 3>& signs, const PassbandRule& rule) {
  if (rule.pieces < 1 || rule.pieces > 64 || rule.order < 1 || rule.order > 64)
    throw Error("pass band rule: pieces and order must lie between 1 and 64");
  for (int s : signs)
    if (s != 1 && s != -1) throw Error("pass band octant: every sign must be +1 or -1");
  const GaussRule g = gauss_legendre(rule.order);
  const int n = rule.pieces, pieces = filter.lattice() == Lattice::bcc ? 4 : 1;
  const int boxes = pieces * n * n * n;
  const double size = 1.0 / n;
  std::vector<PassbandIntegrals> parts(static_cast<std::size_t>(boxes));
  detail::parallel_for(boxes, [&](int box) {
    const int piece = box / (n * n * n), rest = box % (n * n * n);
    const int bt = rest / (n * n), bu = (rest / n) % n, bv = rest % n;
    double smoothing = 0.0, energy = 0.0;
    for (int i = 0; i < rule.order; ++i)
      for (int j = 0; j < rule.order; ++j)
        for (int k = 0; k < rule.order; ++k) {
          double jacobian = 0.0;
          Frequency w = map_point(piece, (bt + g.x[i]) * size, (bu + g.x[j]) * size, (bv + g.x[k]) * size, jacobian);
          for (int d = 0; d < 3; ++d) w[d] *= signs[d];
          const double h = normalised_response(filter, w);
          const double weight = g.w[i] * g.w[j] * g.w[k] * jacobian;
          smoothing += weight * (1.0 - h) * (1.0 - h);
          energy += weight * h * h;
        }
    parts[static_cast<std::size_t>(box)] = {smoothing, energy};
  });
  // In a fixed order, so the result does not depend on the threads.
  PassbandIntegrals sum;
  const double scale = size * size * size * 8.0 / passband_volume(filter.lattice());
  for (const PassbandIntegrals& p : parts) {
    sum.smoothing += p.smoothing * scale;
    sum.energy += p.energy * scale;
  }
  return sum;
}

PoissonSum poisson_sum(const std::function<double(const Frequency&)>& spectrum, double period, int max_shells,
                       double tolerance) {
  if (!(period > 0.0) || !std::isfinite(period)) throw Error("Poisson sum: the period must be positive");
  constexpr int kMinimumShells = 64;
  if (max_shells < kMinimumShells) throw Error("Poisson sum: at least 64 shells");
  const double delta = 2.0 * kPi / period;
  // Σ over the shell max_i |ξ_i| = k·δ, from the wedge 0 ≤ i ≤ j ≤ k with its multiplicity
  // (distinct permutations × sign choices of the non-zero coordinates).
  auto shell = [&](int k) {
    double sum = 0.0;
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i <= j; ++i) {
        const int permutations = (i == j && j == k) ? 1 : (i == j || j == k) ? 3 : 6;
        const double multiplicity = permutations * (i ? 2 : 1) * (j ? 2 : 1) * (k ? 2 : 1);
        sum += multiplicity * spectrum({i * delta, j * delta, k * delta});
      }
    return sum;
  };
  PoissonSum result;
  double sum = shell(0), previous_block = 0.0, previous_ratio = 0.0, tail = 0.0, error_bound = -1.0;
  int last = 0;
  while (last < max_shells) {
    const int first = last + 1, end = std::min(max_shells, std::max(1, 2 * last));  // shells first … end
    std::vector<double> values(static_cast<std::size_t>(end - first + 1));
    detail::parallel_for(end - first + 1, [&](int i) { values[static_cast<std::size_t>(i)] = shell(first + i); });
    double current = 0.0;
    for (double v : values) current += v;
    sum += current;
    last = end;
    // Dyadic blocks of a power-law tail k^−p shrink by a fixed ratio r = 2^(p−3): the rest is
    // current/(r − 1). Trusted only from 64 shells on and once two successive ratios agree to
    // 10 %: before that (8–16 shells) the extrapolation was seen to be 30–80 times off.
    const double ratio = current != 0.0 ? std::abs(previous_block / current) : 0.0;
    const bool settled = ratio > 1.5 && previous_ratio > 0.0 && std::abs(ratio / previous_ratio - 1.0) < 0.1;
    tail = settled ? current / (ratio - 1.0) : std::abs(current) * last;  // else a large stand-in
    if (last >= kMinimumShells) {
      if (settled && std::abs(tail) <= tolerance * std::abs(sum + tail)) break;
      // A block too small to matter (near rounding, where the ratios no longer settle, or a
      // band-limited ĝ): what is left is at most a few such blocks.
      if (ratio > 1.5 && std::abs(current) <= 1e-3 * tolerance * std::abs(sum)) {
        tail = 0.0;
        error_bound = 2.0 * std::abs(current);
        break;
      }
    }
    previous_block = current;
    previous_ratio = ratio;
  }
  const double scale = 1.0 / (period * period * period);
  result.value = (sum + tail) * scale;
  result.tail = (error_bound >= 0.0 ? error_bound : std::abs(tail)) * scale;
  result.shells = last;
  return result;
}

TotalEnergy total_energy(const Filter& filter) {
  TotalEnergy t;
  switch (filter.family()) {
    case Filter::Family::tensor_bspline:
      t.value = std::pow(bspline(2 * filter.order() + 1, 0.0), 3);
      t.closed_form = true;
      return t;
    case Filter::Family::box_spline:
      t.value = bspline_fourth_power_integral(2 * filter.order() - 1);
      t.closed_form = true;
      return t;
    case Filter::Family::bcc_spline:
      break;
  }
  if (filter.order() == 0) {
    t.value = 1.0;
    t.closed_form = true;
    return t;
  }
  // d·(φ*φ)(0) with φ̂² = (H/d)²: the Poisson sum of H²/d.
  const double d = filter.density();
  PoissonSum s = poisson_sum([&](const Frequency& w) {
    const double h = normalised_response(filter, w);
    return h * h / d;
  }, filter.order() + 1.0, 512, 1e-9);
  t.value = s.value;
  t.error = s.tail;
  return t;
}

FrequencyResponse frequency_response(const Filter& filter, const PassbandRule& rule) {
  if (rule.order < 5) throw Error("frequency_response: the rule's order must be at least 5");
  const PassbandIntegrals main = integrate_passband(filter, {1, 1, 1}, rule);
  const PassbandIntegrals check = integrate_passband(filter, {1, 1, 1}, {rule.pieces, rule.order - 4});
  const TotalEnergy total = total_energy(filter);
  FrequencyResponse r;
  r.filter = filter.name();
  r.lattice = filter.lattice();
  r.smoothing = main.smoothing;
  r.energy = main.energy;
  r.total = total.value;
  r.postaliasing = total.value - main.energy;
  r.error = std::max(std::abs(main.smoothing - check.smoothing), std::abs(main.energy - check.energy)) + total.error;
  return r;
}

std::string to_json(const FrequencyResponse& response) { return json_of(response).dump(); }

}  // namespace bccspline
