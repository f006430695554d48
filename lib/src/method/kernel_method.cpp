#include "bccspline/kernel_method.hpp"

#include "bccspline/advanced/method_figures.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/device_measurements.hpp"
#include "filter/filter_registry.hpp"
#include "method/method_choice.hpp"
#include "method/method_measurement.hpp"

namespace bccspline {
namespace {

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

MethodSpeedRatios::Source figures_to_use(const DeviceInfo& device, bool recorded) {
  const FigureSource source = figure_source(device);
  if (source == FigureSource::reference_only) return MethodSpeedRatios::Source::reference;
  if (recorded) return MethodSpeedRatios::Source::recorded;
  return source == FigureSource::recorded_else_reference ? MethodSpeedRatios::Source::reference
                                                         : MethodSpeedRatios::Source::measured;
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

MethodSpeedRatios MethodSpeedRatios::reference(const Filter& filter) {
  // The figures and where they were measured: the filter registry (filter/filter_registry.cpp).
  if (filter.has_exact_method()) {
    const detail::ExactOverTable& r = detail::registry_entry(filter).exact_over_table;
    return {r.random, r.ray, Source::reference};
  }
  throw InvalidArgument("filter " + filter.name() + " has no exact method, so no figures to choose it by");
}

std::string to_string(MethodSpeedRatios::Source source) {
  switch (source) {
    case MethodSpeedRatios::Source::reference: return "reference";
    case MethodSpeedRatios::Source::recorded: return "recorded";
    case MethodSpeedRatios::Source::measured: return "measured";
  }
  return "?";
}

MethodSpeedRatios measure_kernel_methods(Context& context, const Filter& filter) {
  if (filter.piecewise_constant()) return MethodSpeedRatios::reference(filter);  // 1 by construction
  const detail::MethodRatio r = detail::measure_exact_over_table(context, filter);
  detail::record_measurement(context.device(), key(filter, "random"), r.random);
  detail::record_measurement(context.device(), key(filter, "ray"), r.ray);
  return {r.random, r.ray, MethodSpeedRatios::Source::measured};
}

std::string recorded_figures_file(const Context& context) { return detail::measurement_file(context.device()); }

std::string figure_recording_failure(const Context& context) {
  return detail::measurement_write_failure(context.device());
}

void check_method_choice_setting() { detail::method_choice_setting(); }

MethodSpeedRatios method_speed_ratios(Context& context, const Filter& filter) {
  const MethodSpeedRatios reference = MethodSpeedRatios::reference(filter);  // refuses bcc4, bcc5
  if (filter.piecewise_constant()) return reference;
  const auto random = detail::recalled_measurement(context.device(), key(filter, "random"));
  const auto ray = detail::recalled_measurement(context.device(), key(filter, "ray"));
  switch (detail::figures_to_use(context.device(), random && ray)) {
    case MethodSpeedRatios::Source::reference: return reference;
    case MethodSpeedRatios::Source::recorded: return {*random, *ray, MethodSpeedRatios::Source::recorded};
    case MethodSpeedRatios::Source::measured: break;
  }
  return measure_kernel_methods(context, filter);
}

KernelMethod resolve_kernel_method(Context& context, const Filter& filter, KernelMethod method) {
  if (method != KernelMethod::automatic || !filter.has_exact_method()) return resolve_kernel_method(filter, method);
  return method_speed_ratios(context, filter).exact_is_faster() ? KernelMethod::exact : KernelMethod::table;
}

KernelMethod resolve_kernel_method(const Filter& filter, KernelMethod method) {
  switch (method) {
    case KernelMethod::automatic:
      return filter.has_exact_method() && MethodSpeedRatios::reference(filter).exact_is_faster() ? KernelMethod::exact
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
