#include <chrono>
#include <cmath>

#include "bccspline/context.hpp"
#include "bccspline/derivative_table.hpp"
#include "bccspline/error.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "device/context_impl.hpp"
#include "table/derivative_trilinear.hpp"
#include "filter/filter_program.hpp"
#include "table/exact_tabulation.hpp"
#include "table/fft_tabulation.hpp"

namespace bccspline {

TableMethod resolve_derivative_method(const Filter& filter, const TableOptions& options) {
  validate(options);
  if (filter.piecewise_constant())
    throw InvalidArgument("filter " + filter.name() +
                " is piecewise constant: its derivative is zero almost everywhere, so it has no derivative table");
  return resolve_table_method(filter, options);
}

double DerivativeTable::lookup(const std::array<double, 3>& y) const {
  return detail::derivative_trilinear(layout, values, y);
}

std::array<double, 3> DerivativeTable::gradient(const std::array<double, 3>& y) const {
  return {lookup(y), lookup({y[1], y[0], y[2]}), lookup({y[2], y[0], y[1]})};
}

namespace {

// The FFT path of tabulate() with the spectrum multiplied by iω_x (cl/spectrum.cl,
// filter_derivative_spectrum) and the derivative layout's nodes read back (cl/tabulate.cl).
DerivativeTable tabulate_derivative_by_fft(Context::Impl& cl, const Filter& filter, const DerivativeLayout& layout) {
  const int half = layout.resolution() / 2;
  detail::FftTabulation job{"filter_derivative_spectrum",
                            "tabulate_derivative_from_grid",
                            "derivative table",
                            layout.resolution(),
                            layout.half_width(),
                            layout.size(),
                            cl::NDRange(half + 2, half + 2, half + 3),
                            {static_cast<int>(layout.plane_size())}};
  DerivativeTable result{filter, TableMethod::fft, layout, {}, 0.0};
  result.values = detail::run_fft_tabulation(cl, filter, job, result.seconds);
  return result;
}

}  // namespace

DerivativeTable tabulate_derivative(Context& context, const Filter& filter, const TableOptions& options) {
  TableMethod method = resolve_derivative_method(filter, options);
  DerivativeLayout layout(options.resolution, filter.half_width());
  if (method == TableMethod::fft) return tabulate_derivative_by_fft(detail::impl_of(context), filter, layout);
  auto start = std::chrono::steady_clock::now();
  DerivativeTable result{filter, TableMethod::exact, layout, detail::exact_derivative_table(filter, layout), 0.0};
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace bccspline
