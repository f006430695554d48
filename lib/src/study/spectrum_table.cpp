#include "bccspline/study/spectrum_table.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bccspline/study/signal.hpp"
#include "bccspline/study/error_figures.hpp"
#include "bccspline/table.hpp"

namespace bccspline {
namespace {

std::string format(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

}  // namespace

std::vector<SpectrumTableRow> spectrum_table() {
  std::vector<SpectrumTableRow> rows;
  for (const Filter& f : Filter::all()) rows.push_back({frequency_response(f), std::nullopt, 0, 0});
  return rows;
}

std::vector<SpectrumTableRow> spectrum_table(Context& context,
                                             const std::function<void(int, int, const std::string&)>& progress) {
  const std::vector<ErrorSeries> series = paper_error_series();
  const std::vector<Filter> filters = Filter::all();
  const int total = static_cast<int>(filters.size() + series.size());
  int step = 0;
  std::vector<SpectrumTableRow> rows;
  for (const Filter& f : filters) {
    if (progress) progress(++step, total, "spectrum of " + f.name());
    rows.push_back({frequency_response(f), std::nullopt, 0, 0});
  }
  const Signal ml = Signal::parse("ml");
  for (const ErrorSeries& s : series) {
    const Filter filter = Filter::parse(s.filter);
    const int middle = s.resolutions[s.resolutions.size() / 2];
    if (progress) progress(++step, total, "ml error of " + filter.name() + " at " + std::to_string(middle));
    KernelTable table = tabulate(context, filter, TableOptions{});
    ErrorFigures e = measure_error(context, ml, table, middle, ErrorOptions{});
    for (SpectrumTableRow& row : rows)
      if (row.response.filter == filter.name()) {
        row.ml_rms = e.rms;
        row.resolution = e.resolution;
        row.samples = e.samples;
      }
  }
  return rows;
}

std::string to_json(const std::vector<SpectrumTableRow>& rows) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const SpectrumTableRow& row : rows) {
    // The response as the core library writes it, extended by the measured columns.
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(to_json(row.response));
    if (row.ml_rms) {
      j["ml_rms"] = *row.ml_rms;
      j["resolution"] = row.resolution;
      j["samples"] = row.samples;
    }
    a.push_back(j);
  }
  return a.dump(2);
}

std::string to_markdown(const std::vector<SpectrumTableRow>& rows) {
  const bool errors = std::any_of(rows.begin(), rows.end(), [](const SpectrumTableRow& r) { return r.ml_rms.has_value(); });
  std::ostringstream o;
  o << "| filter | lattice | smoothing S | postaliasing P | S + P | total T |" << (errors ? " ML rms | at |" : "") << "\n"
    << "|---|---|---|---|---|---|" << (errors ? "---|---|" : "") << "\n";
  for (const SpectrumTableRow& row : rows) {
    const FrequencyResponse& r = row.response;
    o << "| " << r.filter << " | " << to_string(r.lattice) << " | " << format("%.4e", r.smoothing) << " | "
      << format("%.4e", r.postaliasing) << " | " << format("%.4e", r.smoothing + r.postaliasing) << " | "
      << format("%.6f", r.total) << " |";
    if (errors) {
      if (row.ml_rms) {
        std::string at = r.lattice == Lattice::bcc ? std::to_string(row.resolution) + "³×2" : std::to_string(row.resolution) + "³";
        o << " " << format("%.4e", *row.ml_rms) << " | " << at << " |";
      } else {
        o << " | |";
      }
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace bccspline
