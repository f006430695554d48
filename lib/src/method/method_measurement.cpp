#include "method/method_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "bccspline/error.hpp"
#include "bccspline/table.hpp"
#include "device/context_impl.hpp"
#include "core/median.hpp"
#include "reconstruct/resident_reconstruction.hpp"

namespace bccspline::detail {
namespace {

constexpr std::size_t kFirstCount = 1 << 14, kLastCount = 1 << 22;
constexpr double kLongEnough = 0.02;  // seconds of the faster pass
constexpr int kPasses = 5;

}  // namespace

Volume measurement_volume(const Filter& filter) {
  const bool bcc = filter.lattice() == Lattice::bcc;
  const int n = bcc ? 64 : 81;
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Volume::sample(filter.lattice(), {n, n, n}, 2.0 / n, {-1.0, -1.0, -1.0},
                        [&](double, double, double) { return u(rng); });
}

std::vector<Point> measurement_points(const char* pattern, std::size_t count) {
  std::vector<Point> points(count);
  if (std::string(pattern) == "random") {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> u(-0.9f, 0.9f);
    for (Point& p : points) p = {u(rng), u(rng), u(rng)};
    return points;
  }
  // Rays along d = (0.3, 0.2, 1)/|…| from starts on a square of the plane z = −0.9, each 1.6/d_z
  // long (so that it ends at z = 0.7 and stays inside), in steps of h/2.
  const double norm = std::sqrt(0.09 + 0.04 + 1.0), d[3] = {0.3 / norm, 0.2 / norm, 1.0 / norm};
  const double step = 0.5 * 2.0 / 64;
  const std::size_t steps = static_cast<std::size_t>(1.6 / d[2] / step);
  const std::size_t rays = (count + steps - 1) / steps;
  const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(rays))));
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t ray = i / steps, k = i % steps;
    const double x = -0.6 + 1.0 * (ray % side + 0.5) / side, y = -0.6 + 1.0 * (ray / side + 0.5) / side;
    const double t = k * step;
    points[i] = {static_cast<float>(x + t * d[0]), static_cast<float>(y + t * d[1]), static_cast<float>(-0.9 + t * d[2])};
  }
  return points;
}

MethodRatio measure_exact_over_table(Context& context, const Filter& filter) {
  if (!filter.has_exact_method()) throw InvalidArgument("filter " + filter.name() + " has no exact method to measure");
  Context::Impl& cl = impl_of(context);
  const Volume volume = measurement_volume(filter);
  const KernelTable table = tabulate(context, filter);
  MethodRatio ratio;
  for (const char* pattern : {"random", "ray"}) {
    for (std::size_t count = kFirstCount;; count *= 4) {
      const std::vector<Point> points = measurement_points(pattern, count);
      ResidentReconstruction exact(cl, filter, volume, points), by_table(cl, table, volume, points);
      exact.seconds_once();  // builds nothing (the kernels exist), but touches the buffers first
      by_table.seconds_once();
      std::vector<double> exact_t, table_t;
      for (int i = 0; i < kPasses; ++i) {
        exact_t.push_back(exact.seconds_once());
        table_t.push_back(by_table.seconds_once());
      }
      const double e = median(exact_t), t = median(table_t);
      if (std::min(e, t) >= kLongEnough || count >= kLastCount) {
        (std::string(pattern) == "random" ? ratio.random : ratio.ray) = t / e;
        break;
      }
    }
  }
  return ratio;
}

}  // namespace bccspline::detail
