#include "bccspline/study/signal.hpp"

#include <cmath>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "bccspline/tiled_render.hpp"
#include "core/allocate.hpp"
#include "core/constants.hpp"
#include "core/parallel_for.hpp"
#include "study/native_device.hpp"

namespace bccspline {
namespace {

using detail::kPi;
constexpr double kMlFrequency = 6.0;  // f_M
constexpr double kMlAlpha = 0.25;     // α

}  // namespace

Signal Signal::parse(const std::string& name) {
  for (const Signal& s : all())
    if (s.name() == name) return s;
  throw InvalidArgument("unknown signal '" + name + "' (expected ml, gauss, sphere or linear)");
}

std::vector<Signal> Signal::all() {
  return {Signal(Kind::marschner_lobb), Signal(Kind::gauss), Signal(Kind::sphere), Signal(Kind::linear)};
}

std::string Signal::name() const {
  switch (kind_) {
    case Kind::marschner_lobb: return "ml";
    case Kind::gauss: return "gauss";
    case Kind::sphere: return "sphere";
    case Kind::linear: return "linear";
  }
  return "?";
}

double Signal::value(const std::array<double, 3>& p) const {
  const double x = p[0], y = p[1], z = p[2];
  switch (kind_) {
    case Kind::marschner_lobb: {
      double r = std::sqrt(x * x + y * y);  // the distance to the z axis, not to the origin
      double rho = std::cos(2.0 * kPi * kMlFrequency * std::cos(kPi * r / 2.0));
      return (1.0 - std::sin(kPi * z / 2.0) + kMlAlpha * (1.0 + rho)) / (2.0 * (1.0 + kMlAlpha));
    }
    case Kind::gauss: return std::exp(-4.0 * (x * x + y * y + z * z));
    case Kind::sphere: return std::sqrt(x * x + y * y + z * z);
    case Kind::linear: return 0.5 + 0.2 * x - 0.3 * y + 0.4 * z;
  }
  return 0.0;
}

std::array<double, 3> Signal::gradient(const std::array<double, 3>& p) const {
  const double x = p[0], y = p[1], z = p[2];
  switch (kind_) {
    case Kind::marschner_lobb: {
      // ρ'(r) = π² f_M sin(2π f_M cos(πr/2)) sin(πr/2); ∂r/∂x = x/r. The ratio sin(πr/2)/r is
      // written as (π/2)·sinc(πr/2), finite on the z axis.
      double r = std::sqrt(x * x + y * y);
      double t = kPi * r / 2.0;
      double sin_over_r = t < 1e-8 ? kPi / 2.0 : std::sin(t) / r;
      double drho_over_r = kPi * kPi * kMlFrequency * std::sin(2.0 * kPi * kMlFrequency * std::cos(t)) * sin_over_r;
      double scale = 1.0 / (2.0 * (1.0 + kMlAlpha));
      return {scale * kMlAlpha * drho_over_r * x, scale * kMlAlpha * drho_over_r * y,
              -scale * (kPi / 2.0) * std::cos(kPi * z / 2.0)};
    }
    case Kind::gauss: {
      double f = std::exp(-4.0 * (x * x + y * y + z * z));
      return {-8.0 * x * f, -8.0 * y * f, -8.0 * z * f};
    }
    case Kind::sphere: {
      double r = std::sqrt(x * x + y * y + z * z);
      if (r == 0.0) return {0.0, 0.0, 0.0};
      return {x / r, y / r, z / r};
    }
    case Kind::linear: return {0.2, -0.3, 0.4};
  }
  return {0.0, 0.0, 0.0};
}

long long SignalGrid::nominal_samples() const {
  long long n = static_cast<long long>(resolution) * resolution * resolution;
  return lattice == Lattice::bcc ? 2 * n : n;
}

int sampling_margin(const Filter& filter) {
  return static_cast<int>(std::ceil(filter.half_width())) + 1;
}

SignalGrid signal_grid(const Filter& filter, int resolution) {
  SignalGrid g;
  g.lattice = filter.lattice();
  g.resolution = resolution;
  g.margin = sampling_margin(filter);
  return g;
}

int equal_sample_count_resolution(int bcc_resolution) {
  return static_cast<int>(std::lround(std::cbrt(2.0) * bcc_resolution));
}

namespace {

void check_grid(const SignalGrid& grid) {
  if (grid.resolution < 2 || grid.resolution > 1024)
    throw InvalidArgument("resolution " + std::to_string(grid.resolution) + " is out of range (2 … 1024)");
  if (grid.margin < 0) throw InvalidArgument("the sampling margin must not be negative");
}

// The grid of sample_coefficients: signal_grid widened by the prefilter's margin.
SignalGrid coefficient_grid(const Filter& filter, int resolution, Prefilter prefilter_kind) {
  SignalGrid grid = signal_grid(filter, resolution);
  grid.margin += prefilter_margin(filter, prefilter_kind);
  return grid;
}

}  // namespace

Volume sample_signal(Context& context, const Signal& signal, const SignalGrid& grid) {
  check_grid(grid);
  Volume v;
  v.lattice = grid.lattice;
  int n = grid.points_per_axis();
  v.dims = {n, n, n};
  v.spacing = grid.spacing();
  v.origin = {grid.origin(), grid.origin(), grid.origin()};
  detail::resize(v.samples, v.size(), "the samples of " + signal.name() + " (" + std::to_string(n) + "³" +
                                          (v.sublattices() == 2 ? "×2" : "") + " floats)");

  detail::NativeDevice device(context);
  cl::Kernel k = device.kernel(study_kernels::signals_cl, "sample_signal");
  cl::Buffer out = device.buffer(CL_MEM_WRITE_ONLY, v.samples.size() * sizeof(float), "the sampled signal");
  detail::set_args(k, static_cast<int>(signal.kind()), cl_int4{{n, n, n, v.sublattices()}},
                   cl_float4{{static_cast<float>(v.origin[0]), static_cast<float>(v.origin[1]),
                              static_cast<float>(v.origin[2]), static_cast<float>(v.spacing)}},
                   out);
  detail::run(device.queue, k, cl::NDRange(n, n, n * v.sublattices()));
  detail::read(device.queue, out, v.samples, "the sampled signal");
  return v;
}

PreciseVolume sample_signal_precise(const Signal& signal, const SignalGrid& grid) {
  check_grid(grid);
  PreciseVolume v;
  v.lattice = grid.lattice;
  const int n = grid.points_per_axis();
  v.dims = {n, n, n};
  v.spacing = grid.spacing();
  v.origin = {grid.origin(), grid.origin(), grid.origin()};
  detail::resize(v.samples, static_cast<std::size_t>(n) * n * n * v.sublattices(),
                 "the samples of " + signal.name() + " (" + std::to_string(n) + "³" + (v.sublattices() == 2 ? "×2" : "") +
                     " doubles)");
  detail::parallel_for(n * v.sublattices(), [&](int slab) {
    const int s = slab / n, k = slab % n;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Vec3 x{v.origin[0] + v.spacing * (i + 0.5 * s), v.origin[1] + v.spacing * (j + 0.5 * s),
               v.origin[2] + v.spacing * (k + 0.5 * s)};
        v.samples[((static_cast<std::size_t>(s) * n + k) * n + j) * n + i] = signal.value(x);
      }
  });
  return v;
}

