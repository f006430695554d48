#pragma once
#include "bccspline/export.hpp"
#include <memory>
#include <string>

#include "bccspline/image.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// The outputs of one piece of work, written all or none. Each file is written at once under a
// temporary name next to its target (cleanup.hpp); commit() renames them all onto their targets
// once every one was written. A failed write throws and, like destruction without commit(),
// removes every temporary file: no target has changed. If a rename fails in commit(), the
// targets already renamed onto are put back as they were (an earlier file at that name is
// restored from a second link made before the rename; a new one is removed), then FileError.
// The renames run with the termination signals held back, so a Ctrl-C cannot cut them in half.
class OutputFiles {
 public:
  OutputFiles();
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  // An image, as write_image (image_io.hpp) writes it: .png or .exr by the extension.
  void add_image(const std::string& path, const Image& image);
  // A text file, its bytes as they are.
  void add_text(const std::string& path, const std::string& text);
  // Renames every file onto its target; after it the set is empty.
  void commit();
  // Files written and not yet committed.
  std::size_t size() const;

 private:
  struct BCCSPLINE_NO_EXPORT Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bccspline
