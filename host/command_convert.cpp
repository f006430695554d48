#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {

// Usage: kCommands in host/main.cpp.
int run_convert(const std::vector<std::string>& args) {
  // Arguments knows only long options; -o is the usual spelling of --output.
  std::vector<std::string> tokens = args;
  for (std::string& t : tokens)
    if (t == "-o") t = "--output";
  std::set<std::string> options = volume_value_options();
  options.insert("output");
  Arguments a(tokens, options, {});
  if (a.positional().size() != 1) throw Error("convert needs exactly one input file");
  if (!a.has("output") || a.get("output", "").empty()) throw Error("convert needs -o OUT.nrrd");
  refuse_output_onto_input(a.positional()[0], a.get("output", ""));
  check_volume_output_name(a.get("output", ""));
  Volume v = load_volume(a.positional()[0], a);
  write_volume(v, a.get("output", ""));
  return 0;
}

}  // namespace bccspline::cli
