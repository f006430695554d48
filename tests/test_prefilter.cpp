#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "prefilter/prefilter_detail.hpp"
#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

const char* const kApproximating[] = {"bcc2", "bcc3", "bcc4", "bcc5", "box-cubic", "cc2", "cc3"};

// A volume of 14 samples per axis (BCC 14³×2: the mirror period 27 is a clFFT length; CC 14³:
// 26), spacing h, filled by f.
Volume volume_of(Lattice lattice, double h, const std::function<double(double, double, double)>& f) {
  return Volume::sample(lattice, {14, 14, 14}, h, {-0.3, 0.2, -0.1}, f);
}

// The samples at least `inset` spacings from every face: (sub-lattice, i, j, k).
std::vector<std::array<int, 4>> interior_samples(const Volume& v, int inset) {
  std::vector<std::array<int, 4>> out;
  for (int s = 0; s < v.sublattices(); ++s)
    for (int k = inset; k < v.dims[2] - inset; ++k)
      for (int j = inset; j < v.dims[1] - inset; ++j)
        for (int i = inset; i < v.dims[0] - inset; ++i) out.push_back({s, i, j, k});
  return out;
}

double dtft(const std::vector<LatticeTap>& taps, const std::array<double, 3>& w) {
  double sum = 0.0;
  for (const LatticeTap& t : taps) sum += t.weight * std::cos(w[0] * t.offset[0] + w[1] * t.offset[1] + w[2] * t.offset[2]);
  return sum;
}

}  // namespace

TEST_CASE("prefilter names parse, and unknown ones are refused", "[prefilter]") {
  CHECK(parse_prefilter("none") == Prefilter::none);
  CHECK(parse_prefilter("interp") == Prefilter::interpolate);
  CHECK(parse_prefilter("quasi") == Prefilter::quasi);
  for (Prefilter p : {Prefilter::none, Prefilter::interpolate, Prefilter::quasi}) CHECK(parse_prefilter(to_string(p)) == p);
  CHECK_THROWS_MATCHES(parse_prefilter("cubic"), InvalidArgument, testing::Says(Catch::Contains("unknown prefilter 'cubic'")));
}

TEST_CASE("quasi-interpolation taps invert the spectrum to the filter's order", "[prefilter]") {
  // Q(ω)·d·φ̂(ω) − 1 = O(|ω|^L), checked against the exact spectrum (not the moments the taps
  // were derived from): halving ε must shrink the residual by at least about 2^L. The plain
  // reconstruction (Q = 1) only reaches O(|ω|²) and fails this for L ≥ 3.
  const std::array<double, 3> directions[] = {{1, 0, 0}, {0.6, 0.8, 0}, {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)},
                                              {0.267261, 0.534522, 0.801784}};
  for (const Filter& f : Filter::all()) {
    INFO(f.name());
    std::vector<LatticeTap> taps = quasi_taps(f);
    double total = 0.0;
    for (const LatticeTap& t : taps) total += t.weight;
    CHECK(total == Approx(1.0).margin(1e-12));
    int order = approximation_order(f);
    if (order <= 2) {
      CHECK(taps.size() == 1);
      continue;
    }
    for (const auto& d : directions) {
      auto residual = [&](double eps, bool plain) {
        std::array<double, 3> w{eps * d[0], eps * d[1], eps * d[2]};
        return std::abs((plain ? 1.0 : dtft(taps, w)) * f.density() * f.spectrum(w) - 1.0);
      };
      double coarse = residual(0.2, false), fine = residual(0.1, false);
      CHECK(coarse / fine >= 0.7 * std::pow(2.0, order));
      CHECK(residual(0.2, true) / residual(0.1, true) < 4.5);
    }
  }
  // cc3: the classical (−1, 8, −1)/6 of the cubic B-spline, in 3D a 7-point stencil.
  std::vector<LatticeTap> cc3 = quasi_taps(Filter::parse("cc3"));
  REQUIRE(cc3.size() == 7);
  CHECK(cc3[0].weight == Approx(2.0));
  for (std::size_t n = 1; n < cc3.size(); ++n) CHECK(cc3[n].weight == Approx(-1.0 / 6.0));
}

