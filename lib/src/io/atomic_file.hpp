#pragma once
// A file that appears under its name only when complete: written to a temporary file in the
// target's folder (same file system, so the final rename is atomic) and renamed on commit().
#include <cstdio>
#include <string>

namespace bccspline::io {

class AtomicFile {
 public:
  // Creates the temporary file; throws Error naming the target and the reason.
  explicit AtomicFile(const std::string& path);
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() { return file_; }
  const std::string& temp_path() const { return temp_; }
  // Flushes, syncs and closes the temporary file, then renames it onto the target; throws
  // Error (after removing the temporary file) when any step fails.
  void commit();

 private:
  void discard();
  std::string path_, temp_;
  std::FILE* file_ = nullptr;
  bool done_ = false;
};

}  // namespace bccspline::io
