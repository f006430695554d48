// Generalized interpolation on the device: c = F⁻¹[F[f] / A], A the DTFT of the kernel's lattice
// samples, over the mirror-extended volume (cl/prefilter.cl).
//
// The BCC transform. A BCC volume is two CC grids, sub-lattice 1 offset by (½, ½, ½). With the
// mirror extension both are periodic with periods P_a along the axes, and the BCC lattice modulo
// those periods has 2·P_x P_y P_z points, hence as many frequencies: the CC frequencies
// ω = 2πm/P (m_a < P_a) and their shifts ω + 2π·e_x (2π·e_x is not on the reciprocal FCC
// lattice 2π·{m : Σm even}, so it is a distinct frequency). With F0, F1 the CC transforms of
// the two sub-lattices and t = e^{−iω·(½,½,½)}, the BCC transform is F0 + t·F1 at ω and F0 − t·F1
// at ω + 2π·e_x, and the lattice DTFT is A0 + A1 and A0 − A1. So the BCC transform costs two CC
// transforms of one sub-lattice's size plus a point-wise combination. Both sub-lattices are real,
// so they travel as the real and imaginary parts of one complex grid: one forward and one
// inverse complex FFT of P_x P_y P_z points in all (P_a ≈ 2X_a for the mirror extension, the
// next length clFFT transforms at or above 2X_a − 1), the same as for CC data with the same
// number of samples per sub-lattice. No embedding into a finer CC grid is needed.
#include <algorithm>
#include <cmath>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/launch.hpp"
#include "prefilter/lattice_convolution.hpp"
#include "prefilter/prefilter_detail.hpp"

