#pragma once
#include "bccspline/camera.hpp"
#include "bccspline/study/export.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

// The view the figures use: perspective from azimuth 30°, elevation 35°, distance 5, field of
// view 35°.
Camera default_camera();

}  // namespace bccspline
