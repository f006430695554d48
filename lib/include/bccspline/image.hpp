#pragma once
#include "bccspline/export.hpp"
#include <cstddef>
#include <vector>

namespace bccspline BCCSPLINE_EXPORT {

// A float image: `channels` interleaved values per pixel, rows top to bottom, x fastest.
// Colour images hold display values in [0, 1]; data images (depth, angles) hold raw numbers,
// NaN where a pixel has no value (a ray that missed).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> pixels;

  Image() = default;
  Image(int w, int h, int c, float fill = 0.0f)
      : width(w), height(h), channels(c), pixels(static_cast<std::size_t>(w) * h * c, fill) {}

  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * width + x) * channels;
  }
  float& at(int x, int y, int c) { return pixels[offset(x, y) + c]; }
  float at(int x, int y, int c) const { return pixels[offset(x, y) + c]; }
};

}  // namespace bccspline
