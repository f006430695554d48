#include "bccspline/camera.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "bccspline/error.hpp"
#include "core/constants.hpp"
#include "core/format_number.hpp"

namespace bccspline {
namespace {

using detail::kPi;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Vec3 scaled(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }

bool finite(const Vec3& a) { return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]); }

std::string text(const Vec3& a) {
  return detail::format_number(a[0]) + "," + detail::format_number(a[1]) + "," + detail::format_number(a[2]);
}

}  // namespace

Camera Camera::orbit(double azimuth_deg, double elevation_deg, double distance, const Vec3& target) {
  if (!std::isfinite(azimuth_deg)) throw InvalidArgument("camera azimuth must be a finite number of degrees");
  // The orbit keeps z up, which a view closer to vertical than validate() allows (the angle
  // between view and up below 1e-3 rad, 0.057°) leaves undefined: say so of the elevation given,
  // not of an up vector the caller never gave.
  if (!(std::fabs(elevation_deg) <= 89.9)) {
    // Digits enough that 89.9999999 does not read as 90.
    char given[32];
    std::snprintf(given, sizeof given, "%.10g", elevation_deg);
    throw InvalidArgument(std::string("camera elevation ") + given +
                          "° is out of range: it must lie between −89.9° and 89.9° (z is up)");
  }
  if (!(distance > 0.0) || !std::isfinite(distance))
    throw InvalidArgument("camera distance " + detail::format_number(distance) + " must be positive");
  double az = azimuth_deg * kPi / 180.0, el = elevation_deg * kPi / 180.0;
  Camera c;
  c.look_at = target;
  c.position = {target[0] + distance * std::cos(el) * std::cos(az), target[1] + distance * std::cos(el) * std::sin(az),
                target[2] + distance * std::sin(el)};
  c.up = {0.0, 0.0, 1.0};
  return c;
}

void Camera::validate() const {
  if (!finite(position)) throw InvalidArgument("camera position " + text(position) + " is not finite");
  if (!finite(look_at)) throw InvalidArgument("camera look-at point " + text(look_at) + " is not finite");
  if (!finite(up)) throw InvalidArgument("camera up vector " + text(up) + " is not finite");
  Vec3 view = sub(look_at, position);
  double d = norm(view);
  if (!(d > 1e-9)) throw InvalidArgument("camera position and look-at point coincide (" + text(position) + ")");
  if (!(norm(up) > 1e-9)) throw InvalidArgument("camera up vector is zero");
  // sin of the angle between view and up; below ~0.06° the frame is numerically meaningless.
  if (norm(cross(view, up)) / (d * norm(up)) < 1e-3)
    throw InvalidArgument("camera up vector " + text(up) + " is parallel to the view direction");
  if (projection == Projection::perspective && !(fov_deg > 0.0 && fov_deg < 180.0))
    throw InvalidArgument("camera field of view " + detail::format_number(fov_deg) + "° must lie strictly between 0° and 180°");
  if (projection == Projection::orthographic && !(view_height > 0.0 && std::isfinite(view_height)))
    throw InvalidArgument("orthographic view height " + detail::format_number(view_height) + " must be positive");
}

Camera::Frame Camera::frame() const {
  validate();
  Vec3 f = sub(look_at, position);
  f = scaled(f, 1.0 / norm(f));
  Vec3 r = cross(f, up);
  r = scaled(r, 1.0 / norm(r));
  Vec3 u = cross(r, f);
  return {f, r, u};
}

}  // namespace bccspline
