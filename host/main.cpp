// bccspline: the command-line program of libbccspline.
//
// Each command is described (forms, summary, options) in its own file, host/command_<name>.cpp;
// this file finds the command, prints its help (usage.cpp) or runs it, and reports its failure.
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
#include <system_error>
#include <thread>
#include <vector>

#include "bccspline/advanced/cleanup.hpp"
#include "bccspline/advanced/method_figures.hpp"
#include "bccspline/error.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "usage.hpp"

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

// The commands in the order the overview lists them.
const std::vector<const bccspline::cli::Command*>& all_commands() {
  using namespace bccspline::cli;
  static const std::vector<const Command*> commands{
      &devices_command(),  &filters_command(),     &calibrate_command(), &kernel_command(),
      &error_command(),    &spectrum_command(),    &reconstruct_command(), &info_command(),
      &convert_command(),  &downsample_command(),  &render_command(),    &figures_command(),
      &version_command()};
  return commands;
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
  try {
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
  } catch (const std::system_error&) {
    // No thread to be had (too little memory under a limit): the signals keep their default
    // course, unblocked, rather than being blocked with no one to take them; the command goes
    // on, and whatever it cannot allocate next says so.
    pthread_sigmask(SIG_SETMASK, &mask_at_start, nullptr);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || is_help(argv[1]) || !std::strcmp(argv[1], "help")) {
    bccspline::cli::print_overview(argc < 2 ? stderr : stdout, all_commands());
    return argc < 2 ? 2 : 0;
  }
  std::string command = argv[1];
  if (command == "--version") command = "version";
  std::vector<std::string> args(argv + 2, argv + argc);
  const bccspline::cli::Command* found = nullptr;
  for (const bccspline::cli::Command* c : all_commands())
    if (command == c->name) found = c;
  if (!found) {
    std::fprintf(stderr, "bccspline: unknown command '%s'\n\n", command.c_str());
    bccspline::cli::print_overview(stderr, all_commands());
    return 2;
  }
  // --help before any "--" (after it, everything is an operand).
  if (std::any_of(args.begin(), std::find(args.begin(), args.end(), "--"), is_help)) {
    bccspline::cli::print_usage(stdout, *found);
    return 0;
  }
  remove_temporary_files_on_signals();
  try {
    // The environment before any work: a bad setting would otherwise surface only at the first
    // method choice, after a report's first lines or a minute of measuring.
    if (found != &bccspline::cli::version_command()) bccspline::check_method_choice_setting();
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
