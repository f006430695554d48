#include "bccspline/render.hpp"

#include "bccspline/advanced/method_figures.hpp"

#include "bccspline/derivative_table.hpp"
#include "filter/gradient_program.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/device_measurements.hpp"
#include "method/method_choice.hpp"
#include "render/block_range.hpp"
#include "render/dvr_method_measurement.hpp"
#include "render/gradient_volume.hpp"
#include "device/context_impl.hpp"
#include "device/device_volume.hpp"
#include "device/kernel_arguments.hpp"
#include "device/launch.hpp"
#include "filter/filter_program.hpp"
#include "filter/filter_registry.hpp"
#include "exact/exact_program.hpp"
#include "core/constants.hpp"
#include "core/format_number.hpp"

namespace bccspline {
namespace {

using detail::kPi;

// The most samples one ray may take (RenderOptions::step over the diagonal of the box).
constexpr double kMaxSamplesPerRay = 65536.0;
constexpr int kMaxImageSide = 16384;
constexpr int kTransferEntries = 1024;  // the transfer function's resolution on the device
// Empty-space skipping on two levels (cl/raycast.cl): blocks of kBlockCells³ lattice cells, and
// coarse blocks of kCoarseBlockFactor³ of them, so that a ray through empty space tests a coarse
// block where it would test four blocks (docs/rendering.md, "Empty-space skipping").
constexpr int kBlockCells = 2;
constexpr int kCoarseBlockFactor = 4;

cl_float4 f4(const Vec3& v, double w = 0.0) {
  return {{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(w)}};
}
cl_float4 f4(const std::array<float, 3>& v, float w = 0.0f) { return {{v[0], v[1], v[2], w}}; }

// An InvalidArgument unless the box is finite and not empty on every axis; `subject` names it
// with its verb ("render bounds are").
void check_box(const Box& box, const std::string& subject) {
  for (int a = 0; a < 3; ++a)
    if (!(box.lo[a] < box.hi[a]) || !std::isfinite(box.lo[a]) || !std::isfinite(box.hi[a]))
      throw InvalidArgument(subject + " empty or not finite on axis " + std::string(1, "xyz"[a]));
}

// An InvalidArgument unless the box that clips (`what`) lies inside the sample box: a part of a
// frame casts the frame's samples and cannot reach beyond it.
void check_inside(const Box& box, const Box& sample_box, const std::string& what) {
  auto range = [](double lo, double hi) { return "[" + detail::format_number(lo) + ", " + detail::format_number(hi) + "]"; };
  for (int a = 0; a < 3; ++a)
    if (box.lo[a] < sample_box.lo[a] || box.hi[a] > sample_box.hi[a])
      throw InvalidArgument("the sample box " + range(sample_box.lo[a], sample_box.hi[a]) + " on axis " +
                            std::string(1, "xyz"[a]) + " does not hold " + what + " " + range(box.lo[a], box.hi[a]));
}

// The largest opacity of a piecewise-linear transfer function over [lo, hi]: at the ends or at
// a control point in between.
double max_opacity(const TransferFunction& tf, double lo, double hi) {
  double m = std::max(tf.at(lo)[3], tf.at(hi)[3]);
  for (const auto& p : tf.points)
    if (p.value > lo && p.value < hi) m = std::max(m, p.opacity);
  return m;
}

}  // namespace

Box volume_box(const Volume& volume) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = volume.origin[a];
    b.hi[a] = volume.origin[a] + volume.spacing * (volume.dims[a] - 1);
  }
  return b;
}

Camera framing_camera(const Box& box, double azimuth_deg, double elevation_deg, double fov_deg) {
  Vec3 centre, half;
  for (int a = 0; a < 3; ++a) {
    centre[a] = 0.5 * (box.lo[a] + box.hi[a]);
    half[a] = 0.5 * (box.hi[a] - box.lo[a]);
  }
  const double radius = std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
  if (!(radius > 0.0) || !std::isfinite(radius)) throw InvalidArgument("framing_camera: the box is empty or not finite");
  if (!(fov_deg > 0.0 && fov_deg < 180.0))
    throw InvalidArgument("framing_camera: the field of view must lie strictly between 0° and 180°");
  // The sphere touches the cone of the view at distance r / sin(fov/2) from the eye.
  Camera c = Camera::orbit(azimuth_deg, elevation_deg, radius / std::sin(0.5 * fov_deg * detail::kPi / 180.0), centre);
  c.fov_deg = fov_deg;
  c.view_height = 2.0 * radius;  // an orthographic view of the same camera shows the sphere whole
  return c;
}

