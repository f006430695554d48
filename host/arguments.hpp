#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/kernel_method.hpp"
#include "bccspline/table.hpp"
#include "option.hpp"

namespace bccspline::cli {

// Command-line arguments of one subcommand: options "--name value" or "--name=value", flags
// "--name", and positional arguments. Unknown options and missing values are errors.
class Arguments {
 public:
  // `options`: the command's declared options (Command::options); those with a value placeholder
  // take a value, the others are flags, and a short name ("-o") is its long name's spelling.
  Arguments(const std::vector<std::string>& tokens, const std::vector<OptionGroup>& options);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback) const;
  int get_int(const std::string& name, int fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

// "a,b,c" → {"a", "b", "c"} (a list option's value).
std::vector<std::string> split_list(const std::string& text);

// The kernel table resolution of --table-size N (default 256). The commands whose --table is
// not a flag (filters, kernel) also take --table N for it; giving both is an error.
int table_size(const Arguments& arguments);

// --method M of kernel, reconstruct and error: how the kernel is evaluated (default table).
// The option once named the table method; "--method fft" says so.
// --method, or `fallback` without it (automatic: the faster method, measured per filter).
KernelMethod kernel_method(const Arguments& arguments, KernelMethod fallback = KernelMethod::automatic);
// --table-method M: how a kernel table is made (default automatic).
TableMethod table_method(const Arguments& arguments);

// --lattice bcc|cc (error, reconstruct) only confirms what the filter implies, since every filter
// belongs to one lattice: throws Error when it names the other.
void check_lattice(const Arguments& arguments, const Filter& filter);

// Parses "x,y,z" into three finite numbers; throws Error naming the bad text.
std::array<float, 3> parse_point(const std::string& text);
// The same in double precision: what the commands fold into the volume before rounding to float
// (fold_into_volume), so that a coordinate far outside keeps its meaning.
std::array<double, 3> parse_point_double(const std::string& text);
// Moves each coordinate of `p` that lies farther than `margin` outside [lo, hi] by a whole number
// of `period`s towards the interval, for a function that is zero there (a kernel beyond its
// support), so the value stays the same while the float coordinate cannot round back inside.
std::array<double, 3> fold_towards(const std::array<double, 3>& p, const std::array<double, 3>& lo,
                                   const std::array<double, 3>& hi, double margin, double period);

// The query points of a command: each text parsed as parse_point_double (and refused where
// parse_point refuses it), kept as given for printing, and folded by fold_towards before it is
// rounded to the float the device takes.
struct QueryPoints {
  std::vector<std::array<double, 3>> given;
  std::vector<std::array<float, 3>> folded;
};
QueryPoints query_points(const std::vector<std::string>& texts, const std::array<double, 3>& lo,
                         const std::array<double, 3>& hi, double margin, double period);
// Reflects each coordinate of `p` into [lo, hi] about the interval's ends, in double: with lo and
// hi the volume's outermost lattice planes, f̃ is symmetric about both (the mirror extension of
// docs/mathematics.md, "Beyond the faces"), so the value stays the same while the float
// coordinate keeps its place within a cell, however far outside the point was given.
std::array<double, 3> mirror_into(const std::array<double, 3>& p, const std::array<double, 3>& lo,
                                  const std::array<double, 3>& hi);
// The query points of a reconstruction: as query_points, folded by mirror_into.
QueryPoints mirrored_query_points(const std::vector<std::string>& texts, const std::array<double, 3>& lo,
                                  const std::array<double, 3>& hi);
// The query points of a reconstruction that holds f̃ inside [lo, hi] only (--boundary
// extrapolate): as query_points, unfolded; throws Error naming the first point outside, the axis
// and the interval, and `why`.
QueryPoints boxed_query_points(const std::vector<std::string>& texts, const std::array<double, 3>& lo,
                               const std::array<double, 3>& hi, const std::string& why);
// Parses a whole integer; throws Error naming the option (and the range, for one beyond int).
int parse_int(const std::string& text, const std::string& what);
// Parses a whole number from 0 to 2^64 - 1 (a seed); throws Error naming the option and range.
std::uint64_t parse_unsigned(const std::string& text, const std::string& what);

}  // namespace bccspline::cli
