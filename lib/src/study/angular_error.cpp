#include "bccspline/study/angular_error.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "study/native_device.hpp"

namespace bccspline {

Image angular_error_image(Context& context, const RenderResult& frame, const Signal& signal) {
  const Image& hits = frame.hits;
  const Image& gradients = frame.gradients;
  if (hits.pixels.empty() || hits.channels != 3 || gradients.channels != 3 || gradients.width != hits.width ||
      gradients.height != hits.height || gradients.pixels.size() != hits.pixels.size())
    throw InvalidArgument("an angular-error image needs a frame rendered with RenderOptions::surface_outputs "
                          "(its hits and gradients)");
  const std::size_t pixels = static_cast<std::size_t>(hits.width) * hits.height;
  if (pixels > 0xffffffffu) throw InvalidArgument("the frame has more pixels than a uint counts");
  Image angles(hits.width, hits.height, 1);

  detail::NativeDevice device(context);
  cl::Kernel k = device.kernel(study_kernels::angular_error_cl, "angular_error");
  cl::Buffer in_hits = device.buffer(CL_MEM_READ_ONLY, hits.pixels.size() * sizeof(float), "the hit positions",
                                     hits.pixels.data());
  cl::Buffer in_gradients = device.buffer(CL_MEM_READ_ONLY, gradients.pixels.size() * sizeof(float),
                                          "the gradients at the hits", gradients.pixels.data());
  cl::Buffer out = device.buffer(CL_MEM_WRITE_ONLY, pixels * sizeof(float), "the angular errors");
  detail::set_args(k, static_cast<cl_int>(signal.kind()), in_hits, in_gradients, out, static_cast<cl_uint>(pixels));
  detail::run(device.queue, k, cl::NDRange(pixels));
  detail::read(device.queue, out, angles.pixels, "the angular errors");
  return angles;
}

ErrorStatistics error_statistics(const Image& angles) {
  ErrorStatisticsAccumulator all;
  all.add(angles);
  return all.statistics();
}

void ErrorStatisticsAccumulator::add(const Image& angles) {
  for (float a : angles.pixels)
    if (std::isfinite(a)) {
      angles_.push_back(a);
      total_ += a;
    }
}

ErrorStatistics ErrorStatisticsAccumulator::statistics() {
  ErrorStatistics s;
  s.hits = angles_.size();
  if (angles_.empty()) return s;
  s.mean_deg = total_ / static_cast<double>(angles_.size());
  std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(angles_.size())));
  std::size_t k = std::min(angles_.size() - 1, rank == 0 ? 0 : rank - 1);
  // Floats order as the doubles they convert to: the k-th is the same value either way.
  std::nth_element(angles_.begin(), angles_.begin() + static_cast<std::ptrdiff_t>(k), angles_.end());
  s.p95_deg = angles_[k];
  return s;
}

Image angular_error_view(const Image& angles, double white_deg, const std::array<float, 3>& background) {
  if (angles.channels != 1) throw InvalidArgument("an angular-error image has one channel");
  if (!(white_deg > 0.0)) throw InvalidArgument("the angle mapped to white must be positive");
  Image view(angles.width, angles.height, 3);
  for (int y = 0; y < angles.height; ++y)
    for (int x = 0; x < angles.width; ++x) {
      float a = angles.at(x, y, 0);
      for (int c = 0; c < 3; ++c)
        view.at(x, y, c) = std::isfinite(a) ? static_cast<float>(std::min(1.0, std::max(0.0, a / white_deg)))
                                            : background[c];
    }
  return view;
}

}  // namespace bccspline