ShadingGradient parse_shading_gradient(const std::string& name) {
  if (name == "automatic" || name == "auto") return ShadingGradient::automatic;
  if (name == "central") return ShadingGradient::central;
  if (name == "analytic") return ShadingGradient::analytic;
  if (name == "precomputed") return ShadingGradient::precomputed;
  throw InvalidArgument("unknown gradient '" + name + "' (expected automatic, central, analytic or precomputed)");
}

std::string to_string(ShadingGradient gradient) {
  switch (gradient) {
    case ShadingGradient::automatic: return "automatic";
    case ShadingGradient::central: return "central";
    case ShadingGradient::analytic: return "analytic";
    case ShadingGradient::precomputed: return "precomputed";
  }
  return "?";
}

namespace {

// The exact method's one pass against the table's derivative-table lookups for an analytic
// gradient asked for: the table then reads three derivative tables besides the value's, about
// four table passes a sample, so the exact method wins where its values run at ≥ ¼ of the table's.
constexpr double kAnalyticExactOverTable = 0.25;

std::string dvr_key(const Filter& filter) { return "dvr-table-over-exact/" + filter.name(); }

bool shades_dvr_analytically(const Filter& filter) {
  return filter.has_exact_method() && analytic_shading(filter, ShadingGradient::automatic);
}

}  // namespace

bool analytic_shading(const Filter& filter, ShadingGradient gradient) {
  if (filter.piecewise_constant()) return false;
  return gradient == ShadingGradient::analytic || (gradient == ShadingGradient::automatic && filter.order() >= 2);
}

DvrSpeedRatio DvrSpeedRatio::reference(const Filter& filter) {
  if (!shades_dvr_analytically(filter))
    throw InvalidArgument("filter " + filter.name() + " is not shaded analytically in DVR by an exact method: no DVR figures");
  // The figures and where they were measured: the filter registry (filter/filter_registry.cpp).
  const double ratio = detail::registry_entry(filter).dvr_table_over_exact;
  if (ratio > 0) return {ratio, MethodSpeedRatios::Source::reference};
  return {std::nullopt, MethodSpeedRatios::Source::reference};
}

DvrSpeedRatio measure_dvr_methods(Context& context, const Filter& filter) {
  DvrSpeedRatio::reference(filter);  // refuses the filters without these figures
  const double ratio = detail::measure_dvr_table_over_exact(context, filter);
  detail::record_measurement(context.device(), dvr_key(filter), ratio);
  return {ratio, MethodSpeedRatios::Source::measured};
}

DvrSpeedRatio dvr_speed_ratio(Context& context, const Filter& filter) {
  const DvrSpeedRatio reference = DvrSpeedRatio::reference(filter);
  const std::optional<double> recorded = detail::recalled_measurement(context.device(), dvr_key(filter));
  switch (detail::figures_to_use(context.device(), recorded.has_value())) {
    case MethodSpeedRatios::Source::reference: return reference;
    case MethodSpeedRatios::Source::recorded: return {*recorded, MethodSpeedRatios::Source::recorded};
    case MethodSpeedRatios::Source::measured: break;
  }
  return measure_dvr_methods(context, filter);
}

