#include "volume_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "bccspline/error.hpp"
#include "bccspline/volume_io.hpp"

namespace bccspline::cli {
namespace {

std::array<int, 3> parse_dims(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) parts.push_back(part);
  if (parts.size() != 3 || text.back() == ',')
    throw Error("--dims expects X,Y,Z (three whole numbers), got '" + text + "'");
  std::array<int, 3> dims{};
  for (int d = 0; d < 3; ++d) dims[d] = parse_int(parts[d], "--dims");
  return dims;
}

double parse_spacing(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || !(v > 0.0))
    throw Error("--spacing expects a positive number, got '" + text + "'");
  return v;
}

}  // namespace

OptionGroup raw_volume_options() {
  return {"raw options",
          "volume files: .nii, .nii.gz (NIfTI-1), .nrrd, .nhdr, each read by its header, or a headerless raw "
          "file described by these:",
          {{"dims", "X,Y,Z", "the samples along x, y and z: the input is a raw file"},
           {"type", "uint8|uint16|int16|float32", "the raw file's sample type (needed with --dims)"},
           {"endian", "little|big", "the raw file's byte order (default little)"},
           {"spacing", "H", "the raw file's sample spacing (default 1)"}}};
}

namespace {

// The raw format the options describe, or nothing for a file with a header (whose reader the
// extension chooses).
std::optional<RawFormat> raw_format(const Arguments& args) {
  if (!args.has("dims")) {
    for (const char* raw_only : {"type", "endian", "spacing"})
      if (args.has(raw_only))
        throw Error(std::string("--") + raw_only + " applies to raw input only (give --dims X,Y,Z as well)");
    return std::nullopt;
  }
  if (!args.has("type")) throw Error("raw input needs --type uint8|uint16|int16|float32 with --dims");
  RawFormat format;
  format.dims = parse_dims(args.get("dims", ""));
  format.type = parse_voxel_type(args.get("type", ""));
  std::string endian = args.get("endian", "little");
  if (endian != "little" && endian != "big")
    throw Error("--endian expects little or big, got '" + endian + "'");
  format.big_endian = endian == "big";
  format.spacing = args.has("spacing") ? parse_spacing(args.get("spacing", "")) : 1.0;
  return format;
}

}  // namespace

Volume load_volume(const std::string& path, const Arguments& args) {
  std::optional<RawFormat> raw = raw_format(args);
  return raw ? read_raw(path, *raw) : read_volume(path);
}

VolumeSummary summarize_volume(const std::string& path, const Arguments& args) {
  std::optional<RawFormat> raw = raw_format(args);
  return raw ? bccspline::summarize_raw(path, *raw) : bccspline::summarize_volume(path);
}

void refuse_output_onto_input(const std::string& input, const std::string& output) {
  std::error_code error;
  // equivalent() compares device and inode, so links and other spellings of the path count;
  // an output that does not exist yet cannot be the input.
  if (std::filesystem::exists(output, error) && std::filesystem::equivalent(input, output, error))
    throw Error("the output '" + output + "' is the input file '" + input +
                "': choose another output name (the input is never overwritten)");
}

}  // namespace bccspline::cli
