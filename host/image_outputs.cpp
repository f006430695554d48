#include "image_outputs.hpp"

#include <cctype>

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

void write_color(const std::string& path, const Image& rgba) {
  if (is_exr(path)) return write_image(path, rgba);
  // The kernels already composited misses over the background: drop alpha for the view.
  Image rgb(rgba.width, rgba.height, 3);
  for (std::size_t i = 0, n = static_cast<std::size_t>(rgba.width) * rgba.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb.pixels[3 * i + c] = rgba.pixels[4 * i + c];
  write_image(path, rgb);
}

void write_error(const std::string& path, const Image& angles) {
  write_image(path, is_exr(path) ? angles : angular_error_view(angles));
}

void write_depth(const std::string& path, const Image& depth) { write_image(path, depth); }

}  // namespace bccspline::cli
