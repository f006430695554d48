#include "workloads.hpp"

#include <cmath>
#include <random>

#include "bccspline/error.hpp"
#include "bccspline/study/signal.hpp"

namespace bccspline::bench {

Volume marschner_lobb_volume(Lattice lattice, int bcc_resolution) {
  const int n = lattice == Lattice::bcc ? bcc_resolution : equal_sample_count_resolution(bcc_resolution);
  const Signal ml = Signal::parse("ml");
  return Volume::sample(lattice, {n, n, n}, 2.0 / n, {-1, -1, -1},
                        [&](double x, double y, double z) { return ml.value({x, y, z}); });
}

std::vector<Point> reconstruction_points(const std::string& pattern, long long count, int bcc_resolution) {
  std::vector<Point> points(static_cast<std::size_t>(count));
  if (pattern == "random") {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> u(-0.95f, 0.95f);
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    return points;
  }
  if (pattern != "ray") throw Error("unknown access pattern '" + pattern + "'");
  // An orthonormal frame (a, b, d) with d the view direction; the rays start on the plane
  // through the origin spanned by a and b, and the samples cover [−½, ½] in each frame axis,
  // so every point stays inside [−0.87, 0.87]³.
  const double h = 2.0 / bcc_resolution;
  double d[3] = {0.3, 0.2, 1.0}, a[3] = {1.0, 0.0, 0.0}, b[3];
  auto normalise = [](double* v) {
    double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; ++i) v[i] /= n;
  };
  normalise(d);
  double ad = a[0] * d[0] + a[1] * d[1] + a[2] * d[2];
  for (int i = 0; i < 3; ++i) a[i] -= ad * d[i];
  normalise(a);
  b[0] = d[1] * a[2] - d[2] * a[1];
  b[1] = d[2] * a[0] - d[0] * a[2];
  b[2] = d[0] * a[1] - d[1] * a[0];
  const long long steps = std::max(1LL, static_cast<long long>(std::floor(1.0 / (0.5 * h))));
  const long long rays = (count + steps - 1) / steps;
  const long long side = std::max(1LL, static_cast<long long>(std::ceil(std::sqrt(static_cast<double>(rays)))));
  for (long long i = 0; i < count; ++i) {
    long long ray = i / steps, step = i % steps;
    double s = -0.5 + (ray % side + 0.5) / side, t = -0.5 + (ray / side + 0.5) / side;
    double r = -0.5 + (step + 0.5) * 0.5 * h;
    points[i] = {static_cast<float>(s * a[0] + t * b[0] + r * d[0]), static_cast<float>(s * a[1] + t * b[1] + r * d[1]),
                 static_cast<float>(s * a[2] + t * b[2] + r * d[2])};
  }
  return points;
}

}  // namespace bccspline::bench
