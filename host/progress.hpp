#pragma once
#include <chrono>
#include <string>

namespace bccspline::cli {

// A one-line progress counter on stderr ("[3/12] tabulating bcc3"), shown only when stderr is
// a terminal and not silenced by --quiet. Each line replaces the last: by an ANSI erase where the
// terminal takes one, else by blanks (TERM=dumb or unset).
// The step the last Progress of this process was at ("tabulating bcc3"), shown or not; empty
// before the first. Kept after the Progress is gone, so that a failure's message, printed once the
// stack has unwound, can say what the program was doing.
const std::string& last_progress_step();

class Progress {
 public:
  Progress(int total, bool quiet);
  ~Progress();
  void step(const std::string& what);
  // The fraction (0 … 1) done of the current step, appended to its line ("[3/3] rendering
  // 45%"); redrawn at most every quarter second, and always at 1.
  void fraction(double done);
  // Whether anything is shown: work that costs something to report (a render in bands) is
  // reported only then.
  bool enabled() const { return enabled_; }

 private:
  void clear_line();
  void show(const std::string& line);

  int total_;
  int done_ = 0;
  bool enabled_;
  bool ansi_;
  int shown_ = 0;  // bytes of the line on screen
  std::string what_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace bccspline::cli
