#include "bccspline/study/figures_camera.hpp"

namespace bccspline {

Camera default_camera() {
  // Close enough that the surface of Marschner–Lobb (|z| < 0.4 over the square [−1, 1]²) fills
  // the frame, far enough that the square's corners stay in it.
  Camera c = Camera::orbit(30.0, 35.0, 5.0);
  c.fov_deg = 35.0;
  return c;
}

}  // namespace bccspline
