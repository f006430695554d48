#pragma once
#include <stdexcept>
#include <string>

namespace bccspline {

// Every failure the library reports: bad input, no OpenCL platform, an unknown device,
// a kernel build failure (with its log), an allocation the device refuses.
// The message names the problem; callers need nothing else to explain it to a user.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace bccspline