TEST_CASE("the lattice DTFT of every filter is free of zeros", "[prefilter]") {
  for (const Filter& f : Filter::all()) {
    INFO(f.name());
    KernelTable table = tabulate(context(), f, {64});
    std::vector<LatticeTap> samples = lattice_samples(table);
    DtftRange range = lattice_dtft_range(samples, f.lattice());
    CHECK(range.min > kMinimumLatticeDtft);
    CHECK(dtft(samples, {0, 0, 0}) == Approx(1.0).margin(1e-4));  // partition of unity at a lattice point
    CHECK(range.max <= 1.0 + 1e-4);
  }
  // Synthetic samples with zeros are caught on both lattices; the BCC one vanishes only in the
  // second frequency class ω + 2π·e_x (at ω = 0 there: ½ − ½).
  std::vector<LatticeTap> cc{{{0, 0, 0}, 0.5}, {{1, 0, 0}, 0.25}, {{-1, 0, 0}, 0.25}};
  CHECK(lattice_dtft_range(cc, Lattice::cc).min == Approx(0.0).margin(1e-12));
  std::vector<LatticeTap> bcc{{{0, 0, 0}, 0.5}};
  for (double x : {-0.5, 0.5})
    for (double y : {-0.5, 0.5})
      for (double z : {-0.5, 0.5}) bcc.push_back({{x, y, z}, 1.0 / 16.0});
  CHECK(lattice_dtft_range(bcc, Lattice::bcc).min == Approx(0.0).margin(1e-12));
}

TEST_CASE("interpolation is refused where the lattice DTFT has a zero", "[prefilter]") {
  // A cc3 table whose value at the six axis neighbours is made ½ (instead of 2/27): A gains
  // 0.85·(cos ω_x + cos ω_y + cos ω_z) and becomes negative at ω = (π, π, π).
  KernelTable table = tabulate(context(), Filter::parse("cc3"), {64});
  int node = static_cast<int>(std::lround(1.0 / table.layout.spacing()));
  table.values[table.layout.symmetric_index(node, 0, 0)] = 0.5f;
  Volume v = volume_of(Lattice::cc, 0.1, [](double x, double, double) { return x; });
  CHECK_THROWS_MATCHES(prefilter(context(), v, table, Prefilter::interpolate), InvalidArgument, testing::Says(Catch::Contains("interpolation with cc3 is refused") && Catch::Contains("zero")));
  CHECK_THROWS_MATCHES(prefilter(context(), v, Filter::parse("bcc3"), Prefilter::quasi), InvalidArgument, testing::Says(Catch::Contains("reconstructs bcc data")));
}

TEST_CASE("interpolation reproduces the samples at the lattice points", "[prefilter]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const char* name : {"bcc1", "bcc2", "bcc3", "bcc5", "box-cubic", "cc1", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    KernelTable table = tabulate(context(), f, {64});
    Volume samples = volume_of(f.lattice(), 0.1, [&](double, double, double) { return u(rng); });
    Volume c = prefilter(context(), samples, table, Prefilter::interpolate);
    CHECK(c.dims == samples.dims);
    CHECK(c.origin == samples.origin);
    // The lattice points whose support stays inside the volume (clamping differs from the
    // mirror extension beyond the faces).
    int inset = static_cast<int>(std::ceil(f.half_width())) + 1;
    std::vector<std::array<int, 4>> at = interior_samples(samples, inset);
    std::vector<Point> points;
    for (const auto& s : at) {
      auto p = samples.position(s[0], s[1], s[2], s[3]);
      points.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
    }
    std::vector<float> interpolated = Reconstructor(context(), table, c).values(points);
    std::vector<float> plain = Reconstructor(context(), table, samples).values(points);
    double worst = 0.0, worst_plain = 0.0;
    for (std::size_t n = 0; n < at.size(); ++n) {
      double f_q = samples.samples[samples.index(at[n][0], at[n][1], at[n][2], at[n][3])];
      worst = std::max(worst, std::abs(double(interpolated[n]) - f_q));
      worst_plain = std::max(worst_plain, std::abs(double(plain[n]) - f_q));
    }
    CHECK(worst <= 1e-5);
    if (!f.interpolating()) CHECK(worst_plain > 1e-2);  // the check can fail
  }
}

