#include "bccspline/kernel_method.hpp"

#include "bccspline/error.hpp"

namespace bccspline {
namespace {

// What `automatic` picks, from the benchmark's exact-vs-table/<filter>/<pattern> rows: the exact
// method's samples/s over the table path's (R = 256), ML 64³×2 or 81³, 4 M resident points, in
// alternating passes, on PoCL's CPU device (2 cores), 2026-12-16, the run of docs/exact.md, "Speed"
// (docs/bench-exact.json).
// Exact where it was at least as fast on both access patterns. bcc0 and cc0 run the same
// indicator loop either way (the exact method only skips the table), so 1 by construction.
// bcc3 (its data form's lane evaluator, 235 pieces of degree 9, 88 candidates for 64 points a
// sample) from the same rows of a later run the same day: 1 M points, on a loaded machine, the
// ratio from alternating passes.
struct Measured {
  const char* filter;
  double random, ray;  // exact / table
};
constexpr Measured kExactOverTable[] = {
    {"bcc0", 1.0, 1.0},        {"bcc1", 0.89, 1.22}, {"bcc2", 0.34, 0.38}, {"bcc3", 0.116, 0.117}, {"box-linear", 1.89, 2.37},
    {"box-cubic", 0.91, 1.10}, {"cc0", 1.0, 1.0},    {"cc1", 3.58, 4.47},  {"cc2", 10.33, 10.17},
    {"cc3", 5.47, 5.11},
};

bool exact_is_faster(const Filter& filter) {
  for (const Measured& m : kExactOverTable)
    if (filter.name() == m.filter) return m.random >= 1.0 && m.ray >= 1.0;
  return false;
}

std::string names(const std::vector<Filter>& filters) {
  std::string text;
  for (std::size_t i = 0; i < filters.size(); ++i)
    text += (i == 0 ? "" : (i + 1 == filters.size() ? " and " : ", ")) + filters[i].name();
  return text;
}

}  // namespace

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

KernelMethod resolve_kernel_method(const Filter& filter, KernelMethod method) {
  switch (method) {
    case KernelMethod::automatic:
      return filter.has_exact_method() && exact_is_faster(filter) ? KernelMethod::exact : KernelMethod::table;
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
