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
  if (std::filesystem::is_directory(path, error))
    throw FileError("cannot read transfer function file '" + path + "': it is a directory");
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
