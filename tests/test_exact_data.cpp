// The data form of the exact method (cl/exact/exact_data.clh, lib/src/exact/exact_data.hpp):
// one evaluator for every data-driven filter, reading the pieces and the decision tree from a
// __global array. bcc2 has both forms, so its data form is checked against its generated header
// (the default for bcc2), kernel and reconstruction, values and gradients.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
#include "device/launch.hpp"
#include "exact/exact_program.hpp"
#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::random_points;

namespace {

// Points in a box around bcc2's support and, as many again, within ±1 % of its boundary
// (|x|_∞ = 3/2, |x|_1 = 9/4), where the support test and the outermost pieces decide.
std::vector<Point> bcc2_points(std::size_t n, unsigned seed) {
  std::vector<Point> points = random_points(n, -1.6f, 1.6f, seed);
  std::mt19937 rng(seed + 1);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> near(0.99, 1.01);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = normal(rng), b = normal(rng), c = normal(rng);
    const double linf = std::max({std::abs(a), std::abs(b), std::abs(c)}), l1 = std::abs(a) + std::abs(b) + std::abs(c);
    const double s = near(rng) / std::max(linf / 1.5, l1 / 2.25);
    points.push_back({static_cast<float>(a * s), static_cast<float>(b * s), static_cast<float>(c * s)});
  }
  return points;
}

// `components` floats per point from kernel `name` of reconstruct_exact.cl, built from `program`,
// with `leading` arguments before the points.
template <class... Leading>
std::vector<float> run(const detail::ExactProgram& program, const char* name, const std::vector<Point>& points,
                       std::size_t components, const Leading&... leading) {
  return detail::run_over_points<float>(detail::impl_of(context()),
                                        {kernels::reconstruct_exact_cl, program.options, name, &program.headers},
                                        points, components, "the results", leading...);
}

double worst_difference(const std::vector<float>& a, const std::vector<float>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(double(a[i]) - b[i]));
  return worst;
}

// The monomials (i, j, k), i + j + k ≤ d, in the order of the data form (i, j, k descending).
std::vector<std::array<int, 3>> horner_order(int d) {
  std::vector<std::array<int, 3>> order;
  for (int i = d; i >= 0; --i)
    for (int j = d - i; j >= 0; --j)
      for (int k = d - i - j; k >= 0; --k) order.push_back({i, j, k});
  return order;
}

// A data form re-laid out as a higher degree, the new coefficients zero: the same kernel through
// the evaluator of another degree (bcc3's 9) and the layout that goes with it.
struct Relaid {
  std::vector<float> values;
  std::vector<double> values_double;
  detail::ExactData data;
};

Relaid relay(const detail::ExactData& d, int degree) {
  Relaid r;
  r.data = d;
  r.data.degree = degree;
  r.data.terms = (degree + 1) * (degree + 2) * (degree + 3) / 6;
  r.data.stride = (4 + r.data.terms + 3) / 4 * 4;
  const auto from = horner_order(d.degree), to = horner_order(degree);
  r.values.assign(d.values, d.values + d.piece_offset);
  for (int p = 0; p < d.pieces; ++p) {
    const float* piece = d.values + d.piece_offset + p * d.stride;
    std::vector<float> row(piece, piece + 4);
    for (const auto& e : to) {
      const auto at = std::find(from.begin(), from.end(), e);
      row.push_back(at == from.end() ? 0.0f : piece[4 + (at - from.begin())]);
    }
    row.resize(r.data.stride, 0.0f);
    r.values.insert(r.values.end(), row.begin(), row.end());
  }
  r.values_double.assign(r.values.begin(), r.values.end());
  r.data.size = static_cast<int>(r.values.size());
  r.data.values = r.values.data();
  r.data.values_double = r.values_double.data();
  return r;
}

}  // namespace

