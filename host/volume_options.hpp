#pragma once
#include <string>

#include "arguments.hpp"
#include "bccspline/volume.hpp"
#include "bccspline/volume_io.hpp"
#include "option.hpp"

namespace bccspline::cli {

// The options that describe an input volume, the group "raw options" of a command's --help
// (--dims, --type, --endian, --spacing, each declared with its help in volume_options.cpp).
// --dims makes the input a headerless raw file (--type is then required; --endian defaults to
// little, --spacing to 1); without it the file is read by its extension (.nii, .nii.gz, .nrrd,
// .nhdr), and the raw-only options are refused.
OptionGroup raw_volume_options();

// Reads the volume at `path` as the options in `args` say; throws Error naming the problem.
bccspline::Volume load_volume(const std::string& path, const Arguments& args);

// The summary of the same volume (bccspline/volume_io.hpp: summarize_volume), read piece by
// piece in a few MiB of memory.
bccspline::VolumeSummary summarize_volume(const std::string& path, const Arguments& args);

// Throws Error when `output` names the same file as `input` (also through a link, a hard link or
// another spelling of the path): a command never overwrites the user's input.
void refuse_output_onto_input(const std::string& input, const std::string& output);

}  // namespace bccspline::cli
