#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "bccspline/camera.hpp"
#include "bccspline/image.hpp"
#include "bccspline/kernel_method.hpp"
#include "bccspline/table.hpp"
#include "bccspline/transfer_function.hpp"
#include "bccspline/volume.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

enum class RenderMode {
  isosurface,  // the first crossing of the isovalue, shaded
  dvr          // emission–absorption through a transfer function, shaded
};
RenderMode parse_render_mode(const std::string& name);  // "iso" or "dvr"

// An axis-aligned box in world coordinates.
struct Box {
  Vec3 lo{-1.0, -1.0, -1.0};
  Vec3 hi{1.0, 1.0, 1.0};
};

// The box of a volume's samples (world coordinates): where rays are cast by default.
Box volume_box(const Volume& volume);

// A perspective camera that looks at the centre of `box` from azimuth and elevation (as
// Camera::orbit), at the distance where the box's bounding sphere fills the vertical field of
// view (and, for an orthographic projection, view_height = its diameter): a default view that
// frames any volume, whatever its extent and origin.
Camera framing_camera(const Box& box, double azimuth_deg = 30.0, double elevation_deg = 35.0,
                      double fov_deg = 35.0);

// The gradient of f̃ that shades a sample (the normal) and RenderResult::gradients holds.
enum class ShadingGradient {
  automatic,  // analytic where it comes with the value (the exact method) and the filter's gradient
              //   is continuous (analytic_shading); otherwise in DVR the precomputed gradient
              //   volume (below), for isosurfaces central differences
  central,    // central differences of f̃ with offset h/2: six more reconstructions
  analytic,   // the exact ∇f̃: by the exact method from the same pass over the lattice points as f̃,
              //   by the table method from the filter's derivative table (derivative_table.hpp).
              //   Not for the piecewise-constant bcc0 and cc0, whose gradient is zero.
  precomputed // a gradient volume: the gradient `automatic` shades with, taken once per Renderer at
              //   every sample p, g(p), and reconstructed by the filter with the value, G(x) =
              //   Σ_p g(p) φ((x − p)/h): the table method's weights serve f̃ and G together, so a
              //   shaded DVR sample costs about one reconstruction instead of seven. G is an
              //   approximation of ∇f̃ (the filter smooths g; docs/rendering.md gives its angular
              //   error), continuous for every continuous filter, the C⁰ ones included.
};
// "automatic", "central", "analytic" or "precomputed"
ShadingGradient parse_shading_gradient(const std::string& name);

// Whether `gradient` shades this filter by its analytic gradient: analytic always; automatic for
// the filters whose gradient is continuous (order ≥ 2: bcc2 … bcc5, box-cubic, cc2, cc3), but not
// for the C⁰ ones (bcc1, box-linear, cc1), whose analytic normal jumps across their kinks and
// shows as a fine cross-hatch on smooth surfaces, where central differences smooth over it.
bool analytic_shading(const Filter& filter, ShadingGradient gradient);
std::string to_string(ShadingGradient gradient);

// The kernel method to render `filter` with in `mode`, on `context`'s device: `method` itself
// unless it is automatic (an exact request for a filter without an exact form is an
// InvalidArgument, as for resolve_kernel_method). automatic, for a continuous filter with an
// exact form in DVR:
//   gradient analytic: exact where its values run at ≥ ¼ of the table's (method_speed_ratios:
//     the table's analytic gradient reads three derivative tables besides the value's).
//   gradient automatic, for the filters shaded analytically (order ≥ 2): the faster DVR frame
//     by dvr_speed_ratio; where no DVR figure is known for the filter, the choice by values.
// For isosurfaces, whose march is values one point per work-item (the one gradient per ray at
// the hit hardly counts): on the reference device (PoCL's CPU device, unless
// BCCSPLINE_METHOD_CHOICE=measure) the faster isosurface frame where the filter registry holds
// one (bcc3's table is faster there, its values by the exact method in lanes of many points).
// Otherwise: resolve_kernel_method's choice, by the speed of values. The
// Renderer(…, KernelMethod::automatic) constructor cannot know the mode and takes
// resolve_kernel_method's choice; the CLI and the Python package render with this one. Which
// filters these rules give the exact method on PoCL's CPU device: docs/exact.md, "Choosing the
// method on each device"; the figures: docs/benchmarks.md.
KernelMethod resolve_render_method(Context& context, const Filter& filter, KernelMethod method, RenderMode mode,
                                   ShadingGradient gradient = ShadingGradient::automatic);
