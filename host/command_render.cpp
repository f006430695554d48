#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <new>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "camera_options.hpp"
#include "commands.hpp"
#include "image_outputs.hpp"
#include "progress.hpp"
#include "shared_options.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {
namespace {

// A frame is rendered, measured and written a band of rows at a time, so that what a render
// holds grows with the image's width, not its area: bands of about this many pixels (whole
// 8-row tiles, at least one row of them) keep a 16384² frame within about 85 MiB of buffers,
// and are large enough that a launch's overhead stays small.
constexpr long long kBandPixels = 1 << 19;

int default_band_rows(int width, int height, bool progress) {
  long long rows = std::max(8LL, kBandPixels / width / 8 * 8);
  // A progress display moves in steps of about 5 %, as Renderer::render's does.
  if (progress) rows = std::min(rows, std::max(8LL, (height + 20LL * 8 - 1) / (20 * 8) * 8));
  return static_cast<int>(std::min<long long>(rows, height));
}

std::string mib(unsigned long long bytes) { return std::to_string((bytes + (1ull << 20) - 1) >> 20) + " MiB"; }

int run_render(const std::vector<std::string>& args) {
  Arguments a(args, render_command().options);
  if (!a.positional().empty()) throw Error("render takes no positional arguments, got '" + a.positional()[0] + "'");

  // Everything that can be checked without a device is checked first.
  bool analytic = a.has("signal"), scanned = a.has("volume");
  if (analytic == scanned) throw Error("render needs either --signal S --resolution N or --volume FILE");
  if (analytic && !a.has("resolution")) throw Error("--signal needs --resolution N (BCC N³×2 or CC N³ over [−1, 1]³)");
  if (scanned && a.has("resolution")) throw Error("--resolution applies to --signal only");
  if (!a.has("filter")) throw Error("render needs --filter F");
  if (!a.has("output")) throw Error("render needs -o IMAGE (.png or .exr)");
  check_image_path(a.get("output", ""), "-o");
  if (a.has("error-image")) check_image_path(a.get("error-image", ""), "--error-image");
  if (a.has("depth-image")) check_image_path(a.get("depth-image", ""), "--depth-image", true);
  {
    std::vector<std::pair<std::string, std::string>> outputs{{"-o", a.get("output", "")}};
    for (const char* o : {"error-image", "depth-image"})
      if (a.has(o)) outputs.push_back({std::string("--") + o, a.get(o, "")});
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      for (std::size_t j = i + 1; j < outputs.size(); ++j)
        refuse_same_output(outputs[i].second, outputs[i].first, outputs[j].second, outputs[j].first);
      // A raw volume may carry any name, an image's included.
      if (a.has("volume")) refuse_output_onto_input(a.get("volume", ""), outputs[i].second);
    }
  }
  Filter filter = Filter::parse(a.get("filter", ""));
  TableOptions table_options{a.get_int("table-size", 256), table_method(a)};

  RenderOptions options;
  options.mode = parse_render_mode(a.get("mode", "iso"));
  if (a.has("size")) {
    auto s = parse_size(a.get("size", ""));
    options.width = s[0];
    options.height = s[1];
  }
  if (a.has("step")) options.step = parse_number(a.get("step", ""), "--step");
  if (a.has("iso")) options.iso_value = parse_number(a.get("iso", ""), "--iso");
  options.empty_space_skipping = !a.has("no-skipping");
  if (a.has("jitter")) {
    // A seed of RenderOptions::jitter_seed: an integer in [0, 2^32), 0 meaning no jitter.
    const double seed = parse_number(a.get("jitter", ""), "--jitter");
    if (!(seed >= 0.0 && seed <= 4294967295.0 && seed == std::floor(seed)))
      throw Error("--jitter expects a seed, an integer from 0 (no jitter) to 4294967295, got '" + a.get("jitter", "") + "'");
    options.jitter_seed = static_cast<std::uint32_t>(seed);
  }
  options.gradient = parse_shading_gradient(a.get("gradient", "automatic"));
  if (options.gradient == ShadingGradient::analytic && filter.piecewise_constant())
    throw Error("--gradient analytic: " + filter.name() +
                " is an indicator, whose gradient is zero wherever it exists: use central differences");
  // By the mode: DVR's one-pass gradient makes the exact method the faster one more often.
  // Checked here by the reference figures, before any device work; chosen on the device below.
  const KernelMethod requested = kernel_method(a);
  KernelMethod method = resolve_render_method(filter, requested, options.mode, options.gradient);
  if (method == KernelMethod::table) resolve_table_method(filter, table_options);
  if (a.has("transfer")) {
    if (options.mode != RenderMode::dvr) throw Error("--transfer applies to --mode dvr only");
    options.transfer = TransferFunction::read(a.get("transfer", ""));
  }
  if (a.has("error-image") && !analytic) throw Error("--error-image needs an analytic --signal (its exact gradient)");
  if (a.has("error-image") && options.mode != RenderMode::isosurface) throw Error("--error-image needs --mode iso");
  if (a.has("devices") && a.get("devices", "") != "all")
    throw Error("--devices expects 'all', got '" + a.get("devices", "") + "'");
  if (a.has("devices") && a.has("device")) throw Error("--device and --devices all exclude each other");
  // A scanned volume is framed once it is read (its box); an analytic signal lies in [−1, 1]³.
  Camera camera = camera_from(a);
  Prefilter prefilter_kind = parse_prefilter(a.get("prefilter", "none"));
  const Boundary boundary = parse_boundary(a.get("boundary", "mirror"));
  if (boundary == Boundary::extrapolate && analytic)
    throw Error("--boundary extrapolate applies to a --volume: an analytic signal is sampled beyond the rendered cube");

