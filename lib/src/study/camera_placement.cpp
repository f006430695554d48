#include "bccspline/study/camera_placement.hpp"

#include "bccspline/error.hpp"
#include "bccspline/study/figures_camera.hpp"

namespace bccspline {

Camera place_camera(const CameraPlacement& p, const std::optional<Box>& frame, const std::string& option_prefix) {
  const std::string& o = option_prefix;
  const bool explicit_camera = p.position.has_value();
  if (explicit_camera && (p.azimuth || p.elevation || p.distance))
    throw InvalidArgument(o + "position and " + o + "azimuth/" + o + "elevation/" + o +
                          "distance both place the camera: give one or the other");
  if (p.up && !explicit_camera) throw InvalidArgument(o + "up needs " + o + "position (orbit cameras keep z up)");
  const Camera defaults = default_camera();
  Camera c = defaults;
  if (p.fov) c.fov_deg = *p.fov;
  const double azimuth = p.azimuth.value_or(30.0), elevation = p.elevation.value_or(35.0);
  const Vec3 target = p.look_at.value_or(Vec3{0.0, 0.0, 0.0});
  if (frame && !explicit_camera && !p.distance) {
    // A volume of any extent and origin: look at its centre from the distance that fits it. A
    // field of view outside (0°, 180°) frames with the default one and is refused by validate()
    // below, which names the value given.
    const bool fov_ok = c.fov_deg > 0.0 && c.fov_deg < 180.0;
    Camera framed = framing_camera(*frame, azimuth, elevation, fov_ok ? c.fov_deg : defaults.fov_deg);
    if (p.look_at) {
      // Keep the framing distance and direction, centred on the point asked for.
      for (int i = 0; i < 3; ++i) framed.position[i] += target[i] - framed.look_at[i];
      framed.look_at = target;
    }
    c.position = framed.position;
    c.look_at = framed.look_at;
    c.up = framed.up;
    c.view_height = framed.view_height;
  } else if (explicit_camera) {
    c.position = *p.position;
    c.look_at = target;
    c.up = p.up.value_or(Vec3{0.0, 0.0, 1.0});
  } else {
    const Camera orbit = Camera::orbit(azimuth, elevation, p.distance.value_or(5.0), target);
    c.position = orbit.position;
    c.look_at = orbit.look_at;
    c.up = orbit.up;
  }
  const std::string projection = p.projection.value_or("perspective");
  if (projection == "perspective") c.projection = Projection::perspective;
  else if (projection == "orthographic" || projection == "ortho") c.projection = Projection::orthographic;
  else throw InvalidArgument(o + "projection expects perspective or orthographic, got '" + projection + "'");
  if (p.view_height) c.view_height = *p.view_height;
  c.validate();
  return c;
}

}  // namespace bccspline
