#pragma once
#include "bccspline/export.hpp"
#include <string>

namespace bccspline BCCSPLINE_EXPORT {

// The library's version, "MAJOR.MINOR.PATCH".
std::string version();

}  // namespace bccspline
