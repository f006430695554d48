#include "bccspline/transfer_function.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bccspline/error.hpp"
#include "core/format_number.hpp"

namespace bccspline {
namespace {

TransferFunction parse_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument("transfer function " + source + ": not valid JSON: " + e.what());
  }
  const nlohmann::json* list = &j;
  if (j.is_object()) {
    if (!j.contains("points")) throw InvalidArgument("transfer function " + source + ": the JSON object has no \"points\"");
    list = &j["points"];
  }
  if (!list->is_array()) throw InvalidArgument("transfer function " + source + ": \"points\" must be an array");
  TransferFunction tf;
  int n = 0;
  for (const auto& p : *list) {
    ++n;
    std::string where = "transfer function " + source + ", point " + std::to_string(n) + ": ";
    TransferFunction::ControlPoint c;
    try {
      if (p.is_array()) {
        if (p.size() != 5) throw InvalidArgument(where + "expected [value, r, g, b, alpha]");
        c.value = p[0].get<double>();
        c.color = {p[1].get<double>(), p[2].get<double>(), p[3].get<double>()};
        c.opacity = p[4].get<double>();
      } else if (p.is_object()) {
        if (!p.contains("value") || !p.contains("opacity"))
          throw InvalidArgument(where + "expected {\"value\": v, \"color\": [r, g, b], \"opacity\": a}");
        c.value = p["value"].get<double>();
        c.opacity = p["opacity"].get<double>();
        if (p.contains("color")) {
          const auto& col = p["color"];
          if (!col.is_array() || col.size() != 3) throw InvalidArgument(where + "\"color\" must be [r, g, b]");
          c.color = {col[0].get<double>(), col[1].get<double>(), col[2].get<double>()};
        }
      } else {
        throw InvalidArgument(where + "expected an array or an object");
      }
    } catch (const nlohmann::json::exception&) {
      throw InvalidArgument(where + "every entry must be a number");
    }
    tf.points.push_back(c);
  }
  return tf;
}

TransferFunction parse_text(const std::string& text, const std::string& source) {
  TransferFunction tf;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    for (char& ch : line)
      if (ch == ',' || ch == '\t' || ch == '\r') ch = ' ';
    std::istringstream fields(line);
    std::vector<double> v;
    std::string field;
    while (fields >> field) {
      char* end = nullptr;
      double x = std::strtod(field.c_str(), &end);
      if (*end != '\0')
        throw InvalidArgument("transfer function " + source + ", line " + std::to_string(line_number) + ": '" + field +
                    "' is not a number");
      v.push_back(x);
    }
    if (v.empty()) continue;
    if (v.size() != 5)
      throw InvalidArgument("transfer function " + source + ", line " + std::to_string(line_number) +
                  ": expected 5 numbers (value r g b alpha), got " + std::to_string(v.size()));
    tf.points.push_back({v[0], {v[1], v[2], v[3]}, v[4]});
  }
  return tf;
}

}  // namespace

std::array<double, 4> TransferFunction::at(double value) const {
  if (points.empty()) return {0.0, 0.0, 0.0, 0.0};
  auto pack = [](const ControlPoint& p) { return std::array<double, 4>{p.color[0], p.color[1], p.color[2], p.opacity}; };
  if (value <= points.front().value) return pack(points.front());
  if (value >= points.back().value) return pack(points.back());
  std::size_t i = 1;
  while (points[i].value < value) ++i;
  const ControlPoint &a = points[i - 1], &b = points[i];
  double w = (value - a.value) / (b.value - a.value);
  std::array<double, 4> pa = pack(a), pb = pack(b), r;
  for (int c = 0; c < 4; ++c) r[c] = pa[c] + w * (pb[c] - pa[c]);
  return r;
}

void TransferFunction::validate() const {
  if (points.empty()) throw InvalidArgument("the transfer function has no control points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ControlPoint& p = points[i];
    std::string where = "transfer function point " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(p.value)) throw InvalidArgument(where + "the value is not finite");
    if (i > 0 && !(p.value > points[i - 1].value))
      throw InvalidArgument(where + "value " + detail::format_number(p.value) + " does not increase (previous " + detail::format_number(points[i - 1].value) +
                  "); sort the points by value");
    for (double c : p.color)
      if (!(c >= 0.0 && c <= 1.0)) throw InvalidArgument(where + "colour component " + detail::format_number(c) + " is outside [0, 1]");
    if (!(p.opacity >= 0.0 && p.opacity <= 1.0))
      throw InvalidArgument(where + "opacity " + detail::format_number(p.opacity) + " is outside [0, 1]");
  }
}

TransferFunction TransferFunction::parse(const std::string& text, const std::string& source_name) {
  std::size_t first = text.find_first_not_of(" \t\r\n");
  bool json = first != std::string::npos && (text[first] == '{' || text[first] == '[');
  TransferFunction tf = json ? parse_json(text, source_name) : parse_text(text, source_name);
  try {
    tf.validate();
  } catch (const Error& e) {
    throw InvalidArgument(source_name + ": " + e.what());
  }
  return tf;
}

TransferFunction TransferFunction::read(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status))
    throw FileError("cannot read transfer function file '" + path + "': it is a directory");
  // As volume files: a FIFO, a terminal or a device is refused before it is opened, since
  // opening a FIFO without a writer waits for one forever.
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw FileError("cannot read transfer function file '" + path + "': not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot open transfer function file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  // A text or JSON file holds no NUL and no control characters other than white space; a
  // message quoting a binary file's bytes would help nobody.
  for (unsigned char c : content)
    if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t'))
      throw FileError("transfer function file '" + path + "' is binary, not text or JSON");
  return parse(content, "'" + path + "'");
}