namespace bccspline::detail {
namespace {

std::string size_text(const std::array<int, 3>& d) {
  return std::to_string(d[0]) + "×" + std::to_string(d[1]) + "×" + std::to_string(d[2]);
}

// One solve in the frequency domain. Where the mirror period is a length clFFT transforms, it is
// the interpolation of the mirror extension up to rounding; elsewhere the longer period leaves a
// seam in the extension, whose effect reaches the faces and is removed by interpolate()'s
// refinement.
Volume solve_in_frequency_domain(Context& context, const Volume& samples, const Filter& filter,
                                 const std::vector<LatticeTap>& lattice_values) {
  const bool bcc = samples.lattice == Lattice::bcc;
  const auto& d = samples.dims;
  std::array<int, 3> period{}, tops{};
  for (int a = 0; a < 3; ++a) {
    tops[a] = mirror_top(samples.lattice, d[a]);
    period[a] = fft_length_at_least(bcc ? 2 * d[a] - 1 : 2 * d[a] - 2);
  }

  // The taps of the first octant with their mirror images folded in (A is even in each axis).
  std::vector<cl_int4> tap_index;
  std::vector<float> tap_weight;
  int reach = 0;
  for (const LatticeTap& t : lattice_values) {
    if (t.offset[0] < -1e-9 || t.offset[1] < -1e-9 || t.offset[2] < -1e-9) continue;
    cl_int4 j{};
    double weight = t.weight;
    for (int a = 0; a < 3; ++a) {
      j.s[a] = static_cast<int>(std::lround(2 * t.offset[a]));
      if (j.s[a] != 0) weight *= 2.0;
      reach = std::max(reach, j.s[a]);
    }
    j.s[3] = j.s[0] & 1;  // sub-lattice 1: half-integer coordinates
    tap_index.push_back(j);
    tap_weight.push_back(static_cast<float>(weight));
  }
  if (tap_index.empty()) throw InvalidArgument("internal: no lattice samples for " + filter.name());
  const int stride = reach + 1;
  std::vector<float> cosines;
  cl_int4 cos_offset{};
  const double pi = 3.14159265358979323846;
  for (int a = 0; a < 3; ++a) {
    cos_offset.s[a] = static_cast<int>(cosines.size());
    for (int m = 0; m < period[a]; ++m)
      for (int j = 0; j < stride; ++j) cosines.push_back(static_cast<float>(std::cos(pi * m * j / period[a])));
  }

  Context::Impl& cl = detail::impl_of(context);
  cl::Kernel pack = cl.kernel(kernels::prefilter_cl, "", "pack_mirrored_lattice");
  cl::Kernel divide = cl.kernel(kernels::prefilter_cl, "", bcc ? "divide_bcc" : "divide_cc");
  cl::Kernel unpack = cl.kernel(kernels::prefilter_cl, "", "unpack_lattice");
  FftPlan& plan = cl.fft_plan(period);

  const std::size_t bins = static_cast<std::size_t>(period[0]) * period[1] * period[2];
  const cl::NDRange grid_range(period[0], period[1], period[2]);
  const cl_int4 dims4{{d[0], d[1], d[2], samples.sublattices()}};
  const cl_int4 period4{{period[0], period[1], period[2], 0}};
  cl::Buffer in = cl.buffer(CL_MEM_READ_ONLY, samples.samples.size() * sizeof(float), "the samples to prefilter",
                            samples.samples.data());
  cl::Buffer grid = cl.buffer(CL_MEM_READ_WRITE, bins * 2 * sizeof(float),
                              "the " + size_text(period) + " mirror-extended complex grid");
  cl::Buffer cos_buffer = cl.buffer(CL_MEM_READ_ONLY, cosines.size() * sizeof(float), "the DTFT cosines", cosines.data());
  cl::Buffer index_buffer = cl.buffer(CL_MEM_READ_ONLY, tap_index.size() * sizeof(cl_int4), "the lattice samples",
                                      tap_index.data());
  cl::Buffer weight_buffer = cl.buffer(CL_MEM_READ_ONLY, tap_weight.size() * sizeof(float), "the lattice sample weights",
                                       tap_weight.data());

  set_args(pack, in, dims4, period4, cl_int4{{tops[0], tops[1], tops[2], 0}}, grid);
  run(cl, pack, grid_range, "packing the mirror-extended samples");
  plan.forward(cl.queue, grid);

  // The raw inverse sum needs 1/(P_x P_y P_z); it is folded into the division.
  const float scale = static_cast<float>(1.0 / static_cast<double>(bins));
  cl::Buffer coefficients = grid;
  cl_uint arg = 0;
  if (bcc) {
    // Bin m reads bins m and −m, so the result goes to a second grid (divide_bcc's extra argument).
    coefficients = cl.buffer(CL_MEM_READ_WRITE, bins * 2 * sizeof(float), "the " + size_text(period) + " coefficient grid");
    arg = set_args(divide, grid, coefficients);
  } else {
    arg = set_args(divide, grid);
  }
  set_args_from(divide, arg, period4, cos_buffer, cos_offset, stride, index_buffer, weight_buffer,
                static_cast<int>(tap_index.size()), scale);
  run(cl, divide, grid_range, "dividing by the lattice DTFT");
  if (bcc) grid = cl::Buffer();  // released once the division is done with it
  plan.backward(cl.queue, coefficients);

  Volume out = samples;
  cl::Buffer result = cl.buffer(CL_MEM_WRITE_ONLY, out.samples.size() * sizeof(float), "the interpolation coefficients");
  set_args(unpack, coefficients, period4, dims4, result);
  run(cl, unpack, cl::NDRange(d[0], d[1], d[2]), "taking the coefficients");
  read(cl, result, out.samples, "the interpolation coefficients");
  return out;
}

}  // namespace

// The frequency-domain solve, then iterative refinement against the mirror extension that
// reconstruction reads (core/mirror_index.hpp): the residual r = f − Σ_p c(p) φ(q − p) at every
// sample q, taken in double on the host, is solved again and added, until it is at the float
// rounding of the coefficients. So f̃ meets every sample, on the faces, edges and corners too,
// whatever period the FFT used. With the mirror period itself the first residual is already at
// rounding and nothing more is solved.
Volume interpolate(Context& context, const Volume& samples, const Filter& filter,
                   const std::vector<LatticeTap>& lattice_values) {
  Volume c = solve_in_frequency_domain(context, samples, filter, lattice_values);
  double data_scale = 0.0;
  for (float f : samples.samples) data_scale = std::max(data_scale, std::fabs(static_cast<double>(f)));
  constexpr int kMaxRefinements = 4;
  for (int step = 0; step < kMaxRefinements; ++step) {
    const std::vector<double> fitted = convolve_lattice(samples.lattice, samples.dims, c.samples, lattice_values);
    double scale = data_scale, worst = 0.0;
    for (float v : c.samples) scale = std::max(scale, std::fabs(static_cast<double>(v)));
    Volume residual = samples;
    for (std::size_t n = 0; n < fitted.size(); ++n) {
      const double r = static_cast<double>(samples.samples[n]) - fitted[n];
      residual.samples[n] = static_cast<float>(r);
      worst = std::max(worst, std::fabs(r));
    }
    // About ten float roundings of the largest coefficient: below it a step gains nothing.
    if (worst <= 1e-6 * scale) break;
    const Volume correction = solve_in_frequency_domain(context, residual, filter, lattice_values);
    for (std::size_t n = 0; n < c.samples.size(); ++n) c.samples[n] += correction.samples[n];
  }
  return c;
}

}  // namespace bccspline::detail
