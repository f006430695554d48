#pragma once
#include "bccspline/study/export.hpp"
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bccspline/prefilter.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/study/signal.hpp"
#include "bccspline/table.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

class Context;

// The error figures of docs/mathematics.md for one signal, filter and resolution.
struct ErrorFigures {
  std::string signal;
  Lattice lattice = Lattice::bcc;
  std::string filter;
  int resolution = 0;          // N for BCC N³×2, M for CC M³
  long long samples = 0;       // 2N³ or M³
  double rms = 0.0;            // of f̃ − f over the points
  double max = 0.0;            // max |f̃ − f|
  double grad_mean_deg = 0.0;  // angle between ∇f̃ (central differences, s = h/2, or analytic) and ∇f,
  double grad_p95_deg = 0.0;   //   over the points with |∇f| > 0.5
  bool analytic_gradient = false;  // ∇f̃ from the derivative table instead of central differences
  bool precise = false;            // measured by the precise (double) path
  // Which precise path: "device exact" (PreciseDeviceReconstructor: the exact piecewise
  // polynomials in double on the device, box-cubic and bcc2 on a device with fp64), "host exact"
  // (closed forms) or "host tables" (PreciseReconstructor's double tables); empty otherwise.
  std::string precise_path;
  std::size_t gradient_points = 0;  // how many points that was
  std::optional<double> order;      // log(rms₁/rms₂)/log(N₂/N₁) against the previous resolution
  Prefilter prefilter = Prefilter::none;  // how the samples became coefficients
  Neighbours neighbours = Neighbours::table;  // which lattice points the device path visited
  KernelMethod method = KernelMethod::table;  // how the device path evaluated the kernel (exact or table)
};

struct ErrorOptions {
  std::size_t points = 200000;
  std::uint64_t seed = 20081;
  // ∇f̃ exactly from a derivative table (tabulate_derivative, at the kernel table's resolution)
  // instead of central differences with offset h/2.
  bool analytic_gradient = false;
  // Precise mode (precise.hpp): the signal sampled and f̃, ∇f̃ evaluated in double precision,
  // with kernel evaluation contributing < 1e-8 to f̃: on the device from the exact piecewise
  // polynomials where device_precise_filter() (without a prefilter), otherwise on the host (exact
  // forms, or tricubic interpolation of double tables at PreciseOptions' resolution); the kernel
  // table then only names the filter. ErrorFigures::precise_path says which.
  bool precise = false;
  // Prefiltered reconstruction (prefilter.hpp). The sampled volume is widened by
  // prefilter_margin() spacings so that the mirror extension does not reach the cube.
  Prefilter prefilter = Prefilter::none;
  // The lattice points the device path visits (neighbours.hpp); the precise path always sums
  // every point with a non-zero weight.
  Neighbours neighbours = Neighbours::table;
  // How the device path evaluates the kernel (kernel_method.hpp), resolved per filter: exact
  // reconstructs without a table (the kernel table then serves the prefilter only, and
  // `neighbours` does not apply: the exact method visits the open support), and its analytic
  // gradient is the exact one from the same pass instead of the derivative table's.
  KernelMethod method = KernelMethod::table;
};

// The measurement points: uniform in [−1, 1]³ from std::mt19937_64 seeded with `seed`, each
// coordinate −1 + 2·(r >> 11)·2⁻⁵³ for successive draws r (x, y, z in turn); written out so that
// the points do not depend on a standard library's distribution code.
std::vector<Point> error_points(std::size_t count, std::uint64_t seed);

// Samples the signal on the filter's lattice at `resolution` (with the margin that keeps every
// boundary effect out), reconstructs f̃ and ∇f̃ on the device at the points (on the host in
// precise mode), and compares them with the exact signal and gradient (double precision).
ErrorFigures measure_error(Context& context, const Signal& signal, const KernelTable& table, int resolution,
                           const ErrorOptions& options = {});

// One row of a comparison: a filter at a list of resolutions (orders between successive ones).
struct ErrorSeries {
  std::string filter;
  std::vector<int> resolutions;
};

// The paper's comparison on Marschner–Lobb: bcc1, box-linear, bcc3, box-cubic at N = 32, 64, 96
// and cc1, cc3 on CC at equal sample count (M = 40, 81, 121).
std::vector<ErrorSeries> paper_error_series();

// Measures every series (tables at `table_options`), filling in the orders. `progress` (may be
// empty) is called before each measurement with its step number, the total, and its name.
std::vector<ErrorFigures> measure_error_series(
    Context& context, const Signal& signal, const std::vector<ErrorSeries>& series,
    const TableOptions& table_options = {}, const ErrorOptions& options = {},
    const std::function<void(int, int, const std::string&)>& progress = {});

// One JSON object (keys signal, lattice, filter, resolution, samples, rms, max, grad_mean_deg,
// grad_p95_deg, and order where it applies; gradient, precise, prefilter, neighbours and method
// only where they differ from the defaults), or a JSON array of them.
std::string to_json(const ErrorFigures& figures);
std::string to_json(const std::vector<ErrorFigures>& rows);
// A markdown table, one row per measurement (with a prefilter column when a row has one, and a
// method column when a row was measured by the exact method).
std::string to_markdown(const std::vector<ErrorFigures>& rows);

}  // namespace bccspline
