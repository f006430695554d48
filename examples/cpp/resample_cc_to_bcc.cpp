// CC → BCC: a smooth function sampled on CC 64³, taken onto BCC 32³×2 (half the samples) by the
// ideal FCC low-pass, then reconstructed by interpolating bcc3 from the BCC samples and compared
// with the function at random points. The function is periodic over the volume's extent and
// inside the low-pass's band, so the low-pass keeps it whole and what is left is bcc3's error.
#include <bccspline/bccspline.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

int main() {
  using namespace bccspline;
  const double pi = std::acos(-1.0);
  auto f = [pi](double x, double y, double z) { return std::cos(pi * x) * std::cos(pi * y) + 0.3 * std::sin(2 * pi * z); };
  Context context;
  const Volume cc = Volume::sample(Lattice::cc, {64, 64, 64}, 2.0 / 64, {-1, -1, -1}, f);
  const Volume bcc = downsample_to_bcc(context, cc, 2);
  const KernelTable table = tabulate(context, Filter::parse("bcc3"));
  Reconstructor reconstruct(context, table, prefilter(context, bcc, table, Prefilter::interpolate));
  std::mt19937 random(7);
  std::uniform_real_distribution<float> inside(-0.5f, 0.5f);
  std::vector<Point> points(1000);
  for (Point& p : points) p = {inside(random), inside(random), inside(random)};
  const std::vector<float> values = reconstruct.values(points);
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    worst = std::max(worst, std::abs(values[i] - f(points[i][0], points[i][1], points[i][2])));
  std::printf("CC %d³ (%zu samples) → BCC %d³×2 (%zu samples); bcc3, largest error at 1000 points: %.2e\n",
              cc.dims[0], cc.samples.size(), bcc.dims[0], bcc.samples.size(), worst);
  return worst < 1e-4 ? 0 : 1;
}