  std::optional<Signal> signal;
  int resolution = 0;
  if (analytic) {
    signal = Signal::parse(a.get("signal", ""));
    resolution = a.get_int("resolution", 0);
    if (resolution < 2 || resolution > 1024)
      throw Error("--resolution " + std::to_string(resolution) + " is out of range (2 … 1024)");
    apply_render_defaults(options, &*signal, nullptr, a.has("iso"), a.has("transfer"), "--iso V");
  }
  // The angular error against the signal's exact gradient, from the hits and the gradients there.
  const bool measured = analytic && options.mode == RenderMode::isosurface;
  options.surface_outputs = measured;
  Volume volume;
  if (scanned) {
    volume = load_volume(a.get("volume", ""), a);
    if (volume.lattice != filter.lattice())
      throw Error("--filter " + filter.name() + " reconstructs " + to_string(filter.lattice()) + " data, but '" +
                  a.get("volume", "") + "' is " + to_string(volume.lattice) +
                  (volume.lattice == Lattice::cc ? " (bccspline downsample puts CC data on a BCC lattice)" : ""));
    // One sample along an axis spans nothing there: no box to frame or to cast rays through.
    for (int axis = 0; axis < 3; ++axis)
      if (volume.dims[axis] < 2)
        throw Error("'" + a.get("volume", "") + "' has " + std::to_string(volume.dims[0]) + "×" +
                    std::to_string(volume.dims[1]) + "×" + std::to_string(volume.dims[2]) + " samples" +
                    (volume.lattice == Lattice::bcc ? "×2" : "") + ": rendering needs at least 2 along each axis (" +
                    "xyz"[axis] + " has 1, so the volume has no extent there)");
    apply_render_defaults(options, nullptr, &volume, a.has("iso"), a.has("transfer"), "--iso V");
    // Extrapolated coefficients reach beyond the samples' box, which stays the box rays cross.
    if (boundary == Boundary::extrapolate && !options.bounds) options.bounds = volume_box(volume);
    camera = camera_from(a, options.bounds ? *options.bounds : volume_box(volume));
  }
  options.validate();

