#pragma once
#include <string>

namespace bccspline::cli {

// A one-line progress counter on stderr ("[3/12] tabulating bcc3"), shown only when stderr is
// a terminal and not silenced by --quiet.
class Progress {
 public:
  Progress(int total, bool quiet);
  ~Progress();
  void step(const std::string& what);

 private:
  int total_;
  int done_ = 0;
  bool enabled_;
};

}  // namespace bccspline::cli
