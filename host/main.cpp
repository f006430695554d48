// bccspline: the command-line program of libbccspline.
//
// Every command's usage text lives in kCommands below, once: `bccspline --help` prints the
// overview made from it, `bccspline <command> --help` that command's entry.
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include "bccspline/advanced/cleanup.hpp"
#include "bccspline/advanced/method_figures.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "progress.hpp"

// Every allocation of the process (the libraries' too) goes through these: an allocation that
// fails leaves its size, for the message of a std::bad_alloc that carries none (main below).
// Not under AddressSanitizer, whose own operator new some of the libraries still reach (their
// memory would then be freed here, by free, which it reports as a mismatch); its runs impose no
// memory limits, so the size is not missed there.
namespace {
std::atomic<std::size_t> failed_allocation{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define BCCSPLINE_REPLACE_OPERATOR_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BCCSPLINE_REPLACE_OPERATOR_NEW 0
#endif
#endif
#ifndef BCCSPLINE_REPLACE_OPERATOR_NEW
#define BCCSPLINE_REPLACE_OPERATOR_NEW 1
#endif

#if BCCSPLINE_REPLACE_OPERATOR_NEW
void* operator new(std::size_t bytes) {
  for (;;) {
    if (void* p = std::malloc(bytes ? bytes : 1)) return p;
    // The standard's loop: a new_handler may free memory and let the allocation be tried again.
    std::new_handler handler = std::get_new_handler();
    if (!handler) break;
    handler();
  }
  failed_allocation = bytes;
  throw std::bad_alloc();
}
void* operator new[](std::size_t bytes) { return ::operator new(bytes); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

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
  // The common options (kCommonOptions) the command takes, by name, space-separated: its help
  // lists these and no others.
  const char* common;
};

int run_version(const std::vector<std::string>&) {
  std::printf("bccspline %s\n", bccspline::version().c_str());
  return 0;
}

const char* const kVolumeOptions =
    "volume files: .nii, .nii.gz (NIfTI-1), .nrrd, .nhdr; raw options:\n"
    "  --dims X,Y,Z --type uint8|uint16|int16|float32 [--endian little|big] [--spacing H]\n";

const Command kCommands[] = {
    {"devices", bccspline::cli::run_devices, "devices", "list every OpenCL platform and device", "", ""},
    {"filters", bccspline::cli::run_filters, "filters [--table-size N]",
     "every filter: support, neighbours, table bytes and time, integral, partition of unity,\n"
     "table accuracy",
     "", "device quiet table-size"},
    {"calibrate", bccspline::cli::run_calibrate, "calibrate [--filter F1,F2,...] [--device D]",
     "measure on the device which kernel method is faster for each filter (and in DVR), and\n"
     "record it in the cache folder: --method automatic then chooses by it on this device",
     "  without it, PoCL's CPU device chooses by the figures built into the library and any other\n"
     "  device measures a filter the first time automatic needs it (and records it);\n"
     "  BCCSPLINE_METHOD_CHOICE=reference uses the built-in figures everywhere (docs/exact.md)\n", "device quiet"},
    {"kernel", bccspline::cli::run_kernel,
     "kernel --filter F [--method table|exact|automatic] [--table-size N] [--table-method M]\n"
     "       x,y,z [x,y,z ...]",
     "the filter's value at each point, from its table or its exact form", "",
     "device quiet table-size table-method method"},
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
     "                              (default) or only those in the support (table method)\n",
     "device quiet table-size table-method method"},
    {"spectrum", bccspline::cli::run_spectrum,
     "spectrum --filter F [--json]\n"
     "spectrum --table [--json] [--no-error]\n"
     "spectrum --filter F --profile 100|110|111 | --plane [--extent X] [--samples N]",
     "smoothing S and postaliasing P of the filter's frequency response H = d·φ̂\n"
     "(docs/frequency-response.md); with --table every filter, with the ML rms error of the\n"
     "error table's filters at its middle resolution; --profile and --plane print H along a\n"
     "direction to X (default 3) times the pass band's edge, or on ω_z = 0, as columns for plotting",
     "", "device quiet"},
    {"reconstruct", bccspline::cli::run_reconstruct,
     "reconstruct (--signal S --resolution N | --volume FILE [raw options]) --filter F\n"
     "            [--lattice bcc|cc] [--precise] [--method M] [--neighbours table|filter]\n"
     "            [--prefilter none|interp|quasi]\n"
     "            [--gradient analytic | --gradient central [--offset S]] x,y,z [x,y,z ...]",
     "f̃ at each point, from an analytic signal's samples or a volume file: x y z value\n"
     "(beyond the faces the volume is mirrored about its outermost lattice planes); with\n"
     "--gradient three more columns: analytic: ∇f̃, by either method (the table's from a\n"
     "derivative table; not bcc0, cc0); central: (f̃(x + S·e) − f̃(x − S·e)) / 2S along each\n"
     "axis, S world units (default h/2)",
     kVolumeOptions, "device quiet table-size table-method method"},
    {"info", bccspline::cli::run_info, "info FILE [raw options]",
     "lattice, dims, spacing, origin, sample count, min, max, mean", kVolumeOptions, ""},
    {"convert", bccspline::cli::run_convert, "convert IN -o OUT.nrrd [raw options]",
     "read any supported volume, write it as NRRD", kVolumeOptions, ""},
    {"downsample", bccspline::cli::run_downsample,
     "downsample IN --to bcc [--factor F] -o OUT.nrrd [raw options]\n"
     "downsample IN --to cc --size X,Y,Z -o OUT.nrrd [raw options]",
     "--to bcc: ideal FCC low-pass, then the BCC samples of spacing F·H (F even, default 2):\n"
     "X/F×Y/F×Z/F×2; --to cc: ideal cube low-pass onto a coarser CC grid, same extent",
     kVolumeOptions, "device quiet"},
    {"render", bccspline::cli::run_render,
     "render (--signal S --resolution N | --volume FILE [raw options]) --filter F\n"
     "       [--mode iso|dvr] [--iso V] [--size W[xH]] [--step S] [--transfer FILE]\n"
     "       [camera options] -o IMAGE [--error-image IMAGE] [--depth-image IMAGE.exr]\n"
     "       [--method M] [--prefilter none|interp|quasi]\n"
     "       [--gradient automatic|central|analytic|precomputed]\n"
     "       [--no-skipping] [--jitter SEED] [--devices all] [--band-rows N]",
     "ray-cast an isosurface or a volume rendering (.png/.exr)",
     "--gradient automatic (default): analytic with the exact method (from the value's pass) for\n"
     "  the filters of order >= 2; DVR with a table: precomputed; otherwise central differences\n"
     "--gradient precomputed: the gradients at the samples, made once and reconstructed by the\n"
     "  filter with the value (about one reconstruction a shaded sample instead of seven)\n"
     "--jitter SEED: each ray starts a hashed fraction of a step in (no banding; the same\n"
     "  image for the same seed); 0, the default, starts every ray at the volume's box\n"
     "--band-rows N: rows rendered and written at a time (default: about 2^19 pixels' worth);\n"
     "  memory grows with N times the width, not with the image; the pixels do not depend on N\n"
     "camera options: [--projection perspective|orthographic] [--fov DEG] [--view-height H]\n"
     "  --position X,Y,Z [--look-at X,Y,Z] [--up X,Y,Z] | --azimuth A --elevation E --distance D\n",
     "device quiet table-size table-method method"},
    {"figures", bccspline::cli::run_figures,
     "figures -o DIR [--size N] [--points P] [--prefilter P] [--brain-iso V] [--no-brain]\n"
     "        [--method table|exact|automatic]",
     "the paper's Figures 4-6, the CC sheet, table.md/json",
     "--method exact: the exact method for every filter that has one (all of the paper's)\n",
     "device quiet table-size table-method method"},
    {"version", run_version, "version", "print the library version", "", ""},
};

// The options several commands share; each command's `common` names those it takes.
struct CommonOption {
  const char* name;
  const char* text;
};
const CommonOption kCommonOptions[] = {
    {"device",
     "  --device SEL   <platform substring>[:<device index or name substring>]\n"
     "                 (default: $BCCSPLINE_DEVICE, else PoCL's CPU device, else the first)\n"},
    {"quiet", "  --quiet        no progress display\n"},
    {"table-size", "  --table-size N kernel table resolution (even, 16 ... 512; default 256)\n"},
    {"table-method", "  --table-method M  how a table is made: automatic (default), exact or fft\n"},
    {"method",
     "  --method M     how the kernel is evaluated: automatic (the default; figures, error --table:\n"
     "                 table): the faster, measured per filter; table: the kernel table; exact: its\n"
     "                 exact piecewise-polynomial form, no table, for\n"
     "                 {exact}\n"},
};

const char* const kNames =
    "filters: bcc0 ... bcc5, box-linear, box-cubic, cc0 ... cc3\n"
    "signals: ml (Marschner-Lobb), gauss, sphere, linear\n";

bool takes(const Command& c, const std::string& option) {
  const std::string list = std::string(" ") + c.common + " ";
  return list.find(" " + option + " ") != std::string::npos;
}

// The filters with an exact method, from the library (so the list cannot fall behind it).
std::string exact_method_names() {
  std::string text;
  for (const bccspline::Filter& f : bccspline::exact_method_filters()) text += (text.empty() ? "" : ", ") + f.name();
  return text;
}

// The option's text, its "{exact}" the filters with an exact method.
void print_common_option(std::FILE* out, const CommonOption& o) {
  std::string text = o.text;
  if (auto at = text.find("{exact}"); at != std::string::npos) text.replace(at, 7, exact_method_names());
  std::fputs(text.c_str(), out);
}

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
  std::fputs("\ncommon options (each command's --help lists those it takes):\n", out);
  for (const CommonOption& o : kCommonOptions) {
    print_common_option(out, o);
    std::string users;
    for (const Command& c : kCommands)
      if (takes(c, o.name)) users += (users.empty() ? "" : ", ") + std::string(c.name);
    std::fprintf(out, "                 taken by: %s\n", users.c_str());
  }
  std::fputc('\n', out);
  std::fputs(kNames, out);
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
  if (*c.common) {
    std::fputs("\ncommon options:\n", out);
    for (const CommonOption& o : kCommonOptions)
      if (takes(c, o.name)) print_common_option(out, o);
  }
  std::fputc('\n', out);
  std::fputs(kNames, out);
}

