// bccspline: the command-line program of libbccspline.
//
// Every command's usage text lives in kCommands below, once: `bccspline --help` prints the
// overview made from it, `bccspline <command> --help` that command's entry.
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "bccspline/cleanup.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>& args);
  // The forms of the command, one a line, without the leading "bccspline ".
  const char* synopsis;
  // What it does, one or two lines.
  const char* summary;
  // Further options and notes, shown by `bccspline <command> --help` only (may be empty).
  const char* details;
};

int run_version(const std::vector<std::string>&) {
  std::printf("bccspline %s\n", bccspline::version().c_str());
  return 0;
}

const char* const kVolumeOptions =
    "volume files: .nii, .nii.gz (NIfTI-1), .nrrd, .nhdr; raw options:\n"
    "  --dims X,Y,Z --type uint8|uint16|int16|float32 [--endian little|big] [--spacing H]\n";

const Command kCommands[] = {
    {"devices", bccspline::cli::run_devices, "devices", "list every OpenCL platform and device", ""},
    {"filters", bccspline::cli::run_filters, "filters [--table-size N]",
     "every filter: support, neighbours, table bytes and time, integral, partition of unity,\n"
     "table accuracy",
     ""},
    {"calibrate", bccspline::cli::run_calibrate, "calibrate [--filter F1,F2,...] [--device D]",
     "measure on the device which kernel method is faster for each filter (and in DVR), and\n"
     "record it in the cache folder: --method automatic then chooses by it on this device",
     "  without it, PoCL's CPU device chooses by the figures built into the library and any other\n"
     "  device measures a filter the first time automatic needs it (and records it);\n"
     "  BCCSPLINE_METHOD_CHOICE=reference uses the built-in figures everywhere (docs/exact.md)\n"},
    {"kernel", bccspline::cli::run_kernel,
     "kernel --filter F [--method table|exact|automatic] [--table-size N] [--table-method M]\n"
     "       x,y,z [x,y,z ...]",
     "the filter's value at each point, from its table or its exact form", ""},
    {"error", bccspline::cli::run_error,
     "error --signal S --filter F --resolution N [--lattice bcc|cc] [--method M] [--json]\n"
     "error --table [--signal S] [--json]\n"
     "error --filter F1,F2,... --resolution N1,N2,... [--json]",
     "error figures of one reconstruction (docs/mathematics.md); with --table the paper's\n"
     "comparison: bcc1, box-linear, bcc3, box-cubic at N = 32, 64, 96 and cc1, cc3 at equal\n"
     "sample count; with lists a convergence series: every filter at every N, with orders\n"
     "(CC filters at M = round(2^(1/3) N), the equal sample count)",
     "  --points P, --seed S        the random points (defaults 200000 and 20081)\n"
     "  --gradient central|analytic ∇f̃ by central differences (default) or analytic: from the\n"
     "                              derivative table, or with --method exact the exact gradient\n"
     "                              from the same pass as f̃\n"
     "  --precise                   double precision on the host, kernel error < 1e-8\n"
     "  --prefilter none|interp|quasi  plain (default), interpolating or quasi-interpolating\n"
     "                              reconstruction\n"
     "  --neighbours table|filter   visit every lattice point with a non-zero table weight\n"
     "                              (default) or only those in the support (table method)\n"},
    {"spectrum", bccspline::cli::run_spectrum,
     "spectrum --filter F [--json]\n"
     "spectrum --table [--json] [--no-error]\n"
     "spectrum --filter F --profile 100|110|111 | --plane [--extent X] [--samples N]",
     "smoothing S and postaliasing P of the filter's frequency response H = d·φ̂\n"
     "(docs/frequency-response.md); with --table every filter, with the ML rms error of the\n"
     "error table's filters at its middle resolution; --profile and --plane print H along a\n"
     "direction to X (default 3) times the pass band's edge, or on ω_z = 0, as columns for plotting",
     ""},
    {"reconstruct", bccspline::cli::run_reconstruct,
     "reconstruct (--signal S --resolution N | --volume FILE [raw options]) --filter F\n"
     "            [--lattice bcc|cc] [--precise] [--method M] [--neighbours table|filter]\n"
     "            [--gradient analytic | --gradient central [--offset S]] x,y,z [x,y,z ...]",
     "f̃ at each point, from an analytic signal's samples or a volume file: x y z value\n"
     "(points far outside keep clamp-to-edge); with --gradient three more columns:\n"
     "analytic: ∇f̃, by either method (the table's from a derivative table; not bcc0, cc0);\n"
     "central: (f̃(x + S·e) − f̃(x − S·e)) / 2S along each axis, S world units (default h/2)",
     kVolumeOptions},
    {"info", bccspline::cli::run_info, "info FILE [raw options]",
     "lattice, dims, spacing, origin, sample count, min, max, mean", kVolumeOptions},
    {"convert", bccspline::cli::run_convert, "convert IN -o OUT.nrrd [raw options]",
     "read any supported volume, write it as NRRD", kVolumeOptions},
    {"downsample", bccspline::cli::run_downsample,
     "downsample IN --to bcc [--factor F] -o OUT.nrrd [raw options]\n"
     "downsample IN --to cc --size X,Y,Z -o OUT.nrrd [raw options]",
     "--to bcc: ideal FCC low-pass, then the BCC samples of spacing F·H (F even, default 2):\n"
     "X/F×Y/F×Z/F×2; --to cc: ideal cube low-pass onto a coarser CC grid, same extent",
     kVolumeOptions},
    {"render", bccspline::cli::run_render,
     "render (--signal S --resolution N | --volume FILE [raw options]) --filter F\n"
     "       [--mode iso|dvr] [--iso V] [--size W[xH]] [--step S] [--transfer FILE]\n"
     "       [camera options] -o IMAGE [--error-image IMAGE] [--depth-image IMAGE.exr]\n"
     "       [--method M] [--prefilter none|interp|quasi]\n"
     "       [--gradient automatic|central|analytic|precomputed]\n"
     "       [--no-skipping] [--jitter SEED] [--devices all]",
     "ray-cast an isosurface or a volume rendering (.png/.exr)",
     "--gradient automatic (default): analytic with the exact method (from the value's pass) for\n"
     "  the filters of order >= 2; DVR with a table: precomputed; otherwise central differences\n"
     "--gradient precomputed: the gradients at the samples, made once and reconstructed by the\n"
     "  filter with the value (about one reconstruction a shaded sample instead of seven)\n"
     "--jitter SEED: each ray starts a hashed fraction of a step in (no banding; the same\n"
     "  image for the same seed); 0, the default, starts every ray at the volume's box\n"
     "camera options: [--projection perspective|orthographic] [--fov DEG] [--view-height H]\n"
     "  --position X,Y,Z [--look-at X,Y,Z] [--up X,Y,Z] | --azimuth A --elevation E --distance D\n"},
    {"figures", bccspline::cli::run_figures,
     "figures -o DIR [--size N] [--points P] [--prefilter P] [--brain-iso V] [--no-brain]\n"
     "        [--method table|exact|automatic]",
     "the paper's Figures 4-6, the CC sheet, table.md/json",
     "--method exact: the exact method for every filter that has one (all of the paper's)\n"},
    {"version", run_version, "version", "print the library version", ""},
};

