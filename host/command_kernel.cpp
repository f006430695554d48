#include <cstdio>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "shared_options.hpp"

namespace bccspline::cli {
namespace {

int run_kernel(const std::vector<std::string>& args) {
  Arguments a(args, kernel_command().options);
  if (!a.has("filter")) throw Error("kernel needs --filter F");
  if (a.positional().empty()) throw Error("kernel needs at least one point x,y,z");
  Filter filter = Filter::parse(a.get("filter", ""));
  TableOptions options{table_size(a), table_method(a)};
  // Reject bad options before any OpenCL work.
  const KernelMethod method = kernel_method(a);  // automatic is chosen on the device
  resolve_kernel_method(filter, method);
  resolve_table_method(filter, options);
  // φ is 0 beyond its support: points far out are folded to just beyond it in double before they
  // become floats (which could round them back inside).
  const double B = filter.half_width();
  const QueryPoints query = query_points(a.positional(), {-B, -B, -B}, {B, B, B}, 1.0, 1.0);
  const std::vector<Point>& points = query.folded;
  const auto& given = query.given;  // printed as the user wrote them

  Context context(a.get("device", ""));
  std::vector<float> values = evaluate_kernel(context, filter, points, method, options);
  for (std::size_t i = 0; i < points.size(); ++i)
    std::printf("%.9g %.9g %.9g %.9g\n", given[i][0], given[i][1], given[i][2], values[i]);
  return 0;
}

}  // namespace

const Command& kernel_command() {
  static const Command command{
      "kernel", run_kernel,
      "kernel --filter F [--method table|exact|automatic] [--table-size N] [--table-method M]\n"
      "       x,y,z [x,y,z ...]",
      "the filter's value at each point, from its table or its exact form",
      {{"options", "", {{"filter", "F", "the filter (names below)"}, {"table", "N", "the same as --table-size N"}}},
       common_options(all_common_options())},
      ""};
  return command;
}

}  // namespace bccspline::cli
