#include "bccspline/kernel_method.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/device_measurements.hpp"
#include "reconstruct/method_choice.hpp"
#include "reconstruct/method_measurement.hpp"

namespace bccspline {
namespace {

// The reference figures (KernelMethodTimings::reference): the benchmark's
// exact-vs-table/<filter>/<pattern> rows, the exact method's samples/s over the table path's
// (R = 256), ML 64³×2 or 81³, 4 M resident points, in alternating passes, on PoCL's CPU device
// (pthread-skylake-avx512, 2 cores of an Intel Xeon), 2026-12-16, the run of docs/benchmarks.md,
// "The exact kernel method" (docs/bench-exact.json). bcc0 and cc0 run the same indicator loop either way (the
// exact method only skips the table), so 1 by construction. bcc3 (its data form's lane
// evaluator, 235 pieces of degree 9, 88 candidates for 64 points a sample) from the same rows of
// a later run the same day: 1 M points, on a loaded machine, the ratio from alternating passes.
struct Measured {
  const char* filter;
  double random, ray;  // exact / table
};
constexpr Measured kExactOverTable[] = {
    {"bcc0", 1.0, 1.0},        {"bcc1", 0.89, 1.22}, {"bcc2", 0.34, 0.38}, {"bcc3", 0.116, 0.117}, {"box-linear", 1.89, 2.37},
    {"box-cubic", 0.91, 1.10}, {"cc0", 1.0, 1.0},    {"cc1", 3.58, 4.47},  {"cc2", 10.33, 10.17},
    {"cc3", 5.47, 5.11},
};

std::string key(const Filter& filter, const char* pattern) {
  return "exact-over-table/" + filter.name() + "/" + pattern;
}

std::string names(const std::vector<Filter>& filters) {
  std::string text;
  for (std::size_t i = 0; i < filters.size(); ++i)
    text += (i == 0 ? "" : (i + 1 == filters.size() ? " and " : ", ")) + filters[i].name();
  return text;
}

}  // namespace

namespace detail {

bool is_reference_device(const DeviceInfo& device) {
  std::string platform = device.platform;
  std::transform(platform.begin(), platform.end(), platform.begin(), [](unsigned char c) { return std::tolower(c); });
  return device.cpu && platform.find("portable computing language") != std::string::npos;
}

namespace {

// BCCSPLINE_METHOD_CHOICE, checked: "" (unset), automatic, reference or measure.
std::string method_choice_setting() {
  const char* value = std::getenv("BCCSPLINE_METHOD_CHOICE");
  const std::string choice = value ? value : "";
  if (!choice.empty() && choice != "automatic" && choice != "reference" && choice != "measure")
    throw InvalidArgument("BCCSPLINE_METHOD_CHOICE='" + choice + "' is not one of automatic, reference or measure");
  return choice;
}

}  // namespace

FigureSource figure_source(const DeviceInfo& device) {
  const std::string choice = method_choice_setting();
  if (choice == "reference") return FigureSource::reference_only;
  if (choice == "measure") return FigureSource::recorded_else_measure;
  return is_reference_device(device) ? FigureSource::recorded_else_reference : FigureSource::recorded_else_measure;
}

KernelMethodTimings::Source figures_to_use(const DeviceInfo& device, bool recorded) {
  const FigureSource source = figure_source(device);
  if (source == FigureSource::reference_only) return KernelMethodTimings::Source::reference;
  if (recorded) return KernelMethodTimings::Source::recorded;
  return source == FigureSource::recorded_else_reference ? KernelMethodTimings::Source::reference
                                                         : KernelMethodTimings::Source::measured;
}

}  // namespace detail

std::string to_string(KernelMethod method) {
  switch (method) {
    case KernelMethod::automatic: return "automatic";
    case KernelMethod::exact: return "exact";
    case KernelMethod::table: return "table";
  }
  return "?";
}

KernelMethod parse_kernel_method(const std::string& name) {
  if (name == "automatic" || name == "auto") return KernelMethod::automatic;
  if (name == "exact") return KernelMethod::exact;
  if (name == "table") return KernelMethod::table;
  throw InvalidArgument("unknown kernel method '" + name + "' (expected automatic, exact or table)");
}

std::vector<Filter> exact_method_filters() {
  std::vector<Filter> filters;
  for (const Filter& f : Filter::all())
    if (f.has_exact_method()) filters.push_back(f);
  return filters;
}

KernelMethodTimings KernelMethodTimings::reference(const Filter& filter) {
  if (filter.has_exact_method())
    for (const Measured& m : kExactOverTable)
      if (filter.name() == m.filter) return {m.random, m.ray, Source::reference};
  throw InvalidArgument("filter " + filter.name() + " has no exact method, so no figures to choose it by");
}

std::string to_string(KernelMethodTimings::Source source) {
  switch (source) {
    case KernelMethodTimings::Source::reference: return "reference";
    case KernelMethodTimings::Source::recorded: return "recorded";
    case KernelMethodTimings::Source::measured: return "measured";
  }
  return "?";
}

KernelMethodTimings measure_kernel_methods(Context& context, const Filter& filter) {
  if (filter.piecewise_constant()) return KernelMethodTimings::reference(filter);  // 1 by construction
  const detail::MethodRatio r = detail::measure_exact_over_table(context, filter);
  detail::record_measurement(context.device(), key(filter, "random"), r.random);
  detail::record_measurement(context.device(), key(filter, "ray"), r.ray);
  return {r.random, r.ray, KernelMethodTimings::Source::measured};
}

std::string recorded_figures_file(const Context& context) { return detail::measurement_file(context.device()); }

std::string figure_recording_failure(const Context& context) {
  return detail::measurement_write_failure(context.device());
}

void check_method_choice_setting() { detail::method_choice_setting(); }

KernelMethodTimings kernel_method_timings(Context& context, const Filter& filter) {
  const KernelMethodTimings reference = KernelMethodTimings::reference(filter);  // refuses bcc4, bcc5
  if (filter.piecewise_constant()) return reference;
  const auto random = detail::recalled_measurement(context.device(), key(filter, "random"));
  const auto ray = detail::recalled_measurement(context.device(), key(filter, "ray"));
  switch (detail::figures_to_use(context.device(), random && ray)) {
    case KernelMethodTimings::Source::reference: return reference;
    case KernelMethodTimings::Source::recorded: return {*random, *ray, KernelMethodTimings::Source::recorded};
    case KernelMethodTimings::Source::measured: break;
  }
  return measure_kernel_methods(context, filter);
}

KernelMethod resolve_kernel_method(Context& context, const Filter& filter, KernelMethod method) {
  if (method != KernelMethod::automatic || !filter.has_exact_method()) return resolve_kernel_method(filter, method);
  return kernel_method_timings(context, filter).exact_is_faster() ? KernelMethod::exact : KernelMethod::table;
}

KernelMethod resolve_kernel_method(const Filter& filter, KernelMethod method) {
  switch (method) {
    case KernelMethod::automatic:
      return filter.has_exact_method() && KernelMethodTimings::reference(filter).exact_is_faster() ? KernelMethod::exact
                                                                                                  : KernelMethod::table;
    case KernelMethod::exact:
      if (!filter.has_exact_method())
        throw InvalidArgument("filter " + filter.name() + " has no exact method (only " + names(exact_method_filters()) +
                              " do); use --method table");
      return KernelMethod::exact;
    case KernelMethod::table:
      return KernelMethod::table;
  }
  return KernelMethod::table;
}

}  // namespace bccspline
