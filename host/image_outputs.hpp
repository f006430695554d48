#pragma once
#include <string>

#include "bccspline/image.hpp"
#include "bccspline/advanced/output_files.hpp"
#include "bccspline/render.hpp"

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

// The images of one render, written into `out` (under temporary names) a band of rows at a time
// as the bands are rendered, so that no image is ever held whole; out.commit() then puts them in
// place together, so a failed write leaves none of a command's images. An empty path: that
// image is not written.
class RenderImages {
 public:
  RenderImages(OutputFiles& out, int width, int height, const std::string& color, const std::string& error,
               const std::string& depth);
  // The next rows: the band's colour and depth, and its angular errors (when an error image is
  // written).
  void add(const RenderResult& band, const Image* angles);

 private:
  OutputFiles& out_;
  std::string color_, error_, depth_;
  std::size_t color_index_ = 0, error_index_ = 0, depth_index_ = 0;
};

}  // namespace bccspline::cli