// The same choice by the reference figures (as resolve_kernel_method(filter, method)): checks a
// request before any device exists.
KernelMethod resolve_render_method(const Filter& filter, KernelMethod method, RenderMode mode,
                                   ShadingGradient gradient = ShadingGradient::automatic);


// Blinn–Phong with a headlight (the light sits at the eye, so the half vector is the view
// direction). Two-sided: the normal is turned towards the viewer.
struct Shading {
  std::array<float, 3> color{0.9f, 0.88f, 0.82f};  // surface colour (isosurface mode)
  float ambient = 0.12f;
  float diffuse = 0.75f;
  float specular = 0.35f;
  float shininess = 40.0f;
};

struct RenderOptions {
  int width = 512;
  int height = 512;
  RenderMode mode = RenderMode::isosurface;
  double iso_value = 0.5;
  // The ray-marching step, in units of the volume's spacing h. Isosurface mode looks for a sign
  // change of f̃ − iso between successive samples, so features thinner than a step can be missed.
  double step = 0.5;
  // Isosurface mode: a crossing is refined by bisection until its bracket is below this (in
  // units of h), then by one secant step inside the final bracket.
  double refine_tolerance = 1e-4;
  // Where rays are cast (world coordinates): by default the box of the volume's samples.
  std::optional<Box> bounds;
  // The box whose entry anchors the samples: a ray is sampled at t0 + k·dt, t0 this box's entry
  // (plus the jitter), and casts only the k whose t_k lies inside bounds. By default bounds
  // itself, so that t0 is the entry of the box that clips. A part of a frame (one chunk of a
  // sort-last render) sets it to the whole frame's bounds and bounds to its part, so that its
  // samples are the whole frame's: parts of disjoint boxes that tile the whole take each sample
  // of a ray once (a part owns [entry, exit) of its chord, the last part its exit too), and an
  // isosurface part marches from the sample before its first one, so that it also finds the
  // crossing that begins in the part in front of it (the volume must hold the samples that one
  // reconstructs). Must hold bounds (or, without them, the volume's box).
  std::optional<Box> sample_box;
  // The surface outputs of RenderResult (isosurface mode): where each ray hit and ∇f̃ there, for
  // measurements of one's own on the surface (the study library's angular error, for one).
  bool surface_outputs = false;
  // Skips blocks of 2³ lattice cells in which f̃ cannot reach the isovalue (or, in DVR mode,
  // where the transfer function is transparent), judged from the samples under the filter's
  // support. The image is the same with and without it.
  bool empty_space_skipping = true;
  // How the normal (and RenderResult::gradients) is found (ShadingGradient).
  ShadingGradient gradient = ShadingGradient::automatic;
  Shading shading;
  std::array<float, 3> background{0.0f, 0.0f, 0.0f};
  TransferFunction transfer;  // DVR mode
  // DVR: a ray stops once its accumulated opacity exceeds this. A part of a frame (sample_box)
  // stops at its own opacity: composited front to back, the parts then give at least the whole
  // ray's colour and opacity and exceed them by at most (1 − termination_opacity) times the
  // largest shaded colour (1 − termination_opacity in opacity), the light behind the point where
  // the whole ray stops; with 1 they are the whole ray's to float rounding.
  double termination_opacity = 0.99;
  // DVR: the colour is clamped to [0, 1] (the specular term adds past 1 where the diffuse one is
  // bright). A part of a frame that is composited with others leaves it unclamped, with a black
  // background: the clamp of a sum is not the sum of the clamped parts, so the compositor
  // clamps once, after the background.
  bool clamp_color = true;
  // Jittered ray starts: with a seed other than 0, each ray's first sample is moved into the
  // volume by a fraction in [0, 1) of a step, hashed from the seed and the pixel, so the banding
  // of a fixed step (DVR's wood grain, an isosurface's terraces) becomes fine noise. The same
  // seed gives the same image, bit for bit, on the same device (banded, tiled or in one piece;
  // with or without empty-space skipping). 0, the default, casts every ray from the box's entry,
  // as before jitter existed, so that images made without a seed stay as they were.
  std::uint32_t jitter_seed = 0;
  // For a progress display: with it, render() casts the frame in bands of rows (the same pixels
  // as in one piece) and calls it after each band with the fraction of rows done, increasing to
  // 1 at the end; TiledRenderer::render calls it as its devices finish bands, one call at a
  // time, from its threads. Without it, a frame is one launch. render_rows() never calls it.
  std::function<void(double fraction)> progress;
  // The frame's profile counts (RenderResult::counts): the ray caster is then built with its
  // counters and adds each ray's counts with atomics at its end, a cost a profile accepts and
  // a frame without it does not pay.
  bool count_samples = false;