  bool quiet = a.has("quiet");
  Progress progress(a.has("devices") ? 4 : 3, quiet);
  int band_rows = default_band_rows(options.width, options.height, progress.enabled());
  if (a.has("band-rows")) {
    band_rows = a.get_int("band-rows", 0);
    if (band_rows < 1 || band_rows > 16384)
      throw Error("--band-rows " + a.get("band-rows", "") + " is out of range (1 … 16384)");
    band_rows = std::min(band_rows, options.height);
  }
  {
    // What the frame holds at once, in bytes a pixel of a band: the ray caster's colour and
    // depth on the device (20) and on the host (36), the rows as written (an RGB view and its
    // 8-bit form, 15); for the angular error the hits and gradients (48), the angles (32) and
    // the error view (15); with several devices, the band put together from their parts.
    const bool several = a.has("devices");
    unsigned long long per_pixel = 20 + 36 + 15;
    if (measured) per_pixel += 48 + 32 + 15;
    if (several) per_pixel += 36 + (measured ? 24 : 0);
    const unsigned long long band = per_pixel * static_cast<unsigned long long>(options.width) * band_rows;
    // The angular error's p95 needs every hit's angle: up to 4 bytes a pixel of the frame.
    const unsigned long long statistics =
        measured ? 4ull * static_cast<unsigned long long>(options.width) * options.height : 0;
    // A CPU device's buffers are the host's memory; asked for at once (address space only, no
    // page touched), a memory limit refuses the render here, with the figures, instead of
    // killing it mid-frame.
    void* probe = std::malloc(band + statistics);
    if (!probe)
      throw Error("a " + std::to_string(options.width) + "x" + std::to_string(options.height) + " render needs about " +
                  mib(band + statistics) + " (" + mib(band) + " for a band of " + std::to_string(band_rows) + " rows" +
                  (measured ? ", " + mib(statistics) + " for the angular errors" : "") +
                  "), more than can be allocated: out of memory" +
                  (band_rows > 8 ? " (--band-rows N with a smaller N needs less)" : ""));
    std::free(probe);
  }
  // Each band as a frame of its own rows (the same pixels as in one piece); progress is shown
  // here, band by band.
  RenderOptions band_options = options;
  band_options.progress = nullptr;
  std::function<RenderResult(int, int)> render_band;
  std::function<Image(const RenderResult&)> angles_of;
  std::optional<TiledRenderer> tiled;
  std::optional<Context> context;
  std::optional<KernelTable> table;
  std::optional<Renderer> renderer;
  std::string devices_used;
  if (a.has("devices")) {
    progress.step("opening every OpenCL device");
    // One method for every tile: the first device's choice by the speed of values (TiledRenderer).
    tiled.emplace(TiledRenderer::all_devices(filter, table_options, requested));
    method = tiled->method();
    progress.step("sampling and uploading the volume");
    if (analytic) load_signal(*tiled, *signal, resolution, prefilter_kind);
    else tiled->load_volume(volume, prefilter_kind, boundary);
    progress.step("rendering on " + std::to_string(tiled->devices()) + " devices");
    render_band = [&](int row0, int row1) { return tiled->render_rows(camera, band_options, row0, row1); };
    angles_of = [&](const RenderResult& band) { return angular_error_image(tiled->context(0), band, *signal); };
    devices_used = std::to_string(tiled->devices()) + " devices";
  } else {
    context.emplace(a.get("device", ""));
    method = resolve_render_method(*context, filter, requested, options.mode, options.gradient);
    if (method == KernelMethod::table) resolve_table_method(filter, table_options);
    if (method == KernelMethod::table) {
      progress.step("tabulating " + filter.name());
      table.emplace(tabulate(*context, filter, table_options));
    } else {
      progress.step("sampling the volume");
    }
    if (analytic) {
      volume = table ? sample_coefficients(*context, *signal, *table, resolution, prefilter_kind)
                     : sample_coefficients(*context, *signal, filter, resolution, prefilter_kind);
    } else if (prefilter_kind != Prefilter::none || boundary == Boundary::extrapolate) {
      volume = table ? prefilter(*context, volume, *table, prefilter_kind, boundary)
                     : prefilter(*context, volume, filter, prefilter_kind, boundary);
    }
    progress.step("building the ray caster");
    if (table) renderer.emplace(*context, *table, volume);
    else renderer.emplace(*context, filter, volume, KernelMethod::exact);
    progress.step("rendering");
    render_band = [&](int row0, int row1) { return renderer->render_rows(camera, band_options, row0, row1); };
    angles_of = [&](const RenderResult& band) { return angular_error_image(*context, band, *signal); };
    devices_used = context->device().device;
  }
  // All the images or none: a failed one (a missing folder, a full disk) leaves no other. Each
  // band is written as it comes; the files take their names only once the last band is in.
  OutputFiles out;
  RenderImages images(out, options.width, options.height, a.get("output", ""), a.get("error-image", ""),
                      a.get("depth-image", ""));
  double frame_seconds = 0.0, gradient_volume_seconds = 0.0;
  ErrorStatisticsAccumulator statistics;
  bool anything = false;  // any pixel not the background
  for (int row0 = 0; row0 < options.height; row0 += band_rows) {
    const int row1 = std::min(options.height, row0 + band_rows);
    RenderResult band;
    Image angles;
    try {
      band = render_band(row0, row1);
      if (measured) angles = angles_of(band);
      images.add(band, measured ? &angles : nullptr);
    } catch (const std::bad_alloc&) {
      throw Error("out of memory in a band of " + std::to_string(row1 - row0) + " rows of " +
                  std::to_string(options.width) + " pixels (--band-rows N with a smaller N needs less)");
    }
    frame_seconds += band.seconds;
    gradient_volume_seconds += band.gradient_volume_seconds;
    if (measured) statistics.add(angles);
    for (std::size_t i = 3; i < band.color.pixels.size() && !anything; i += 4) anything = band.color.pixels[i] > 0.0f;
    if (progress.enabled()) progress.fraction(static_cast<double>(row1) / options.height);
  }
  out.commit();