TEST_CASE("interpolation coefficients of an impulse match the closed form for cc2 and cc3", "[prefilter]") {
  // In 1D the inverse of the B-spline samples (1, 6, 1)/8 and (1, 4, 1)/6 is √2 and √3 at the
  // centre; the tensor product makes it 2√2 and 3√3 in 3D.
  for (auto [name, expected] : {std::pair<const char*, double>{"cc2", 2 * std::sqrt(2.0)}, {"cc3", 3 * std::sqrt(3.0)}}) {
    INFO(name);
    Volume impulse = Volume::sample(Lattice::cc, {32, 32, 32}, 1.0, {0, 0, 0}, [](double x, double y, double z) {
      return x == 16 && y == 16 && z == 16 ? 1.0 : 0.0;
    });
    Volume c = prefilter(context(), impulse, Filter::parse(name), Prefilter::interpolate);
    CHECK(c.samples[c.index(0, 16, 16, 16)] == Approx(expected).epsilon(1e-5));
    // 1D pole 2√2 − 3 (cc2) or √3 − 2 (cc3): the neighbour along x is the centre times it.
    double pole = std::string(name) == "cc2" ? 2 * std::sqrt(2.0) - 3 : std::sqrt(3.0) - 2;
    CHECK(c.samples[c.index(0, 17, 16, 16)] == Approx(expected * pole).epsilon(1e-5));
  }
}

TEST_CASE("the mirror extension keeps the faces' effect within the documented margin", "[prefilter]") {
  // For a linear signal the coefficients on an infinite lattice are the samples divided by
  // A(0) = Σ_p φ(p) (φ is even, so Σ_p φ(p)·p = 0): the samples themselves up to the table's
  // partition-of-unity error. The mirror extension bends the signal at
  // the faces; prefilter_margin() spacings inside, the coefficients must be the samples again
  // to 1e-7, which is what lets measure_error widen its margin by that much. Interpolation is
  // checked in precise mode: the single-precision solve has a noise floor of its own (about
  // 3e-6 of the data for bcc3, 1e-5 for bcc5: rounding amplified by 1/min A), which would hide
  // the boundary's effect.
  for (const char* name : {"bcc3", "bcc5", "box-cubic", "cc3"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    for (Prefilter p : {Prefilter::interpolate, Prefilter::quasi}) {
      INFO(to_string(p));
      auto linear = [](double x, double y, double z) { return 0.2 + 0.5 * x - 0.3 * y + 0.4 * z; };
      Volume samples = Volume::sample(f.lattice(), {34, 34, 34}, 1.0 / 34, {0, 0, 0}, linear);
      // In double: the float rounding of the samples is not linear, and interpolation amplifies it
      // (to about 1e-7).
      PreciseVolume exact = PreciseVolume::from(samples);
      for (int s = 0; s < samples.sublattices(); ++s)
        for (int k = 0; k < 34; ++k)
          for (int j = 0; j < 34; ++j)
            for (int i = 0; i < 34; ++i) {
              auto x = samples.position(s, i, j, k);
              exact.samples[samples.index(s, i, j, k)] = linear(x[0], x[1], x[2]);
            }
      std::vector<double> c(samples.samples.begin(), samples.samples.end());
      double scale = 1.0;
      if (p == Prefilter::quasi) {
        Volume q = prefilter(context(), samples, f, p);
        c.assign(q.samples.begin(), q.samples.end());
      } else {
        PreciseKernel kernel(f, {64});
        // A(0) over every lattice point the precise kernel reaches: its tabulated form is not
        // zero just past the support, and the precise prefilter counts those values too.
        double a0 = 0.0;
        const int n = static_cast<int>(std::ceil(kernel.reach()));
        for (int s = 0; s < samples.sublattices(); ++s)
          for (int k = -n; k <= n; ++k)
            for (int j = -n; j <= n; ++j)
              for (int i = -n; i <= n; ++i) a0 += kernel.value({i + 0.5 * s, j + 0.5 * s, k + 0.5 * s});
        scale = 1.0 / a0;
        c = prefilter(context(), exact, kernel, p).samples;
      }
      double worst = 0.0, worst_face = 0.0;
      for (const auto& s : interior_samples(samples, prefilter_margin(f, p))) {
        std::size_t n = samples.index(s[0], s[1], s[2], s[3]);
        worst = std::max(worst, std::abs(c[n] - scale * (p == Prefilter::quasi ? samples.samples[n] : exact.samples[n])));
      }
      for (int i = 0; i < 34; ++i) {  // along the face x = 0: bent by the mirror
        std::size_t n = samples.index(0, 0, i, 17);
        worst_face = std::max(worst_face, std::abs(c[n] - scale * samples.samples[n]));
      }
      CHECK(worst <= (p == Prefilter::quasi ? 1e-6 : 1e-7));
      CHECK(worst_face > 1e-4);  // the extension is not free of effect; the margin is needed
    }
  }
}

TEST_CASE("quasi-interpolation reproduces polynomials up to its order", "[prefilter]") {
  // f̃ is evaluated where x − p is a table node for every lattice point p (positions on the
  // table's grid), so the only error left is that of the table's values: "table accuracy".
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  for (const char* name : kApproximating) {
    INFO(name);
    Filter f = Filter::parse(name);
    int degree = approximation_order(f) - 1;
    // A random polynomial of that degree in s = (x − centre)/(7h), the volume's half extent.
    std::vector<std::pair<std::array<int, 3>, double>> terms;
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b)
        for (int c = 0; a + b + c <= degree; ++c) terms.push_back({{a, b, c}, coefficient(rng)});
    const double h = 0.1;
    const std::array<double, 3> origin{-0.3, 0.2, -0.1}, centre{origin[0] + 7 * h, origin[1] + 7 * h, origin[2] + 7 * h};
    auto poly = [&](double x, double y, double z) {
      double s[3] = {(x - centre[0]) / (7 * h), (y - centre[1]) / (7 * h), (z - centre[2]) / (7 * h)}, sum = 0.0;
      for (const auto& [e, w] : terms) sum += w * std::pow(s[0], e[0]) * std::pow(s[1], e[1]) * std::pow(s[2], e[2]);
      return sum;
    };
    KernelTable table = tabulate(context(), f);
    Volume samples = volume_of(f.lattice(), h, poly);
    Volume c = prefilter(context(), samples, table, Prefilter::quasi);
    // Node positions within 2 spacings of the centre (the support then stays inside).
    const double node = table.layout.spacing() * h;
    const int reach = static_cast<int>(2 * h / node);
    std::uniform_int_distribution<int> offset(-reach, reach);
    std::vector<Point> points;
    std::vector<double> expected;
    for (int n = 0; n < 300; ++n) {
      double x = centre[0] + offset(rng) * node, y = centre[1] + offset(rng) * node, z = centre[2] + offset(rng) * node;
      points.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
      expected.push_back(poly(points.back()[0], points.back()[1], points.back()[2]));
    }
    std::vector<float> quasi = Reconstructor(context(), table, c).values(points);
    std::vector<float> plain = Reconstructor(context(), table, samples).values(points);
    double worst = 0.0, worst_plain = 0.0;
    for (std::size_t n = 0; n < points.size(); ++n) {
      worst = std::max(worst, std::abs(double(quasi[n]) - expected[n]));
      worst_plain = std::max(worst_plain, std::abs(double(plain[n]) - expected[n]));
    }
    CHECK(worst <= 2e-5);
    CHECK(worst_plain > 1e-3);  // plain reconstruction does not reproduce degree ≥ 2
  }
}

