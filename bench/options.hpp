#pragma once
#include <string>

namespace bccspline::bench {

// What one run of bccspline-bench measures, from its command line.
struct Options {
  std::string device;        // --device SEL (as the bccspline program takes it); empty: the default
  bool all_devices = false;  // --all-devices: one section per OpenCL device present
  std::string json;          // --json FILE
  bool smoke = false;        // --smoke: every row family at toy sizes, a few filters each, for CI
  int repeats = 3;           // --repeats N: each measurement is repeated, the median reported
  std::string only;          // --only P1,P2,…: rows whose name starts with one of them (and what they need)

  // Sizes; --smoke shrinks them.
  int table_size = 256;             // the tables reconstruction and lookup/raw use
  int tabulate_sizes[2] = {128, 256};
  int volume_size = 64;             // BCC N³×2; CC at equal sample count
  long long points = 4 << 20;       // --points N: reconstruction points per measurement
  long long raw_lookups = 16 << 20; // lookups per lookup/raw measurement
  bool startup = true;              // the cold/warm process starts
};

// Parses argv; throws Error for an unknown option or a bad value. --help prints usage and exits.
Options parse_options(int argc, char** argv);

}  // namespace bccspline::bench
