#pragma once
#include <cstdio>
#include <vector>

#include "command.hpp"

namespace bccspline::cli {

// `bccspline --help`: every command's forms and summary, then the common options with the
// commands that take each.
void print_overview(std::FILE* out, const std::vector<const Command*>& commands);

// `bccspline <command> --help`: its forms, summary and notes, then every option it takes under
// the headings of its groups ("options:", "raw options:", …, "common options:"), each option on
// a line of its own that starts with two blanks and the option ("  --size W[xH]  …"; the help
// wraps onto lines indented further), which tests/cli/declared_options.sh reads back.
void print_usage(std::FILE* out, const Command& command);

}  // namespace bccspline::cli
