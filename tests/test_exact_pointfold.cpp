// The point-fold form of the exact method (cl/exact/exact_pointfold.clh, the generated
// cl/exact/generated/exact_pointfold_<ident>.clh): f̃ as one polynomial per point after folding
// the point by the lattice's symmetry, against the per-neighbour sum over the kernel's pieces
// (the same program without the point-fold header, ExactSum::per_neighbour), which shares none
// of its fold, stencil, cases or coefficients (bcc2's in work-items of many points, sorted by
// case into lanes of eight; bcc3's point-fold form as data, exact_pointfold_data.clh, against the
// per-neighbour sum over its pieces' data form); and the lane forms (eight points per work-item) of the separable
// cc<n> against their one-point sums.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>

#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
#include "device/launch.hpp"
#include "exact/exact_program.hpp"
#include "filter/filter_registry.hpp"
#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

// Four floats per point (f̃, ∇f̃ in world units) from exact_values_gradients of `program`.
std::vector<float> values_gradients(const detail::ExactProgram& program, const detail::DeviceVolume& dv,
                                    const std::vector<Point>& points) {
  return detail::run_over_points<float>(
      detail::impl_of(context()),
      {kernels::reconstruct_exact_cl, program.options, "exact_values_gradients", &program.headers, program.points_per_item},
      points, 4, "the results", dv.samples, dv.dims, dv.origin_h, program.data);
}

// The distance (lattice units) from u to the nearest plane of the families that hold every case,
// fold and nearest-site boundary of the point-fold forms and every kink of f̃: u_i ∈ ¼Z,
// ±u_x ± u_y ± u_z ∈ ¼Z and u_i ± u_j ∈ ½Z.
double distance_to_planes(const double u[3]) {
  auto off = [](double t, double step) { return std::abs(t - std::round(t / step) * step); };
  double d = std::min({off(u[0], 0.25), off(u[1], 0.25), off(u[2], 0.25)});
  for (double sy : {-1.0, 1.0})
    for (double sz : {-1.0, 1.0}) d = std::min(d, off(u[0] + sy * u[1] + sz * u[2], 0.25) / std::sqrt(3.0));
  for (int a = 0; a < 3; ++a)
    for (double s : {-1.0, 1.0}) d = std::min(d, off(u[a] + s * u[(a + 1) % 3], 0.5) / std::sqrt(2.0));
  return d;
}

// Points of a box reaching `beyond` world units past the volume's faces (the mirror extension)
// and, as many again, within 1e-3 lattice units of a plane of those families. None lies within
// 3e-5 of any of them, beyond the reach of the C⁰ kernels' one-sided gradient (from the direction
// EXACT_NUDGE, 2.1e-5 long): nearer, the point-fold form takes value and gradient from the
// polynomial of the side u + nudge lies in, so that its value is off by at most the distance
// times the gradient's jump (docs/exact.md), and float rounding of u + nudge picks the side.
std::vector<Point> test_points(std::size_t n, const Volume& volume, double beyond, unsigned seed) {
  std::mt19937 rng(seed);
  const auto& o = volume.origin;
  const double h = volume.spacing;
  std::uniform_real_distribution<double> uniform(0.0, 1.0), offset(-1e-3, 1e-3);
  std::vector<Point> points;
  auto lattice_box = [&](int axis) {
    const double extent = (volume.dims[axis] - 0.5) * h;
    return (o[axis] - beyond + uniform(rng) * (extent + 2 * beyond) - o[axis]) / h;
  };
  while (points.size() < 2 * n) {
    const std::size_t i = points.size();
    double u[3] = {lattice_box(0), lattice_box(1), lattice_box(2)};
    if (i % 2) {
      const double delta = offset(rng);
      const int family = static_cast<int>(uniform(rng) * 3);
      if (family == 0) {  // u_i = k/4 + δ
        const int a = static_cast<int>(uniform(rng) * 3);
        u[a] = std::round(4 * u[a]) / 4 + delta;
      } else if (family == 1) {  // s·u = k/4 + δ, s a sign vector
        const double s[3] = {1.0, uniform(rng) < 0.5 ? -1.0 : 1.0, uniform(rng) < 0.5 ? -1.0 : 1.0};
        const double t = s[0] * u[0] + s[1] * u[1] + s[2] * u[2];
        const double move = (std::round(4 * t) / 4 + delta - t) / 3;
        for (int a = 0; a < 3; ++a) u[a] += move * s[a];
      } else {  // u_a ± u_b = k/2 + δ
        const int a = static_cast<int>(uniform(rng) * 3), b = (a + 1) % 3;
        const double s = uniform(rng) < 0.5 ? -1.0 : 1.0;
        const double t = u[a] + s * u[b];
        const double move = (std::round(2 * t) / 2 + delta - t) / 2;
        u[a] += move;
        u[b] += move * s;
      }
    }
    const Point p = {static_cast<float>(o[0] + u[0] * h), static_cast<float>(o[1] + u[1] * h),
                     static_cast<float>(o[2] + u[2] * h)};
    // u as the device computes it, in float.
    const double at[3] = {double(float(float(p[0] - float(o[0])) / float(h))),
                          double(float(float(p[1] - float(o[1])) / float(h))),
                          double(float(float(p[2] - float(o[2])) / float(h)))};
    if (distance_to_planes(at) >= 3e-5) points.push_back(p);
  }
  return points;
}

