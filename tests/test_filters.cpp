#include <catch2/catch.hpp>
#include <cmath>

#include "support.hpp"

using namespace bccspline;

TEST_CASE("filter names parse, round-trip, and bad ones are refused", "[filter]") {
  for (const Filter& f : Filter::all()) CHECK(Filter::parse(f.name()) == f);
  CHECK(Filter::all().size() == 12);
  for (const char* bad : {"bcc6", "cc4", "bcc", "cc", "box-quadratic", "", "BCC1", "bcc1x", "bcc-1", "bcc100"}) {
    INFO(bad);
    CHECK_THROWS_AS(Filter::parse(bad), Error);
  }
  CHECK_THROWS_MATCHES(Filter::parse("bcc6"), InvalidArgument, testing::Says(Catch::Contains("out of range")));
  CHECK_THROWS_MATCHES(Filter::parse("gauss"), InvalidArgument, testing::Says(Catch::Contains("unknown filter 'gauss'")));
}

TEST_CASE("support sizes and neighbour counts follow from the support volumes", "[filter]") {
  CHECK(Filter::parse("bcc1").neighbours() == 8);
  CHECK(Filter::parse("bcc3").neighbours() == 64);
  CHECK(Filter::parse("box-linear").neighbours() == 4);
  CHECK(Filter::parse("box-cubic").neighbours() == 32);
  CHECK(Filter::parse("cc3").neighbours() == 64);
  CHECK(Filter::parse("bcc5").half_width() == 3.0);
  CHECK(Filter::parse("box-cubic").half_width() == 2.0);
  CHECK(Filter::parse("cc3").lattice() == Lattice::cc);
}

TEST_CASE("spectra: the integral at ω = 0, zeros on the reciprocal lattice, 48 symmetries", "[filter][spectrum]") {
  const double tau = 2.0 * M_PI;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (const Filter& f : Filter::all()) {
    INFO(f.name());
    CHECK(f.spectrum({0, 0, 0}) == Approx(f.integral()).epsilon(1e-15));
    // Strang–Fix: φ̂ vanishes at the non-zero points of the reciprocal lattice (FCC for BCC).
    if (f.lattice() == Lattice::bcc) {
      for (std::array<double, 3> k : {std::array<double, 3>{1, 1, 0}, {2, 0, 0}, {1, 0, -1}, {2, 2, 2}, {3, 1, 0}})
        CHECK(std::abs(f.spectrum({tau * k[0], tau * k[1], tau * k[2]})) < 1e-12);
    } else {
      for (std::array<double, 3> k : {std::array<double, 3>{1, 0, 0}, {1, 1, 0}, {0, 2, 1}})
        CHECK(std::abs(f.spectrum({tau * k[0], tau * k[1], tau * k[2]})) < 1e-12);
    }
    for (int trial = 0; trial < 20; ++trial) {
      std::array<double, 3> w{u(rng), u(rng), u(rng)};
      double v = f.spectrum(w);
      int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
      for (auto& p : perms)
        for (int signs = 0; signs < 8; ++signs) {
          std::array<double, 3> m;
          for (int d = 0; d < 3; ++d) m[d] = ((signs >> d) & 1 ? -1 : 1) * w[p[d]];
          CHECK(f.spectrum(m) == Approx(v).margin(1e-14));
        }
    }
  }
}

TEST_CASE("the closed-form linear box spline has the box spline's spectrum", "[filter][box]") {
  // Independent check of the closed form 1 − max(|y_i| + |y_j|): its Fourier integral by a
  // midpoint rule equals ½ Π sinc(d_k·ω/2).
  Filter f = Filter::parse("box-linear");
  const int n = 320;
  const double h = 2.0 / n;
  for (std::array<double, 3> w : {std::array<double, 3>{0, 0, 0}, {1, 2, 3}, {4, 4, 0}, {6, -2, 5}}) {
    double sum = 0.0;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          double x = -1 + (i + 0.5) * h, y = -1 + (j + 0.5) * h, z = -1 + (k + 0.5) * h;
          double a = std::abs(x), b = std::abs(y), c = std::abs(z);
          double value = std::max(0.0, 1.0 - (a + b + c - std::min({a, b, c})));
          sum += value * std::cos(w[0] * x + w[1] * y + w[2] * z);
        }
    INFO(w[0] << "," << w[1] << "," << w[2]);
    CHECK(sum * h * h * h == Approx(f.spectrum(w)).margin(1e-5));
  }
}

TEST_CASE("exact spatial forms: interpolation and the overlap-volume definition of bcc1", "[filter][exact]") {
  Filter bcc1 = Filter::parse("bcc1"), box = Filter::parse("box-linear"), bcc0 = Filter::parse("bcc0");
  CHECK(bcc1.exact_value({0, 0, 0}) == Approx(1.0).epsilon(1e-14));
  CHECK(box.exact_value({0, 0, 0}) == 1.0);
  for (std::array<double, 3> p : {std::array<double, 3>{0.5, 0.5, 0.5}, {1, 0, 0}, {0.5, -0.5, 0.5}, {1, 1, 0}, {0, 1, 0}}) {
    CHECK(std::abs(bcc1.exact_value(p)) < 1e-14);
    CHECK(std::abs(box.exact_value(p)) < 1e-14);
  }
  CHECK(bcc1.exact_value({0.3, 0.1, 0.2}) ==
        Approx(truncated_octahedron::overlap_volume({0.3, 0.1, 0.2}) / 0.5).epsilon(1e-14));
  CHECK(bcc0.exact_value({0.5, 0, 0}) == 0.5);
  CHECK_THROWS_AS(Filter::parse("bcc3").exact_value({0, 0, 0}), Error);
}
