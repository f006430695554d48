#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {
namespace {

int run_convert(const std::vector<std::string>& args) {
  Arguments a(args, convert_command().options);
  if (a.positional().size() != 1) throw Error("convert needs exactly one input file");
  if (!a.has("output") || a.get("output", "").empty()) throw Error("convert needs -o OUT.nrrd");
  refuse_output_onto_input(a.positional()[0], a.get("output", ""));
  check_volume_output_name(a.get("output", ""));
  Volume v = load_volume(a.positional()[0], a);
  write_volume(v, a.get("output", ""));
  return 0;
}

}  // namespace

const Command& convert_command() {
  static const Command command{
      "convert", run_convert, "convert IN -o OUT.nrrd [raw options]", "read any supported volume, write it as NRRD",
      {{"options", "", {{"output", "OUT.nrrd", "the NRRD file written", 'o'}}}, raw_volume_options()},
      ""};
  return command;
}

}  // namespace bccspline::cli
