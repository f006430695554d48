#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define BCCSPLINE_SANITIZER_REPORTS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BCCSPLINE_SANITIZER_REPORTS 1
#endif
#endif
#ifdef BCCSPLINE_SANITIZER_REPORTS
#include <sanitizer/common_interface_defs.h>
#endif

namespace bccspline::detail {

// Holds back what is written to file descriptor 2 while it lives: PoCL's compiler prints
// "N warnings generated." for programs that build (the generated exact forms of cl/exact/ among
// them), and clFFT's generated kernels (not ours to fix) draw such notes. A caller whose work
// failed calls release() to pass the text on; on success it is dropped, so a command that
// succeeds leaves the user's terminal clean.
//
// File descriptor 2 belongs to the process, and programs may build on several threads at once
// (a context per device): the first live QuietStderr redirects it, the last one restores it, and
// they share the held-back text. In a sanitizer build the sanitizers' reports go to the real
// stderr meanwhile: a report ends the process, which would otherwise take it down unseen.
class QuietStderr {
 public:
  QuietStderr() {
    std::lock_guard<std::mutex> lock(shared().mutex);
    Shared& s = shared();
    if (s.depth++ > 0) return;
    std::fflush(stderr);
    s.file = std::tmpfile();
    s.saved = s.file ? ::dup(2) : -1;
    if (s.saved < 0 || ::dup2(::fileno(s.file), 2) < 0) {
      restore(s);
      return;
    }
#ifdef BCCSPLINE_SANITIZER_REPORTS
    __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<std::intptr_t>(s.saved)));
#endif
  }
  ~QuietStderr() {
    std::lock_guard<std::mutex> lock(shared().mutex);
    Shared& s = shared();
    if (released_) return;
    if (--s.depth == 0) restore(s);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

  // Writes what was held back (by every live QuietStderr) to the real stderr, and holds back
  // nothing more for this one.
  void release() {
    std::lock_guard<std::mutex> lock(shared().mutex);
    Shared& s = shared();
    if (released_) return;
    released_ = true;
    if (s.file) {
      std::fflush(stderr);
      std::string text;
      std::rewind(s.file);
      char buf[4096];
      for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, s.file)) > 0;) text.append(buf, n);
      std::fseek(s.file, 0, SEEK_END);
      const int out = s.saved >= 0 ? s.saved : 2;
      for (std::size_t done = 0; done < text.size();) {
        const ssize_t n = ::write(out, text.data() + done, text.size() - done);
        if (n <= 0) break;
        done += static_cast<std::size_t>(n);
      }
    }
    if (--s.depth == 0) restore(s);
  }

 private:
  struct Shared {
    std::mutex mutex;
    int depth = 0;
    std::FILE* file = nullptr;
    int saved = -1;
  };
  static Shared& shared() {
    static Shared s;
    return s;
  }
  static void restore(Shared& s) {
    if (s.saved >= 0) {
#ifdef BCCSPLINE_SANITIZER_REPORTS
      __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<std::intptr_t>(2)));
#endif
      std::fflush(stderr);
      ::dup2(s.saved, 2);
      ::close(s.saved);
      s.saved = -1;
    }
    if (s.file) {
      std::fclose(s.file);
      s.file = nullptr;
    }
  }
  bool released_ = false;
};

}  // namespace bccspline::detail
