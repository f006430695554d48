#include "bccspline/study/render_defaults.hpp"

#include "bccspline/error.hpp"

namespace bccspline {

void apply_render_defaults(RenderOptions& options, const Signal* signal, const Volume* samples, bool given_iso,
                           bool given_transfer, const std::string& iso_option) {
  const bool dvr = options.mode == RenderMode::dvr;
  if (signal) {
    if (!given_iso) options.iso_value = signal->iso_value();
    options.bounds = Box{};  // an analytic signal is defined on [−1, 1]³ only
    if (dvr && !given_transfer) {
      const auto [lo, hi] = signal->range();
      options.transfer = TransferFunction::for_range(lo, hi);
    }
  } else if (samples) {
    if (!dvr && !given_iso) throw InvalidArgument("a volume of data in isosurface mode needs " + iso_option + " (the isovalue)");
    if (dvr && !given_transfer)
      options.transfer = TransferFunction::from_histogram(samples->samples.data(), samples->samples.size());
  } else {
    throw InvalidArgument("render defaults need a signal or a volume of samples");
  }
}

}  // namespace bccspline
