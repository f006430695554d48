#pragma once
#include "bccspline/study/export.hpp"
#include <array>
#include <cstddef>
#include <vector>

#include "bccspline/image.hpp"
#include "bccspline/render.hpp"
#include "bccspline/study/signal.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

class Context;

// The angular-error image of a rendered isosurface: at every hit of `frame` (rendered with
// RenderOptions::surface_outputs), the angle in degrees between ∇f̃ (RenderResult::gradients)
// and the signal's exact gradient at the hit (RenderResult::hits), as atan2(|a×b|, a·b) in
// single precision on the device of `context` (cl/study/angular_error.cl); NaN where the ray
// missed. One channel, the frame's size. Throws InvalidArgument for a frame without surface
// outputs.
Image angular_error_image(Context& context, const RenderResult& frame, const Signal& signal);

// Statistics of the angular error over the pixels whose ray hit the surface.
struct ErrorStatistics {
  std::size_t hits = 0;
  double mean_deg = 0.0;
  double p95_deg = 0.0;  // the value at rank ⌈0.95·n⌉ of the sorted angles
};
// Statistics of the finite pixels of an angle image.
ErrorStatistics error_statistics(const Image& angles);

// The same statistics gathered a band of rows at a time, for a frame rendered and written in
// bands: add() each band's angle image, top to bottom; statistics() is then error_statistics
// of the whole image, exactly. Holds the finite angles only (4 bytes a hit), not the image.
class ErrorStatisticsAccumulator {
 public:
  void add(const Image& angles);
  // May reorder the angles held (a selection for the p95); add() may follow.
  ErrorStatistics statistics();

 private:
  std::vector<float> angles_;
  double total_ = 0.0;  // summed in the order added, as error_statistics sums
};

// The view of an angular-error image: 0° black, `white_deg` and above white, pixels without a
// value in `background` (a blue, distinct from every grey).
Image angular_error_view(const Image& angles, double white_deg = 30.0,
                         const std::array<float, 3>& background = {0.12f, 0.2f, 0.42f});

}  // namespace bccspline