namespace {

// The isosurface frames' figure of a filter on the reference device (the registry's), if measured.
// An isosurface marches on values one point per work-item, where the values' figures come from
// lanes of many points, so a measured frame decides; elsewhere the values' figures do.
std::optional<double> iso_table_over_exact(const Filter& filter) {
  if (!filter.has_exact_method()) return std::nullopt;
  const double ratio = detail::registry_entry(filter).iso_table_over_exact;
  return ratio > 0 ? std::optional<double>(ratio) : std::nullopt;
}

// resolve_render_method's rule, from the figures of one device (`iso_figure`: the isosurface
// frames' figure where it applies there).
template <class ExactOverTable, class DvrTableOverExact>
KernelMethod render_method(const Filter& filter, KernelMethod method, RenderMode mode, ShadingGradient gradient,
                           ExactOverTable&& exact_over_table, DvrTableOverExact&& dvr_table_over_exact,
                           std::optional<double> iso_figure) {
  if (method == KernelMethod::automatic && mode == RenderMode::dvr && filter.has_exact_method() &&
      !filter.piecewise_constant()) {
    if (gradient == ShadingGradient::analytic)
      return exact_over_table().random >= kAnalyticExactOverTable ? KernelMethod::exact : KernelMethod::table;
    if (analytic_shading(filter, gradient)) {
      const std::optional<double> ratio = dvr_table_over_exact().table_over_exact;
      if (ratio) return *ratio > 1.0 ? KernelMethod::exact : KernelMethod::table;
    }
  }
  if (method == KernelMethod::automatic && mode == RenderMode::isosurface && iso_figure)
    return *iso_figure > 1.0 ? KernelMethod::exact : KernelMethod::table;
  return KernelMethod::automatic;  // the choice by values
}

}  // namespace

KernelMethod resolve_render_method(const Filter& filter, KernelMethod method, RenderMode mode,
                                   ShadingGradient gradient) {
  const KernelMethod chosen =
      render_method(filter, method, mode, gradient, [&] { return MethodSpeedRatios::reference(filter); },
                    [&] { return DvrSpeedRatio::reference(filter); }, iso_table_over_exact(filter));
  return chosen == KernelMethod::automatic ? resolve_kernel_method(filter, method) : chosen;
}

KernelMethod resolve_render_method(Context& context, const Filter& filter, KernelMethod method, RenderMode mode,
                                   ShadingGradient gradient) {
  // The isosurface figures were measured on the reference device and are not recorded per device.
  const bool reference_device = detail::figure_source(context.device()) != detail::FigureSource::recorded_else_measure;
  const KernelMethod chosen =
      render_method(filter, method, mode, gradient, [&] { return method_speed_ratios(context, filter); },
                    [&] { return dvr_speed_ratio(context, filter); },
                    reference_device ? iso_table_over_exact(filter) : std::nullopt);
  return chosen == KernelMethod::automatic ? resolve_kernel_method(context, filter, method) : chosen;
}

RenderMode parse_render_mode(const std::string& name) {
  if (name == "iso" || name == "isosurface") return RenderMode::isosurface;
  if (name == "dvr") return RenderMode::dvr;
  throw InvalidArgument("unknown render mode '" + name + "' (expected iso or dvr)");
}

void RenderOptions::validate() const {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw InvalidArgument("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range (1 … " +
                std::to_string(kMaxImageSide) + " pixels per side)");
  if (!(step > 0.0 && step <= 4.0))
    throw InvalidArgument("ray step " + detail::format_number(step) + " is out of range: it must lie in (0, 4] (units of h)");
  if (!(refine_tolerance > 0.0 && refine_tolerance < 1.0))
    throw InvalidArgument("refinement tolerance " + detail::format_number(refine_tolerance) + " must lie in (0, 1) (units of h)");
  if (!std::isfinite(iso_value)) throw InvalidArgument("iso value must be a finite number");
  if (bounds) check_box(*bounds, "render bounds are");
  if (sample_box) {
    check_box(*sample_box, "the sample box is");
    if (bounds) check_inside(*bounds, *sample_box, "render bounds");
  }
  if (!(termination_opacity > 0.0 && termination_opacity <= 1.0))
    throw InvalidArgument("termination opacity " + detail::format_number(termination_opacity) + " must lie in (0, 1]");
  if (mode == RenderMode::dvr) transfer.validate();
}

struct Renderer::Impl {
  explicit Impl(const Filter& f) : filter(f) {}
  Context* context = nullptr;
  Context::Impl* cl = nullptr;
  Filter filter;
  KernelMethod method = KernelMethod::table;
  std::vector<const KernelSource*> headers;  // the exact method's (exact_program)
  int table_resolution = 256;  // of the derivative table, as the kernel table's
  // The derivative table, tabulated on the first frame that asks for analytic gradients.
  std::optional<cl::Buffer> derivative;
  float d_inv_spacing = 0.0f;
  int d_half_res = 0, d_plane_size = 0;

