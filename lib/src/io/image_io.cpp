#include "bccspline/image_io.hpp"

#include <OpenImageIO/imageio.h>

#include <fcntl.h>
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
#include "bccspline/output_files.hpp"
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

// One file of an OutputFiles set: the temporary file written, and the target it becomes.
struct Staged {
  std::string target, temp;
};

// Flushes a written temporary file to the disk, so that a crash after the rename cannot leave
// an empty or partial file under the target's name.
void sync_file(const std::string& temp, const std::string& target) {
  int fd = ::open(temp.c_str(), O_RDONLY);
  int e = fd < 0 ? errno : (::fsync(fd) == 0 ? 0 : errno);
  if (fd >= 0) ::close(fd);
  if (e) throw FileError("cannot write '" + target + "' (syncing): " + std::strerror(e));
}

// Encodes `image` into the file `temp` (already created) in the format of `target`'s extension.
void encode_image(const std::string& target, const std::string& temp, const Image& image) {
  std::string ext = extension(target);
  bool png = ext == ".png", exr = ext == ".exr";
  if (!png && !exr)
    throw InvalidArgument("cannot write image '" + target + "': unknown extension '" + ext + "' (expected .png or .exr)");
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
    throw InvalidArgument("cannot write image '" + target + "': the image is empty or malformed");

  OIIO::ImageSpec spec(image.width, image.height, image.channels, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  if (exr) spec.attribute("compression", "zip");
  auto out = OIIO::ImageOutput::create(temp);
  if (!out) throw FileError("cannot write image '" + target + "': " + OIIO::geterror());
  if (!out->open(temp, spec)) throw FileError("cannot write image '" + target + "': " + out->geterror());
  bool ok;
  if (png) {
    std::vector<unsigned char> bytes(image.pixels.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      float v = image.pixels[i];
      v = std::isnan(v) ? 0.0f : std::min(1.0f, std::max(0.0f, v));
      bytes[i] = static_cast<unsigned char>(std::lround(v * 255.0f));
    }
    ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
  }
  std::string why = ok ? "" : out->geterror();
  ok = out->close() && ok;
  if (!ok) throw FileError("cannot write image '" + target + "': " + (why.empty() ? out->geterror() : why));
  sync_file(temp, target);
}

}  // namespace

struct OutputFiles::Impl {
  std::vector<Staged> files;

  // A temporary file for `target`, created and registered, added to the set before anything is
  // written into it (so that a failure below removes it).
  Staged& stage(const std::string& target, const std::string& suffix) {
    for (const Staged& f : files)
      if (f.target == target) throw InvalidArgument("'" + target + "' is written twice by one command");
    std::string temp;
    int fd = io::create_temporary(target, suffix, temp);
    ::close(fd);
    files.push_back({target, temp});
    return files.back();
  }
  // Removes the temporary file of the last staged file (its write failed) from disk and set.
  void drop_last() {
    ::unlink(files.back().temp.c_str());
    io::unregister_temporary(files.back().temp);
    files.pop_back();
  }
  void discard() {
    while (!files.empty()) drop_last();
  }
};

OutputFiles::OutputFiles() : impl_(std::make_unique<Impl>()) {}
OutputFiles::~OutputFiles() { impl_->discard(); }
std::size_t OutputFiles::size() const { return impl_->files.size(); }

void OutputFiles::add_image(const std::string& path, const Image& image) {
  // The temporary name keeps the extension: OpenImageIO chooses the format by it.
  std::string ext = extension(path);
  if (ext != ".png" && ext != ".exr")
    throw InvalidArgument("cannot write image '" + path + "': unknown extension '" + ext + "' (expected .png or .exr)");
  Staged* staged = nullptr;
  try {
    staged = &impl_->stage(path, ext);
  } catch (const FileError& e) {
    throw FileError(std::string("cannot write image ") + e.what());  // "'path': cannot create ..."
  }
  Staged& f = *staged;
  try {
    encode_image(f.target, f.temp, image);
  } catch (...) {
    impl_->drop_last();
    throw;
  }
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
}

void write_image(const std::string& path, const Image& image) {
  OutputFiles out;
  out.add_image(path, image);
  out.commit();
}

Image read_image(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw FileError("cannot read image '" + path + "': " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image(spec.width, spec.height, spec.nchannels);
  bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
  std::string why = ok ? "" : in->geterror();
  in->close();
  if (!ok) throw FileError("cannot read image '" + path + "': " + why);
  return image;
}

}  // namespace bccspline
