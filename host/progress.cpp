#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace bccspline::cli {

namespace {

// A terminal that takes ANSI escapes: TERM=dumb (Emacs' shell, some CI logs) shows them as
// garbage, and without TERM nothing says they work.
bool understands_ansi() {
  const char* term = std::getenv("TERM");
  return term && *term && std::strcmp(term, "dumb") != 0;
}

std::string& last_step() {
  static std::string step;
  return step;
}

}  // namespace

const std::string& last_progress_step() { return last_step(); }

Progress::Progress(int total, bool quiet)
    : total_(total), enabled_(!quiet && isatty(STDERR_FILENO)), ansi_(understands_ansi()) {}

Progress::~Progress() {
  if (enabled_ && done_ > 0) clear_line();
}

void Progress::clear_line() {
  if (ansi_) {
    std::fputs("\r\033[K", stderr);
  } else {
    // Overwrite the previous line with blanks, then return to its start.
    std::fprintf(stderr, "\r%*s\r", shown_, "");
  }
}

void Progress::show(const std::string& line) {
  clear_line();
  std::fputs(line.c_str(), stderr);
  shown_ = static_cast<int>(line.size());
  std::fflush(stderr);
}

void Progress::step(const std::string& what) {
  ++done_;
  what_ = what;
  last_step() = what;
  last_ = std::chrono::steady_clock::now();
  if (!enabled_) return;
  show("[" + std::to_string(done_) + "/" + std::to_string(total_) + "] " + what);
}

void Progress::fraction(double done) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (done < 1.0 && now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  show("[" + std::to_string(done_) + "/" + std::to_string(total_) + "] " + what_ + " " +
       std::to_string(static_cast<int>(100.0 * done)) + "%");
}

}  // namespace bccspline::cli