struct Worst {
  double value = 0.0, gradient = 0.0;
};

Worst worst_difference(const std::vector<float>& a, const std::vector<float>& b) {
  REQUIRE(a.size() == b.size());
  Worst w;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = std::abs(double(a[i]) - b[i]);
    if (i % 4 == 0)
      w.value = std::max(w.value, d);
    else
      w.gradient = std::max(w.gradient, d);
  }
  return w;
}

}  // namespace

TEST_CASE("exact point-fold form: equals the per-neighbour sum, values and gradients", "[exact][pointfold]") {
  Context::Impl& cl = detail::impl_of(context());
  int with_form = 0;
  for (const detail::FilterEntry& entry : detail::filter_registry()) {
    if (!entry.pointfold_header && !entry.pointfold_data) continue;
    ++with_form;
    const Filter f = Filter::parse(entry.name);
    INFO(f.name());
    const detail::ExactProgram fold = detail::exact_program(cl, f);
    const detail::ExactProgram oracle = detail::exact_program(cl, f, false, nullptr, detail::ExactSum::per_neighbour);
    // bcc3's point-fold form is data (exact_pointfold_data.clh), its oracle the per-neighbour sum
    // over its pieces' data form.
    CHECK(fold.options.find(entry.pointfold_data ? "-DEXACT_POINTFOLD_DATA=1" : "-DEXACT_POINTFOLD=1") !=
          std::string::npos);
    CHECK(oracle.options.find("EXACT_POINTFOLD") == std::string::npos);

    std::mt19937 rng(41);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double h = 0.5;
    const Volume volume =
        Volume::sample(Lattice::bcc, {9, 8, 10}, h, {-1.0, 0.5, 2.0}, [&](double, double, double) { return unit(rng); });
    const detail::DeviceVolume dv(cl, volume, f);
    // 100 000 points (bcc2, whose per-neighbour sum walks a deep tree for each of 27 points: 20 000).
    const std::size_t half = f.name() == "bcc2" ? 10000 : 50000;
    const std::vector<Point> points = test_points(half, volume, 2 * h, 42);
    const Worst w = worst_difference(values_gradients(fold, dv, points), values_gradients(oracle, dv, points));
    // Samples in [0, 1]: float rounding of two different sums; gradients in world units (1/h).
    CHECK(w.value <= 1e-6);
    CHECK(w.gradient <= 1e-6 * 8 / h);
    WARN(f.name() << ": point-fold against per-neighbour over " << points.size() << " points: value "
                  << w.value << ", gradient " << w.gradient);
    // Work-items of several lane groups (bcc2's and bcc3's, sorted by case) that the point count leaves
    // partly filled: each point's result still lands at its own index.
    CHECK(fold.points_per_item == (entry.pointfold_data       ? detail::kCaseSortedDataPoints
                                   : f.name() == "bcc2" ? detail::kCaseSortedPoints
                                                        : 8));
    for (std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{9}, fold.points_per_item + 2}) {
      INFO(n << " points");
      const std::vector<Point> few(points.begin(), points.begin() + n);
      const Worst wf = worst_difference(values_gradients(fold, dv, few), values_gradients(oracle, dv, few));
      CHECK(wf.value <= 1e-6);
      CHECK(wf.gradient <= 1e-6 * 8 / h);
    }
  }
  CHECK(with_form >= 5);  // box-linear, bcc1, box-cubic, bcc2, bcc3
}

