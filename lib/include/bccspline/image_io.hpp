#pragma once
#include "bccspline/export.hpp"
#include <string>

#include "bccspline/image.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// Image files through OpenImageIO, the format chosen by the extension (case-insensitive):
//   .png  8 bits per channel, for views: values clamped to [0, 1] and rounded (NaN → 0)
//   .exr  32-bit float, for data (depth, angles): values as they are, NaN kept
// 1, 2, 3 or 4 channels (Y, YA, RGB, RGBA). The file is written under a temporary name in the
// same folder and renamed when complete, so a failure never leaves a partial file behind.
// Throws Error for another extension, an empty image, or a failed write (with OIIO's reason).
void write_image(const std::string& path, const Image& image);

// Reads any file OpenImageIO can read, as floats (8-bit files scaled to [0, 1]).
Image read_image(const std::string& path);

}  // namespace bccspline
