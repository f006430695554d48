#pragma once
#include <string>

namespace bccspline {

// The library's version, "MAJOR.MINOR.PATCH".
std::string version();

}  // namespace bccspline
