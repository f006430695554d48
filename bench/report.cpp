#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace bccspline::bench {

void Report::add(Row row) { rows_.push_back(std::move(row)); }

const Row* Report::find(const std::string& device, const std::string& name) const {
  for (const Row& r : rows_)
    if (r.device == device && r.name == name) return &r;
  return nullptr;
}

std::string format_value(double value, const std::string& unit) {
  char text[64];
  if (unit == "bytes") {
    const char* suffix[] = {"B", "KiB", "MiB", "GiB"};
    int k = 0;
    while (k < 3 && std::abs(value) >= 1024.0) value /= 1024.0, ++k;
    std::snprintf(text, sizeof text, k ? "%.3g %s" : "%.0f %s", value, suffix[k]);
    return text;
  }
  const char* suffix = "";
  double a = std::abs(value);
  if (unit != "s" && unit != "x" && unit != "fraction") {
    if (a >= 1e9) value /= 1e9, suffix = " G";
    else if (a >= 1e6) value /= 1e6, suffix = " M";
    else if (a >= 1e3) value /= 1e3, suffix = " k";
  }
  std::snprintf(text, sizeof text, "%.3g%s", value, suffix);
  return text;
}

std::string Report::markdown(const std::string& device) const {
  std::ostringstream out;
  out << "| name | value | unit | baseline | ratio | note |\n|---|---|---|---|---|---|\n";
  for (const Row& r : rows_) {
    if (r.device != device) continue;
    out << "| " << r.name << " | " << format_value(r.value, r.unit) << " | " << r.unit << " | "
        << (r.baseline ? *r.baseline : "") << " | ";
    if (r.ratio) out << format_value(*r.ratio, "x");
    out << " | " << r.note << " |\n";
  }
  return out.str();
}

std::string Report::json() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const Row& r : rows_) {
    nlohmann::json j;
    j["name"] = r.name;
    j["device"] = r.device;
    j["value"] = r.value;
    j["unit"] = r.unit;
    if (r.baseline) j["baseline"] = *r.baseline;
    if (r.ratio) j["ratio"] = *r.ratio;
    for (const auto& [key, v] : r.extra) j[key] = v;
    if (!r.note.empty()) j["note"] = r.note;
    rows.push_back(std::move(j));
  }
  return rows.dump(1) + "\n";
}

}  // namespace bccspline::bench
