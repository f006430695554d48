#pragma once
#include "bccspline/export.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace bccspline BCCSPLINE_EXPORT {

// Every failure the library reports. The message names the problem; callers need nothing else
// to explain it to a user. The subclasses say what kind of failure it is, so that a caller
// can react to the kind without matching message text.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Bad input from the caller: an unknown name, a value out of range, a lattice a filter does not
// reconstruct, a malformed transfer function or camera.
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

// A file that cannot be read or written, or whose contents are not what its format promises.
class FileError : public Error {
 public:
  using Error::Error;
};

// An allocation the memory at hand cannot satisfy (the host's, under its limits, or the
// device's): the message says how much was asked for and for what, so that a user can judge
// what a smaller problem would need.
class OutOfMemory : public Error {
 public:
  using Error::Error;
};

// An OpenCL or clFFT failure: no platform or device, a refused allocation, a failed call, a
// kernel that does not build. status() is the OpenCL (or clFFT) status code where there is one
// (0 otherwise); build_log() holds the compiler's log for a build failure (empty otherwise).
class DeviceError : public Error {
 public:
  explicit DeviceError(const std::string& message, int status = 0, std::string build_log = {})
      : Error(message), status_(status), build_log_(std::move(build_log)) {}
  int status() const { return status_; }
  const std::string& build_log() const { return build_log_; }

 private:
  int status_;
  std::string build_log_;
};

}  // namespace bccspline