TEST_CASE("exact data form: bcc2 from data equals bcc2 from its generated header", "[exact][exact-data]") {
  Context::Impl& cl = detail::impl_of(context());
  const Filter f = Filter::parse("bcc2");
  const detail::ExactData* data = detail::exact_data_of("bcc2");
  REQUIRE(data != nullptr);
  CHECK(detail::exact_data(f) == nullptr);  // bcc2's exact method keeps its generated header
  CHECK(data->degree == 6);
  CHECK(data->terms == 84);
  CHECK(data->pieces == 99);
  const detail::ExactProgram generated = detail::exact_program(cl, f);
  const detail::ExactProgram from_data = detail::exact_program(cl, f, false, data);
  CHECK(generated.options.find("EXACT_DATA") == std::string::npos);
  CHECK(from_data.options.find("-DEXACT_DATA=1") != std::string::npos);

  const std::vector<Point> points = bcc2_points(2500, 31);
  SECTION("the kernel: values and gradients") {
    const std::vector<float> v0 = run(generated, "exact_kernel_values", points, 1, generated.data);
    const std::vector<float> v1 = run(from_data, "exact_kernel_values", points, 1, from_data.data);
    const std::vector<float> g0 = run(generated, "exact_kernel_gradients", points, 3, generated.data);
    const std::vector<float> g1 = run(from_data, "exact_kernel_gradients", points, 3, from_data.data);
    CHECK(worst_difference(v0, v1) <= 1e-6);
    CHECK(worst_difference(g0, g1) <= 1e-6);
    // Both are zero outside the open support, at the same points.
    int inside = 0, disagree = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      inside += v0[i] != 0.0f;
      disagree += (v0[i] == 0.0f) != (v1[i] == 0.0f) && std::abs(v0[i]) + std::abs(v1[i]) > 1e-9f;
    }
    CHECK(inside > 2000);
    CHECK(disagree == 0);
  }
  SECTION("reconstruction: values and gradients in one pass, and the points visited") {
    std::mt19937 rng(32);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Volume volume =
        Volume::sample(Lattice::bcc, {12, 10, 11}, 0.25, {-1.2, -1.0, -0.8}, [&](double, double, double) { return u(rng); });
    const detail::DeviceVolume dv(cl, volume, f);
    const std::vector<Point> at = random_points(3000, -1.6f, 2.0f, 33);
    const std::vector<float> r0 = run(generated, "exact_values_gradients", at, 4, dv.samples, dv.dims, dv.origin_h,
                                      generated.data);
    const std::vector<float> r1 = run(from_data, "exact_values_gradients", at, 4, dv.samples, dv.dims, dv.origin_h,
                                      from_data.data);
    CHECK(worst_difference(r0, r1) <= 1e-6 * 4 / 0.25);  // gradients in world units: h = 0.25
    double worst_value = 0.0;
    for (std::size_t i = 0; i < at.size(); ++i) worst_value = std::max(worst_value, std::abs(double(r0[4 * i]) - r1[4 * i]));
    CHECK(worst_value <= 1e-6);
    auto counts = [&](const detail::ExactProgram& p) {
      return detail::run_over_points<int>(cl, {kernels::reconstruct_exact_cl, p.options, "exact_neighbour_counts",
                                               &p.headers},
                                          at, 1, "the counts", dv.samples, dv.dims, dv.origin_h, p.data);
    };
    const std::vector<int> c = counts(from_data);
    CHECK(c == counts(generated));
    CHECK(std::all_of(c.begin(), c.end(), [](int n) { return n == 27; }));
  }
}

TEST_CASE("exact data form: the evaluator of degree 9 (bcc3's), on bcc2's pieces laid out as degree 9", "[exact][exact-data]") {
  // The degree is a build option of the evaluator (its loops unrolled for it): bcc2's sextics
  // with zero coefficients up to degree 9 (220 per piece, as bcc3's) must give bcc2 again.
  Context::Impl& cl = detail::impl_of(context());
  const Filter f = Filter::parse("bcc2");
  const Relaid nine = relay(*detail::exact_data_of("bcc2"), 9);
  REQUIRE(nine.data.terms == 220);
  const detail::ExactProgram generated = detail::exact_program(cl, f);
  const detail::ExactProgram as_nine = detail::exact_program(cl, f, false, &nine.data);
  CHECK(as_nine.options.find("-DEXACT_DATA_DEGREE=9") != std::string::npos);
  const std::vector<Point> points = bcc2_points(1500, 34);
  CHECK(worst_difference(run(generated, "exact_kernel_values", points, 1, generated.data),
                         run(as_nine, "exact_kernel_values", points, 1, as_nine.data)) <= 1e-6);
  CHECK(worst_difference(run(generated, "exact_kernel_gradients", points, 3, generated.data),
                         run(as_nine, "exact_kernel_gradients", points, 3, as_nine.data)) <= 1e-6);
}

