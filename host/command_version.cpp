#include <cstdio>

#include "bccspline/version.hpp"
#include "commands.hpp"

namespace bccspline::cli {
namespace {

// Any arguments are ignored, as they always were.
int run_version(const std::vector<std::string>&) {
  std::printf("bccspline %s\n", version().c_str());
  return 0;
}

}  // namespace

const Command& version_command() {
  static const Command command{"version", run_version, "version", "print the library version", {}, ""};
  return command;
}

}  // namespace bccspline::cli
