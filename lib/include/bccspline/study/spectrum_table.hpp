#pragma once
#include "bccspline/study/export.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bccspline/frequency_response.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

class Context;

// One line of `bccspline spectrum --table`: the response and, for the filters of the error
// table (paper_error_series), the Marschner–Lobb RMS error at its middle resolution
// (BCC 64³×2, CC 81³), measured as `bccspline error` does by default.
struct SpectrumTableRow {
  FrequencyResponse response;
  std::optional<double> ml_rms;
  int resolution = 0;     // N of BCC N³×2 or M of CC M³, where ml_rms is set
  long long samples = 0;  // 2N³ or M³
};
// Every filter of Filter::all(), without the error column.
std::vector<SpectrumTableRow> spectrum_table();
// The same with the error column, measured on the context's device; `progress` (may be empty)
// is called before each step with its number, the total and its name.
std::vector<SpectrumTableRow> spectrum_table(Context& context,
                                             const std::function<void(int, int, const std::string&)>& progress = {});

// The table rows with "ml_rms", "resolution", "samples" where measured, as a JSON array.
std::string to_json(const std::vector<SpectrumTableRow>& rows);
// A markdown table (S, P, S + P, T, and the error column where any row has it).
std::string to_markdown(const std::vector<SpectrumTableRow>& rows);

}  // namespace bccspline
