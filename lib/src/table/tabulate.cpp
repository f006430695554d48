#include <chrono>
#include <array>
#include <cmath>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "bccspline/table.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "bccspline/version.hpp"
#include "device/context_impl.hpp"
#include "core/cache_directory.hpp"
#include "filter/filter_program.hpp"
#include "table/exact_tabulation.hpp"
#include "table/fft_tabulation.hpp"
#include "table/support_mask.hpp"
#include "table/table_cache.hpp"
#include "table/trilinear.hpp"

namespace bccspline {

std::string to_string(TableMethod method) {
  switch (method) {
    case TableMethod::automatic:
      return "automatic";
    case TableMethod::exact:
      return "exact";
    case TableMethod::fft:
      return "fft";
  }
  return "?";
}

TableMethod parse_table_method(const std::string& name) {
  if (name == "automatic" || name == "auto") return TableMethod::automatic;
  if (name == "exact") return TableMethod::exact;
  if (name == "fft") return TableMethod::fft;
  throw InvalidArgument("unknown table method '" + name + "' (expected automatic, exact or fft)");
}

void validate(const TableOptions& options) { TableLayout(options.resolution, 1.0); }

TableMethod resolve_table_method(const Filter& filter, const TableOptions& options) {
  validate(options);
  switch (options.method) {
    case TableMethod::automatic:
      return filter.has_exact_spatial_form() ? TableMethod::exact : TableMethod::fft;
    case TableMethod::exact:
      if (!filter.has_exact_spatial_form())
        throw InvalidArgument("filter " + filter.name() +
                    " has no exact spatial form (only bcc0, bcc1, box-linear and cc<n> do); use --table-method fft");
      return TableMethod::exact;
    case TableMethod::fft:
      return TableMethod::fft;
  }
  return TableMethod::fft;
}

double KernelTable::lookup(const std::array<double, 3>& y) const {
  return detail::trilinear_lookup(layout, values, y);
}


namespace {

KernelTable tabulate_by_fft(Context::Impl& cl, const Filter& filter, const TableLayout& layout) {
  const int half = layout.resolution() / 2;
  detail::FftTabulation job{"filter_spectrum",
                            "tabulate_from_grid",
                            "kernel table",
                            layout.resolution(),
                            layout.half_width(),
                            layout.size(),
                            cl::NDRange(half + 1, half + 2, half + 3),
                            {}};
  KernelTable result{filter, TableMethod::fft, layout, {}, 0.0};
  result.values = detail::run_fft_tabulation(cl, filter, job, result.seconds);
  detail::zero_outside_support(filter, layout, result.values);
  return result;
}

}  // namespace

namespace {

KernelTable compute_table(Context& context, const Filter& filter, TableMethod method, const TableLayout& layout) {
  if (method == TableMethod::fft) return tabulate_by_fft(detail::impl_of(context), filter, layout);

  auto start = std::chrono::steady_clock::now();
  KernelTable result{filter, TableMethod::exact, layout, detail::exact_value_table(filter, layout), 0.0};
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

KernelTable tabulate(Context& context, const Filter& filter, const TableOptions& options) {
  TableMethod method = resolve_table_method(filter, options);
  TableLayout layout(options.resolution, filter.half_width());
  // The cache is looked at before any program is built or FFT plan baked: a warm start
  // skips the compilation too.
  std::optional<std::filesystem::path> file;
  if (options.use_cache) {
    if (auto directory = detail::cache_directory())
      file = detail::table_cache_file(*directory, filter, method, options.resolution, version());
  }
  if (file) {
    auto start = std::chrono::steady_clock::now();
    if (auto cached = detail::read_cached_table(*file, filter, method, layout, version())) {
      cached->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return std::move(*cached);
    }
  }
  KernelTable table = compute_table(context, filter, method, layout);
  if (file) detail::write_cached_table(*file, table, version());
  return table;
}

}  // namespace bccspline
