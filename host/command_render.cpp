#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "arguments.hpp"
#include "bccspline/study.hpp"
#include "camera_options.hpp"
#include "commands.hpp"
#include "image_outputs.hpp"
#include "progress.hpp"
#include "volume_options.hpp"

namespace bccspline::cli {

// Usage: kCommands in host/main.cpp.
int run_render(const std::vector<std::string>& raw_args) {
  // "-o FILE" is the short form of --output.
  std::vector<std::string> args;
  for (const std::string& t : raw_args) args.push_back(t == "-o" ? "--output" : t);
  std::set<std::string> values{"signal", "resolution", "volume", "filter", "mode", "iso", "size", "step",
                               "transfer", "output", "error-image", "depth-image", "table-size", "table-method", "method", "device",
                               "devices", "prefilter", "gradient", "jitter"};
  for (const std::string& o : camera_value_options()) values.insert(o);
  for (const std::string& o : volume_value_options()) values.insert(o);
  Arguments a(args, values, {"quiet", "no-skipping"});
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
    camera = camera_from(a, options.bounds ? *options.bounds : volume_box(volume));
  }
  options.validate();

  bool quiet = a.has("quiet");
  Progress progress(a.has("devices") ? 4 : 3, quiet);
  // A large frame takes minutes: its progress, where progress is shown (a band of rows at a time).
  if (progress.enabled()) options.progress = [&progress](double done) { progress.fraction(done); };
  RenderResult result;
  Image angles;
  double frame_seconds = 0.0;
  std::string devices_used;
  if (a.has("devices")) {
    progress.step("opening every OpenCL device");
    // One method for every tile: the first device's choice by the speed of values (TiledRenderer).
    TiledRenderer tiled = TiledRenderer::all_devices(filter, table_options, requested);
    method = tiled.method();
    progress.step("sampling and uploading the volume");
    if (analytic) load_signal(tiled, *signal, resolution, prefilter_kind);
    else tiled.load_volume(volume, prefilter_kind);
    progress.step("rendering on " + std::to_string(tiled.devices()) + " devices");
    result = tiled.render(camera, options);
    frame_seconds = result.seconds;
    if (measured) angles = angular_error_image(tiled.context(0), result, *signal);
    devices_used = std::to_string(tiled.devices()) + " devices";
  } else {
    Context context(a.get("device", ""));
    method = resolve_render_method(context, filter, requested, options.mode, options.gradient);
    if (method == KernelMethod::table) resolve_table_method(filter, table_options);
    std::optional<KernelTable> table;
    if (method == KernelMethod::table) {
      progress.step("tabulating " + filter.name());
      table.emplace(tabulate(context, filter, table_options));
    } else {
      progress.step("sampling the volume");
    }
    if (analytic) {
      volume = table ? sample_coefficients(context, *signal, *table, resolution, prefilter_kind)
                     : sample_coefficients(context, *signal, filter, resolution, prefilter_kind);
    } else if (prefilter_kind != Prefilter::none) {
      volume = table ? prefilter(context, volume, *table, prefilter_kind) : prefilter(context, volume, filter, prefilter_kind);
    }
    progress.step("building the ray caster");
    Renderer renderer = table ? Renderer(context, *table, volume) : Renderer(context, filter, volume, KernelMethod::exact);
    progress.step("rendering");
    result = renderer.render(camera, options);
    frame_seconds = result.seconds;
    if (measured) angles = angular_error_image(context, result, *signal);
    devices_used = context.device().device;
  }
  // All the images or none: a failed one (a missing folder, a full disk) leaves no other.
  OutputFiles out;
  write_color(out, a.get("output", ""), result.color);
  if (a.has("error-image")) write_error(out, a.get("error-image", ""), angles);
  if (a.has("depth-image")) write_depth(out, a.get("depth-image", ""), result.depth);
  out.commit();

  std::string what = analytic ? signal->name() + " " + std::to_string(resolution) +
                                    (filter.lattice() == Lattice::bcc ? "^3x2" : "^3")
                              : a.get("volume", "");
  std::printf("%s: %dx%d %s %s, %s, %.3f s", a.get("output", "").c_str(), options.width, options.height,
              options.mode == RenderMode::isosurface ? "isosurface" : "dvr", filter.name().c_str(), what.c_str(),
              frame_seconds);
  if (measured) {
    ErrorStatistics stats = error_statistics(angles);
    std::printf(", %zu hits, angular error mean %.3f deg, p95 %.3f deg", stats.hits, stats.mean_deg, stats.p95_deg);
  }
  if (result.gradient_volume_seconds > 0.0) std::printf(" + %.3f s gradient volume", result.gradient_volume_seconds);
  std::printf(" (%s method, %s)\n", to_string(method).c_str(), devices_used.c_str());
  // An image of background only is almost always a camera or an isovalue that misses: say so.
  bool anything = false;
  for (int y = 0; y < result.color.height && !anything; ++y)
    for (int x = 0; x < result.color.width && !anything; ++x) anything = result.color.at(x, y, 3) > 0.0f;
  if (!anything)
    std::fprintf(stderr, "bccspline render: warning: no ray met %s; the image holds the background only "
                         "(check the camera and %s)\n",
                 options.mode == RenderMode::isosurface ? "the isosurface" : "a visible part of the volume",
                 options.mode == RenderMode::isosurface ? "--iso" : "--transfer");
  return 0;
}

}  // namespace bccspline::cli
