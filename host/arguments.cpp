#include "arguments.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "bccspline/error.hpp"
#include "bccspline/lattice.hpp"

namespace bccspline::cli {

namespace {

// The declared options by long name, and the long name of each short one.
struct DeclaredOptions {
  std::map<std::string, const Option*> by_name;
  std::map<std::string, std::string> long_name_of;  // "-o" → "output"
};

DeclaredOptions declared_options(const std::vector<OptionGroup>& groups) {
  DeclaredOptions d;
  for (const OptionGroup& g : groups)
    for (const Option& o : g.options) {
      // Two declarations of one name would leave its help and its value ambiguous.
      if (!d.by_name.emplace(o.name, &o).second) throw std::logic_error("option --" + o.name + " is declared twice");
      if (o.short_name) d.long_name_of[std::string("-") + o.short_name] = o.name;
    }
  return d;
}

}  // namespace

Arguments::Arguments(const std::vector<std::string>& tokens, const std::vector<OptionGroup>& options) {
  const DeclaredOptions declared = declared_options(options);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    // A short option is its long one ("-o FILE" is "--output FILE"), in messages too.
    auto short_option = declared.long_name_of.find(tokens[i]);
    const std::string t = short_option == declared.long_name_of.end() ? tokens[i] : "--" + short_option->second;
    // "--" ends the options: what follows is positional even if it starts with "--".
    if (t == "--") {
      positional_.insert(positional_.end(), tokens.begin() + static_cast<std::ptrdiff_t>(i) + 1, tokens.end());
      break;
    }
    // A leading '-' followed by a digit or '.' is a number (a negative coordinate), not an option.
    bool looks_numeric = t.size() > 1 && t[0] == '-' && (std::isdigit(static_cast<unsigned char>(t[1])) || t[1] == '.');
    if (t.rfind("--", 0) != 0 || looks_numeric) {
      positional_.push_back(t);
      continue;
    }
    std::string name = t.substr(2), value;
    bool inline_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    auto option = declared.by_name.find(name);
    if (option == declared.by_name.end()) throw Error("unknown option --" + name);
    // A second value would silently replace the first: the user meant one of them.
    if (values_.count(name)) throw Error("option --" + name + " is given more than once");
    if (option->second->is_flag()) {
      if (inline_value) throw Error("option --" + name + " takes no value");
      values_[name] = "1";
    } else {
      if (!inline_value) {
        if (i + 1 >= tokens.size()) throw Error("option --" + name + " needs a value");
        value = tokens[++i];
      }
      values_[name] = value;
    }
  }
}

std::string Arguments::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

int Arguments::get_int(const std::string& name, int fallback) const {
  return has(name) ? parse_int(get(name, ""), "--" + name) : fallback;
}

int parse_int(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') throw Error(what + " expects a whole number, got '" + text + "'");
  // A whole number all the same: what is wrong is its size.
  if (errno == ERANGE || v < -2147483647L || v > 2147483647L)
    throw Error(what + " expects a whole number from -2147483647 to 2147483647, got '" + text + "'");
  return static_cast<int>(v);
}

std::uint64_t parse_unsigned(const std::string& text, const std::string& what) {
  const std::string range = " expects a whole number from 0 to 18446744073709551615, got '" + text + "'";
  // Digits only: strtoull would take "-1" as 2^64 - 1, and leading blanks or a sign.
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) throw Error(what + range);
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) throw Error(what + range);
  return static_cast<std::uint64_t>(v);
}

namespace {

// Throws unless every coordinate of the point `text` (parsed as d) fits a float: a double that
// float cannot hold would become inf.
void check_single_precision(const std::string& text, const std::array<double, 3>& d) {
  for (int i = 0; i < 3; ++i)
    if (std::fabs(d[i]) > std::numeric_limits<float>::max())
      throw Error("bad point '" + text + "': coordinate " + std::to_string(i + 1) +
                  " is beyond single precision (at most 3.4e38 in magnitude)");
}

std::array<float, 3> to_float(const std::array<double, 3>& d) {
  return {static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2])};
}

}  // namespace

std::array<float, 3> parse_point(const std::string& text) {
  const std::array<double, 3> d = parse_point_double(text);
  check_single_precision(text, d);
  return to_float(d);
}

namespace {

// Each text parsed in double, kept as given, folded by `fold` and then rounded to float.
template <class Fold>
QueryPoints folded_query_points(const std::vector<std::string>& texts, Fold fold) {
  QueryPoints q;
  for (const std::string& text : texts) {
    q.given.push_back(parse_point_double(text));
    check_single_precision(text, q.given.back());
    q.folded.push_back(to_float(fold(q.given.back())));
  }
  return q;
}

}  // namespace

QueryPoints query_points(const std::vector<std::string>& texts, const std::array<double, 3>& lo,
                         const std::array<double, 3>& hi, double margin, double period) {
  return folded_query_points(texts,
                             [&](const std::array<double, 3>& p) { return fold_towards(p, lo, hi, margin, period); });
}

