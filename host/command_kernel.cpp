#include <cstdio>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"

namespace bccspline::cli {

// Usage: kCommands in host/main.cpp.
int run_kernel(const std::vector<std::string>& args) {
  Arguments a(args, {"filter", "table-size", "table", "method", "table-method", "device"}, {"quiet"});
  if (!a.has("filter")) throw Error("kernel needs --filter F");
  if (a.positional().empty()) throw Error("kernel needs at least one point x,y,z");
  Filter filter = Filter::parse(a.get("filter", ""));
  TableOptions options{table_size(a), table_method(a)};
  // Reject bad options before any OpenCL work.
  const KernelMethod method = resolve_kernel_method(filter, kernel_method(a));
  resolve_table_method(filter, options);
  std::vector<Point> points;
  for (const std::string& text : a.positional()) points.push_back(parse_point(text));

  Context context(a.get("device", ""));
  std::vector<float> values = evaluate_kernel(context, filter, points, method, options);
  for (std::size_t i = 0; i < points.size(); ++i)
    std::printf("%.9g %.9g %.9g %.9g\n", points[i][0], points[i][1], points[i][2], values[i]);
  return 0;
}

}  // namespace bccspline::cli
