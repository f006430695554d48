#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "io/volume_io_internal.hpp"

namespace bccspline::io {
namespace {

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

}  // namespace

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  if (path.empty() || path.back() == '/') throw file_error(path, "cannot write: not a file name");
  // Hidden and marked, so a leftover (after a crash) is recognisable and not mistaken for data.
  std::string pattern = folder_of(path) + "/." + name_of(path) + ".tmp-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  int fd = ::mkstemp(buffer.data());
  if (fd < 0)
    throw file_error(path, "cannot create a temporary file in '" + folder_of(path) + "': " + std::strerror(errno));
  temp_ = buffer.data();
  // mkstemp creates 0600; an output file gets the usual permissions (0666 less the umask).
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    int e = errno;
    ::close(fd);
    discard();
    throw file_error(path, std::string("cannot write: ") + std::strerror(e));
  }
}

AtomicFile::~AtomicFile() {
  if (!done_) discard();
}

void AtomicFile::discard() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
}

void AtomicFile::commit() {
  auto fail = [&](const std::string& step, int e) {
    discard();
    return file_error(path_, "cannot write (" + step + "): " + std::strerror(e));
  };
  if (std::fflush(file_) != 0 || std::ferror(file_)) throw fail("writing", errno ? errno : EIO);
  if (::fsync(::fileno(file_)) != 0) throw fail("syncing", errno);
  int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw fail("closing", errno);
  if (::rename(temp_.c_str(), path_.c_str()) != 0) throw fail("renaming the temporary file onto it", errno);
  temp_.clear();
  done_ = true;
}

}  // namespace bccspline::io
