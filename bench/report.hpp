#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bccspline::bench {

// One measured figure. A comparison names its baseline and gives ratio = this project's speed
// over the baseline's (above 1: this project is faster), whatever the unit.
struct Row {
  std::string name;    // stable, e.g. "reconstruct/bcc3/random" (bench/README.md lists them)
  std::string device;  // the OpenCL device that produced it
  double value = 0.0;
  std::string unit;    // "s", "samples/s", "lookups/s", "bytes", "fraction", "x"
  std::optional<std::string> baseline;
  std::optional<double> ratio;
  std::map<std::string, double> extra;  // further numbers of the row (e.g. "baseline_value")
  std::string note;                     // a short remark for the printed table
};

// The rows of a run: printed as one markdown table per device and written as JSON.
class Report {
 public:
  void add(Row row);
  const std::vector<Row>& rows() const { return rows_; }
  // The first row with this name on this device, or nullptr.
  const Row* find(const std::string& device, const std::string& name) const;

  // A markdown table of one device's rows (in the order they were added).
  std::string markdown(const std::string& device) const;
  // [ {"name":…, "device":…, "value":…, "unit":…, "baseline":…, "ratio":…, …}, … ]
  std::string json() const;

 private:
  std::vector<Row> rows_;
};

// Three significant digits, with an SI suffix for large rates ("412 M", "1.46 Mi" for bytes).
std::string format_value(double value, const std::string& unit);

}  // namespace bccspline::bench
