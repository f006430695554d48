#include "bccspline/version.hpp"

namespace bccspline {

std::string version() { return BCCSPLINE_VERSION; }

}  // namespace bccspline
