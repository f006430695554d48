#pragma once
#include "bccspline/export.hpp"
#include "bccspline/lattice.hpp"
#include <array>

namespace bccspline BCCSPLINE_EXPORT {


enum class Projection { orthographic, perspective };

// A pinhole (perspective) or parallel (orthographic) camera in world coordinates.
//   perspective:  every ray starts at `position`; the image spans `fov_deg` vertically.
//   orthographic: rays are parallel to the view direction and start on the image plane through
//                 `position`; the image spans `view_height` world units vertically.
// Pixels are square: the horizontal extent follows from the image's aspect ratio.
struct Camera {
  Projection projection = Projection::perspective;
  Vec3 position{0.0, 0.0, 6.0};
  Vec3 look_at{0.0, 0.0, 0.0};
  Vec3 up{0.0, 1.0, 0.0};
  double fov_deg = 35.0;
  double view_height = 3.2;

  // A camera on a sphere around `target`: azimuth in the xy plane from +x towards +y, elevation
  // above that plane towards +z (z is up, the axis of Marschner–Lobb), both in degrees.
  // Throws Error for |elevation| ≥ 90 (the view would be parallel to up) or distance ≤ 0.
  static Camera orbit(double azimuth_deg, double elevation_deg, double distance, const Vec3& target = {0.0, 0.0, 0.0});

  // Checks the camera; throws Error naming the bad field (position equal to look-at, up parallel
  // to the view direction, a field of view outside (0, 180), a non-positive view height,
  // non-finite numbers).
  void validate() const;

  // The orthonormal frame of the view: forward (towards look_at), right, and the true up.
  struct Frame {
    Vec3 forward, right, up;
  };
  Frame frame() const;
};

}  // namespace bccspline
