#include "camera_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "bccspline/error.hpp"
#include "bccspline/study/camera_placement.hpp"

namespace bccspline::cli {

OptionGroup camera_options() {
  return {"camera options",
          "an explicit camera (--position) or an orbit around --look-at (--azimuth, --elevation, --distance); "
          "without either, azimuth 30, elevation 35 at distance 5, or for a volume the distance that frames it",
          {{"projection", "perspective|orthographic", "perspective (default) or parallel rays"},
           {"position", "X,Y,Z", "where an explicit camera is"},
           {"look-at", "X,Y,Z", "the point looked at (default the origin, or a volume's centre)"},
           {"up", "X,Y,Z", "the up direction of an explicit camera (default +z)"},
           {"azimuth", "DEG", "orbit: the angle in the xy plane from +x towards +y (default 30)"},
           {"elevation", "DEG", "orbit: the angle towards +z, at most 89.9 either way (default 35)"},
           {"distance", "D", "orbit: the distance from the look-at point"},
           {"fov", "DEG", "perspective: the vertical field of view (default 35)"},
           {"view-height", "H", "orthographic: the image's height in world units (default 3.2)"}}};
}

double parse_number(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error(what + " expects a finite number, got '" + text + "'");
  return v;
}

std::array<int, 2> parse_size(const std::string& text) {
  std::size_t x = text.find_first_of("xX");
  auto side = [&](const std::string& part) {
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(part.c_str(), &end, 10);
    if (part.empty() || *end != '\0' || errno == ERANGE || v < 1 || v > 16384)
      throw Error("--size expects W or WxH with whole numbers from 1 to 16384, got '" + text + "'");
    return static_cast<int>(v);
  };
  if (x == std::string::npos) {
    int w = side(text);
    return {w, w};
  }
  return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

namespace {

Vec3 point_option(const Arguments& a, const std::string& name) {
  try {
    auto p = parse_point(a.get(name, ""));
    return {p[0], p[1], p[2]};
  } catch (const Error& e) {
    throw InvalidArgument("--" + name + ": " + e.what());
  }
}

}  // namespace

Camera camera_from(const Arguments& a, const std::optional<Box>& frame) {
  CameraPlacement p;
  if (a.has("projection")) p.projection = a.get("projection", "");
  if (a.has("position")) p.position = point_option(a, "position");
  if (a.has("look-at")) p.look_at = point_option(a, "look-at");
  if (a.has("up")) p.up = point_option(a, "up");
  auto number = [&](const char* name, std::optional<double>& field) {
    if (a.has(name)) field = parse_number(a.get(name, ""), std::string("--") + name);
  };
  number("azimuth", p.azimuth);
  number("elevation", p.elevation);
  number("distance", p.distance);
  number("fov", p.fov);
  number("view-height", p.view_height);
  return place_camera(p, frame, "--");
}

}  // namespace bccspline::cli
