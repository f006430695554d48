#pragma once
#include <optional>
#include <string>

#include "bccspline/camera.hpp"
#include "bccspline/render.hpp"
#include "bccspline/study/export.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

// The camera of `bccspline render`'s options and of the Python package's render() keywords of
// the same names, by one set of rules for both:
//   projection            "perspective" (default), "orthographic" or "ortho"
//   position, look_at, up an explicit camera (look_at defaults to the origin, up to +z), or
//   azimuth, elevation, distance  an orbit around look_at (default_camera's 30°, 35°, 5)
//   fov                   perspective: vertical field of view (default 35°)
//   view_height           orthographic: image height in world units
// Without a placement, default_camera()'s view. With `frame` (a volume's box) and neither
// position nor distance, the camera frames the box instead (framing_camera): it looks at the
// box's centre, or at look_at keeping that distance and direction, from azimuth and elevation.
struct CameraPlacement {
  std::optional<std::string> projection;
  std::optional<Vec3> position, look_at, up;
  std::optional<double> azimuth, elevation, distance, fov, view_height;
};

// The placed and validated camera. InvalidArgument for contradictory options (position with an
// orbit's azimuth, elevation or distance; up without position), an unknown projection and a
// camera that validate() refuses; the options are named with `option_prefix` before them ("--"
// on the command line, nothing in Python).
Camera place_camera(const CameraPlacement& placement, const std::optional<Box>& frame = std::nullopt,
                    const std::string& option_prefix = "");

}  // namespace bccspline