  // Throws Error naming the bad option (size, step, tolerance, iso value, bounds, sample box (and
  // bounds outside it), transfer function).
  void validate() const;
};

// What one frame's rays did (RenderOptions::count_samples; all 0 without it). marched counts
// every sample position t_k a ray reached before it left the box, hit the surface or turned
// opaque; each of them was either skipped (in an empty-space block, no reconstruction) or
// reconstructed. reconstructed also counts an isosurface's refinement; composited counts the DVR
// samples shaded and blended (opacity above 1e-5) and the isosurface hits shaded.
struct RenderCounts {
  std::uint64_t rays = 0;  // that enter the box
  std::uint64_t samples_marched = 0;
  std::uint64_t samples_skipped = 0;
  std::uint64_t samples_reconstructed = 0;
  std::uint64_t samples_composited = 0;
};
// The counts of two parts of a frame (bands of rows, devices) together.
inline RenderCounts& operator+=(RenderCounts& a, const RenderCounts& b) {
  a.rays += b.rays;
  a.samples_marched += b.samples_marched;
  a.samples_skipped += b.samples_skipped;
  a.samples_reconstructed += b.samples_reconstructed;
  a.samples_composited += b.samples_composited;
  return a;
}

struct RenderResult {
  Image color;  // RGBA in [0, 1]; alpha is 1 where a ray hit (isosurface) or its accumulated opacity (DVR)
  Image depth;  // 1 channel: ray distance to the hit (from the eye, or from the image plane for
                //   orthographic views); NaN where the ray missed
  // With RenderOptions::surface_outputs (empty images otherwise), 3 channels each, NaN where the
  // ray missed (everywhere in DVR mode):
  Image hits;       // the world position of the hit: the refined crossing of the isovalue
  Image gradients;  // ∇f̃ there in world units, as the shading has it (not normalised): central
                    //   differences, or analytic (RenderOptions::gradient)
  double seconds = 0.0;  // device time of the frame (programs already built)
  // With RenderOptions::gradient precomputed: the device time this call spent making the
  // renderer's gradient volume (on its first such frame; 0 once it exists), not in `seconds`.
  double gradient_volume_seconds = 0.0;
  RenderCounts counts;  // with RenderOptions::count_samples (Renderer and TiledRenderer alike)
};

// Ray casting of a volume on one device, reconstructing by the same code as Reconstructor, by
// one of its two methods (kernel_method.hpp):
//   table  trilinear lookups in a kernel table (reconstruct_at in cl/common.clh); the normal by
//          central differences of f̃ (six more reconstructions) or the derivative table
//   exact  the kernel's exact piecewise-polynomial form (cl/exact/): f̃ and the analytic ∇f̃ for
//          the shading from one pass over the lattice points (DVR: at every sample it composites;
//          isosurfaces: at the refined hit). The piecewise-constant bcc0 and cc0, whose gradient is
//          zero, are shaded by central differences of their exact values.
// The volume (and the table) are uploaded once; each render() casts one frame.
class Renderer {
 public:
  // The table method with this table.
  Renderer(Context& context, const KernelTable& table, const Volume& volume);
  // By `method`, resolved for the filter on the context's device (resolve_kernel_method(context,
  // filter, method): automatic picks exact where it is the faster there; exact for a filter
  // without an exact form is an InvalidArgument); the table method tabulates with `table_options`.
  Renderer(Context& context, const Filter& filter, const Volume& volume, KernelMethod method = KernelMethod::automatic,
           const TableOptions& table_options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  RenderResult render(const Camera& camera, const RenderOptions& options);
  // Makes now what frames of these options need once per Renderer (the gradient volume, the
  // derivative table), so that no frame pays for it; returns the gradient volume's seconds (0
  // when it exists or is not needed). render() calls it itself.
  double prepare(const RenderOptions& options);
  // Rows [row_begin, row_end) of the frame only, as images of that many rows; a frame is split
  // this way over several devices.
  RenderResult render_rows(const Camera& camera, const RenderOptions& options, int row_begin, int row_end);

  const Volume& volume() const;
  double spacing() const;
  // The method in use: exact or table.
  KernelMethod method() const;

 private:
  struct BCCSPLINE_NO_EXPORT Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bccspline