  void ensure_derivative() {
    if (derivative) return;
    DerivativeTable d = tabulate_derivative(*context, filter, {table_resolution, TableMethod::automatic});
    derivative = cl->buffer(CL_MEM_READ_ONLY, d.values.size() * sizeof(float),
                            "the derivative table of " + filter.name(), d.values.data());
    d_inv_spacing = static_cast<float>(1.0 / d.layout.spacing());
    d_half_res = d.layout.resolution() / 2;
    d_plane_size = static_cast<int>(d.layout.plane_size());
  }
  // The gradient volume (RenderOptions::gradient precomputed), made on the first frame that asks.
  std::optional<cl::Buffer> gradient_volume;

  // Makes the gradient volume if there is none (render/gradient_volume.hpp), its stencil from
  // cl/raycast.cl's lattice_gradients built as a frame of `automatic` would be. Returns the device
  // time it took (0 when it existed).
  double ensure_gradient_volume() {
    if (gradient_volume) return 0.0;
    const bool one_pass = method == KernelMethod::exact && analytic_shading(filter, ShadingGradient::automatic);
    const auto start = std::chrono::steady_clock::now();
    cl::Kernel k = cl->kernel(kernels::raycast_cl,
                              options + " -DANALYTIC_GRADIENT=0 -DGRADIENT_VOLUME=0" +
                                  (one_pass ? " -DONE_PASS_GRADIENT=1" : " -DONE_PASS_GRADIENT=0"),
                              "lattice_gradients", headers);
    auto lattice_gradients = [&](const Volume& impulse) {
      const detail::DeviceVolume v(*cl, impulse, filter);
      std::vector<float> g(3 * impulse.size());
      cl::Buffer out = cl->buffer(CL_MEM_WRITE_ONLY, g.size() * sizeof(float), "the gradients of an impulse");
      detail::set_args(k, v.samples, v.dims, table, inv_spacing, half_res, table, 0.0f, cl_int{0}, cl_int{0}, table,
                       out);
      detail::run(*cl, k, detail::point_range(impulse.size()), detail::point_group(), "the gradient stencil");
      detail::read(*cl, out, g, "the gradients of an impulse");
      return g;
    };
    gradient_volume =
        detail::make_gradient_volume(*cl, filter, samples, volume, options, lattice_gradients, channels_with_value());
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  // The gradient volume where asked, and by default for DVR wherever the shading is not the exact
  // method's one-pass analytic gradient (the table method; the exact method of the C⁰ filters):
  // central differences cost six reconstructions a composited sample, the volume's G none with
  // the table's weights or three without (render-brain/<filter>/dvr-precomputed against
  // …/dvr-central, docs/benchmarks.md).
  // Whether the reconstruction takes the gradient volume's channels with the value in one pass
  // (the table method; the exact method of cc<n>, whose separable weights serve both, and of the
  // point-fold forms with a channels form, exact_reconstructs_channels): its volume is then
  // interleaved, the value beside the gradient (cl/raycast.cl, CHANNELS_WITH_VALUE).
  bool channels_with_value() const {
    return !filter.piecewise_constant() &&
           (method == KernelMethod::table || detail::exact_reconstructs_channels(filter));
  }
  bool uses_gradient_volume(const RenderOptions& o) const {
    if (o.gradient == ShadingGradient::precomputed) return true;
    if (o.gradient != ShadingGradient::automatic || o.mode != RenderMode::dvr || filter.piecewise_constant()) return false;
    return method == KernelMethod::table || !analytic_shading(filter, o.gradient);
  }
  // Renderer::prepare: the derivative table (an analytic gradient by the table method) and the
  // gradient volume that frames of `o` need, made once; the seconds of the gradient volume.
  double prepare(const RenderOptions& o) {
    if (o.gradient == ShadingGradient::analytic && method == KernelMethod::table) ensure_derivative();
    return uses_gradient_volume(o) ? ensure_gradient_volume() : 0.0;
  }
  Volume volume;  // the samples are kept for the block ranges; the device holds its own copy
  std::string options;
  detail::DeviceVolume samples;
  cl::Buffer table;  // the exact method's data array (exact_program): read only by a data-driven filter
  float inv_spacing = 0.0f;
  int half_res = 0;
  detail::BlockRanges ranges;

  Box extent() const { return volume_box(volume); }

  // The per-block states of raycast.cl for this frame.
  std::vector<std::int8_t> block_states(const RenderOptions& o) const {
    std::vector<std::int8_t> s(ranges.count(), 0);
    for (std::size_t b = 0; b < s.size(); ++b) {
      double lo = ranges.min[b] - ranges.margin, hi = ranges.max[b] + ranges.margin;
      if (o.mode == RenderMode::isosurface) {
        if (lo > o.iso_value) s[b] = 1;
        else if (hi < o.iso_value) s[b] = -1;
      } else if (max_opacity(o.transfer, lo, hi) <= 0.0) {
        s[b] = 1;
      }
    }
    return s;
  }
};

Renderer::Renderer(Context& context, const KernelTable& table, const Volume& volume)
    : impl_(std::make_unique<Impl>(table.filter)) {
  Impl& m = *impl_;
  m.context = &context;
  m.cl = &detail::impl_of(context);
  m.samples = detail::DeviceVolume(*m.cl, volume, table.filter);
  m.table_resolution = table.layout.resolution();
  m.volume = volume;
  m.options = detail::filter_build_options(table.filter) + " -DEXACT_METHOD=0";
  m.table = m.cl->buffer(CL_MEM_READ_ONLY, table.values.size() * sizeof(float),
                         "the kernel table of " + table.filter.name(), table.values.data());
  m.inv_spacing = static_cast<float>(1.0 / table.layout.spacing());
  m.half_res = table.layout.resolution() / 2;
  m.ranges = detail::block_ranges(volume, table.filter, kBlockCells);
}

Renderer::Renderer(Context& context, const Filter& filter, const Volume& volume, KernelMethod method,
                   const TableOptions& table_options) {
  const KernelMethod resolved = resolve_kernel_method(context, filter, method);  // bad input before any device work
  if (resolved == KernelMethod::table) {
    resolve_table_method(filter, table_options);
    *this = Renderer(context, tabulate(context, filter, table_options), volume);
    impl_->table_resolution = table_options.resolution;
    return;
  }
  impl_ = std::make_unique<Impl>(filter);
  Impl& m = *impl_;
  m.context = &context;
  m.cl = &detail::impl_of(context);
  m.samples = detail::DeviceVolume(*m.cl, volume, filter);
  m.volume = volume;
  m.method = KernelMethod::exact;
  // The exact programs never read a table: its argument carries the data array of a data-driven
  // filter (cl/exact/exact_data.clh), or a one-number stand-in.
  detail::ExactProgram exact = detail::exact_program(*m.cl, filter);
  m.options = exact.options + " -DEXACT_METHOD=1";
  m.headers = exact.headers;
  m.table = exact.data;
  m.ranges = detail::block_ranges(volume, filter, kBlockCells);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

double Renderer::prepare(const RenderOptions& options) {
  options.validate();
  return impl_->prepare(options);
}

const Volume& Renderer::volume() const { return impl_->volume; }
KernelMethod Renderer::method() const { return impl_->method; }
double Renderer::spacing() const { return impl_->volume.spacing; }

RenderResult Renderer::render(const Camera& camera, const RenderOptions& options) {
  if (!options.progress) return render_rows(camera, options, 0, options.height);
  options.validate();
  // About 20 bands, whole 8-row tiles each: progress in steps of 5 %, for a few launches more.
  const int band = std::max(8, (options.height + 20 * 8 - 1) / (20 * 8) * 8);
  RenderResult r;
  for (int row0 = 0; row0 < options.height; row0 += band) {
    const int row1 = std::min(options.height, row0 + band);
    RenderResult part = render_rows(camera, options, row0, row1);
    if (row0 == 0) {
      r.color = Image(options.width, options.height, part.color.channels);
      r.depth = Image(options.width, options.height, part.depth.channels);
      if (!part.hits.pixels.empty()) {
        r.hits = Image(options.width, options.height, part.hits.channels);
        r.gradients = Image(options.width, options.height, part.gradients.channels);
      }
    }
    auto copy_rows = [row0](Image& into, const Image& from) {
      std::copy(from.pixels.begin(), from.pixels.end(), into.pixels.begin() + into.offset(0, row0));
    };
    copy_rows(r.color, part.color);
    copy_rows(r.depth, part.depth);
    if (!part.hits.pixels.empty()) {
      copy_rows(r.hits, part.hits);
      copy_rows(r.gradients, part.gradients);
    }
    r.seconds += part.seconds;
    r.gradient_volume_seconds += part.gradient_volume_seconds;
    r.counts += part.counts;
    options.progress(static_cast<double>(row1) / options.height);
  }
  return r;
}

namespace {

// The image plane's right and up vectors at half the image's extent (at unit distance for
// perspective views): the camera's frame scaled to the field of view or the view height.
struct ImagePlane {
  Vec3 right, up;
};

ImagePlane image_plane(const Camera& camera, const Camera::Frame& frame, const RenderOptions& options) {
  const double half_h = camera.projection == Projection::perspective ? std::tan(camera.fov_deg * kPi / 360.0)
                                                                     : camera.view_height / 2.0;
  const double half_w = half_h * options.width / options.height;
  ImagePlane plane;
  for (int a = 0; a < 3; ++a) {
    plane.right[a] = frame.right[a] * half_w;
    plane.up[a] = frame.up[a] * half_h;
  }
  return plane;
}

// A ray crosses the box in at most its diagonal; a step so small that one ray takes more than
// kMaxSamplesPerRay samples would run for hours without changing the image.
void check_samples_per_ray(const Box& box, double step, double spacing) {
  double diagonal = 0.0;
  for (int a = 0; a < 3; ++a) diagonal += (box.hi[a] - box.lo[a]) * (box.hi[a] - box.lo[a]);
  diagonal = std::sqrt(diagonal);
  const double samples = diagonal / (step * spacing);
  if (samples > kMaxSamplesPerRay)
    throw InvalidArgument("ray step " + detail::format_number(step) + " h takes up to " +
                          detail::format_number(std::ceil(samples)) + " samples per ray through this volume, more than the " +
                          detail::format_number(kMaxSamplesPerRay) + " allowed: use a step of at least " +
                          detail::format_number(diagonal / (kMaxSamplesPerRay * spacing)) + " h");
}

// The transfer function on the device: kTransferEntries entries over its control points' range
// (constant beyond it), each entry's opacity per h corrected for the step, 1 − (1 − α)^step, once
// per frame here rather than by a pow at every sample (raycast_dvr).
struct TransferTable {
  std::vector<cl_float4> entries;
  cl_float2 range;
};

TransferTable transfer_table(const RenderOptions& options) {
  double lo = options.transfer.points.front().value, hi = options.transfer.points.back().value;
  if (!(hi > lo)) {
    lo -= 1.0;
    hi += 1.0;
  }
  TransferTable t;
  t.range = {{static_cast<float>(lo), static_cast<float>(hi)}};
  t.entries.resize(kTransferEntries);
  for (int i = 0; i < kTransferEntries; ++i) {
    auto c = options.transfer.at(lo + (hi - lo) * i / (kTransferEntries - 1));
    const double alpha = 1.0 - std::pow(1.0 - std::clamp(c[3], 0.0, 1.0), options.step);
    t.entries[i] = {{static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]),
                     static_cast<float>(alpha)}};
  }
  return t;
}

// The profile counters (raycast.cl): five 64-bit totals, read back only when counted.
constexpr std::size_t kCounters = 5;

// What one launch writes: colours and depths, the surface outputs (three floats a pixel, empty
// without them: the kernel then writes nothing there) and the profile counters.
struct FrameBuffers {
  cl::Buffer color, depth, hits, gradients, counters;
};

FrameBuffers frame_buffers(Context::Impl& cl, std::size_t pixels, bool surface) {
  FrameBuffers b;
  b.color = cl.buffer(CL_MEM_WRITE_ONLY, pixels * sizeof(cl_float4), "the rendered colours");
  b.depth = cl.buffer(CL_MEM_WRITE_ONLY, pixels * sizeof(float), "the rendered depths");
  const std::size_t surface_floats = surface ? 3 * pixels : 0;
  b.hits = cl.buffer(CL_MEM_WRITE_ONLY, surface_floats * sizeof(float), "the hit positions");
  b.gradients = cl.buffer(CL_MEM_WRITE_ONLY, surface_floats * sizeof(float), "the gradients at the hits");
  std::vector<cl_ulong> zeros(kCounters, 0);
  b.counters = cl.buffer(CL_MEM_READ_WRITE, kCounters * sizeof(cl_ulong), "the profile counters", zeros.data());
  return b;
}

}  // namespace

