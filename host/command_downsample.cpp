#include <chrono>
#include <cstdio>
#include <sstream>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "shared_options.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {
namespace {

// "X,Y,Z" → three whole numbers; throws Error naming the text.
std::array<int, 3> parse_size(const std::string& text) {
  std::array<int, 3> size{};
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3) break;
    size[n++] = parse_int(part, "--size");
  }
  if (n != 3 || std::getline(in, part) || text.empty() || text.back() == ',')
    throw Error("bad --size '" + text + "': expected X,Y,Z with three whole numbers");
  return size;
}

std::string describe(const Volume& v) {
  std::string d = std::to_string(v.dims[0]) + "×" + std::to_string(v.dims[1]) + "×" + std::to_string(v.dims[2]);
  return to_string(v.lattice) + " " + d + (v.lattice == Lattice::bcc ? "×2" : "");
}

int run_downsample(const std::vector<std::string>& args) {
  Arguments a(args, downsample_command().options);
  if (a.positional().size() != 1) throw Error("downsample needs exactly one input file");
  if (!a.has("output") || a.get("output", "").empty()) throw Error("downsample needs -o OUT.nrrd");
  if (!a.has("to")) throw Error("downsample needs --to bcc or --to cc");
  const std::string to = a.get("to", "");
  if (to != "bcc" && to != "cc") throw Error("unknown target lattice --to '" + to + "' (expected bcc or cc)");
  refuse_output_onto_input(a.positional()[0], a.get("output", ""));
  check_volume_output_name(a.get("output", ""));
  // Check the options before reading anything.
  int factor = 2;
  std::array<int, 3> size{};
  if (to == "bcc") {
    if (a.has("size")) throw Error("--size is for --to cc; --to bcc takes --factor");
    factor = a.get_int("factor", 2);
    if (factor < 2 || factor % 2 != 0)
      throw Error("the factor must be even and at least 2 (got " + std::to_string(factor) + ")");
  } else {
    if (a.has("factor")) throw Error("--factor is for --to bcc; --to cc takes --size X,Y,Z");
    if (!a.has("size")) throw Error("downsample --to cc needs --size X,Y,Z");
    size = parse_size(a.get("size", ""));
  }

  Progress progress(3, a.has("quiet"));
  progress.step("reading " + a.positional()[0]);
  Volume in = load_volume(a.positional()[0], a);
  if (in.lattice != Lattice::cc) throw Error("downsample needs a CC volume; " + a.positional()[0] + " is BCC");
  Context context(a.get("device", ""));
  progress.step("low-pass filtering on " + context.device().device);
  auto start = std::chrono::steady_clock::now();
  Volume out = to == "bcc" ? downsample_to_bcc(context, in, factor) : resample_cc(context, in, size);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.step("writing " + a.get("output", ""));
  write_volume(out, a.get("output", ""));
  std::printf("%s → %s, spacing %.9g → %.9g, %.3f s (of which %.3f s building kernels and FFT plans)\n",
              describe(in).c_str(), describe(out).c_str(), in.spacing, out.spacing, seconds, context.build_seconds());
  return 0;
}

}  // namespace

const Command& downsample_command() {
  static const Command command{
      "downsample", run_downsample,
      "downsample IN --to bcc [--factor F] -o OUT.nrrd [raw options]\n"
      "downsample IN --to cc --size X,Y,Z -o OUT.nrrd [raw options]",
      "--to bcc: ideal FCC low-pass, then the BCC samples of spacing F·H (F even, default 2):\n"
      "X/F×Y/F×Z/F×2; --to cc: ideal cube low-pass onto a coarser CC grid, same extent",
      {{"options", "",
        {{"to", "bcc|cc", "the lattice of the samples written"},
         {"factor", "F", "--to bcc: the new spacing in units of the old, even (default 2)"},
         {"size", "X,Y,Z", "--to cc: the samples of the coarser CC grid along x, y and z"},
         {"output", "OUT.nrrd", "the NRRD file written", 'o'}}},
       raw_volume_options(),
       common_options({device_option(), quiet_option()})},
      ""};
  return command;
}

}  // namespace bccspline::cli
