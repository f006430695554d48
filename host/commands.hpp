#pragma once
#include "command.hpp"

namespace bccspline::cli {

// Each subcommand, as its file (host/command_<name>.cpp) describes it; built on first use, so
// that a description may ask the library (the filters with an exact method) without depending
// on the order of static initialisation.
const Command& devices_command();
const Command& filters_command();
const Command& calibrate_command();
const Command& kernel_command();
const Command& error_command();
const Command& spectrum_command();
const Command& reconstruct_command();
const Command& info_command();
const Command& convert_command();
const Command& downsample_command();
const Command& render_command();
const Command& figures_command();
const Command& version_command();

}  // namespace bccspline::cli
