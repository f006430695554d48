#include "render/dvr_method_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bccspline/error.hpp"
#include "bccspline/render.hpp"
#include "core/median.hpp"

namespace bccspline::detail {
namespace {

constexpr int kFirstSide = 64, kLastSide = 512;
constexpr double kLongEnough = 0.05;  // seconds of the faster frame
constexpr int kFrames = 3;

// A blob with ripples over [−1, 1]³, so that the rays meet empty space, a veil and a core.
Volume smooth_volume(const Filter& filter) {
  const int n = filter.lattice() == Lattice::bcc ? 32 : 40;
  return Volume::sample(filter.lattice(), {n, n, n}, 2.0 / n, {-1.0, -1.0, -1.0}, [](double x, double y, double z) {
    return std::exp(-2.0 * (x * x + y * y + z * z)) + 0.1 * std::sin(6 * x) * std::sin(5 * y) * std::sin(4 * z);
  });
}

}  // namespace

double measure_dvr_table_over_exact(Context& context, const Filter& filter) {
  if (!filter.has_exact_method() || filter.piecewise_constant())
    throw InvalidArgument("filter " + filter.name() + " has no analytic DVR shading by the exact method to measure");
  const Volume volume = smooth_volume(filter);
  const auto [lo, hi] = std::minmax_element(volume.samples.begin(), volume.samples.end());
  Renderer by_table(context, filter, volume, KernelMethod::table), exact(context, filter, volume, KernelMethod::exact);
  RenderOptions options;
  options.mode = RenderMode::dvr;
  options.transfer = TransferFunction::for_range(*lo, *hi);
  const Camera camera = framing_camera(volume_box(volume));
  for (int side = kFirstSide;; side *= 2) {
    options.width = options.height = side;
    by_table.render(camera, options);
    exact.render(camera, options);
    std::vector<double> table_t, exact_t;
    for (int i = 0; i < kFrames; ++i) {
      table_t.push_back(by_table.render(camera, options).seconds);
      exact_t.push_back(exact.render(camera, options).seconds);
    }
    const double t = median(table_t), e = median(exact_t);
    if (std::min(t, e) >= kLongEnough || side >= kLastSide) return t / e;
  }
}

}  // namespace bccspline::detail
