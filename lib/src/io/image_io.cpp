#include "bccspline/image_io.hpp"

// BCCSPLINE_WITH_IMAGE_IO=0 (the CMake option BCCSPLINE_WITH_IMAGE_IO=OFF, as the Python
// package builds it): no OpenImageIO; writing or reading an image throws Error, text files and
// the rest of OutputFiles work as before.
#ifndef BCCSPLINE_WITH_IMAGE_IO
#define BCCSPLINE_WITH_IMAGE_IO 1
#endif
#if BCCSPLINE_WITH_IMAGE_IO
#include <OpenImageIO/imageio.h>
#endif

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "bccspline/error.hpp"
#include "bccspline/advanced/output_files.hpp"
#include "io/temporary_file.hpp"

namespace bccspline {
namespace {

std::string extension(const std::string& path) {
  std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

#if !BCCSPLINE_WITH_IMAGE_IO
[[noreturn]] void no_image_io(const std::string& what) {
  throw Error("cannot " + what + ": this build of bccspline has no image files (built with BCCSPLINE_WITH_IMAGE_IO=OFF, "
              "without OpenImageIO)");
}
#endif

// An image file being encoded, a band of rows at a time, by OpenImageIO.
struct ImageStream {
#if BCCSPLINE_WITH_IMAGE_IO
  std::unique_ptr<OIIO::ImageOutput> out;
#endif
  int width = 0, height = 0, channels = 0, rows_written = 0;
  bool png = false;
};

// One file of an OutputFiles set: the temporary file written, and the target it becomes; an
// image written by rows holds its encoder until the last row.
struct Staged {
  std::string target, temp;
  std::unique_ptr<ImageStream> stream;
};

// Flushes a written temporary file to the disk, so that a crash after the rename cannot leave
// an empty or partial file under the target's name.
void sync_file(const std::string& temp, const std::string& target) {
  int fd = ::open(temp.c_str(), O_RDONLY);
  int e = fd < 0 ? errno : (::fsync(fd) == 0 ? 0 : errno);
  if (fd >= 0) ::close(fd);
  if (e) throw FileError("cannot write '" + target + "' (syncing): " + std::strerror(e));
}

std::string image_extension(const std::string& target) {
  std::string ext = extension(target);
  if (ext != ".png" && ext != ".exr")
    throw InvalidArgument("cannot write image '" + target + "': unknown extension '" + ext + "' (expected .png or .exr)");
  return ext;
}

// Opens the encoder of `target`'s format on the file `temp` (already created).
std::unique_ptr<ImageStream> open_image(const std::string& target, const std::string& temp, int width, int height,
                                        int channels) {
  const bool png = image_extension(target) == ".png";
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4)
    throw InvalidArgument("cannot write image '" + target + "': the image is empty or malformed");
#if !BCCSPLINE_WITH_IMAGE_IO
  (void)temp;
  (void)png;
  no_image_io("write image '" + target + "'");
#else
  OIIO::ImageSpec spec(width, height, channels, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  if (!png) spec.attribute("compression", "zip");
  auto stream = std::make_unique<ImageStream>();
  stream->out = OIIO::ImageOutput::create(temp);
  if (!stream->out) throw FileError("cannot write image '" + target + "': " + OIIO::geterror());
  if (!stream->out->open(temp, spec)) throw FileError("cannot write image '" + target + "': " + stream->out->geterror());
  stream->width = width;
  stream->height = height;
  stream->channels = channels;
  stream->png = png;
  return stream;
#endif
}

#if BCCSPLINE_WITH_IMAGE_IO
// OpenImageIO's reasons for a failed write name no system error. A file that has come within
// reach of the file-size limit (ulimit -f; the program ignores SIGXFSZ, so a write past it
// fails with EFBIG instead of killing it) was most likely stopped by it: say so.
std::string file_size_note(const std::string& temp, std::size_t pending) {
  struct rlimit limit {};
  struct stat st {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return "";
  if (::stat(temp.c_str(), &st) != 0) return "";
  const unsigned long long reach = static_cast<unsigned long long>(st.st_size) + pending + (1u << 20);
  if (reach < limit.rlim_cur) return "";
  return " (File too large: the file-size limit, ulimit -f, is " + std::to_string(limit.rlim_cur >> 10) + " KiB)";
}
#endif

// Encodes the next rows; after the last one closes the encoder and syncs the file.
void encode_rows(ImageStream& s, const std::string& target, const std::string& temp, const Image& rows) {
  if (rows.width != s.width || rows.channels != s.channels || rows.height <= 0 ||
      rows.pixels.size() != static_cast<std::size_t>(rows.width) * rows.height * rows.channels)
    throw InvalidArgument("cannot write image '" + target + "': rows of " + std::to_string(rows.width) + " pixels × " +
                          std::to_string(rows.channels) + " channels for an image of " + std::to_string(s.width) +
                          " × " + std::to_string(s.channels));
  if (s.rows_written + rows.height > s.height)
    throw InvalidArgument("cannot write image '" + target + "': more rows than its " + std::to_string(s.height));
#if !BCCSPLINE_WITH_IMAGE_IO
  (void)temp;
  no_image_io("write image '" + target + "'");
#else
  const int y0 = s.rows_written, y1 = y0 + rows.height;
  bool ok;
  if (s.png) {
    std::vector<unsigned char> bytes(rows.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      float v = rows.pixels[i];
      v = std::isnan(v) ? 0.0f : std::min(1.0f, std::max(0.0f, v));
      bytes[i] = static_cast<unsigned char>(std::lround(v * 255.0f));
    }
    ok = s.out->write_scanlines(y0, y1, 0, OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    ok = s.out->write_scanlines(y0, y1, 0, OIIO::TypeDesc::FLOAT, rows.pixels.data());
  }
  const std::size_t pending = rows.pixels.size() * (s.png ? 1 : sizeof(float));
  if (!ok) throw FileError("cannot write image '" + target + "': " + s.out->geterror() + file_size_note(temp, pending));
  s.rows_written = y1;
  if (s.rows_written < s.height) return;
  ok = s.out->close();
  if (!ok) throw FileError("cannot write image '" + target + "': " + s.out->geterror() + file_size_note(temp, pending));
  s.out.reset();
  sync_file(temp, target);
#endif
}

}  // namespace

struct OutputFiles::Impl {
  std::vector<Staged> files;
  // The folders this set made, outermost first.
  std::vector<std::string> folders;

  // A temporary file for `target`, created and registered, added to the set before anything is
  // written into it (so that a failure below removes it).
  Staged& stage(const std::string& target, const std::string& suffix) {
    for (const Staged& f : files)
      if (f.target == target) throw InvalidArgument("'" + target + "' is written twice by one command");
    std::string temp;
    int fd = io::create_temporary(target, suffix, temp);
    ::close(fd);
    files.push_back({target, temp, nullptr});
    return files.back();
  }
  // Removes the temporary file of the last staged file (its write failed) from disk and set.
  void drop_last() {
    files.back().stream.reset();  // closes its encoder, if open, before the file goes
    ::unlink(files.back().temp.c_str());
    io::unregister_temporary(files.back().temp);
    files.pop_back();
  }
  void discard() {
    while (!files.empty()) drop_last();
  }
  void remove_folders() {
    for (auto it = folders.rbegin(); it != folders.rend(); ++it) {
      ::rmdir(it->c_str());  // empty ones only: nothing put there by anyone else goes
      io::unregister_folder(*it);
    }
    folders.clear();
  }
  void keep_folders() {
    for (const std::string& f : folders) io::unregister_folder(f);
    folders.clear();
  }
};

OutputFiles::OutputFiles() : impl_(std::make_unique<Impl>()) {}
OutputFiles::~OutputFiles() {
  impl_->discard();
  impl_->remove_folders();
}

void OutputFiles::make_folders(const std::string& dir) {
  std::vector<std::string> missing;
  struct stat st {};
  for (std::string p = dir; !p.empty() && ::stat(p.c_str(), &st) != 0;) {
    missing.push_back(p);
    std::string parent = io::folder_of(p);
    if (parent == p || (parent == "." && p.find('/') == std::string::npos)) break;
    p = parent;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    int made, error;
    {
      // Made and registered together: a signal finds every folder this set made.
      io::SignalBlock block;
      made = ::mkdir(it->c_str(), 0777);
      error = errno;
      if (made == 0) io::register_folder(*it);
    }
    if (made != 0 && error != EEXIST)
      throw FileError("cannot create the output folder '" + *it + "': " + std::strerror(error));
    if (made == 0) impl_->folders.push_back(*it);
  }
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw FileError("cannot create the output folder '" + dir + "': not a folder");
}
std::size_t OutputFiles::size() const { return impl_->files.size(); }

void OutputFiles::add_image(const std::string& path, const Image& image) {
  image_extension(path);
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
    throw InvalidArgument("cannot write image '" + path + "': the image is empty or malformed");
  std::size_t index = begin_image(path, image.width, image.height, image.channels);
  try {
    encode_rows(*impl_->files[index].stream, path, impl_->files[index].temp, image);
  } catch (...) {
    // Only this file: the others of the set stay, as before the call.
    impl_->drop_last();
    throw;
  }
  impl_->files[index].stream.reset();
}

std::size_t OutputFiles::begin_image(const std::string& path, int width, int height, int channels) {
  // The temporary name keeps the extension: OpenImageIO chooses the format by it.
  const std::string ext = image_extension(path);
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4)
    throw InvalidArgument("cannot write image '" + path + "': the image is empty or malformed");
  Staged* staged = nullptr;
  try {
    staged = &impl_->stage(path, ext);
  } catch (const FileError& e) {
    throw FileError(std::string("cannot write image ") + e.what());  // "'path': cannot create ..."
  }
  try {
    staged->stream = open_image(staged->target, staged->temp, width, height, channels);
  } catch (...) {
    impl_->drop_last();
    throw;
  }
  return impl_->files.size() - 1;
}

void OutputFiles::add_rows(std::size_t image, const Image& rows) {
  if (image >= impl_->files.size() || !impl_->files[image].stream)
    throw InvalidArgument("add_rows: image " + std::to_string(image) + " of this set is not being written");
  Staged& f = impl_->files[image];
  try {
    encode_rows(*f.stream, f.target, f.temp, rows);
  } catch (...) {
    impl_->discard();
    throw;
  }
  if (f.stream->rows_written == f.stream->height) f.stream.reset();
}

void OutputFiles::add_text(const std::string& path, const std::string& text) {
  Staged& f = impl_->stage(path, "");
  std::FILE* out = std::fopen(f.temp.c_str(), "wb");
  int e = out ? 0 : errno;
  if (out && std::fwrite(text.data(), 1, text.size(), out) != text.size()) e = errno ? errno : EIO;
  if (out && std::fclose(out) != 0 && !e) e = errno;
  if (e) {
    std::string target = f.target;
    impl_->drop_last();
    throw FileError("cannot write '" + target + "': " + std::strerror(e));
  }
  try {
    sync_file(f.temp, f.target);
  } catch (...) {
    impl_->drop_last();
    throw;
  }
}

void OutputFiles::commit() {
  std::vector<Staged>& files = impl_->files;
  for (const Staged& f : files)
    if (f.stream) {
      const std::string target = f.target;
      const int written = f.stream->rows_written, height = f.stream->height;
      impl_->discard();
      throw InvalidArgument("cannot write image '" + target + "': " + std::to_string(written) + " of its " +
                            std::to_string(height) + " rows were written");
    }
  // For each target renamed onto: the second link to what was there before ("" if nothing).
  std::vector<std::string> backups;
  io::SignalBlock block;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Staged& f = files[i];
    std::string backup;
    struct stat st {};
    if (::lstat(f.target.c_str(), &st) == 0 && !S_ISDIR(st.st_mode)) {
      backup = io::backup_name(f.target);
      // Without hard links (some file systems) the old file cannot be kept: it is replaced.
      if (::link(f.target.c_str(), backup.c_str()) != 0) backup.clear();
    }
    if (::rename(f.temp.c_str(), f.target.c_str()) != 0) {
      int e = errno;
      if (!backup.empty()) ::unlink(backup.c_str());
      // Undo: the earlier targets get back what they held, in reverse order.
      for (std::size_t j = i; j-- > 0;) {
        if (!backups[j].empty()) ::rename(backups[j].c_str(), files[j].target.c_str());
        else ::unlink(files[j].target.c_str());
        io::unregister_temporary(files[j].temp);
      }
      std::string target = f.target;  // f is erased next
      files.erase(files.begin(), files.begin() + static_cast<std::ptrdiff_t>(i));
      impl_->discard();
      throw FileError("cannot write '" + target + "' (renaming the temporary file onto it): " + std::strerror(e) +
                      (i ? "; the " + std::to_string(i) + " file(s) renamed before it were put back" : ""));
    }
    backups.push_back(backup);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!backups[i].empty()) ::unlink(backups[i].c_str());
    io::unregister_temporary(files[i].temp);
  }
  files.clear();
  impl_->keep_folders();
}

void write_image(const std::string& path, const Image& image) {
  OutputFiles out;
  out.add_image(path, image);
  out.commit();
}

Image read_image(const std::string& path) {
#if !BCCSPLINE_WITH_IMAGE_IO
  no_image_io("read image '" + path + "'");
#else
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw FileError("cannot read image '" + path + "': " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image(spec.width, spec.height, spec.nchannels);
  bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
  std::string why = ok ? "" : in->geterror();
  in->close();
  if (!ok) throw FileError("cannot read image '" + path + "': " + why);
  return image;
#endif
}

}  // namespace bccspline
