#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "bccspline/render.hpp"
#include "bccspline/resample.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume_io.hpp"
#include "suites.hpp"
#include "workloads.hpp"

namespace bccspline::bench {
namespace {

// The brain that Debian's mricron-data installs: Colin27, 181×217×181 at 1 mm.
const char* const brain_path = "/usr/share/mricron/templates/ch2.nii.gz";

// Device seconds of one frame. A small frame first builds the programs; the full frame is timed
// once only, since a DVR frame of the brain takes tens of seconds on a CPU device and the
// whole run has to stay within minutes.
double frame_seconds(Renderer& renderer, const Camera& camera, const RenderOptions& options) {
  RenderOptions small = options;
  small.width = small.height = 16;
  renderer.render(camera, small);
  return renderer.render(camera, options).seconds;
}

Camera view_of(const Volume& v) {
  Vec3 centre, extent;
  for (int d = 0; d < 3; ++d) {
    extent[d] = v.spacing * (v.dims[d] - 1);
    centre[d] = v.origin[d] + 0.5 * extent[d];
  }
  double size = std::max({extent[0], extent[1], extent[2]});
  return Camera::orbit(30.0, 35.0, 2.5 * size, centre);
}

}  // namespace

void render_rows(Run& run) {
  if (!run.wants("render/")) return;
  const Options& o = run.options;
  const int side = o.smoke ? 64 : 512;
  const char* filters[] = {"bcc1", "bcc3", "box-linear", "box-cubic", "cc1", "cc3"};

  // Isosurface f = 0.5 of Marschner–Lobb, BCC 64³×2 (CC 81³ for the cc filters).
  for (const char* name : filters) {
    std::string row = std::string("render/") + name + "/iso";
    if (!run.wants(row)) continue;
    std::fprintf(stderr, "bccspline-bench: %s\n", row.c_str());
    Filter f = Filter::parse(name);
    Renderer renderer(run.context, tabulate(run.context, f, {o.table_size, TableMethod::automatic}),
                      marschner_lobb_volume(f.lattice(), o.volume_size));
    RenderOptions options;
    options.width = options.height = side;
    options.mode = RenderMode::isosurface;
    double s = frame_seconds(renderer, Camera::orbit(30.0, 35.0, 5.0), options);
    run.report.add({row, run.device, s, "s", std::nullopt, std::nullopt, {},
                    std::to_string(side) + "^2 frame, ML, iso 0.5, step h/2, device time"});
  }

  // Direct volume rendering of the brain: the CC volume as read for the cc filters, downsampled
  // to BCC by a factor of 2 (downsample_to_bcc) for the BCC filters.
  if (!std::filesystem::exists(brain_path)) {
    std::fprintf(stderr, "bccspline-bench: no %s, render/*/dvr left out\n", brain_path);
    return;
  }
  Volume cc = read_volume(brain_path);
  Volume bcc = downsample_to_bcc(run.context, cc, 2);
  auto [lo, hi] = std::minmax_element(cc.samples.begin(), cc.samples.end());
  for (const char* name : filters) {
    std::string row = std::string("render/") + name + "/dvr";
    if (!run.wants(row)) continue;
    std::fprintf(stderr, "bccspline-bench: %s\n", row.c_str());
    Filter f = Filter::parse(name);
    const Volume& v = f.lattice() == Lattice::bcc ? bcc : cc;
    Renderer renderer(run.context, tabulate(run.context, f, {o.table_size, TableMethod::automatic}), v);
    RenderOptions options;
    options.width = options.height = side;
    options.mode = RenderMode::dvr;
    options.transfer = TransferFunction::ramp(*lo + 0.3 * (*hi - *lo), *hi);
    double s = frame_seconds(renderer, view_of(v), options);
    std::string dims = std::to_string(v.dims[0]) + "x" + std::to_string(v.dims[1]) + "x" + std::to_string(v.dims[2]) +
                       (f.lattice() == Lattice::bcc ? "x2" : "");
    run.report.add({row, run.device, s, "s", std::nullopt, std::nullopt, {},
                    std::to_string(side) + "^2 frame, brain " + dims + ", DVR, device time"});
  }
}

}  // namespace bccspline::bench
