#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace bccspline::cli {

Progress::Progress(int total, bool quiet) : total_(total), enabled_(!quiet && isatty(STDERR_FILENO)) {}

Progress::~Progress() {
  if (enabled_ && done_ > 0) std::fprintf(stderr, "\r\033[K");
}

void Progress::step(const std::string& what) {
  ++done_;
  what_ = what;
  last_ = std::chrono::steady_clock::now();
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K[%d/%d] %s", done_, total_, what.c_str());
  std::fflush(stderr);
}

}  // namespace bccspline::cli

namespace bccspline::cli {

void Progress::fraction(double done) {
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (done < 1.0 && now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  std::fprintf(stderr, "\r\033[K[%d/%d] %s %d%%", done_, total_, what_.c_str(), static_cast<int>(100.0 * done));
  std::fflush(stderr);
}

}  // namespace bccspline::cli
