#pragma once
#include <optional>
#include <string>

#include "arguments.hpp"
#include "bccspline/camera.hpp"
#include "bccspline/render.hpp"
#include "option.hpp"

namespace bccspline::cli {

// The options that place the camera, the group "camera options" of a command's --help (each
// declared with its help in camera_options.cpp): an explicit camera (--position, --look-at, --up)
// or an orbit around --look-at (--azimuth, --elevation, --distance), and the projection.
// Without any placement the default view (azimuth 30°, elevation 35°, distance 5) is used; with
// `frame` (a volume's box) and neither --position nor --distance, the camera frames the box
// instead: it looks at the box's centre (or --look-at) from --azimuth/--elevation (default 30°,
// 35°) at the distance where the box fills the view.
OptionGroup camera_options();
// Builds and validates the camera; throws Error naming the option and its value.
bccspline::Camera camera_from(const Arguments& args, const std::optional<bccspline::Box>& frame = std::nullopt);

// "W" or "WxH" (a square image for "W"); throws Error naming --size and the text.
std::array<int, 2> parse_size(const std::string& text);
// A finite number; throws Error naming the option.
double parse_number(const std::string& text, const std::string& what);

}  // namespace bccspline::cli
