// Boundary::extrapolate: the samples continued polynomially beyond the faces before the
// prefilter, so that every prefilter keeps its order up to the faces (prefilter.hpp).
#include <algorithm>
#include <cmath>
#include <random>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

// A random polynomial of total degree `degree` in s = (x − centre)/scale.
struct Polynomial {
  std::vector<std::pair<std::array<int, 3>, double>> terms;
  std::array<double, 3> centre{};
  double scale = 1.0;
  double operator()(double x, double y, double z) const {
    const double s[3] = {(x - centre[0]) / scale, (y - centre[1]) / scale, (z - centre[2]) / scale};
    double sum = 0.0;
    for (const auto& [e, w] : terms) sum += w * std::pow(s[0], e[0]) * std::pow(s[1], e[1]) * std::pow(s[2], e[2]);
    return sum;
  }
};

Polynomial random_polynomial(int degree, std::mt19937& rng, std::array<double, 3> centre, double scale) {
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  Polynomial p;
  p.centre = centre;
  p.scale = scale;
  for (int a = 0; a <= degree; ++a)
    for (int b = 0; a + b <= degree; ++b)
      for (int c = 0; a + b + c <= degree; ++c) p.terms.push_back({{a, b, c}, coefficient(rng)});
  return p;
}

// The samples' box: from the origin to the outermost lattice plane (BCC: sub-lattice 1's last).
std::array<double, 3> box_top(const Volume& v) {
  std::array<double, 3> hi{};
  for (int d = 0; d < 3; ++d)
    hi[d] = v.origin[d] + v.spacing * (v.dims[d] - 1 + (v.lattice == Lattice::bcc ? 0.5 : 0.0));
  return hi;
}

// Points all over the box, a third of them on its faces, edges and corners (a coordinate at
// either end), the others inside.
std::vector<Point> points_in_box(const Volume& v, int count, std::mt19937& rng) {
  const std::array<double, 3> lo = v.origin, hi = box_top(v);
  std::uniform_real_distribution<double> t(0.0, 1.0);
  std::uniform_int_distribution<int> end(0, 5);
  std::vector<Point> points;
  for (int n = 0; n < count; ++n) {
    Point p{};
    for (int d = 0; d < 3; ++d) {
      const int e = n % 3 == 0 ? end(rng) : 5;
      const double x = e == 0 ? lo[d] : e == 1 ? hi[d] : lo[d] + t(rng) * (hi[d] - lo[d]);
      p[d] = static_cast<float>(x);
    }
    points.push_back(p);
  }
  return points;
}

template <class F>
double worst_miss(const std::vector<float>& values, const std::vector<Point>& points, const F& f) {
  double worst = 0.0;
  for (std::size_t n = 0; n < points.size(); ++n)
    worst = std::max(worst, std::abs(double(values[n]) - f(points[n][0], points[n][1], points[n][2])));
  return worst;
}

}  // namespace

TEST_CASE("boundary names parse, and unknown ones are refused", "[prefilter][boundary]") {
  CHECK(parse_boundary("mirror") == Boundary::mirror);
  CHECK(parse_boundary("extrapolate") == Boundary::extrapolate);
  CHECK(to_string(Boundary::extrapolate) == "extrapolate");
  CHECK_THROWS_MATCHES(parse_boundary("clamp"), Error, testing::Says(Catch::Contains("mirror or extrapolate")));
}

TEST_CASE("extrapolated samples continue a polynomial of the degree exactly", "[prefilter][boundary]") {
  // A cubic with integer coefficients at integer and half-integer positions: its samples are
  // exact in float, the extrapolation weights from consecutive nodes are integers, so the
  // continued samples are exact too, in the corners as well.
  auto cubic = [](double x, double y, double z) { return 2 * x * x * x - 3 * x * y * z + y * y - 5 * z + 7 * y * y * z + 1; };
  for (Lattice lattice : {Lattice::bcc, Lattice::cc}) {
    INFO(to_string(lattice));
    const Volume samples = Volume::sample(lattice, {6, 7, 5}, 1.0, {2.0, -4.0, 1.0}, cubic);
    const Volume padded = extrapolate_samples(samples, 4, 3);
    CHECK(padded.dims == std::array<int, 3>{14, 15, 13});
    CHECK(padded.origin == std::array<double, 3>{-2.0, -8.0, -3.0});
    const Volume expected = Volume::sample(lattice, padded.dims, padded.spacing, padded.origin, cubic);
    std::size_t differ = 0;
    for (std::size_t n = 0; n < padded.size(); ++n) differ += padded.samples[n] != expected.samples[n];
    CHECK(differ == 0);
    // One degree lower does not continue the cubic: the check can fail.
    const Volume quadratic = extrapolate_samples(samples, 4, 2);
    double miss = 0.0;
    for (std::size_t n = 0; n < quadratic.size(); ++n)
      miss = std::max(miss, std::abs(double(quadratic.samples[n]) - expected.samples[n]));
    CHECK(miss > 1.0);
  }
  const Volume v = Volume::sample(Lattice::cc, {3, 3, 3}, 1.0, {0, 0, 0}, [](double x, double, double) { return x; });
  CHECK_THROWS_MATCHES(extrapolate_samples(v, -1, 2), Error, testing::Says(Catch::Contains("must not be negative")));
  // An axis of 2 samples extrapolates linearly: x is continued, whatever the degree asked for.
  const Volume two = Volume::sample(Lattice::cc, {2, 3, 3}, 1.0, {0, 0, 0}, [](double x, double, double) { return x; });
  const Volume line = extrapolate_samples(two, 2, 3);
  CHECK(line.samples[line.index(0, 0, 3, 3)] == Approx(-2.0));
  CHECK(line.samples[line.index(0, 5, 3, 3)] == Approx(3.0));
}

