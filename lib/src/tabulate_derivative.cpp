#include <chrono>
#include <cmath>

#include "bccspline/context.hpp"
#include "bccspline/derivative_table.hpp"
#include "bccspline/error.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "context_impl.hpp"
#include "derivative_trilinear.hpp"
#include "filter_program.hpp"
#include "packed_tiles.hpp"

namespace bccspline {

TableMethod resolve_derivative_method(const Filter& filter, const TableOptions& options) {
  validate(options);
  if (filter.piecewise_constant())
    throw Error("filter " + filter.name() +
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
  const int R = layout.resolution();
  const double B = layout.half_width();
  const std::size_t grid_points = static_cast<std::size_t>(R) * R * R;
  const std::string options = detail::filter_build_options(filter);

  // Build everything before the clock starts: compilation is reported apart.
  cl::Kernel spectrum = cl.kernel("spectrum.cl", kernels::spectrum_cl, options, "filter_derivative_spectrum");
  cl::Kernel tabulate = cl.kernel("tabulate.cl", kernels::tabulate_cl, "", "tabulate_derivative_from_grid");
  detail::FftPlan& plan = cl.fft_plan({R, R, R});

  auto start = std::chrono::steady_clock::now();
  cl::Buffer grid = cl.buffer(CL_MEM_READ_WRITE, grid_points * 2 * sizeof(float),
                              "the " + std::to_string(R) + "³ derivative spectrum grid of " + filter.name());
  std::vector<float> tiles = detail::packed_tiles();
  cl::Buffer tile_buffer = cl.buffer(CL_MEM_READ_ONLY, tiles.size() * sizeof(float),
                                     "the truncated-octahedron tiles", tiles.data());
  cl::Buffer table = cl.buffer(CL_MEM_WRITE_ONLY, layout.size() * sizeof(float),
                               "the derivative table of " + filter.name());

  spectrum.setArg(0, grid);
  spectrum.setArg(1, R);
  spectrum.setArg(2, static_cast<float>(M_PI / B));
  spectrum.setArg(3, tile_buffer);
  spectrum.setArg(4, static_cast<int>(truncated_octahedron::tiling().size()));
  detail::check(cl.queue.enqueueNDRangeKernel(spectrum, cl::NullRange, cl::NDRange(R / 2 + 1, R / 2 + 1, R / 2 + 1)),
                "evaluating the derivative spectrum of " + filter.name());

  plan.backward(cl.queue, grid);

  const int half = R / 2;
  tabulate.setArg(0, grid);
  tabulate.setArg(1, R);
  tabulate.setArg(2, static_cast<float>(1.0 / std::pow(2.0 * B, 3)));
  tabulate.setArg(3, static_cast<int>(layout.plane_size()));
  tabulate.setArg(4, table);
  detail::check(cl.queue.enqueueNDRangeKernel(tabulate, cl::NullRange, cl::NDRange(half + 2, half + 2, half + 3)),
                "tabulating the derivative of " + filter.name());

  DerivativeTable result{filter, TableMethod::fft, layout, std::vector<float>(layout.size()), 0.0};
  detail::check(cl.queue.enqueueReadBuffer(table, CL_TRUE, 0, layout.size() * sizeof(float), result.values.data()),
                "reading the derivative table of " + filter.name());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

DerivativeTable tabulate_derivative(Context& context, const Filter& filter, const TableOptions& options) {
  TableMethod method = resolve_derivative_method(filter, options);
  DerivativeLayout layout(options.resolution, filter.half_width());
  if (method == TableMethod::fft) return tabulate_derivative_by_fft(context.impl(), filter, layout);
  // The exact derivatives are evaluated on the host in double precision, then rounded.
  auto start = std::chrono::steady_clock::now();
  reference::DerivativeTable exact = reference::tabulate_derivative(filter, {options.resolution, TableMethod::exact});
  DerivativeTable result{filter, TableMethod::exact, layout,
                         std::vector<float>(exact.values.begin(), exact.values.end()), 0.0};
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace bccspline
