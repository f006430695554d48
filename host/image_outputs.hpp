#pragma once
#include <string>

#include "bccspline/image.hpp"
#include "bccspline/output_files.hpp"

namespace bccspline::cli {

// Where the images of a render go, by option; checked before any rendering so that a typo in an
// extension fails at once.
//   colour: .png the shaded view (RGB over the background), .exr RGBA float
//   error:  .png the 0°…30° black-to-white view with misses in blue, .exr the angles in degrees
//   depth:  .exr only, the ray distance (NaN for misses)
void check_image_path(const std::string& path, const std::string& option, bool float_only = false);
bool is_exr(const std::string& path);

// Throws Error when the two options name one file: the same path, another spelling of it, or
// a link to it. One output would silently replace the other.
void refuse_same_output(const std::string& a, const std::string& option_a, const std::string& b,
                        const std::string& option_b);

// Each writes its image into `out` (under a temporary name); out.commit() puts them in place
// together, so a failed write leaves none of a command's images.
void write_color(OutputFiles& out, const std::string& path, const Image& rgba);
void write_error(OutputFiles& out, const std::string& path, const Image& angles);
void write_depth(OutputFiles& out, const std::string& path, const Image& depth);

}  // namespace bccspline::cli
