#include "io/temporary_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "bccspline/advanced/cleanup.hpp"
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
// The SignalBlocks this thread is inside (a nested one does not wait for the end, below).
thread_local int depth = 0;
// Set by remove_temporary_files() before it waits for the blocks to end: a thread that starts
// a block after it (to create or rename a file) waits instead, so that no file appears after
// the handler's pass and outlives the program.
std::atomic<int> terminating{0};

// The folders made for outputs (OutputFiles::make_folders), removed by the handler when empty.
// Fewer than files: a command makes a few (figures: 6).
constexpr int kFolderSlots = 32;
Slot folder_slots[kFolderSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

template <int N>
void register_in(Slot (&table)[N], const std::string& name) {
  if (name.size() >= PATH_MAX) return;
  for (Slot& s : table) {
    int expected = 0;
    if (!s.state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(s.path, name.c_str(), name.size() + 1);
    s.state.store(2);
    return;
  }
}

template <int N>
void unregister_in(Slot (&table)[N], const std::string& name) {
  for (Slot& s : table) {
    int expected = 2;
    if (s.state.load() != 2 || std::strcmp(s.path, name.c_str()) != 0) continue;
    if (s.state.compare_exchange_strong(expected, 1)) s.state.store(0);
    return;
  }
}

std::size_t name_max(const std::string& folder) {
  long n = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  return n > 0 ? static_cast<std::size_t>(n) : 255;
}

// "." + NAME, NAME keeping as many of its leading bytes as leave `reserved` more bytes within
// NAME_MAX, cut at a UTF-8 character boundary; with the folder of `path` in front.
std::string fitted_prefix(const std::string& path, std::size_t reserved) {
  std::string folder = folder_of(path), name = name_of(path);
  std::size_t limit = name_max(folder), fixed = 1 + reserved;
  if (fixed + name.size() > limit) {
    std::size_t keep = limit > fixed ? limit - fixed : 0;
    while (keep > 0 && (static_cast<unsigned char>(name[keep]) & 0xC0) == 0x80) --keep;
    name.resize(keep);
  }
  return (path.find('/') == std::string::npos ? std::string() : folder + "/") + "." + name;
}

// "." + NAME + middle + suffix in at most NAME_MAX bytes.
std::string fitted_name(const std::string& path, const std::string& middle, const std::string& suffix) {
  return fitted_prefix(path, middle.size() + suffix.size()) + middle + suffix;
}

// A temporary file's name says who made it: ".NAME.tmp-PID-HOST-XXXXXX" SUFFIX, HOST a hash of
// the machine's name (a folder may be shared between machines, whose process ids are unrelated).
// A process killed outright (SIGKILL, a power cut) removes nothing; a later write of the same
// target recognises the temporary files of processes of this machine that no longer exist and
// removes them. NAME is shortened as if PID had its widest form, so that every process of every
// width of id has the same prefix for one target.
constexpr std::size_t kPidWidth = 10, kHostWidth = 8, kRandomWidth = 6;
const char kTmpMark[] = ".tmp-";

const std::string& host_tag() {
  static const std::string tag = [] {
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
    std::uint32_t h = 2166136261u;  // FNV-1a
    for (const char* c = host; *c; ++c) h = (h ^ static_cast<unsigned char>(*c)) * 16777619u;
    char text[16];
    std::snprintf(text, sizeof text, "%08x", static_cast<unsigned>(h));
    return std::string(text);
  }();
  return tag;
}

std::size_t reserved_for_temporary(const std::string& suffix) {
  return sizeof kTmpMark - 1 + kPidWidth + 1 + kHostWidth + 1 + kRandomWidth + suffix.size();
}

// Removes the temporary files of `path` (with `suffix`) left by processes of this machine that
// have ended. A name that does not parse, another machine's, or one of a process that exists
// (this one included: its files are in use) is left alone.
void remove_stale_temporaries(const std::string& path, const std::string& suffix) {
  const std::string prefix = fitted_prefix(path, reserved_for_temporary(suffix)) + kTmpMark;
  const std::string folder = folder_of(path), start = name_of(prefix);
  DIR* d = ::opendir(folder.c_str());
  if (!d) return;
  const std::string& host = host_tag();
  while (const dirent* e = ::readdir(d)) {
    const std::string entry = e->d_name;
    if (entry.compare(0, start.size(), start) != 0) continue;
    // PID-HOST-XXXXXX SUFFIX
    const std::string rest = entry.substr(start.size());
    std::size_t dash = rest.find('-');
    if (dash == std::string::npos || dash == 0 || dash > kPidWidth) continue;
    if (rest.find_first_not_of("0123456789") != dash) continue;
    if (rest.size() != dash + 1 + kHostWidth + 1 + kRandomWidth + suffix.size()) continue;
    if (rest.compare(dash + 1, kHostWidth, host) != 0 || rest[dash + 1 + kHostWidth] != '-') continue;
    if (rest.compare(rest.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to ask
    const std::string stale = (path.find('/') == std::string::npos ? std::string() : folder + "/") + entry;
    struct stat st {};
    if (::lstat(stale.c_str(), &st) == 0 && S_ISREG(st.st_mode)) ::unlink(stale.c_str());
  }
  ::closedir(d);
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
  remove_stale_temporaries(path, suffix);
  std::string pattern = fitted_prefix(path, reserved_for_temporary(suffix)) + kTmpMark +
                        std::to_string(::getpid()) + "-" + host_tag() + "-XXXXXX" + suffix;
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  int fd, error;
  {
    SignalBlock block;
    fd = ::mkstemps(buffer.data(), static_cast<int>(suffix.size()));
    error = errno;
    if (fd >= 0) register_in(slots, buffer.data());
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

void unregister_temporary(const std::string& created) { unregister_in(slots, created); }

void register_folder(const std::string& folder) { register_in(folder_slots, folder); }
void unregister_folder(const std::string& folder) { unregister_in(folder_slots, folder); }

SignalBlock::SignalBlock() {
  sigset_t block;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&block, sig);
  pthread_sigmask(SIG_BLOCK, &block, &saved_);
  ++blocked;
  // The program is being ended by a signal another thread handles: what this block would
  // create or rename could appear after the handler's pass. Wait for the end instead (the
  // handler re-raises the signal once its pass is done). A nested block does not wait: its
  // thread already holds the handler back, which would then wait for it in turn.
  if (depth == 0 && terminating.load() != 0) {
    --blocked;
    const timespec pause{1, 0};
    for (;;) ::nanosleep(&pause, nullptr);
  }
  ++depth;
}

SignalBlock::~SignalBlock() {
  --depth;
  --blocked;
  pthread_sigmask(SIG_SETMASK, &saved_, nullptr);
}

}  // namespace io

void remove_temporary_files() noexcept {
  // unlink, nanosleep and the atomic loads are async-signal-safe; nothing else is called. The
  // caller is in no SignalBlock (a handler runs in a thread where the signal is not blocked; a
  // thread that waits for the signals holds no block), so waiting for the blocks to end cannot
  // wait for itself.
  io::terminating.store(1);
  const timespec pause{0, 1000000};
  while (io::blocked.load() > 0) ::nanosleep(&pause, nullptr);
  for (io::Slot& s : io::slots)
    if (s.state.load() == 2) ::unlink(s.path);
  // Then the folders made for the outputs, now empty unless something else was put there
  // (rmdir removes empty folders only); a folder inside another goes first, so as many passes
  // as there are slots remove any nesting, whichever order the slots hold them in.
  for (int pass = 0; pass < io::kFolderSlots; ++pass) {
    bool removed = false;
    for (io::Slot& s : io::folder_slots)
      if (s.state.load() == 2 && ::rmdir(s.path) == 0) removed = true;
    if (!removed) break;
  }
}

}  // namespace bccspline