std::array<double, 2> Signal::range() const {
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k <= 32; ++k)
    for (int j = 0; j <= 32; ++j)
      for (int i = 0; i <= 32; ++i) {
        const double v = value({i / 16.0 - 1.0, j / 16.0 - 1.0, k / 16.0 - 1.0});
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  return {lo, hi};
}

Volume sample_coefficients(Context& context, const Signal& signal, const KernelTable& table, int resolution,
                           Prefilter prefilter_kind) {
  Volume samples = sample_signal(context, signal, coefficient_grid(table.filter, resolution, prefilter_kind));
  if (prefilter_kind == Prefilter::none) return samples;
  return prefilter(context, samples, table, prefilter_kind);
}

Volume sample_coefficients(Context& context, const Signal& signal, const Filter& filter, int resolution,
                           Prefilter prefilter_kind) {
  Volume samples = sample_signal(context, signal, coefficient_grid(filter, resolution, prefilter_kind));
  if (prefilter_kind == Prefilter::none) return samples;
  return prefilter(context, samples, filter, prefilter_kind);
}

void load_signal(TiledRenderer& renderer, const Signal& signal, int resolution, Prefilter prefilter_kind) {
  Volume samples =
      sample_signal(renderer.context(0), signal, coefficient_grid(renderer.filter(), resolution, prefilter_kind));
  renderer.load_volume(samples, prefilter_kind);
}

}  // namespace bccspline
