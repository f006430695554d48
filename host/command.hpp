#pragma once
#include <string>
#include <vector>

#include "option.hpp"

namespace bccspline::cli {

// A subcommand of the program, described where it is implemented (host/command_*.cpp): main.cpp
// runs it, usage.cpp prints its help from this description, and its options are parsed by
// Arguments from the same `options`.
struct Command {
  std::string name;
  // Takes the arguments after the command's name and returns the exit code.
  int (*run)(const std::vector<std::string>& args);
  // The forms of the command, one a line, without the leading "bccspline ".
  std::string synopsis;
  // What it does, one or two lines (the overview shows it too).
  std::string summary;
  // Every option it takes, under the headings of its --help; the common options (shared_options.hpp)
  // under the heading "common options".
  std::vector<OptionGroup> options;
  // A paragraph its --help adds after the summary (may be empty).
  std::string notes;
};

}  // namespace bccspline::cli