TEST_CASE("extrapolation keeps polynomial reproduction up to the faces, by both methods", "[prefilter][boundary]") {
  // Under the mirror, the coefficients beyond a face are those of the polynomial's reflection,
  // so reproduction fails within the kernel's reach of the faces; extrapolated, it holds on the
  // faces, edges and corners too, for every prefilter of the filter's order.
  std::mt19937 rng(43);
  struct Case {
    const char* filter;
    Prefilter prefilter;
  };
  const Case cases[] = {{"bcc1", Prefilter::none},      {"box-linear", Prefilter::none}, {"cc1", Prefilter::none},
                        {"bcc2", Prefilter::quasi},     {"bcc3", Prefilter::quasi},      {"box-cubic", Prefilter::quasi},
                        {"cc2", Prefilter::quasi},      {"cc3", Prefilter::quasi},       {"bcc3", Prefilter::interpolate},
                        {"box-cubic", Prefilter::interpolate}, {"cc3", Prefilter::interpolate}};
  for (const Case& c : cases) {
    const Filter f = Filter::parse(c.filter);
    INFO(c.filter << " " << to_string(c.prefilter));
    const std::array<int, 3> dims = f.lattice() == Lattice::bcc ? std::array<int, 3>{7, 6, 8} : std::array<int, 3>{9, 8, 10};
    const double h = 0.125;
    const std::array<double, 3> origin{-0.3, 0.2, -0.1};
    const Polynomial p =
        random_polynomial(approximation_order(f) - 1, rng, {origin[0] + 0.5, origin[1] + 0.4, origin[2] + 0.6}, 0.5);
    const Volume samples = Volume::sample(f.lattice(), dims, h, origin, p);
    const std::vector<Point> points = points_in_box(samples, 600, rng);

    const Volume extrapolated = prefilter(context(), samples, f, c.prefilter, Boundary::extrapolate);
    CHECK(extrapolated.dims[0] == dims[0] + 2 * kernel_reach(f));
    const double exact = worst_miss(Reconstructor(context(), f, extrapolated, KernelMethod::exact).values(points), points, p);
    const Volume mirrored = prefilter(context(), samples, f, c.prefilter, Boundary::mirror);
    const double mirror = worst_miss(Reconstructor(context(), f, mirrored, KernelMethod::exact).values(points), points, p);
    INFO("extrapolated " << exact << ", mirrored " << mirror);
    CHECK(exact <= (c.prefilter == Prefilter::interpolate ? 2e-4 : 5e-5));
    // What the mirror gives at the faces: the check can fail. (Trilinear reads no sample beyond
    // the faces from a point inside, so cc1 reproduces linear functions under either rule.)
    if (f.name() != "cc1") CHECK(mirror > 1e-2);

    // The table method, from coefficients made for its own table (its error: the table's).
    const KernelTable table = tabulate(context(), f, {128});
    const Volume by_table = prefilter(context(), samples, table, c.prefilter, Boundary::extrapolate);
    const double tabled = worst_miss(Reconstructor(context(), table, by_table).values(points), points, p);
    INFO("table " << tabled);
    CHECK(tabled <= 2e-3);
  }
}

TEST_CASE("extrapolated interpolation still meets every sample", "[prefilter][boundary]") {
  std::mt19937 rng(47);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const char* name : {"bcc3", "cc3"}) {
    INFO(name);
    const Filter f = Filter::parse(name);
    const Volume samples = Volume::sample(f.lattice(), {9, 11, 7}, 0.1, {-0.3, 0.2, -0.1},
                                          [&](double, double, double) { return u(rng); });
    std::vector<Point> points;
    std::vector<double> expected;
    testing::every_sample(samples, points, expected);
    const Volume c = prefilter(context(), samples, f, Prefilter::interpolate, Boundary::extrapolate);
    const std::vector<float> values = Reconstructor(context(), f, c, KernelMethod::exact).values(points);
    double worst = 0.0, largest = 0.0;
    for (std::size_t n = 0; n < values.size(); ++n) worst = std::max(worst, std::abs(values[n] - expected[n]));
    for (float v : c.samples) largest = std::max(largest, std::abs(double(v)));
    INFO("worst " << worst << ", largest coefficient " << largest);
    // Random data continued cubically: the coefficients beyond the corners grow to hundreds of
    // times the data, and f̃ at a sample is met to their float rounding.
    CHECK(worst <= 1e-6 * largest);
    CHECK(largest > 10.0);
  }
}

