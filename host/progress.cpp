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
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K[%d/%d] %s", done_, total_, what.c_str());
  std::fflush(stderr);
}

}  // namespace bccspline::cli
