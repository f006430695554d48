#pragma once
#include "bccspline/export.hpp"
#include <memory>
#include <string>

#include "bccspline/image.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// The outputs of one piece of work, written all or none (and the folders made for them). Each file is written at once under a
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
  // An image too large to hold whole, written as its rows come: begin_image() stages it (.png
  // or .exr by the extension, as add_image) and returns its number in the set; add_rows() then
  // writes its next rows, top to bottom, as an image `width` wide with `channels` channels and
  // any number of rows; with the last row the file is complete. The file is the one add_image
  // writes for the same pixels, byte for byte. A failed write throws and discards the whole
  // set (every file of it); commit() refuses an image with rows missing.
  std::size_t begin_image(const std::string& path, int width, int height, int channels);
  void add_rows(std::size_t image, const Image& rows);
  // A text file, its bytes as they are.
  void add_text(const std::string& path, const std::string& text);
  // Creates the folder `dir` and those above it that are missing, for files of this set. Kept
  // by commit(); removed again (those this set made, innermost first, when empty) when the set
  // is discarded, and by remove_temporary_files() when a signal ends the program. Throws
  // FileError when one cannot be made or `dir` is not a folder.
  void make_folders(const std::string& dir);
  // Renames every file onto its target; after it the set is empty.
  void commit();
  // Files written and not yet committed.
  std::size_t size() const;

 private:
  struct BCCSPLINE_NO_EXPORT Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bccspline
