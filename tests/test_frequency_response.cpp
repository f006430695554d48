// Smoothing and postaliasing of the filters' frequency responses (docs/frequency-response.md).
#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace bccspline;

namespace {

const double kPi = 3.14159265358979323846;

// The Poisson sum of a filter's own spectrum: φ(0) for a φ that vanishes on PZ³ ∖ {0}.
double value_at_origin(const Filter& f, double period) {
  return poisson_sum([&](const Frequency& w) { return f.spectrum(w); }, period, 512, 1e-8).value;
}

double sinc(double t) { return std::abs(t) < 1e-8 ? 1.0 : std::sin(t) / t; }

// (1/2π) ∫_{−π}^{π} sinc(w/2)^p dw by composite Simpson (2·10⁴ intervals: error far below 1e-12).
double band_mean(int p) {
  const int n = 20000;
  const double step = 2.0 * kPi / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = -kPi + i * step;
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * std::pow(sinc(0.5 * w), p);
  }
  return sum * step / 3.0 / (2.0 * kPi);
}

}  // namespace

TEST_CASE("pass band: volume, membership and the edge along [100], [110], [111]", "[spectrum]") {
  CHECK(passband_volume(Lattice::bcc) == Approx(16.0 * kPi * kPi * kPi));
  CHECK(passband_volume(Lattice::cc) == Approx(8.0 * kPi * kPi * kPi));
  CHECK(passband_edge(Lattice::bcc, {1, 0, 0}) == Approx(2.0 * kPi));
  CHECK(passband_edge(Lattice::cc, {0, 0, -3}) == Approx(kPi));
  for (Lattice l : {Lattice::bcc, Lattice::cc}) {
    CHECK(passband_edge(l, {1, 1, 0}) == Approx(std::sqrt(2.0) * kPi));
    CHECK(passband_edge(l, {1, -1, 1}) == Approx(std::sqrt(3.0) * kPi));
    // The edge lies on the boundary of V*.
    for (Frequency u : {Frequency{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0.3, -0.5, 0.8}}) {
      const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), e = passband_edge(l, u);
      CHECK(in_passband(l, {u[0] / n * e * (1 - 1e-9), u[1] / n * e * (1 - 1e-9), u[2] / n * e * (1 - 1e-9)}));
      CHECK_FALSE(in_passband(l, {u[0] / n * e * (1 + 1e-9), u[1] / n * e * (1 + 1e-9), u[2] / n * e * (1 + 1e-9)}));
    }
  }
  CHECK(in_passband(Lattice::bcc, {kPi, kPi, kPi}));  // a vertex of the rhombic dodecahedron
  CHECK_FALSE(in_passband(Lattice::bcc, {1.01 * kPi, 1.01 * kPi, 0}));
  CHECK_THROWS_AS(passband_edge(Lattice::bcc, {0, 0, 0}), Error);
  for (const Filter& f : Filter::all()) CHECK(normalised_response(f, {0, 0, 0}) == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("Parseval: T = ∫H²/|V*| is the value at 0 of the filter convolved with itself", "[spectrum]") {
  // cc1 * cc1 = cc3: the exact spatial B-spline product at 0, (2/3)³.
  const Filter cc1 = Filter::parse("cc1"), cc3 = Filter::parse("cc3");
  CHECK(total_energy(cc1).value == Approx(cc3.exact_value({0, 0, 0})).epsilon(1e-13));
  CHECK(std::abs(total_energy(cc1).value - value_at_origin(cc3, 4.0)) < 1e-6);

  // box-linear: d·∫φ² with φ = 1 − ‖y‖ on the unit ball of the rhombic dodecahedron's norm,
  // ∫(1 − ‖y‖)² = 3·vol·∫₀¹ r²(1 − r)² dr = vol/10 = 1/5, so T = 2/5; and (φ*φ)/Ω = box-cubic.
  const Filter box_linear = Filter::parse("box-linear"), box_cubic = Filter::parse("box-cubic");
  CHECK(total_energy(box_linear).value == Approx(0.4).epsilon(1e-14));
  CHECK(std::abs(total_energy(box_linear).value - value_at_origin(box_cubic, 4.0)) < 1e-6);

  // bcc1 * bcc1 = Ω·bcc3, so T(bcc1) = bcc3(0): from bcc3's own spectrum on another Poisson
  // lattice than the library's (period 3 against 2), and from the host FFT table of bcc3.
  const Filter bcc1 = Filter::parse("bcc1"), bcc3 = Filter::parse("bcc3");
  const TotalEnergy t1 = total_energy(bcc1);
  CHECK_FALSE(t1.closed_form);
  CHECK(t1.error < 1e-9);
  CHECK(std::abs(t1.value - value_at_origin(bcc3, 3.0)) < 1e-9);
  reference::Table table = reference::tabulate(bcc3, {128, TableMethod::fft});
  CHECK(std::abs(t1.value - table.lookup({0, 0, 0})) < 1e-6);

  // bcc2 * bcc2 = Ω·bcc5.
  CHECK(std::abs(total_energy(Filter::parse("bcc2")).value - value_at_origin(Filter::parse("bcc5"), 4.0)) < 1e-9);

  // Every closed form against the Poisson sum of φ̂² (period: twice the support's half-width).
  for (const Filter& f : Filter::all()) {
    if (f.piecewise_constant()) continue;  // T = 1 for the indicators; their sums converge too slowly
    INFO(f.name());
    const double d = f.density();
    PoissonSum s = poisson_sum([&](const Frequency& w) { return d * f.spectrum(w) * f.spectrum(w); },
                               2.0 * f.half_width() + 1.0, 512, 1e-7);
    CHECK(std::abs((f == bcc1 ? t1 : total_energy(f)).value - s.value) < 1e-6);
  }
}

TEST_CASE("cc1 and cc3: S and P against separable 1D integrals", "[spectrum]") {
  // H = Π_i s(ω_i)^(n+1), s(w) = sinc(w/2): with a = mean of s^(n+1) and b = mean of s^(2n+2)
  // over [−π, π], and c = ∫_ℝ s^(2n+2)/2π = β_{2n+1}(0) (2/3 for cubic, 151/315 for degree 7),
  //   S = 1 − 2a³ + b³,  P = c³ − b³.
  for (int n : {1, 3}) {
    INFO("cc" << n);
    const double a = band_mean(n + 1), b = band_mean(2 * n + 2), c = n == 1 ? 2.0 / 3.0 : 151.0 / 315.0;
    const FrequencyResponse r = frequency_response(Filter::parse("cc" + std::to_string(n)));
    CHECK(r.smoothing == Approx(1.0 - 2.0 * a * a * a + b * b * b).epsilon(1e-12));
    CHECK(r.postaliasing == Approx(c * c * c - b * b * b).epsilon(1e-10));
    CHECK(r.energy == Approx(b * b * b).epsilon(1e-12));
    CHECK(r.error < 1e-12);
  }
}

TEST_CASE("symmetry: every octant of the pass band gives the same S and P", "[spectrum]") {
  for (const char* name : {"bcc1", "bcc3", "box-linear", "box-cubic", "cc1"}) {
    INFO(name);
    const Filter f = Filter::parse(name);
    const PassbandIntegrals first = integrate_passband(f, {1, 1, 1}, {2, 12});
    for (int octant = 1; octant < 8; ++octant) {
      const std::array<int, 3> signs{octant & 1 ? -1 : 1, octant & 2 ? -1 : 1, octant & 4 ? -1 : 1};
      const PassbandIntegrals other = integrate_passband(f, signs, {2, 12});
      CHECK(other.smoothing == Approx(first.smoothing).epsilon(1e-13));
      CHECK(other.energy == Approx(first.energy).epsilon(1e-13));
    }
  }
  CHECK_THROWS_AS(integrate_passband(Filter::parse("bcc1"), {1, 0, 1}), Error);
}

TEST_CASE("the pass band rule has converged: a finer tiling and order agree", "[spectrum]") {
  for (const char* name : {"bcc1", "bcc5", "box-linear", "box-cubic", "cc3"}) {
    INFO(name);
    const Filter f = Filter::parse(name);
    const FrequencyResponse r = frequency_response(f);
    const PassbandIntegrals fine = integrate_passband(f, {1, 1, 1}, {3, 20});
    CHECK(std::abs(r.smoothing - fine.smoothing) < 1e-13);
    CHECK(std::abs(r.energy - fine.energy) < 1e-13);
    CHECK(r.error < 1e-9);
    // The relative accuracy asked for: 1e-4 of P, which is the smaller of the two.
    CHECK(r.error < 1e-4 * r.postaliasing);
  }
}

TEST_CASE("the table: every filter, the known orderings, JSON and markdown", "[spectrum]") {
  std::vector<SpectrumTableRow> rows = spectrum_table();
  REQUIRE(rows.size() == Filter::all().size());
  auto find = [&](const std::string& name) {
    for (const SpectrumTableRow& r : rows)
      if (r.response.filter == name) return r.response;
    FAIL("no row for " << name);
    return FrequencyResponse{};
  };
  for (const SpectrumTableRow& r : rows) {
    INFO(r.response.filter);
    CHECK(r.response.smoothing > 0.0);
    CHECK(r.response.smoothing < 1.0);
    CHECK(r.response.postaliasing > 0.0);
    CHECK(r.response.energy + r.response.postaliasing == Approx(r.response.total));
    CHECK_FALSE(r.ml_rms.has_value());
  }
  // bcc3 smooths more than box-cubic; bcc1 smooths more but postaliases less than box-linear.
  CHECK(find("bcc3").smoothing > find("box-cubic").smoothing);
  CHECK(find("bcc1").smoothing > find("box-linear").smoothing);
  CHECK(find("bcc1").postaliasing < find("box-linear").postaliasing);
  // Higher orders smooth more and postalias less.
  for (int n = 1; n <= 5; ++n) {
    CHECK(find("bcc" + std::to_string(n)).smoothing > find("bcc" + std::to_string(n - 1)).smoothing);
    CHECK(find("bcc" + std::to_string(n)).postaliasing < find("bcc" + std::to_string(n - 1)).postaliasing);
  }
  const std::string json = to_json(find("bcc1"));
  CHECK(json.rfind("{\"filter\":\"bcc1\",\"lattice\":\"bcc\",\"smoothing\":0.29", 0) == 0);
  CHECK(to_markdown(rows).find("| box-cubic | bcc | 5.0042e-01 | 4.0226e-03 |") != std::string::npos);
}