bool is_help(const std::string& s) { return s == "--help" || s == "-h"; }

constexpr int kTerminationSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

// Ctrl-C, kill, a closed terminal: the temporary files of outputs being written and the folders
// made for them are removed, then the signal takes its default course, so the exit status still
// says which signal ended the program (a shell sees 128 + the signal number).
//
// The signals are not taken by a handler but by one thread that waits for them (sigwait), with
// them blocked in every other thread: LLVM, loaded by PoCL to compile the kernels, installs its
// own handlers for SIGINT, SIGTERM and SIGHUP (SA_RESETHAND | SA_NODEFER) over the program's,
// so that a second Ctrl-C arriving while the first is handled (timeout -s INT sends two) met the
// default action and ended the program before any file was removed. A blocked signal reaches no
// handler, whoever installed it; two of them in a row are one pending signal for the waiting
// thread. Threads inherit the mask of the thread that creates them, and this runs before any
// other thread exists.
sigset_t mask_at_start;

// A program run from here (a linker PoCL may call) starts with the signals of its own caller.
extern "C" void restore_signal_mask_in_child() { pthread_sigmask(SIG_SETMASK, &mask_at_start, nullptr); }

void remove_temporary_files_on_signals() {
  // A file-size limit (ulimit -f) would kill the program by SIGXFSZ in the middle of a write,
  // leaving its temporary file; ignored, the write fails with EFBIG instead, which every writer
  // reports (naming the file) after removing what it wrote.
  ::signal(SIGXFSZ, SIG_IGN);
  sigset_t termination, watched;
  sigemptyset(&termination);
  sigemptyset(&watched);
  bool any_watched = false;
  for (int sig : kTerminationSignals) {
    sigaddset(&termination, sig);
    struct sigaction old {};
    // A signal the caller ignores (nohup, a background job's SIGINT) stays ignored: blocked
    // like the others, so that no handler installed later acts on it, but never waited for.
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaddset(&watched, sig);
    any_watched = true;
  }
  pthread_sigmask(SIG_BLOCK, &termination, &mask_at_start);
  pthread_atfork(nullptr, nullptr, restore_signal_mask_in_child);
  if (!any_watched) return;
  std::thread([watched] {
    int sig = 0;
    if (sigwait(&watched, &sig) != 0) return;  // only for an invalid set, which this is not
    bccspline::remove_temporary_files();
    // The default action, in this thread, the only one where the signal is then unblocked.
    ::signal(sig, SIG_DFL);
    sigset_t just_this;
    sigemptyset(&just_this);
    sigaddset(&just_this, sig);
    pthread_sigmask(SIG_UNBLOCK, &just_this, nullptr);
    ::raise(sig);
    ::_exit(128 + sig);  // not reached: the signal ends the program
  }).detach();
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
    // The environment before any work: a bad setting would otherwise surface only at the first
    // method choice, after a report's first lines or a minute of measuring.
    if (found->run != run_version) bccspline::check_method_choice_setting();
    return found->run(args);
  } catch (const bccspline::Error& e) {
    std::fprintf(stderr, "bccspline %s: error: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    // An allocation without a message of its own (the library's volumes and buffers say how
    // much and for what): the size it asked for, and the step the command was at.
    std::string text = "out of memory";
    if (failed_allocation > 0) {
      const unsigned long long b = failed_allocation;
      text = "cannot allocate " +
             (b < (1ull << 20) ? std::to_string((b + 1023) >> 10) + " KiB" : std::to_string((b + (1ull << 20) - 1) >> 20) + " MiB");
      if (!bccspline::cli::last_progress_step().empty()) text += " while " + bccspline::cli::last_progress_step();
      text += ": out of memory";
    }
    std::fprintf(stderr, "bccspline %s: error: %s\n", command.c_str(), text.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bccspline %s: unexpected error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