  std::string what = analytic ? signal->name() + " " + std::to_string(resolution) +
                                    (filter.lattice() == Lattice::bcc ? "^3x2" : "^3")
                              : a.get("volume", "");
  std::printf("%s: %dx%d %s %s, %s, %.3f s", a.get("output", "").c_str(), options.width, options.height,
              options.mode == RenderMode::isosurface ? "isosurface" : "dvr", filter.name().c_str(), what.c_str(),
              frame_seconds);
  if (measured) {
    ErrorStatistics stats = statistics.statistics();
    std::printf(", %zu hits, angular error mean %.3f deg, p95 %.3f deg", stats.hits, stats.mean_deg, stats.p95_deg);
  }
  if (gradient_volume_seconds > 0.0) std::printf(" + %.3f s gradient volume", gradient_volume_seconds);
  std::printf(" (%s method, %s)\n", to_string(method).c_str(), devices_used.c_str());
  // An image of background only is almost always a camera or an isovalue that misses: say so.
  if (!anything)
    std::fprintf(stderr, "bccspline render: warning: no ray met %s; the image holds the background only "
                         "(check the camera and %s)\n",
                 options.mode == RenderMode::isosurface ? "the isosurface" : "a visible part of the volume",
                 options.mode == RenderMode::isosurface ? "--iso" : "--transfer");
  return 0;
}

}  // namespace

const Command& render_command() {
  static const Command command{
      "render", run_render,
      "render (--signal S --resolution N | --volume FILE [raw options]) --filter F\n"
      "       [--mode iso|dvr] [--iso V] [--size W[xH]] [--step S] [--transfer FILE]\n"
      "       [camera options] -o IMAGE [--error-image IMAGE] [--depth-image IMAGE.exr]\n"
      "       [--method M] [--prefilter none|interp|quasi] [--boundary mirror|extrapolate]\n"
      "       [--gradient automatic|central|analytic|precomputed]\n"
      "       [--no-skipping] [--jitter SEED] [--devices all] [--band-rows N]",
      "ray-cast an isosurface or a volume rendering (.png/.exr)",
      {{"options", "",
        {{"signal", "S", "an analytic signal (names below), sampled on [−1, 1]³"},
         {"resolution", "N", "its samples: BCC N³×2 or CC N³ (2 ... 1024)"},
         {"volume", "FILE", "the samples of a volume file instead (raw options below)"},
         {"filter", "F", "the filter (names below); its lattice must be the samples'"},
         {"mode", "iso|dvr", "a shaded isosurface (default) or direct volume rendering"},
         {"iso", "V", "the isovalue (default: the signal's; a volume needs it)"},
         {"size", "W[xH]", "the image in pixels, at most 16384 a side (default 512)"},
         {"step", "S", "the ray's step in units of the lattice spacing h (default 0.5)"},
         {"transfer", "FILE", "--mode dvr: the transfer function (docs/rendering.md)"},
         {"output", "IMAGE", "the shaded image: .png 8-bit RGB, .exr RGBA float", 'o'},
         {"error-image", "IMAGE",
          "the angular error against the signal's exact gradient (--signal, --mode iso): .png 0° black to 30° "
          "white, misses blue; .exr the degrees"},
         {"depth-image", "IMAGE.exr", "the ray distance to the hit, NaN for misses"},
         prefilter_option(),
         boundary_option(),
         {"gradient", "automatic|central|analytic|precomputed",
          "automatic (default): analytic with the exact method (from the value's pass) for the filters of order >= "
          "2; otherwise DVR: precomputed, isosurfaces: central differences. precomputed: the gradients at the "
          "samples, made once and reconstructed by the filter with the value (about one reconstruction a shaded "
          "sample instead of seven)"},
         {"no-skipping", "", "no empty-space skipping"},
         {"jitter", "SEED",
          "each ray starts a hashed fraction of a step in (no banding; the same image for the same seed); 0, the "
          "default, starts every ray at the volume's box"},
         {"devices", "all", "every OpenCL device, each rendering its tiles (instead of --device)"},
         {"band-rows", "N",
          "rows rendered and written at a time (default: about 2^19 pixels' worth); memory grows with N times the "
          "width, not with the image; the pixels do not depend on N"}}},
       camera_options(),
       raw_volume_options(),
       common_options(all_common_options())},
      ""};
  return command;
}

}  // namespace bccspline::cli
