#pragma once
#include <string>

#include "bccspline/image.hpp"

namespace bccspline::cli {

// Where the images of a render go, by option; checked before any rendering so that a typo in an
// extension fails at once.
//   colour: .png the shaded view (RGB over the background), .exr RGBA float
//   error:  .png the 0°…30° black-to-white view with misses in blue, .exr the angles in degrees
//   depth:  .exr only, the ray distance (NaN for misses)
void check_image_path(const std::string& path, const std::string& option, bool float_only = false);
bool is_exr(const std::string& path);

void write_color(const std::string& path, const Image& rgba);
void write_error(const std::string& path, const Image& angles);
void write_depth(const std::string& path, const Image& depth);

}  // namespace bccspline::cli