TEST_CASE("quasi-interpolation with cc3 reproduces cubics exactly with the exact kernel", "[prefilter]") {
  // Independent of the tables: Σ_p c(p) φ(x − p) in double with Filter::exact_value at random
  // points (not nodes) of the volume's centre.
  Filter f = Filter::parse("cc3");
  auto cubic = [](double x, double y, double z) { return 0.3 + x * x * y - 0.5 * z * z * z + 0.2 * x * y * z - y * y; };
  Volume samples = volume_of(Lattice::cc, 0.1, cubic);
  Volume c = prefilter(context(), samples, f, Prefilter::quasi);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(6.0, 7.0);  // lattice units, around the centre
  double worst = 0.0;
  for (int n = 0; n < 50; ++n) {
    std::array<double, 3> lu{u(rng), u(rng), u(rng)};
    double sum = 0.0;
    for (int k = 4; k <= 9; ++k)
      for (int j = 4; j <= 9; ++j)
        for (int i = 4; i <= 9; ++i)
          sum += c.samples[c.index(0, i, j, k)] * f.exact_value({lu[0] - i, lu[1] - j, lu[2] - k});
    auto x = [&](int a) { return samples.origin[a] + samples.spacing * lu[a]; };
    worst = std::max(worst, std::abs(sum - cubic(x(0), x(1), x(2))));
  }
  CHECK(worst <= 2e-6);  // float coefficients
}

