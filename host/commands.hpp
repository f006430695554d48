#pragma once
#include <string>
#include <vector>

namespace bccspline::cli {

// Each subcommand takes its own arguments (after the command name) and returns the exit code.
int run_devices(const std::vector<std::string>& args);
int run_filters(const std::vector<std::string>& args);
int run_kernel(const std::vector<std::string>& args);

}  // namespace bccspline::cli