TransferFunction TransferFunction::with_opacity_per(double from, double to) const {
  if (!(from > 0.0) || !(to > 0.0) || !std::isfinite(from) || !std::isfinite(to))
    throw InvalidArgument("transfer function: slab thicknesses must be positive and finite");
  TransferFunction t = *this;
  for (auto& p : t.points) p.opacity = 1.0 - std::pow(1.0 - std::clamp(p.opacity, 0.0, 1.0), to / from);
  return t;
}

namespace {

// Otsu's threshold over bins [first, last) of a histogram: the bin boundary that maximises the
// between-class variance of the two sides (bin index b: the classes [first, b) and [b, last)).
// Returns first when no split has both sides non-empty.
std::size_t otsu_split(const std::vector<double>& counts, std::size_t first, std::size_t last) {
  double total = 0.0, moment = 0.0;
  for (std::size_t b = first; b < last; ++b) {
    total += counts[b];
    moment += counts[b] * static_cast<double>(b);
  }
  double below = 0.0, below_moment = 0.0, best = -1.0;
  std::size_t split = first;
  for (std::size_t b = first + 1; b < last; ++b) {
    below += counts[b - 1];
    below_moment += counts[b - 1] * static_cast<double>(b - 1);
    const double above = total - below;
    if (below <= 0.0 || above <= 0.0) continue;
    const double mean_below = below_moment / below, mean_above = (moment - below_moment) / above;
    const double between = below * above * (mean_below - mean_above) * (mean_below - mean_above);
    if (between > best) {
      best = between;
      split = b;
    }
  }
  return split;
}

}  // namespace

TransferFunction TransferFunction::from_histogram(const float* samples, std::size_t count) {
  if (count == 0) throw InvalidArgument("a default transfer function needs samples, but the volume is empty");
  double lo = samples[0], hi = samples[0];
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(samples[i])) throw InvalidArgument("a default transfer function needs finite samples");
    lo = std::min<double>(lo, samples[i]);
    hi = std::max<double>(hi, samples[i]);
  }
  if (!(lo < hi)) return ramp(lo, hi);  // the constant volume's clear error
  std::vector<double> counts(kHistogramBins, 0.0);
  count_histogram(samples, count, lo, hi, counts);
  return from_histogram(counts, lo, hi);
}

void TransferFunction::count_histogram(const float* samples, std::size_t count, double lo, double hi,
                                       std::vector<double>& counts) {
  if (counts.size() != kHistogramBins)
    throw InvalidArgument("a histogram for the default transfer function has " + std::to_string(kHistogramBins) +
                          " bins, got " + std::to_string(counts.size()));
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) return;
  const double scale = kHistogramBins / (hi - lo);
  for (std::size_t i = 0; i < count; ++i) {
    const double v = samples[i];
    if (!(v >= lo && v <= hi))
      throw InvalidArgument("a histogram sample (" + std::to_string(v) + ") lies outside the range counted, [" +
                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
    ++counts[std::min(kHistogramBins - 1, static_cast<std::size_t>((v - lo) * scale))];
  }
}

TransferFunction TransferFunction::from_histogram(const std::vector<double>& counts, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw InvalidArgument("a default transfer function needs finite samples");
  if (!(lo < hi)) return ramp(lo, hi);  // the constant volume's clear error
  if (counts.size() != kHistogramBins)
    throw InvalidArgument("a histogram for the default transfer function has " + std::to_string(kHistogramBins) +
                          " bins, got " + std::to_string(counts.size()));
  constexpr std::size_t bins = kHistogramBins;
  const double scale = bins / (hi - lo);
  auto value_of = [&](std::size_t b) { return lo + static_cast<double>(b) / scale; };  // a bin's lower edge
  const std::size_t t0 = otsu_split(counts, 0, bins);
  const std::size_t t1 = t0 > 0 ? otsu_split(counts, t0, bins) : 0;
  // The 99th percentile of the object's values (bins from t0 on), at its bin's upper edge.
  std::size_t q = bins;
  {
    double object = 0.0, seen = 0.0;
    for (std::size_t b = t0; b < bins; ++b) object += counts[b];
    for (std::size_t b = t0; b < bins; ++b) {
      seen += counts[b];
      if (seen >= 0.99 * object) {
        q = b + 1;
        break;
      }
    }
  }
  if (!(t0 > 0 && t1 > t0 && q > t1)) return for_range(lo, hi);
  TransferFunction tf;
  tf.points.push_back({value_of(t0), {0.25, 0.25, 0.25}, 0.0});
  tf.points.push_back({value_of(t1), {0.6, 0.6, 0.6}, 0.08});
  tf.points.push_back({value_of(q), {1.0, 1.0, 1.0}, 0.6});
  return tf;
}

TransferFunction TransferFunction::for_range(double min, double max) { return ramp(min + 0.3 * (max - min), max); }

TransferFunction TransferFunction::ramp(double lo, double hi) {
  if (!(lo < hi))
    throw InvalidArgument("a default transfer function needs a range of values, but the volume is constant "
                          "(every sample is " + detail::format_number(hi) + "); give a transfer function");
  TransferFunction tf;
  tf.points.push_back({lo, {1.0, 1.0, 1.0}, 0.0});
  tf.points.push_back({hi, {1.0, 1.0, 1.0}, 0.2});
  return tf;
}

}  // namespace bccspline
