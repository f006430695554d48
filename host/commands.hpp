#pragma once
#include <string>
#include <vector>

namespace bccspline::cli {

// Each subcommand takes its own arguments (after the command name) and returns the exit code.
int run_devices(const std::vector<std::string>& args);
int run_calibrate(const std::vector<std::string>& args);
int run_filters(const std::vector<std::string>& args);
int run_kernel(const std::vector<std::string>& args);
int run_info(const std::vector<std::string>& args);
int run_convert(const std::vector<std::string>& args);
int run_downsample(const std::vector<std::string>& args);
int run_error(const std::vector<std::string>& args);
int run_reconstruct(const std::vector<std::string>& args);
int run_render(const std::vector<std::string>& args);
int run_figures(const std::vector<std::string>& args);
int run_spectrum(const std::vector<std::string>& args);

}  // namespace bccspline::cli