const char* const kCommonOptions =
    "common options:\n"
    "  --device SEL   <platform substring>[:<device index or name substring>]\n"
    "                 (default: $BCCSPLINE_DEVICE, else PoCL's CPU device, else the first)\n"
    "  --quiet        no progress display\n"
    "  --table-size N kernel table resolution (even, 16 ... 512; default 256)\n"
    "  --table-method M  how a table is made: automatic (default), exact or fft\n"
    "                 (kernel, reconstruct, error, render, figures; filters reports every method)\n"
    "  --method M     how the kernel is evaluated (kernel, reconstruct, error, render, figures):\n"
    "                 automatic (the default; figures, error --table: table): the faster, measured\n"
    "                 per filter; exact: its exact piecewise-polynomial form, no table (bcc0, bcc1,\n"
    "                 bcc2, box-linear, box-cubic, cc0 ... cc3); table: the kernel table\n"
    "\n"
    "filters: bcc0 ... bcc5, box-linear, box-cubic, cc0 ... cc3\n"
    "signals: ml (Marschner-Lobb), gauss, sphere, linear\n";

// Prints `text` with every line indented by `indent` spaces.
void print_indented(std::FILE* out, const char* text, int indent) {
  std::string s(text);
  std::size_t start = 0;
  while (start < s.size()) {
    std::size_t end = s.find('\n', start);
    if (end == std::string::npos) end = s.size();
    std::fprintf(out, "%*s%s\n", indent, "", s.substr(start, end - start).c_str());
    start = end + 1;
  }
}

