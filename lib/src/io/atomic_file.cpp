#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/temporary_file.hpp"
#include "io/volume_io_internal.hpp"

namespace bccspline::io {

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  // Hidden and marked, so a leftover (after a crash) is recognisable and not mistaken for data;
  // registered, so that an interrupted program removes it (cleanup.hpp).
  int fd = create_temporary(path, "", temp_);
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
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    unregister_temporary(temp_);
  }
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
  {
    SignalBlock block;  // the rename and the registry agree at every signal
    if (::rename(temp_.c_str(), path_.c_str()) != 0) throw fail("renaming the temporary file onto it", errno);
    unregister_temporary(temp_);
  }
  temp_.clear();
  done_ = true;
}

}  // namespace bccspline::io