RenderResult Renderer::render_rows(const Camera& camera, const RenderOptions& options, int row_begin, int row_end) {
  options.validate();
  const Camera::Frame frame = camera.frame();  // validates the camera
  if (row_begin < 0 || row_end > options.height || row_begin >= row_end)
    throw InvalidArgument("row range [" + std::to_string(row_begin) + ", " + std::to_string(row_end) +
                          ") is empty or outside the image's " + std::to_string(options.height) + " rows");
  Impl& self = *impl_;
  const int rows = row_end - row_begin;
  const std::size_t pixels = static_cast<std::size_t>(options.width) * rows;
  const bool iso = options.mode == RenderMode::isosurface;
  const bool surface = options.surface_outputs && iso;
  if (options.gradient == ShadingGradient::analytic && self.filter.piecewise_constant())
    throw InvalidArgument("an analytic gradient is zero wherever it exists for " + self.filter.name() +
                          " (piecewise constant): shade it by central differences");

  // Where rays march, and the empty-space blocks they may skip.
  const ImagePlane plane = image_plane(camera, frame, options);
  const Box box = options.bounds ? *options.bounds : self.extent();
  if (options.sample_box && !options.bounds) check_inside(box, *options.sample_box, "the volume's box (the default bounds)");
  // Without a sample box the box that clips anchors the samples too (the kernel then marches as
  // it always has).
  const Box sample_box = options.sample_box ? *options.sample_box : box;
  check_samples_per_ray(box, options.step, self.volume.spacing);
  const std::vector<std::int8_t> states = self.block_states(options);
  const detail::CoarseBlocks coarse = detail::coarse_blocks(states, self.ranges, kCoarseBlockFactor);
  cl::Buffer blocks = self.cl->buffer(CL_MEM_READ_ONLY, states.size(), "the empty-space blocks", states.data());
  cl::Buffer coarse_blocks = self.cl->buffer(CL_MEM_READ_ONLY, coarse.states.size(), "the coarse empty-space blocks",
                                             coarse.states.data());

  // How the shading gradient is had: the exact method of a continuous filter has the analytic
  // gradient with the value; the table method has it from the derivative table, only when asked
  // for; or from the precomputed gradient volume.
  const bool one_pass = self.method == KernelMethod::exact && analytic_shading(self.filter, options.gradient);
  const bool derivative_table = options.gradient == ShadingGradient::analytic && self.method == KernelMethod::table;
  const bool gradient_volume = self.uses_gradient_volume(options);
  const double gradient_volume_seconds = self.prepare(options);
  const std::string build_options =
      (derivative_table ? detail::gradient_build_options(self.filter) + " -DEXACT_METHOD=0 -DANALYTIC_GRADIENT=1"
                        : self.options + " -DANALYTIC_GRADIENT=0") +
      (one_pass ? " -DONE_PASS_GRADIENT=1" : " -DONE_PASS_GRADIENT=0") +
      (gradient_volume ? " -DGRADIENT_VOLUME=1" : " -DGRADIENT_VOLUME=0") +
      (gradient_volume && self.channels_with_value() ? " -DGRADIENT_VOLUME_INTERLEAVED=1" : "") +
      (options.count_samples ? " -DSAMPLE_COUNTERS=1" : "") + detail::kKernelArgInfoOption;
  cl::Kernel kernel = self.cl->kernel(kernels::raycast_cl, build_options, iso ? "raycast_iso" : "raycast_dvr", self.headers);
  FrameBuffers out = frame_buffers(*self.cl, pixels, surface);

  // The arguments of raycast_iso and raycast_dvr (cl/raycast.cl), by the names the kernel
  // declares: what the two modes share, then each mode's own.
  detail::KernelArguments args(kernel);
  args.set("volume", self.samples.samples)
      .set("dims", self.samples.dims)
      .set("table", self.table)
      .set("inv_spacing", self.inv_spacing)
      .set("half_res", self.half_res)
      .set("derivative", derivative_table ? *self.derivative : self.table)
      .set("d_inv_spacing", self.d_inv_spacing)
      .set("d_half_res", self.d_half_res)
      .set("d_plane_size", self.d_plane_size)
      .set("gradient_volume", gradient_volume ? *self.gradient_volume : self.table)
      .set("origin_h", self.samples.origin_h)
      .set("blocks", blocks)
      .set("block_dims", cl_int4{{self.ranges.blocks[0], self.ranges.blocks[1], self.ranges.blocks[2], self.ranges.size}})
      .set("coarse_blocks", coarse_blocks)
      .set("coarse_dims", cl_int4{{coarse.blocks[0], coarse.blocks[1], coarse.blocks[2], coarse.size}})
      .set("skipping", static_cast<cl_int>(options.empty_space_skipping ? 1 : 0))
      .set("box_lo", f4(box.lo))
      .set("box_hi", f4(box.hi))
      .set("sample_lo", f4(sample_box.lo))
      .set("sample_hi", f4(sample_box.hi))
      .set("cam_position", f4(camera.position))
      .set("cam_forward", f4(frame.forward))
      .set("cam_right", f4(plane.right))
      .set("cam_up", f4(plane.up))
      .set("perspective", static_cast<cl_int>(camera.projection == Projection::perspective ? 1 : 0))
      .set("width", static_cast<cl_int>(options.width))
      .set("height", static_cast<cl_int>(options.height))
      .set("row0", static_cast<cl_int>(row_begin))
      .set("rows", static_cast<cl_int>(rows))
      .set("jitter_seed", static_cast<cl_uint>(options.jitter_seed))
      .set("step", static_cast<float>(options.step))
      .set("shading", cl_float4{{options.shading.ambient, options.shading.diffuse, options.shading.specular,
                                 options.shading.shininess}})
      .set("background", f4(options.background))
      .set("color", out.color)
      .set("depth", out.depth)
      .set("counters", out.counters);
  cl::Buffer transfer;
  if (iso) {
    args.set("iso", static_cast<float>(options.iso_value))
        .set("tolerance", static_cast<float>(options.refine_tolerance))
        .set("surface_outputs", static_cast<cl_int>(surface ? 1 : 0))
        .set("surface", f4(options.shading.color))
        .set("hits", out.hits)
        .set("gradients", out.gradients);
  } else {
    const TransferTable table = transfer_table(options);
    transfer = self.cl->buffer(CL_MEM_READ_ONLY, table.entries.size() * sizeof(cl_float4), "the transfer function",
                               table.entries.data());
    args.set("tf", transfer)
        .set("tf_size", static_cast<cl_int>(kTransferEntries))
        .set("tf_range", table.range)
        .set("termination", static_cast<float>(options.termination_opacity))
        .set("clamp_color", static_cast<cl_int>(options.clamp_color ? 1 : 0));
  }
  args.check_complete();

  // One work-item per pixel of whole 8×8 tiles (raycast.cl's tile_pixel), in groups of one tile;
  // the frame's time is the launch and the colours' read-back.
  const auto start = std::chrono::steady_clock::now();
  const std::size_t tiles = static_cast<std::size_t>((options.width + 7) / 8) * ((rows + 7) / 8);
  detail::run(*self.cl, kernel, cl::NDRange(tiles * 64), cl::NDRange(64));
  RenderResult result;
  result.gradient_volume_seconds = gradient_volume_seconds;
  std::vector<cl_float4> rgba(pixels);
  detail::read(*self.cl, out.color, rgba, "the rendered colours");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  result.depth = Image(options.width, rows, 1);
  detail::read(*self.cl, out.depth, result.depth.pixels, "the rendered depths");
  result.color = Image(options.width, rows, 4);
  for (std::size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < 4; ++c) result.color.pixels[4 * i + c] = rgba[i].s[c];
  if (surface) {
    result.hits = Image(options.width, rows, 3);
    result.gradients = Image(options.width, rows, 3);
    detail::read(*self.cl, out.hits, result.hits.pixels, "the hit positions");
    detail::read(*self.cl, out.gradients, result.gradients.pixels, "the gradients at the hits");
  } else if (options.surface_outputs) {
    // Volume rendering finds no surface.
    result.hits = Image(options.width, rows, 3, std::numeric_limits<float>::quiet_NaN());
    result.gradients = Image(options.width, rows, 3, std::numeric_limits<float>::quiet_NaN());
  }
  if (options.count_samples) {
    std::vector<cl_ulong> counts(kCounters, 0);
    detail::read(*self.cl, out.counters, counts, "the profile counters");
    result.counts = {counts[0], counts[1], counts[2], counts[3], counts[4]};
  }
  return result;
}

}  // namespace bccspline