TEST_CASE("prefiltered error figures carry the prefilter; the plain ones keep their keys", "[prefilter]") {
  Filter f = Filter::parse("bcc3");
  KernelTable table = tabulate(context(), f, {64});
  ErrorOptions options;
  options.points = 500;
  ErrorFigures plain = measure_error(context(), Signal::parse("gauss"), table, 8, options);
  CHECK(to_json(plain).find("prefilter") == std::string::npos);
  CHECK(to_markdown({plain}).find("prefilter") == std::string::npos);
  options.prefilter = Prefilter::quasi;
  ErrorFigures quasi = measure_error(context(), Signal::parse("gauss"), table, 8, options);
  CHECK(to_json(quasi).find("\"prefilter\":\"quasi\"") != std::string::npos);
  CHECK(to_markdown({quasi}).find("| quasi |") != std::string::npos);
  CHECK(quasi.rms < plain.rms);
}

TEST_CASE("interpolation for the exact method: its reconstruction meets the samples", "[prefilter][exact]") {
  // prefilter() for a Filter divides by the DTFT of the exact kernel's lattice values (box-cubic,
  // bcc2 and bcc3 from their exact piecewise polynomials, no table), so the exact method's f̃
  // equals the samples at the lattice points, inside the mirror margin, to the float solve's noise.
  for (const char* name : {"box-cubic", "bcc2", "bcc3"}) {
    INFO(name);
    const Filter f = Filter::parse(name);
    Volume samples = Volume::sample(Lattice::bcc, {20, 20, 20}, 0.1, {-1, -1, -1}, [](double x, double y, double z) {
      return std::exp(-2.0 * (x * x + y * y + z * z)) + 0.3 * std::sin(3.0 * x + y);
    });
    Volume coefficients = prefilter(context(), samples, f, Prefilter::interpolate);
    std::vector<Point> points;
    std::vector<float> expected;
    for (int s = 0; s < 2; ++s)
      for (int k = 7; k < 13; ++k)
        for (int j = 7; j < 13; ++j)
          for (int i = 7; i < 13; ++i) {
            auto p = samples.position(s, i, j, k);
            points.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
            expected.push_back(samples.samples[samples.index(s, i, j, k)]);
          }
    std::vector<float> exact = Reconstructor(context(), f, coefficients, KernelMethod::exact).values(points);
    std::vector<float> plain = Reconstructor(context(), f, samples, KernelMethod::exact).values(points);
    double worst = 0.0, worst_plain = 0.0;
    for (std::size_t n = 0; n < points.size(); ++n) {
      worst = std::max(worst, std::abs(double(exact[n]) - expected[n]));
      worst_plain = std::max(worst_plain, std::abs(double(plain[n]) - expected[n]));
    }
    INFO("interpolated " << worst << ", plain " << worst_plain);
    CHECK(worst < 2e-5);
    CHECK(worst_plain > 1e-3);  // without the prefilter the smoothing shows: the check can fail
  }
}

namespace {

// Every sample position of v, as points, with the samples themselves.
double worst_miss(const std::vector<float>& values, const std::vector<double>& expected) {
  double worst = 0.0;
  for (std::size_t n = 0; n < values.size(); ++n) worst = std::max(worst, std::abs(values[n] - expected[n]));
  return worst;
}

}  // namespace