QueryPoints mirrored_query_points(const std::vector<std::string>& texts, const std::array<double, 3>& lo,
                                  const std::array<double, 3>& hi) {
  return folded_query_points(texts, [&](const std::array<double, 3>& p) { return mirror_into(p, lo, hi); });
}

QueryPoints boxed_query_points(const std::vector<std::string>& texts, const std::array<double, 3>& lo,
                               const std::array<double, 3>& hi, const std::string& why) {
  return folded_query_points(texts, [&](const std::array<double, 3>& p) {
    for (int i = 0; i < 3; ++i)
      if (!(p[i] >= lo[i] && p[i] <= hi[i])) {
        char text[160];
        std::snprintf(text, sizeof text, "the point %.9g,%.9g,%.9g lies outside the samples' box (%c in [%.9g, %.9g]): ",
                      p[0], p[1], p[2], "xyz"[i], lo[i], hi[i]);
        throw Error(text + why);
      }
    return p;
  });
}

std::array<double, 3> mirror_into(const std::array<double, 3>& p, const std::array<double, 3>& lo,
                                  const std::array<double, 3>& hi) {
  std::array<double, 3> q = p;
  for (int i = 0; i < 3; ++i) {
    if (q[i] >= lo[i] && q[i] <= hi[i]) continue;
    const double period = 2.0 * (hi[i] - lo[i]);
    if (!(period > 0.0)) {  // one sample plane: the extension is constant along the axis
      q[i] = lo[i];
      continue;
    }
    // r = q − lo modulo the period, in [0, period); fmod is exact, so r keeps q's place even
    // where q − lo itself would round away (|q| near 1e30).
    double r = std::fmod(q[i], period) - std::fmod(lo[i], period);
    r -= period * std::floor(r / period);
    if (r > 0.5 * period) r = period - r;
    q[i] = std::min(hi[i], lo[i] + r);
  }
  return q;
}

std::array<double, 3> fold_towards(const std::array<double, 3>& p, const std::array<double, 3>& lo,
                                   const std::array<double, 3>& hi, double margin, double period) {
  // The point congruent to q modulo `period` in [edge, edge + period). fmod is exact, so this
  // keeps q's place within a period even where q − edge would round away (|q| near 1e30).
  auto wrap = [period](double q, double edge) {
    double r = std::fmod(q, period) - std::fmod(edge, period);
    r -= period * std::floor(r / period);
    return edge + r;
  };
  std::array<double, 3> q = p;
  for (int i = 0; i < 3; ++i) {
    if (q[i] < lo[i] - margin) q[i] = wrap(q[i], lo[i] - margin - period);
    if (q[i] > hi[i] + margin) q[i] = wrap(q[i], hi[i] + margin);
  }
  return q;
}

std::array<double, 3> parse_point_double(const std::string& text) {
  std::array<double, 3> p{};
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3) break;
    errno = 0;
    char* end = nullptr;
    double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      throw Error("bad point '" + text + "': expected x,y,z with three finite numbers");
    p[n++] = v;
  }
  if (n != 3 || std::count(text.begin(), text.end(), ',') != 2)
    throw Error("bad point '" + text + "': expected x,y,z with three finite numbers");
  return p;
}

int table_size(const Arguments& arguments) {
  if (arguments.has("table") && arguments.has("table-size"))
    throw Error("--table and --table-size name the same option; give one");
  return arguments.has("table") ? arguments.get_int("table", 256) : arguments.get_int("table-size", 256);
}

void check_lattice(const Arguments& arguments, const Filter& filter) {
  if (!arguments.has("lattice")) return;
  Lattice wanted = parse_lattice(arguments.get("lattice", ""));
  if (wanted != filter.lattice())
    throw Error("filter " + filter.name() + " reconstructs " + to_string(filter.lattice()) +
                " data; --lattice " + to_string(wanted) + " needs a " + to_string(wanted) + " filter");
}

KernelMethod kernel_method(const Arguments& arguments, KernelMethod fallback) {
  if (!arguments.has("method")) {
    // Saying how a table is made asks for the table: automatic would not read it where it picks
    // the exact method.
    if (fallback == KernelMethod::automatic && arguments.has("table-method")) return KernelMethod::table;
    return fallback;
  }
  const std::string name = arguments.get("method", "");
  if (name == "fft")
    throw InvalidArgument("unknown kernel method 'fft' (expected automatic, exact or table); how a table is made "
                          "is --table-method automatic|exact|fft");
  return parse_kernel_method(name);
}

TableMethod table_method(const Arguments& arguments) { return parse_table_method(arguments.get("table-method", "automatic")); }

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    items.push_back(text.substr(start, comma - start));
  items.push_back(text.substr(start));
  return items;
}

}  // namespace bccspline::cli