TEST_CASE("exact point-fold form: partition of unity and the linear signal", "[exact][pointfold]") {
  Context::Impl& cl = detail::impl_of(context());
  for (const detail::FilterEntry& entry : detail::filter_registry()) {
    if (!entry.pointfold_header && !entry.pointfold_data) continue;
    const Filter f = Filter::parse(entry.name);
    INFO(f.name());
    const detail::ExactProgram fold = detail::exact_program(cl, f);
    const double h = 0.25;
    const std::array<double, 3> origin = {0.3, -0.2, 0.1};
    const Volume ones = Volume::sample(Lattice::bcc, {8, 9, 7}, h, origin, [](double, double, double) { return 1.0; });
    const Volume linear =
        Volume::sample(Lattice::bcc, {8, 9, 7}, h, origin, [](double x, double y, double z) { return x - 2 * y + 0.5 * z; });
    // Inside, away from the faces by the stencil's reach (the mirror extension bends the linear signal).
    std::vector<Point> points = test_points(5000, ones, -2.5 * h, 43);
    const std::vector<float> one = values_gradients(fold, detail::DeviceVolume(cl, ones, f), points);
    const std::vector<float> lin = values_gradients(fold, detail::DeviceVolume(cl, linear, f), points);
    double unity = 0.0, flat = 0.0, value = 0.0, slope = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point& p = points[i];
      unity = std::max(unity, std::abs(one[4 * i] - 1.0));
      for (int a = 1; a < 4; ++a) flat = std::max(flat, std::abs(double(one[4 * i + a])));
      value = std::max(value, std::abs(lin[4 * i] - (p[0] - 2.0 * p[1] + 0.5 * p[2])));
      slope = std::max({slope, std::abs(lin[4 * i + 1] - 1.0), std::abs(lin[4 * i + 2] + 2.0),
                        std::abs(lin[4 * i + 3] - 0.5)});
    }
    CHECK(unity <= 1e-6);
    CHECK(flat <= 1e-6 * 8 / h);
    CHECK(value <= 2e-6);
    CHECK(slope <= 1e-5 * 8 / h);
  }
}

TEST_CASE("exact lanes: the separable cc<n>, eight points per work-item, equal one at a time", "[exact][pointfold]") {
  Context::Impl& cl = detail::impl_of(context());
  for (const char* name : {"cc1", "cc2", "cc3"}) {
    const Filter f = Filter::parse(name);
    INFO(f.name());
    const detail::ExactProgram lanes = detail::exact_program(cl, f);
    const detail::ExactProgram single = detail::exact_program(cl, f, false, nullptr, detail::ExactSum::per_neighbour);
    CHECK(lanes.points_per_item == 8);
    CHECK(single.points_per_item == 1);
    std::mt19937 rng(44);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double h = 0.5;
    const Volume volume =
        Volume::sample(Lattice::cc, {9, 8, 10}, h, {-1.0, 0.5, 2.0}, [&](double, double, double) { return unit(rng); });
    const detail::DeviceVolume dv(cl, volume, f);
    // 20 001 points: the last work-item holds a single one.
    std::vector<Point> points = test_points(10000, volume, 2 * h, 45);
    points.push_back(points.front());
    const Worst w = worst_difference(values_gradients(lanes, dv, points), values_gradients(single, dv, points));
    CHECK(w.value <= 1e-6);
    CHECK(w.gradient <= 1e-6 * 8 / h);
  }
}
