#include "camera_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "bccspline/error.hpp"
#include "bccspline/study/figures_camera.hpp"

namespace bccspline::cli {

std::set<std::string> camera_value_options() {
  return {"projection", "position", "look-at", "up", "azimuth", "elevation", "distance", "fov", "view-height"};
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
  bool explicit_camera = a.has("position");
  bool orbit = a.has("azimuth") || a.has("elevation") || a.has("distance");
  if (explicit_camera && orbit)
    throw Error("--position and --azimuth/--elevation/--distance both place the camera: give one or the other");
  if (a.has("up") && !explicit_camera) throw Error("--up needs --position (orbit cameras keep z up)");
  const Camera defaults = default_camera();
  Camera c = defaults;
  if (a.has("fov")) c.fov_deg = parse_number(a.get("fov", ""), "--fov");
  const double az = a.has("azimuth") ? parse_number(a.get("azimuth", ""), "--azimuth") : 30.0;
  const double el = a.has("elevation") ? parse_number(a.get("elevation", ""), "--elevation") : 35.0;
  Vec3 target = a.has("look-at") ? point_option(a, "look-at") : Vec3{0.0, 0.0, 0.0};
  if (frame && !explicit_camera && !a.has("distance")) {
    // A volume of any extent and origin: look at its centre from the distance that fits it. A
    // field of view outside (0°, 180°) frames with the default one and is refused by validate()
    // below, which names the value given.
    const bool fov_ok = c.fov_deg > 0.0 && c.fov_deg < 180.0;
    Camera framed = framing_camera(*frame, az, el, fov_ok ? c.fov_deg : defaults.fov_deg);
    if (a.has("look-at")) {
      // Keep the framing distance and direction, centred on the point asked for.
      for (int i = 0; i < 3; ++i) framed.position[i] += target[i] - framed.look_at[i];
      framed.look_at = target;
    }
    c.position = framed.position;
    c.look_at = framed.look_at;
    c.up = framed.up;
    c.view_height = framed.view_height;
  } else if (explicit_camera) {
    c.position = point_option(a, "position");
    c.look_at = target;
    c.up = a.has("up") ? point_option(a, "up") : Vec3{0.0, 0.0, 1.0};
  } else {
    double d = a.has("distance") ? parse_number(a.get("distance", ""), "--distance") : 5.0;
    Camera o = Camera::orbit(az, el, d, target);
    c.position = o.position;
    c.look_at = o.look_at;
    c.up = o.up;
  }
  std::string projection = a.get("projection", "perspective");
  if (projection == "perspective") c.projection = Projection::perspective;
  else if (projection == "orthographic" || projection == "ortho") c.projection = Projection::orthographic;
  else throw Error("--projection expects perspective or orthographic, got '" + projection + "'");
  if (a.has("view-height")) c.view_height = parse_number(a.get("view-height", ""), "--view-height");
  c.validate();
  return c;
}

}  // namespace bccspline::cli
