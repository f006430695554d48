#pragma once
#include <vector>

#include "option.hpp"

namespace bccspline::cli {

// The options several commands take with one meaning, each declared once here with its help.
//
// The common options: a command takes those it lists in its group "common options"
// (common_options below), and the overview (`bccspline --help`) shows each with the commands
// that take it.
Option device_option();        // --device SEL
Option quiet_option();         // --quiet
Option table_size_option();    // --table-size N
Option table_method_option();  // --table-method M
Option method_option();        // --method M (its help names the filters with an exact method)

// Every common option, in the overview's order.
std::vector<Option> all_common_options();

// The group "common options" of a command's --help, holding `options`.
OptionGroup common_options(std::vector<Option> options);

// Shared by a few commands, which list them among their own options.
Option lattice_option();     // --lattice bcc|cc
Option prefilter_option();   // --prefilter none|interp|quasi
Option boundary_option();    // --boundary mirror|extrapolate
Option neighbours_option();  // --neighbours table|filter
Option json_option();        // --json

}  // namespace bccspline::cli
