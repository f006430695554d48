#include "io/temporary_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <vector>

#include "bccspline/cleanup.hpp"
#include "bccspline/error.hpp"

namespace bccspline {
namespace io {
namespace {

// The registry: fixed storage, since a signal handler may neither allocate nor lock. A slot is
// free (0), being filled or emptied (1), or holds a registered name (2); the handler reads only
// slots in state 2, whose name no one changes meanwhile. 128 slots cover the most files one
// command writes at once (figures: 64); a file beyond them is still removed by its
// owner on every path but a signal's.
constexpr int kSlots = 128;
struct Slot {
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
Slot slots[kSlots];
// Threads inside a SignalBlock.
std::atomic<int> blocked{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

void register_name(const std::string& name) {
  if (name.size() >= PATH_MAX) return;
  for (Slot& s : slots) {
    int expected = 0;
    if (!s.state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(s.path, name.c_str(), name.size() + 1);
    s.state.store(2);
    return;
  }
}

std::size_t name_max(const std::string& folder) {
  long n = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  return n > 0 ? static_cast<std::size_t>(n) : 255;
}

// "." + NAME + middle + suffix in at most NAME_MAX bytes: NAME keeps as many of its leading
// bytes as fit, cut at a UTF-8 character boundary.
std::string fitted_name(const std::string& path, const std::string& middle, const std::string& suffix) {
  std::string folder = folder_of(path), name = name_of(path);
  std::size_t limit = name_max(folder), fixed = 1 + middle.size() + suffix.size();
  if (1 + name.size() + middle.size() + suffix.size() > limit) {
    std::size_t keep = limit > fixed ? limit - fixed : 0;
    while (keep > 0 && (static_cast<unsigned char>(name[keep]) & 0xC0) == 0x80) --keep;
    name.resize(keep);
  }
  return (path.find('/') == std::string::npos ? std::string() : folder + "/") + "." + name + middle + suffix;
}

}  // namespace

std::string folder_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

int create_temporary(const std::string& path, const std::string& suffix, std::string& created) {
  if (path.empty() || path.back() == '/') throw FileError("'" + path + "': cannot write: not a file name");
  std::string pattern = fitted_name(path, ".tmp-XXXXXX", suffix);
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  int fd, error;
  {
    SignalBlock block;
    fd = ::mkstemps(buffer.data(), static_cast<int>(suffix.size()));
    error = errno;
    if (fd >= 0) register_name(buffer.data());
  }
  if (fd < 0)
    throw FileError("'" + path + "': cannot create a temporary file in '" + folder_of(path) + "': " + std::strerror(error));
  created = buffer.data();
  // mkstemp creates 0600; an output file gets the usual permissions (0666 less the umask).
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  return fd;
}

std::string backup_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return fitted_name(path, ".old-" + std::to_string(::getpid()) + "-" + std::to_string(counter++), "");
}

void unregister_temporary(const std::string& created) {
  for (Slot& s : slots) {
    int expected = 2;
    if (s.state.load() != 2 || std::strcmp(s.path, created.c_str()) != 0) continue;
    if (s.state.compare_exchange_strong(expected, 1)) s.state.store(0);
    return;
  }
}

SignalBlock::SignalBlock() {
  sigset_t block;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&block, sig);
  pthread_sigmask(SIG_BLOCK, &block, &saved_);
  ++blocked;
}

SignalBlock::~SignalBlock() {
  --blocked;
  pthread_sigmask(SIG_SETMASK, &saved_, nullptr);
}

}  // namespace io

void remove_temporary_files() noexcept {
  // unlink, nanosleep and the atomic loads are async-signal-safe; nothing else is called. The
  // handler runs in a thread without a SignalBlock (the blocked ones cannot take the signal),
  // so waiting for the blocks to end cannot wait for itself.
  const timespec pause{0, 1000000};
  while (io::blocked.load() > 0) ::nanosleep(&pause, nullptr);
  for (io::Slot& s : io::slots)
    if (s.state.load() == 2) ::unlink(s.path);
}

}  // namespace bccspline
