// Interpolating reconstruction with bcc3: a Gaussian sampled on BCC 32³×2 over [−1, 1]³,
// prefiltered so that f̃ meets every sample, evaluated at one point. The README's example.
#include <bccspline/bccspline.hpp>
#include <cmath>
#include <cstdio>

int main() {
  using namespace bccspline;
  auto f = [](double x, double y, double z) { return std::exp(-4 * (x * x + y * y + z * z)); };
  Context context;                                   // PoCL's CPU device unless told otherwise
  Filter filter = Filter::parse("bcc3");
  KernelTable table = tabulate(context, filter);     // 256³ wedge table, by FFT
  Volume volume = Volume::sample(Lattice::bcc, {32, 32, 32}, 2.0 / 32, {-1, -1, -1}, f);
  Volume coefficients = prefilter(context, volume, table, Prefilter::interpolate);
  Reconstructor reconstruct(context, table, coefficients);
  std::vector<Point> points{{0.1f, 0.2f, 0.3f}};
  const double value = reconstruct.values(points)[0], exact = f(0.1, 0.2, 0.3);
  std::printf("f~(0.1, 0.2, 0.3) = %.6f, f = %.6f\n", value, exact);
  return std::abs(value - exact) < 1e-3 ? 0 : 1;
}
