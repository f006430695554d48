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

void write_color(OutputFiles& out, const std::string& path, const Image& rgba) {
  if (is_exr(path)) return out.add_image(path, rgba);
  // The kernels already composited misses over the background: drop alpha for the view.
  Image rgb(rgba.width, rgba.height, 3);
  for (std::size_t i = 0, n = static_cast<std::size_t>(rgba.width) * rgba.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb.pixels[3 * i + c] = rgba.pixels[4 * i + c];
  out.add_image(path, rgb);
}

void write_error(OutputFiles& out, const std::string& path, const Image& angles) {
  out.add_image(path, is_exr(path) ? angles : angular_error_view(angles));
}

void write_depth(OutputFiles& out, const std::string& path, const Image& depth) { out.add_image(path, depth); }

}  // namespace bccspline::cli