void print_overview(std::FILE* out) {
  std::fputs("usage: bccspline <command> [options]   (bccspline <command> --help for one command)\n\ncommands:\n", out);
  for (const Command& c : kCommands) {
    print_indented(out, c.synopsis, 2);
    print_indented(out, c.summary, 6);
  }
  std::fputc('\n', out);
  std::fputs(kCommonOptions, out);
}

void print_usage(std::FILE* out, const Command& c) {
  // Each form starts with the command's name and gets the program's; continuation lines are
  // shifted as far.
  std::string synopsis;
  const std::string text(c.synopsis), name(c.name);
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = std::min(text.find('\n', start), text.size());
    std::string line = text.substr(start, end - start);
    synopsis += (line.compare(0, name.size(), name) == 0 ? "bccspline " : "          ") + line + "\n";
    start = end + 1;
  }
  std::fputs("usage:\n", out);
  print_indented(out, synopsis.c_str(), 2);
  std::fputc('\n', out);
  print_indented(out, c.summary, 0);
  if (*c.details) {
    std::fputc('\n', out);
    std::fputs(c.details, out);
  }
  std::fputc('\n', out);
  std::fputs(kCommonOptions, out);
}

bool is_help(const std::string& s) { return s == "--help" || s == "-h"; }

// Ctrl-C, kill, a closed terminal: the temporary files of outputs being written are removed,
// then the signal takes its default course, so the exit status still says which signal ended
// the program (a shell sees 128 + the signal number).
extern "C" void on_termination_signal(int sig) {
  bccspline::remove_temporary_files();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void remove_temporary_files_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    struct sigaction old {};
    // A signal the caller ignores (nohup, a background job's SIGINT) stays ignored.
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_termination_signal;
    sigemptyset(&action.sa_mask);
    // SA_RESETHAND: a second signal while the first is handled kills at once.
    action.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &action, nullptr);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || is_help(argv[1]) || !std::strcmp(argv[1], "help")) {
    print_overview(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  std::string command = argv[1];
  if (command == "--version") command = "version";
  std::vector<std::string> args(argv + 2, argv + argc);
  const Command* found = nullptr;
  for (const Command& c : kCommands)
    if (command == c.name) found = &c;
  if (!found) {
    std::fprintf(stderr, "bccspline: unknown command '%s'\n\n", command.c_str());
    print_overview(stderr);
    return 2;
  }
  // --help before any "--" (after it, everything is an operand).
  if (std::any_of(args.begin(), std::find(args.begin(), args.end(), "--"), is_help)) {
    print_usage(stdout, *found);
    return 0;
  }
  remove_temporary_files_on_signals();
  try {
    return found->run(args);
  } catch (const bccspline::Error& e) {
    std::fprintf(stderr, "bccspline %s: error: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    // An allocation without a message of its own (the library's volumes and buffers say how
    // much and for what): at least not "std::bad_alloc".
    std::fprintf(stderr, "bccspline %s: error: out of memory\n", command.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bccspline %s: unexpected error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
