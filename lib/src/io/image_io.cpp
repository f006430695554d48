#include "bccspline/image_io.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <unistd.h>

#include "bccspline/error.hpp"

namespace bccspline {
namespace {

std::string extension(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// A name next to `path` (same folder, so rename() stays on one file system), hidden, unique
// within this process and across processes, keeping the extension OIIO chooses the format by.
std::string temporary_name(const std::string& path, const std::string& ext) {
  static std::atomic<unsigned> counter{0};
  std::size_t slash = path.find_last_of('/');
  std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + base + ".tmp" + std::to_string(getpid()) + "-" + std::to_string(counter++) + ext;
}

}  // namespace

void write_image(const std::string& path, const Image& image) {
  std::string ext = extension(path);
  bool png = ext == ".png", exr = ext == ".exr";
  if (!png && !exr)
    throw InvalidArgument("cannot write image '" + path + "': unknown extension '" + ext + "' (expected .png or .exr)");
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
    throw InvalidArgument("cannot write image '" + path + "': the image is empty or malformed");

  OIIO::ImageSpec spec(image.width, image.height, image.channels, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  if (exr) spec.attribute("compression", "zip");
  std::string tmp = temporary_name(path, ext);
  auto out = OIIO::ImageOutput::create(tmp);
  if (!out) throw FileError("cannot write image '" + path + "': " + OIIO::geterror());
  if (!out->open(tmp, spec)) {
    std::string why = out->geterror();
    throw FileError("cannot write image '" + path + "': " + why);
  }
  bool ok;
  if (png) {
    std::vector<unsigned char> bytes(image.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      float v = image.pixels[i];
      v = std::isnan(v) ? 0.0f : std::min(1.0f, std::max(0.0f, v));
      bytes[i] = static_cast<unsigned char>(std::lround(v * 255.0f));
    }
    ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
  }
  std::string why = ok ? "" : out->geterror();
  ok = out->close() && ok;
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
    why = "renaming the finished file failed";
    ok = false;
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw FileError("cannot write image '" + path + "': " + (why.empty() ? out->geterror() : why));
  }
}

Image read_image(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw FileError("cannot read image '" + path + "': " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image(spec.width, spec.height, spec.nchannels);
  bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
  std::string why = ok ? "" : in->geterror();
  in->close();
  if (!ok) throw FileError("cannot read image '" + path + "': " + why);
  return image;
}

}  // namespace bccspline
