#pragma once
#include <string>
#include <vector>

namespace bccspline::cli {

// One command-line option, declared once in the file of the command that takes it (or, for the
// options several commands share, in shared_options.cpp, volume_options.cpp, camera_options.cpp).
// Everything else follows from the declaration: the options Arguments accepts and whether each
// takes a value, the option lists of the usage text (usage.cpp), and what
// tests/cli/options_documented.sh checks docs/cli.md against.
struct Option {
  // The long name, without the leading "--".
  std::string name;
  // The value as the usage text shows it ("N", "iso|dvr", "X,Y,Z"), without blanks; empty for a
  // flag, which takes no value.
  std::string value;
  // What it does, with its default: one line of text, which the usage text wraps.
  std::string help;
  // The one-letter spelling ('o' for -o, the usual spelling of --output), or 0 for none.
  char short_name = 0;

  bool is_flag() const { return value.empty(); }
};

// The options a command's --help lists under one heading ("options:", "raw options:", …).
struct OptionGroup {
  std::string title;
  // A line shown between the heading and the options (may be empty).
  std::string note;
  std::vector<Option> options;
};

}  // namespace bccspline::cli