TEST_CASE("quasi-interpolation keeps its order on the faces when extrapolated", "[prefilter][boundary]") {
  // A smooth signal with non-zero normal derivatives on every face, at h and h/2 over the same
  // box: the largest error on the faces falls as h^L extrapolated (L = 4 here), as h mirrored.
  auto f = [](double x, double y, double z) { return std::sin(1.3 * x + 0.7 * y) * std::exp(0.6 * z) + 0.4 * y * z; };
  for (const char* name : {"cc3", "bcc3", "box-cubic"}) {
    INFO(name);
    const Filter filter = Filter::parse(name);
    const bool bcc = filter.lattice() == Lattice::bcc;
    // The largest error on the faces of about [0, 2]³ sampled with n + 1 planes per axis (BCC:
    // sub-lattice 1's last plane at 2).
    auto face_error = [&](int n, Boundary boundary) {
      const double h = bcc ? 2.0 / (n - 0.5) : 2.0 / n;
      const int count = bcc ? n : n + 1;
      const Volume samples = Volume::sample(filter.lattice(), {count, count, count}, h, {0.0, 0.0, 0.0}, f);
      const Volume c = prefilter(context(), samples, filter, Prefilter::quasi, boundary);
      std::mt19937 rng(53);
      std::uniform_real_distribution<double> t(0.0, 1.0);
      const std::array<double, 3> hi = box_top(samples);
      std::vector<Point> points;
      for (int m = 0; m < 600; ++m) {
        Point p{};
        for (int d = 0; d < 3; ++d) p[d] = static_cast<float>(t(rng) * hi[d]);
        p[m % 3] = (m / 3) % 2 ? static_cast<float>(hi[m % 3]) : 0.0f;  // on a face
        points.push_back(p);
      }
      return worst_miss(Reconstructor(context(), filter, c, KernelMethod::exact).values(points), points, f);
    };
    const int n = bcc ? 8 : 10;
    const double step = bcc ? std::log2((2 * n - 0.5) / (n - 0.5)) : 1.0;  // log2 of h / (h at 2n)
    const double coarse = face_error(n, Boundary::extrapolate), fine = face_error(2 * n, Boundary::extrapolate);
    const double mirror_coarse = face_error(n, Boundary::mirror), mirror_fine = face_error(2 * n, Boundary::mirror);
    const double order = std::log2(coarse / fine) / step, mirror_order = std::log2(mirror_coarse / mirror_fine) / step;
    INFO("extrapolated " << coarse << " → " << fine << " (order " << order << "); mirrored " << mirror_coarse << " → "
                         << mirror_fine << " (order " << mirror_order << ")");
    CHECK(order >= approximation_order(filter) - 0.6);
    CHECK(mirror_order < 2.0);
    CHECK(fine < mirror_fine / 10);
  }
}

TEST_CASE("the precise prefilters extrapolate as the device's", "[prefilter][boundary][precise]") {
  std::mt19937 rng(59);
  const Filter f = Filter::parse("cc3");
  const Polynomial cubic = random_polynomial(3, rng, {0.5, 0.5, 0.5}, 0.5);
  const Volume samples = Volume::sample(Lattice::cc, {8, 9, 7}, 0.125, {0.0, 0.0, 0.0}, cubic);
  const PreciseKernel kernel(f);
  const std::vector<Point> points = points_in_box(samples, 300, rng);
  for (Prefilter p : {Prefilter::quasi, Prefilter::interpolate}) {
    INFO(to_string(p));
    const PreciseVolume c = prefilter(context(), PreciseVolume::from(samples), kernel, p, Boundary::extrapolate);
    CHECK(c.dims == std::array<int, 3>{8 + 2 * kernel_reach(f), 9 + 2 * kernel_reach(f), 7 + 2 * kernel_reach(f)});
    const std::vector<double> values = PreciseReconstructor(kernel, c).values(points);
    double worst = 0.0;
    for (std::size_t n = 0; n < values.size(); ++n)
      worst = std::max(worst, std::abs(values[n] - cubic(points[n][0], points[n][1], points[n][2])));
    CHECK(worst <= (p == Prefilter::quasi ? 1e-6 : 1e-5));  // float samples continued in double
  }
}
