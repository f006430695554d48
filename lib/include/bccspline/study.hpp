#pragma once
// Umbrella header of the study library (target bccspline::study): what the paper's comparison
// needs beyond the library itself. The analytic test signals (sampled on the device) and the
// angular error of a rendered surface against their exact gradients, the plain C++ reference
// path the tests compare the device with, the error figures, contact sheets and the camera of
// the figures.
#include "bccspline/bccspline.hpp"
#include "bccspline/study/angular_error.hpp"
#include "bccspline/study/brain.hpp"
#include "bccspline/study/contact_sheet.hpp"
#include "bccspline/study/error_figures.hpp"
#include "bccspline/study/camera_placement.hpp"
#include "bccspline/study/figures_camera.hpp"
#include "bccspline/study/render_defaults.hpp"
#include "bccspline/study/reference.hpp"
#include "bccspline/study/signal.hpp"
#include "bccspline/study/spectrum_table.hpp"
