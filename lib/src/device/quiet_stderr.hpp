#pragma once
#include <unistd.h>

#include <cstdio>
#include <string>

namespace bccspline::detail {

// Holds back what is written to file descriptor 2 while it lives: PoCL's compiler prints
// "N warnings generated." for programs that build, and clFFT's generated kernels (not ours to
// fix) draw such notes. A caller whose work failed calls release() to pass the text on; on
// success it is dropped, so a command that succeeds leaves the user's terminal clean.
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = file_ ? ::dup(2) : -1;
    if (saved_ < 0 || ::dup2(::fileno(file_), 2) < 0) restore();
  }
  ~QuietStderr() { restore(); }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

  // Restores stderr and writes what was held back to it.
  void release() {
    if (!file_) return;
    std::fflush(stderr);
    std::string text;
    std::rewind(file_);
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, file_)) > 0;) text.append(buf, n);
    restore();
    std::fputs(text.c_str(), stderr);
  }

 private:
  void restore() {
    if (saved_ >= 0) {
      std::fflush(stderr);
      ::dup2(saved_, 2);
      ::close(saved_);
      saved_ = -1;
    }
    if (file_) {
      std::fclose(file_);
      file_ = nullptr;
    }
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

}  // namespace bccspline::detail
