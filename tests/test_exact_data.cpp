// The data form of the exact method (cl/exact/exact_data.clh, lib/src/reconstruct/exact_data.hpp):
// one evaluator for every data-driven filter, reading the pieces and the decision tree from a
// __global array. bcc2 has both forms, so its data form is checked against its generated header
// (the default for bcc2), kernel and reconstruction, values and gradients.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
#include "device/launch.hpp"
#include "reconstruct/exact_program.hpp"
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
