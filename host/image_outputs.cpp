#include "image_outputs.hpp"

#include <cctype>
#include <filesystem>

#include "bccspline/error.hpp"
#include "bccspline/image_io.hpp"
#include "bccspline/study/angular_error.hpp"

namespace bccspline::cli {
namespace {

std::string lower_extension(const std::string& path) {
  std::size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

bool is_exr(const std::string& path) { return lower_extension(path) == ".exr"; }

void check_image_path(const std::string& path, const std::string& option, bool float_only) {
  if (path.empty()) throw Error(option + " needs a file name");
  std::string e = lower_extension(path);
  if (float_only && e != ".exr")
    throw Error(option + " '" + path + "': depth is float data, written as .exr only");
  if (e != ".png" && e != ".exr")
    throw Error(option + " '" + path + "': unknown image extension '" + e + "' (expected .png or .exr)");
}

void refuse_same_output(const std::string& a, const std::string& option_a, const std::string& b,
                        const std::string& option_b) {
  namespace fs = std::filesystem;
  // Existing files: equivalent() compares device and inode (hard and symbolic links count). New
  // ones: the paths with every existing folder and link resolved ("./x", "d/../x", "link/x").
  auto resolved = [](const std::string& p) {
    std::error_code e;
    fs::path absolute = fs::absolute(p, e).lexically_normal();
    fs::path r = fs::weakly_canonical(absolute, e);
    return e ? absolute : r;
  };
  std::error_code error;
  bool both_exist = fs::exists(a, error) && fs::exists(b, error);
  if (both_exist ? fs::equivalent(a, b, error) : resolved(a) == resolved(b))
    throw Error(option_a + " '" + a + "' and " + option_b + " '" + b + "' name the same file: give each output its own name");
}

RenderImages::RenderImages(OutputFiles& out, int width, int height, const std::string& color, const std::string& error,
                           const std::string& depth)
    : out_(out), color_(color), error_(error), depth_(depth) {
  //   colour: .png the shaded view (RGB over the background), .exr RGBA float
  //   error:  .png the 0°…30° black-to-white view with misses in blue, .exr the angles in degrees
  //   depth:  .exr only, the ray distance (NaN for misses)
  if (!color_.empty()) color_index_ = out_.begin_image(color_, width, height, is_exr(color_) ? 4 : 3);
  if (!error_.empty()) error_index_ = out_.begin_image(error_, width, height, is_exr(error_) ? 1 : 3);
  if (!depth_.empty()) depth_index_ = out_.begin_image(depth_, width, height, 1);
}

void RenderImages::add(const RenderResult& band, const Image* angles) {
  if (!color_.empty()) {
    if (is_exr(color_)) {
      out_.add_rows(color_index_, band.color);
    } else {
      // The kernels already composited misses over the background: drop alpha for the view.
      const Image& rgba = band.color;
      Image rgb(rgba.width, rgba.height, 3);
      for (std::size_t i = 0, n = static_cast<std::size_t>(rgba.width) * rgba.height; i < n; ++i)
        for (int c = 0; c < 3; ++c) rgb.pixels[3 * i + c] = rgba.pixels[4 * i + c];
      out_.add_rows(color_index_, rgb);
    }
  }
  if (!error_.empty()) {
    if (!angles) throw Error("an error image needs the angular errors of every band");
    out_.add_rows(error_index_, is_exr(error_) ? *angles : angular_error_view(*angles));
  }
  if (!depth_.empty()) out_.add_rows(depth_index_, band.depth);
}

}  // namespace bccspline::cli
