#include "bccspline/resample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "bccspline/error.hpp"
#include "core/allocate.hpp"
#include "device/context_impl.hpp"
#include "device/launch.hpp"
#include "reconstruct/resample_detail.hpp"

namespace bccspline {
namespace {

std::string size_text(const std::array<int, 3>& d) {
  return std::to_string(d[0]) + "×" + std::to_string(d[1]) + "×" + std::to_string(d[2]);
}

cl_int4 int4_of(const std::array<int, 3>& d) { return {{d[0], d[1], d[2], 0}}; }

std::size_t count(const std::array<int, 3>& d) {
  return static_cast<std::size_t>(d[0]) * d[1] * d[2];
}

cl::NDRange range_of(const std::array<int, 3>& d) {
  return cl::NDRange(static_cast<std::size_t>(d[0]), static_cast<std::size_t>(d[1]), static_cast<std::size_t>(d[2]));
}

void check_cc_input(const Volume& cc, const char* operation) {
  cc.validate();
  if (cc.lattice != Lattice::cc)
    throw InvalidArgument(std::string(operation) + " needs a CC volume; this one is BCC (" + size_text(cc.dims) + "×2)");
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
    if (cc.dims[a] < 2)
      throw InvalidArgument(std::string(operation) + " needs at least 2 samples along each axis; the volume has " +
                  std::to_string(cc.dims[a]) + " along " + axes[a]);
}

// The spectrum of a CC volume: the samples packed into a complex grid of the padded size (the
// padding mirrored), transformed forward in place (raw sums).
cl::Buffer spectrum_of(Context::Impl& cl, const Volume& cc, const std::array<int, 3>& padded,
                       detail::FftPlan& plan, cl::Kernel& pack) {
  cl::Buffer samples = cl.buffer(CL_MEM_READ_ONLY, cc.samples.size() * sizeof(float),
                                 "the " + size_text(cc.dims) + " input samples", cc.samples.data());
  cl::Buffer grid = cl.buffer(CL_MEM_READ_WRITE, count(padded) * 2 * sizeof(float),
                              "the " + size_text(padded) + " complex spectrum grid");
  detail::set_args(pack, samples, int4_of(cc.dims), grid, int4_of(padded));
  detail::run(cl, pack, range_of(padded), "packing the samples");
  plan.forward(cl.queue, grid);
  return grid;
}

// The result of a resampling: a volume of `dims` on `lattice` with its samples allocated, and
// the device buffer the last kernel writes them to (read back by read_back).
struct DeviceVolume {
  Volume volume;
  cl::Buffer samples;
};

DeviceVolume output_volume(Context::Impl& cl, Lattice lattice, const std::array<int, 3>& dims, double spacing,
                           const std::array<double, 3>& origin, const std::string& what) {
  DeviceVolume out;
  out.volume.lattice = lattice;
  out.volume.dims = dims;
  out.volume.spacing = spacing;
  out.volume.origin = origin;
  detail::resize(out.volume.samples, out.volume.size(), "the resampled volume");
  out.samples = cl.buffer(CL_MEM_WRITE_ONLY, out.volume.samples.size() * sizeof(float), what);
  return out;
}

Volume read_back(Context::Impl& cl, DeviceVolume& out, const std::string& what) {
  detail::read(cl, out.samples, out.volume.samples, what);
  return std::move(out.volume);
}

}  // namespace

namespace detail {

std::array<int, 3> padded_dims(const std::array<int, 3>& dims) {
  return {fft_length_at_least(dims[0]), fft_length_at_least(dims[1]), fft_length_at_least(dims[2])};
}

std::vector<float> fcc_passband(Context& context, std::array<int, 3> padded, int factor) {
  Context::Impl& cl = detail::impl_of(context);
  cl::Kernel mask = cl.kernel(kernels::lowpass_cl, "", "fcc_lowpass");
  std::vector<float> ones(count(padded) * 2);
  for (std::size_t n = 0; n < ones.size(); n += 2) ones[n] = 1.0f;
  cl::Buffer grid = cl.buffer(CL_MEM_READ_WRITE, ones.size() * sizeof(float), "the pass-band grid", ones.data());
  set_args(mask, grid, int4_of(padded), factor);
  run(cl, mask, range_of(padded), "masking the pass band");
  read(cl, grid, ones, "the pass band");
  std::vector<float> weights(count(padded));
  for (std::size_t n = 0; n < weights.size(); ++n) weights[n] = ones[2 * n];
  return weights;
}

}  // namespace detail

Volume downsample_to_bcc(Context& context, const Volume& cc, int factor) {
  check_cc_input(cc, "downsample_to_bcc");
  if (factor < 2 || factor % 2 != 0)
    throw InvalidArgument("downsample_to_bcc: the factor must be even and at least 2 (got " + std::to_string(factor) +
                "): the BCC sub-lattice 1 sits at half the output spacing, on a CC sample only for even factors");
  std::array<int, 3> out_dims{cc.dims[0] / factor, cc.dims[1] / factor, cc.dims[2] / factor};
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
    if (out_dims[a] < 2)
      throw InvalidArgument("downsample_to_bcc: factor " + std::to_string(factor) + " leaves " + std::to_string(out_dims[a]) +
                  " sample(s) along " + axes[a] + " (the volume has " + std::to_string(cc.dims[a]) +
                  "); at least 2 per axis are needed");

  Context::Impl& cl = detail::impl_of(context);
  const std::array<int, 3> padded = detail::padded_dims(cc.dims);
  // Build everything first: compilation and plan baking are reported apart (build_seconds).
  cl::Kernel pack = cl.kernel(kernels::lowpass_cl, "", "pack_mirrored");
  cl::Kernel mask = cl.kernel(kernels::lowpass_cl, "", "fcc_lowpass");
  cl::Kernel gather = cl.kernel(kernels::lowpass_cl, "", "gather_bcc");
  detail::FftPlan& plan = cl.fft_plan(padded);

  cl::Buffer grid = spectrum_of(cl, cc, padded, plan, pack);
  detail::set_args(mask, grid, int4_of(padded), factor);
  detail::run(cl, mask, range_of(padded), "applying the FCC pass band");
  plan.backward(cl.queue, grid);

  const std::string what = "the " + size_text(out_dims) + "×2 BCC samples";
  DeviceVolume out = output_volume(cl, Lattice::bcc, out_dims, cc.spacing * factor, cc.origin, what);
  const float scale = static_cast<float>(1.0 / static_cast<double>(count(padded)));
  detail::set_args(gather, grid, int4_of(padded), factor, scale, out.samples, int4_of(out_dims));
  detail::run(cl, gather, range_of(out_dims), "taking the BCC samples");
  return read_back(cl, out, what);
}

Volume resample_cc(Context& context, const Volume& cc, std::array<int, 3> size) {
  check_cc_input(cc, "resample_cc");
  for (int n : size)
    if (n < 1) throw InvalidArgument("resample_cc: the target size must be positive along every axis (got " + size_text(size) + ")");
  // One spacing for the three axes: the mean ratio, which must reproduce every target length.
  double ratio = 0.0;
  for (int a = 0; a < 3; ++a) ratio += static_cast<double>(cc.dims[a]) / size[a] / 3.0;
  for (int a = 0; a < 3; ++a)
    if (std::abs(cc.dims[a] / ratio - size[a]) > 0.5) {
      char text[160];
      std::snprintf(text, sizeof text, "%.4g, %.4g, %.4g", double(cc.dims[0]) / size[0], double(cc.dims[1]) / size[1],
                    double(cc.dims[2]) / size[2]);
      throw InvalidArgument("resample_cc: the target " + size_text(size) + " does not share one spacing with the source " +
                  size_text(cc.dims) + " (the ratios per axis are " + text +
                  "; each axis must round to its target at one common ratio)");
    }

  Context::Impl& cl = detail::impl_of(context);
  const std::array<int, 3> padded = detail::padded_dims(cc.dims);
  // The cube pass band |s| ≤ P/(2r) in bins (closed; the relative slack keeps a band edge that
  // is exactly on a bin, such as r = 2, from being lost to rounding), at most the Nyquist bin.
  std::array<int, 3> half_band{}, compact{};
  for (int a = 0; a < 3; ++a) {
    half_band[a] = std::min(static_cast<int>(std::floor(padded[a] / (2.0 * ratio) * (1.0 + 1e-12))), padded[a] / 2);
    compact[a] = 2 * half_band[a] + 1;
  }

  cl::Kernel pack = cl.kernel(kernels::lowpass_cl, "", "pack_mirrored");
  cl::Kernel crop = cl.kernel(kernels::lowpass_cl, "", "crop_cube");
  cl::Kernel evaluate = cl.kernel(kernels::lowpass_cl, "", "evaluate_axis");
  cl::Kernel real = cl.kernel(kernels::lowpass_cl, "", "real_part");
  detail::FftPlan& plan = cl.fft_plan(padded);

  cl::Buffer grid = spectrum_of(cl, cc, padded, plan, pack);
  cl::Buffer current = cl.buffer(CL_MEM_READ_WRITE, count(compact) * 2 * sizeof(float),
                                 "the " + size_text(compact) + " cropped spectrum");
  detail::set_args(crop, grid, int4_of(padded), int4_of(half_band), current);
  detail::run(cl, crop, range_of(compact), "cropping the spectrum");
  // The full grid and each pass's inputs are released as soon as the queue is done with them
  // (OpenCL keeps a released buffer alive until the commands using it have finished).
  grid = cl::Buffer();

  // Target sample n along an axis sits at u = n·r source samples; bin s contributes
  // e^{2πi s u/P}/P there (the 1/P of each axis makes the three passes the inverse DFT).
  std::array<int, 3> dims = compact;
  for (int a = 0; a < 3; ++a) {
    std::vector<float> twiddle(static_cast<std::size_t>(size[a]) * compact[a] * 2);
    for (int n = 0; n < size[a]; ++n)
      for (int m = 0; m < compact[a]; ++m) {
        double phase = 2.0 * M_PI * (m - half_band[a]) * (n * ratio) / padded[a];
        std::size_t at = (static_cast<std::size_t>(n) * compact[a] + m) * 2;
        twiddle[at] = static_cast<float>(std::cos(phase) / padded[a]);
        twiddle[at + 1] = static_cast<float>(std::sin(phase) / padded[a]);
      }
    cl::Buffer twiddle_buffer = cl.buffer(CL_MEM_READ_ONLY, twiddle.size() * sizeof(float),
                                          "the twiddle factors of one axis", twiddle.data());
    std::array<int, 3> next = dims;
    next[a] = size[a];
    cl::Buffer out = cl.buffer(CL_MEM_READ_WRITE, count(next) * 2 * sizeof(float),
                               "a " + size_text(next) + " partial evaluation");
    detail::set_args(evaluate, current, int4_of(dims), out, int4_of(next), twiddle_buffer, a);
    detail::run(cl, evaluate, range_of(next), "evaluating the cropped spectrum along one axis");
    current = out;
    dims = next;
  }

  const std::string what = "the " + size_text(size) + " resampled volume";
  DeviceVolume result = output_volume(cl, Lattice::cc, size, cc.spacing * ratio, cc.origin, what);
  detail::set_args(real, current, result.samples);
  detail::run(cl, real, cl::NDRange(result.volume.samples.size()), "taking the real part");
  return read_back(cl, result, what);
}

}  // namespace bccspline