TEST_CASE("exact data form: the double evaluator (the precise mode) of bcc2's data equals its generated header's",
          "[exact][exact-data][precise]") {
  if (!context().device().double_precision) {
    WARN("the device has no double precision: skipped");
    return;
  }
  Context::Impl& cl = detail::impl_of(context());
  const Filter f = Filter::parse("bcc2");
  const detail::ExactProgram generated = detail::exact_program(cl, f, true);
  const detail::ExactProgram from_data = detail::exact_program(cl, f, true, detail::exact_data_of("bcc2"));
  std::mt19937 rng(35);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> samples(2 * 9 * 8 * 10);
  for (double& x : samples) x = u(rng);
  cl::Buffer volume = cl.buffer(CL_MEM_READ_ONLY, samples.size() * sizeof(double), "the samples", samples.data());
  const cl_int4 dims{{9, 8, 10, 0}};
  const cl_double4 origin_h{{-1.0, -0.9, -1.1, 0.25}};
  const std::vector<Point> at = random_points(800, -1.3f, 1.4f, 36);
  auto run_double = [&](const detail::ExactProgram& p) {
    return detail::run_over_points<double>(cl, {kernels::reconstruct_exact_double_cl, p.options,
                                                "exact_values_gradients_double", &p.headers},
                                           at, 4, "the precise results", volume, dims, origin_h, p.data_double);
  };
  const std::vector<double> a = run_double(generated), b = run_double(from_data);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  CHECK(worst <= 1e-12);
}

TEST_CASE("exact data form: bcc3, the data-driven filter", "[exact][exact-data]") {
  const Filter f = Filter::parse("bcc3");
  REQUIRE(f.has_exact_method());
  const detail::ExactData* data = detail::exact_data(f);
  REQUIRE(data != nullptr);  // bcc3's exact method is its data form: it has no generated header
  CHECK(data->degree == 9);
  CHECK(data->terms == 220);
  CHECK(detail::exact_ident(f).empty());
  // The kernel's gradient against central differences of its exact values, at points where
  // steps δ and 2δ agree (bcc3 is C², so nearly everywhere).
  const std::vector<Point> points = random_points(2000, -1.9f, 1.9f, 37);
  const std::vector<Point> gradients = evaluate_kernel_gradients(context(), f, points);
  const float delta = 1.0f / 256;
  std::vector<Point> shifted;
  for (const Point& p : points)
    for (int d = 0; d < 3; ++d)
      for (float s : {-2.0f, -1.0f, 1.0f, 2.0f}) {
        Point q = p;
        q[d] += s * delta;
        shifted.push_back(q);
      }
  const std::vector<float> v = evaluate_kernel(context(), f, shifted, KernelMethod::exact);
  double worst = 0.0;
  int compared = 0, inside = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool smooth = true;
    std::array<double, 3> central{};
    for (int d = 0; d < 3; ++d) {
      const float* w = &v[(3 * i + d) * 4];
      const double step1 = double(points[i][d] + delta) - double(points[i][d] - delta);
      const double step2 = double(points[i][d] + 2 * delta) - double(points[i][d] - 2 * delta);
      const double d1 = (w[2] - w[1]) / step1, d2 = (w[3] - w[0]) / step2;
      smooth &= std::abs(d1 - d2) <= 1e-3;
      central[d] = d1;
    }
    inside += gradients[i][0] != 0.0f || gradients[i][1] != 0.0f || gradients[i][2] != 0.0f;
    if (!smooth) continue;
    ++compared;
    for (int d = 0; d < 3; ++d) worst = std::max(worst, std::abs(gradients[i][d] - central[d]));
  }
  CHECK(inside > 300);
  CHECK(compared > 1800);
  CHECK(worst <= 2e-4);
}
