// Boundary::extrapolate: the samples extended beyond the faces by polynomial extrapolation, then
// prefiltered (in double; beyond the padding by the one mirror rule), and the coefficients
// cropped to the band the kernel reaches.
//
// Why it keeps the order: a reconstruction with a prefilter of order L reproduces a polynomial P
// of degree < L only where every coefficient it reads is the one P gives. Under the mirror, the
// coefficients beyond a face are those of P's reflection, so even a linear P with a non-zero
// normal derivative is lost within the kernel's reach of the face. Extrapolation of degree L − 1
// continues P itself: one-dimensional Lagrange extrapolation along an axis is exact for every
// polynomial of degree ≤ L − 1 in that coordinate (whatever the others do), so applied axis by
// axis it is exact for total degree ≤ L − 1, and each BCC sub-lattice is a CC grid of its own.
// The prefilter then sees P over a margin wide enough that its own mirror, at the padded faces,
// does not reach the band that is kept (prefilter_margin).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bccspline/error.hpp"
#include "bccspline/precise.hpp"
#include "bccspline/prefilter.hpp"
#include "prefilter/lattice_convolution.hpp"
#include "prefilter/prefilter_detail.hpp"

namespace bccspline {
namespace {

// Lagrange weights w_j of the nodes 0 … degree for the value at t: P(t) = Σ_j w_j P(j).
std::vector<double> lagrange_weights(int degree, double t) {
  std::vector<double> w(static_cast<std::size_t>(degree) + 1, 1.0);
  for (int j = 0; j <= degree; ++j)
    for (int m = 0; m <= degree; ++m)
      if (m != j) w[j] *= (t - m) / (j - m);
  return w;
}

// One axis padded: every line of samples along `axis` (per sub-lattice) gets `padding` samples
// before its first and after its last, extrapolated from the nearest ones.
PreciseVolume pad_axis(const PreciseVolume& in, int axis, int padding, int degree) {
  PreciseVolume out{in.lattice, in.dims, in.spacing, in.origin, {}};  // the samples below
  out.dims[axis] += 2 * padding;
  out.origin[axis] -= padding * in.spacing;
  const int n = in.dims[axis];
  const int d = std::min(degree, n - 1);
  // weights[k − 1]: the value k samples beyond the face from the samples 0 … d inward.
  std::vector<std::vector<double>> weights;
  for (int k = 1; k <= padding; ++k) weights.push_back(lagrange_weights(d, -static_cast<double>(k)));

  const auto& di = in.dims;
  const auto& dout = out.dims;
  std::size_t stride_in = 1, stride_out = 1;
  for (int a = 0; a < axis; ++a) {
    stride_in *= static_cast<std::size_t>(di[a]);
    stride_out *= static_cast<std::size_t>(dout[a]);
  }
  const std::size_t lines_before = stride_in;  // the axes below `axis` (same in and out)
  std::size_t lines_after = static_cast<std::size_t>(in.sublattices());
  for (int a = axis + 1; a < 3; ++a) lines_after *= static_cast<std::size_t>(di[a]);
  out.samples.assign(static_cast<std::size_t>(dout[0]) * dout[1] * dout[2] * in.sublattices(), 0);

  for (std::size_t outer = 0; outer < lines_after; ++outer)
    for (std::size_t inner = 0; inner < lines_before; ++inner) {
      const std::size_t base_in = outer * n * stride_in + inner;
      const std::size_t base_out = outer * dout[axis] * stride_out + inner;
      auto at = [&](int i) { return in.samples[base_in + static_cast<std::size_t>(i) * stride_in]; };
      auto put = [&](int i, double v) { out.samples[base_out + static_cast<std::size_t>(i + padding) * stride_out] = v; };
      for (int i = 0; i < n; ++i) put(i, at(i));
      for (int k = 1; k <= padding; ++k) {
        double low = 0.0, high = 0.0;
        for (int j = 0; j <= d; ++j) {
          low += weights[k - 1][j] * at(j);
          high += weights[k - 1][j] * at(n - 1 - j);
        }
        put(-k, low);
        put(n - 1 + k, high);
      }
    }
  return out;
}

PreciseVolume extrapolate(const PreciseVolume& samples, int padding, int degree) {
  if (padding < 0 || degree < 0)
    throw InvalidArgument("extrapolate_samples: the padding (" + std::to_string(padding) + ") and the degree (" +
                          std::to_string(degree) + ") must not be negative");
  PreciseVolume out = samples;
  for (int axis = 0; axis < 3; ++axis) out = pad_axis(out, axis, padding, degree);
  return out;
}

// `cut` samples off both ends of every axis.
PreciseVolume crop(const PreciseVolume& in, int cut) {
  PreciseVolume out{in.lattice, in.dims, in.spacing, in.origin, {}};  // the samples below
  for (int a = 0; a < 3; ++a) {
    out.dims[a] -= 2 * cut;
    out.origin[a] += cut * in.spacing;
  }
  out.samples.resize(static_cast<std::size_t>(out.dims[0]) * out.dims[1] * out.dims[2] * in.sublattices());
  std::size_t n = 0;
  for (int s = 0; s < in.sublattices(); ++s)
    for (int k = 0; k < out.dims[2]; ++k)
      for (int j = 0; j < out.dims[1]; ++j)
        for (int i = 0; i < out.dims[0]; ++i)
          out.samples[n++] =
              in.samples[((static_cast<std::size_t>(s) * in.dims[2] + k + cut) * in.dims[1] + j + cut) * in.dims[0] + i + cut];
  return out;
}

}  // namespace

Boundary parse_boundary(const std::string& name) {
  if (name == "mirror") return Boundary::mirror;
  if (name == "extrapolate") return Boundary::extrapolate;
  throw InvalidArgument("unknown boundary rule '" + name + "' (expected mirror or extrapolate)");
}

std::string to_string(Boundary boundary) { return boundary == Boundary::mirror ? "mirror" : "extrapolate"; }

int kernel_reach(const Filter& filter) { return static_cast<int>(std::ceil(filter.half_width())); }

Volume extrapolate_samples(const Volume& samples, int padding, int degree) {
  samples.validate();
  // In double, rounded once: each axis's pass would otherwise round values it then amplifies.
  return detail::single_precision(extrapolate(PreciseVolume::from(samples), padding, degree));
}

namespace detail {

Volume single_precision(const PreciseVolume& layout, const std::vector<double>& values) {
  Volume out;
  out.lattice = layout.lattice;
  out.dims = layout.dims;
  out.spacing = layout.spacing;
  out.origin = layout.origin;
  out.samples.assign(values.begin(), values.end());
  return out;
}

PreciseVolume extrapolated_coefficients(Context& context, const PreciseVolume& samples, const Filter& filter,
                                        Prefilter kind, const std::vector<LatticeTap>& lattice_values) {
  for (int n : samples.dims)
    if (n < 2) throw InvalidArgument("prefilter: extrapolation beyond the faces needs at least 2 samples along each axis");
  const int band = kernel_reach(filter);
  const int padding = band + prefilter_margin(filter, kind);
  const PreciseVolume f = extrapolate(samples, padding, approximation_order(filter) - 1);
  PreciseVolume c = f;
  if (kind == Prefilter::quasi) c.samples = convolve_lattice(f.lattice, f.dims, f.samples, quasi_taps(filter));
  if (kind == Prefilter::interpolate) {
    // The continued samples grow away from the faces (random data continued cubically over
    // twenty spacings reach 10⁹ in the corners), and one float solve's error is a fraction of
    // the largest of them everywhere. So the coefficients are held in double and refined
    // against the double residual, each float solve multiplying the error by about 1e-6: three
    // solves bring it below the float rounding of the band that is kept.
    std::fill(c.samples.begin(), c.samples.end(), 0.0);
    Volume residual = single_precision(f);  // c = 0: the first residual is f itself
    for (int step = 0; step < 3; ++step) {
      if (step > 0) {
        const std::vector<double> fitted = convolve_lattice(f.lattice, f.dims, c.samples, lattice_values);
        for (std::size_t n = 0; n < fitted.size(); ++n) residual.samples[n] = static_cast<float>(f.samples[n] - fitted[n]);
      }
      const Volume correction = interpolate(context, residual, filter, lattice_values);
      for (std::size_t n = 0; n < c.samples.size(); ++n) c.samples[n] += correction.samples[n];
    }
  }
  return crop(c, padding - band);
}

}  // namespace detail

}  // namespace bccspline