TEST_CASE("interpolation meets every sample, faces, edges and corners included", "[prefilter][boundary]") {
  // Small random volumes whose mirror periods clFFT does and does not transform (BCC 12: 23,
  // 9×11×7: 17, 21, 13; CC 20: 38, 7×10×13: 12, 18, 24), by the table and by the exact method:
  // the prefilter and the reconstruction extend the volume beyond its faces by the same rule,
  // so f̃ equals the data at every sample.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::array<int, 3> bcc_sizes[] = {{12, 12, 12}, {9, 11, 7}};
  const std::array<int, 3> cc_sizes[] = {{20, 20, 20}, {7, 10, 13}};
  for (const char* name : {"bcc2", "bcc3", "box-cubic", "cc2", "cc3"}) {
    const Filter f = Filter::parse(name);
    const KernelTable table = tabulate(context(), f, {128});
    for (const auto& dims : f.lattice() == Lattice::bcc ? bcc_sizes : cc_sizes) {
      INFO(name << " " << dims[0] << "×" << dims[1] << "×" << dims[2]);
      const Volume samples =
          Volume::sample(f.lattice(), dims, 0.1, {-0.3, 0.2, -0.1}, [&](double, double, double) { return u(rng); });
      std::vector<Point> points;
      std::vector<double> expected;
      testing::every_sample(samples, points, expected);
      const Volume c = prefilter(context(), samples, table, Prefilter::interpolate);
      const double by_table = worst_miss(Reconstructor(context(), table, c).values(points), expected);
      const double plain = worst_miss(Reconstructor(context(), table, samples).values(points), expected);
      INFO("table " << by_table << ", plain " << plain);
      CHECK(by_table <= 1e-5);
      CHECK(plain > 1e-2);  // the check can fail
      if (f.has_exact_method()) {
        const Volume ce = prefilter(context(), samples, f, Prefilter::interpolate);
        const double by_exact =
            worst_miss(Reconstructor(context(), f, ce, KernelMethod::exact).values(points), expected);
        INFO("exact " << by_exact);
        CHECK(by_exact <= 1e-5);
      }
    }
  }
}

TEST_CASE("the precise interpolation meets every sample, faces included", "[prefilter][boundary][precise]") {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const char* name : {"bcc3", "cc3"}) {
    INFO(name);
    const Filter f = Filter::parse(name);
    const Volume samples =
        Volume::sample(f.lattice(), {9, 11, 7}, 0.125, {0.0, 0.0, 0.0}, [&](double, double, double) { return u(rng); });
    std::vector<Point> points;  // exact in float: multiples of 1/16
    std::vector<double> expected;
    testing::every_sample(samples, points, expected);
    const PreciseKernel kernel(f);
    const PreciseVolume c = prefilter(context(), PreciseVolume::from(samples), kernel, Prefilter::interpolate);
    const std::vector<double> values = PreciseReconstructor(kernel, c).values(points);
    double worst = 0.0;
    for (std::size_t n = 0; n < values.size(); ++n) worst = std::max(worst, std::abs(values[n] - expected[n]));
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("beyond the faces f̃ is the mirror image of f̃ inside", "[reconstruct][boundary]") {
  // The extension mirrors about the outermost lattice planes (CC: the first and last samples;
  // BCC: sub-lattice 0's first and sub-lattice 1's last), so f̃ at a point outside equals f̃ at
  // its reflection, by both methods, plain and prefiltered, however far out.
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const char* name : {"bcc1", "bcc3", "box-cubic", "cc1", "cc3"}) {
    INFO(name);
    const Filter f = Filter::parse(name);
    const Volume v = Volume::sample(f.lattice(), {8, 9, 10}, 0.5, {1.0, -2.0, 0.5}, [&](double, double, double) { return u(rng); });
    std::array<double, 3> lo = v.origin, hi{};
    for (int d = 0; d < 3; ++d) hi[d] = v.origin[d] + v.spacing * (v.dims[d] - 1 + (f.lattice() == Lattice::bcc ? 0.5 : 0.0));
    std::vector<Point> outside, reflected;
    std::uniform_real_distribution<double> t(0.0, 1.0);
    for (int n = 0; n < 400; ++n) {
      Point a{}, b{};
      for (int d = 0; d < 3; ++d) {
        const double inside = lo[d] + t(rng) * (hi[d] - lo[d]);
        const double w = hi[d] - lo[d];
        // Once or twice reflected: below lo, above hi, or a period and more away.
        const int kind = (n + d) % 4;
        const double x = kind == 0 ? 2 * lo[d] - inside : kind == 1 ? 2 * hi[d] - inside : kind == 2 ? inside + 2 * w : inside;
        a[d] = static_cast<float>(x);
        b[d] = static_cast<float>(inside);
      }
      outside.push_back(a);
      reflected.push_back(b);
    }
    const KernelTable table = tabulate(context(), f, {128});
    Reconstructor by_table(context(), table, v);
    const std::vector<float> r = by_table.values(reflected);
    CHECK(worst_miss(by_table.values(outside), std::vector<double>(r.begin(), r.end())) <= 2e-5);
    if (f.has_exact_method()) {
      Reconstructor exact(context(), f, v, KernelMethod::exact);
      const std::vector<float> re = exact.values(reflected);
      CHECK(worst_miss(exact.values(outside), std::vector<double>(re.begin(), re.end())) <= 2e-5);
    }
  }
}
