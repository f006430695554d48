#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "bccspline/render.hpp"
#include "bccspline/resample.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume_io.hpp"
#include "bccspline/study/brain.hpp"
#include "suites.hpp"
#include "workloads.hpp"

namespace bccspline::bench {
namespace {

// The brain that Debian's mricron-data installs: Colin27, 181×217×181 at 1 mm.
const char* const brain_path = kColin27Path;

// Device seconds of one frame. A warm-up frame first builds the programs: of the same size, so
// that PoCL also compiles the kernels for the frame's launch (it compiles anew for a launch
// geometry it has not seen, inside the launch: after a 16² warm-up, a first 512² frame of an
// exact-method isosurface took 0.42 s with PoCL's kernel cache empty and 0.08 s with it full),
// but through a box far from the volume, which every ray misses at once. The full frame is timed
// once only, since a DVR frame of the brain takes seconds to tens of seconds on a CPU device and
// the whole run has to stay within minutes.
// With RenderOptions::gradient precomputed, the warm-up frame also makes the gradient volume:
// *gradient_volume_seconds gets its time.
double frame_seconds(Renderer& renderer, const Camera& camera, const RenderOptions& options,
                     double* gradient_volume_seconds = nullptr) {
  RenderOptions warm_up = options;
  warm_up.bounds = Box{{1e6, 1e6, 1e6}, {1e6 + 1.0, 1e6 + 1.0, 1e6 + 1.0}};
  warm_up.sample_box.reset();
  const RenderResult first = renderer.render(camera, warm_up);
  if (gradient_volume_seconds) *gradient_volume_seconds = first.gradient_volume_seconds;
  return renderer.render(camera, options).seconds;
}

// The profile of the same frame (RenderOptions::count_samples, RenderCounts), from one more
// frame that is not timed: the counters' atomics stay out of the timed one.
std::map<std::string, double> profile_counts(Renderer& renderer, const Camera& camera, RenderOptions options) {
  options.count_samples = true;
  const RenderCounts c = renderer.render(camera, options).counts;
  return {{"rays", static_cast<double>(c.rays)},
          {"samples_marched", static_cast<double>(c.samples_marched)},
          {"samples_skipped", static_cast<double>(c.samples_skipped)},
          {"samples_reconstructed", static_cast<double>(c.samples_reconstructed)},
          {"samples_composited", static_cast<double>(c.samples_composited)}};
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

std::string dims_text(const Volume& v) {
  return std::to_string(v.dims[0]) + "x" + std::to_string(v.dims[1]) + "x" + std::to_string(v.dims[2]) +
         (v.lattice == Lattice::bcc ? "x2" : "");
}

const char* method_name(KernelMethod m) { return m == KernelMethod::exact ? "exact" : "table"; }

// render/<filter>/<mode> is the default (automatic, resolve_render_method) method; render-table/… and render-exact/…
// are the two methods, the latter with the table as baseline (ratio = table time / exact time,
// above 1: exact is faster), as exact-vs-table/… has it for reconstruction. The automatic row
// repeats the measurement of the method it resolves to rather than timing it a third time.
void method_rows(Run& run, const std::string& filter_name, const std::string& mode, const Volume& volume,
                 const Camera& camera, const RenderOptions& options, const std::string& what) {
  const std::string tail = filter_name + "/" + mode;
  const std::string row = "render/" + tail, table_row = "render-table/" + tail, exact_row = "render-exact/" + tail;
  if (!run.wants(row) && !run.wants(table_row) && !run.wants(exact_row)) return;
  const Filter f = Filter::parse(filter_name);
  // The default as the CLI renders: by the mode (resolve_render_method).
  const KernelMethod automatic =
      resolve_render_method(run.context, f, KernelMethod::automatic, mode == "dvr" ? RenderMode::dvr : RenderMode::isosurface);
  std::optional<double> table_s, exact_s;
  // A method is timed when its own row is asked for, or the default row needs it.
  const bool need_table = run.wants(table_row) || run.wants(exact_row) || (run.wants(row) && automatic == KernelMethod::table);
  const bool need_exact = f.has_exact_method() && (run.wants(exact_row) || (run.wants(row) && automatic == KernelMethod::exact));
  const TableOptions table_options{run.options.table_size, TableMethod::automatic};
  if (need_table) {
    std::fprintf(stderr, "bccspline-bench: %s\n", table_row.c_str());
    Renderer r(run.context, f, volume, KernelMethod::table, table_options);
    table_s = frame_seconds(r, camera, options);
    if (run.wants(table_row))
      run.report.add({table_row, run.device, *table_s, "s", std::nullopt, std::nullopt, {}, what + ", table method"});
  }
  if (need_exact) {
    std::fprintf(stderr, "bccspline-bench: %s\n", exact_row.c_str());
    Renderer r(run.context, f, volume, KernelMethod::exact);
    exact_s = frame_seconds(r, camera, options);
    if (run.wants(exact_row)) {
      if (table_s)
        run.report.add({exact_row, run.device, *exact_s, "s", table_row, *table_s / *exact_s,
                        {{"baseline_value", *table_s}}, what + ", exact method; ratio table / exact time"});
      else
        run.report.add({exact_row, run.device, *exact_s, "s", std::nullopt, std::nullopt, {}, what + ", exact method"});
    }
  }
  if (run.wants(row)) {
    const std::optional<double> s = automatic == KernelMethod::exact ? exact_s : table_s;
    run.report.add({row, run.device, *s, "s", std::nullopt, std::nullopt, {},
                    what + ", default method (automatic: " + method_name(automatic) + ", the render-" +
                        method_name(automatic) + "/ row's frame)"});
  }
}

// ---- VTK as a measured peer (bench/vtk_peer.py) ----

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return std::filesystem::exists(program);
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && std::filesystem::exists(std::filesystem::path(dir) / program)) return true;
  return false;
}

std::string csv(const Vec3& v) {
  char text[128];
  std::snprintf(text, sizeof text, "%.9g,%.9g,%.9g", v[0], v[1], v[2]);
  return text;
}

// The brain's DVR transfer function and isovalue are the study library's (study/brain.hpp), the
// ones of the figures' DVR sheet; colin27_transfer_function(1.0) is per millimetre, as VTK takes it.
constexpr double brain_iso = kColin27Iso;
TransferFunction brain_transfer_function(double h_mm) { return colin27_transfer_function(h_mm); }

struct PeerRows {
  std::optional<double> dvr, iso;  // seconds, when measured
};

// Runs the peer on the CC brain with the camera, step, size and transfer function of the
// render-brain rows and adds peer/vtk-fixedpoint/dvr and peer/vtk-flyingedges/iso. Without VTK
// (no xvfb-run, no Python with VTK) or when the peer fails, it says so on stderr and adds nothing.
// BCCSPLINE_VTK_PEER_COMMAND replaces `xvfb-run -a PYTHON bench/vtk_peer.py` (the arguments are
// appended), BCCSPLINE_VTK_PYTHON the interpreter (default: Debian's /usr/bin/python3, where
// python3-vtk9 installs, else python3 on the PATH).
PeerRows peer_rows(Run& run, const Volume& cc, const Camera& camera, int side, double step_mm, bool wanted) {
  PeerRows peer;
  auto left_out = [](const std::string& why) {
    std::fprintf(stderr, "bccspline-bench: peer/vtk-* left out (render-brain/* without a baseline): %s\n", why.c_str());
  };
  std::string command;
  if (const char* c = std::getenv("BCCSPLINE_VTK_PEER_COMMAND"); c && *c) {
    command = c;
  } else {
    std::string python = "python3";
    if (const char* p = std::getenv("BCCSPLINE_VTK_PYTHON"); p && *p) python = p;
    else if (std::filesystem::exists("/usr/bin/python3")) python = "/usr/bin/python3";
    const std::string script = std::string(BCCSPLINE_BENCH_SOURCE_DIR) + "/vtk_peer.py";
    if (!on_path("xvfb-run")) return left_out("no xvfb-run (scripts/install-deps.sh --with-vtk installs it)"), peer;
    if (!on_path(python)) return left_out("no Python interpreter '" + python + "'"), peer;
    if (!std::filesystem::exists(script)) return left_out("no " + script), peer;
    command = "xvfb-run -a " + shell_quoted(python) + " " + shell_quoted(script);
  }
  const Camera::Frame frame = camera.frame();
  Vec3 up = frame.up;
  std::string tf;
  for (const auto& p : colin27_transfer_function(1.0).points) {
    char text[96];
    std::snprintf(text, sizeof text, "%s%.9g:%.9g:%.9g", tf.empty() ? "" : ",", p.value, p.color[0], p.opacity);
    tf += text;
  }
  const int threads = std::max(1u, std::thread::hardware_concurrency());
  char numbers[256];
  std::snprintf(numbers, sizeof numbers, " --spacing %.9g --fov %.9g --size %d --sample-distance %.9g --threads %d --iso %.9g",
                cc.spacing, camera.fov_deg, side, step_mm, threads, brain_iso);
  command += " " + shell_quoted(brain_path) + " --origin=" + csv(Vec3{cc.origin[0], cc.origin[1], cc.origin[2]}) +
             " --position=" + csv(camera.position) + " --focal=" + csv(camera.look_at) + " --up=" + csv(up) +
             numbers + " --transfer " + shell_quoted(tf) + " 2>&1";
  std::fprintf(stderr, "bccspline-bench: peer/vtk-fixedpoint/dvr, peer/vtk-flyingedges/iso: %s\n", command.c_str());
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return left_out("cannot start '" + command + "'"), peer;
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = pclose(pipe);
  // The result is the last line that parses as a JSON object; VTK and Mesa may print before it.
  nlohmann::json result;
  {
    std::stringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
      if (line.empty() || line[0] != '{') continue;
      nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (!j.is_discarded() && j.is_object()) result = std::move(j);
    }
  }
  auto tail = [&] { return output.size() > 600 ? "…" + output.substr(output.size() - 600) : output; };
  if (status != 0) return left_out("the peer failed (status " + std::to_string(status) + "): " + tail()), peer;
  if (!result.is_object()) return left_out("no JSON result in the peer's output: " + tail()), peer;
  if (result.contains("skipped")) return left_out(result["skipped"].is_string() ? result["skipped"].get<std::string>() : "skipped"), peer;
  const std::string version = result.value("vtk_version", std::string("?"));
  auto seconds_of = [](const nlohmann::json& j, const char* key) -> std::optional<double> {
    if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
    const double s = j[key].get<double>();
    return s > 0.0 && std::isfinite(s) ? std::optional<double>(s) : std::nullopt;
  };
  auto extras = [&](const nlohmann::json& j, std::initializer_list<const char*> keys) {
    std::map<std::string, double> m;
    for (const char* k : keys)
      if (auto v = seconds_of(j, k)) m[k] = *v;
    return m;
  };
  char step_text[32];
  std::snprintf(step_text, sizeof step_text, "%.3g", step_mm);
  const std::string where = std::to_string(side) + "^2 frame, brain CC " + dims_text(cc) + ", framing camera";
  if (result.contains("dvr")) {
    peer.dvr = seconds_of(result["dvr"], "seconds");
    if (peer.dvr && wanted)
      run.report.add({"peer/vtk-fixedpoint/dvr", run.device, *peer.dvr, "s", std::nullopt, std::nullopt,
                      extras(result["dvr"], {"first_frame_seconds", "time_to_draw"}),
                      "VTK " + version + " vtkFixedPointVolumeRayCastMapper on the host CPU, " + std::to_string(threads) +
                          " threads, trilinear, shaded, sample distance " + step_text + " mm, " + where +
                          ", wall time of the frame after a warm-up frame"});
  }
  if (result.contains("iso")) {
    peer.iso = seconds_of(result["iso"], "seconds");
    if (peer.iso && wanted)
      run.report.add({"peer/vtk-flyingedges/iso", run.device, *peer.iso, "s", std::nullopt, std::nullopt,
                      extras(result["iso"], {"extract_seconds", "frame_seconds", "second_frame_seconds", "triangles"}),
                      "VTK " + version + " vtkFlyingEdges3D at 70 with normals + the first frame of the mesh through "
                      "Mesa's software OpenGL, " + where + ", wall time"});
  }
  if (!peer.dvr && !peer.iso) left_out("the peer's JSON has no timings: " + result.dump());
  return peer;
}

// render-brain/<filter>/<dvr|iso>: the brain as a user would render it, against VTK;
// render-brain/<filter>/dvr-precomputed: DVR shaded from the precomputed gradient volume
// (RenderOptions::gradient precomputed, VTK's lever too: it precomputes its normals), the frame
// after the volume exists, whose time is the row's gradient_volume_seconds; the default of the
// table method, so for those filters the …/dvr row times the same again.
// render-brain/<filter>/dvr-central: shaded by central differences of f̃ (six reconstructions
// more a composited sample), the table method's default before the gradient volume.
void brain_rows(Run& run, const Volume& cc, const std::optional<Volume>& bcc, int side) {
  const bool any = run.wants("render-brain/") || run.wants("peer/");
  if (!any) return;
  const Camera cc_camera = framing_camera(volume_box(cc));
  // Step ½ h: 0.5 mm on the CC original, 1 mm on the BCC volume; VTK samples at 0.5 mm.
  const PeerRows peer = peer_rows(run, cc, cc_camera, side, 0.5 * cc.spacing, run.wants("peer/"));
  for (const char* name : run.filters({"cc1", "cc3", "bcc1", "box-linear", "bcc3", "box-cubic"}, {"cc1", "bcc3"})) {
    const Filter f = Filter::parse(name);
    for (const std::string mode : {"dvr", "iso", "dvr-precomputed", "dvr-central"}) {
      const std::string row = std::string("render-brain/") + name + "/" + mode;
      if (!run.wants(row)) continue;
      const Volume& v = f.lattice() == Lattice::bcc ? *bcc : cc;  // made whenever a BCC row is wanted
      std::fprintf(stderr, "bccspline-bench: %s\n", row.c_str());
      const bool dvr = mode != "iso", precomputed = mode == "dvr-precomputed";
      RenderOptions options;
      options.width = options.height = side;
      options.step = 0.5;
      if (precomputed) options.gradient = ShadingGradient::precomputed;
      if (mode == "dvr-central") options.gradient = ShadingGradient::central;
      Renderer renderer(run.context, f, v,  // the default method, as the CLI renders
                        resolve_render_method(run.context, f, KernelMethod::automatic, dvr ? RenderMode::dvr : RenderMode::isosurface,
                                              options.gradient));
      if (dvr) {
        options.mode = RenderMode::dvr;
        options.transfer = brain_transfer_function(v.spacing);
      } else {
        options.mode = RenderMode::isosurface;
        options.iso_value = brain_iso;
      }
      double gradient_volume_s = 0.0;
      const double s = frame_seconds(renderer, framing_camera(volume_box(v)), options, &gradient_volume_s);
      char note[320];
      std::snprintf(note, sizeof note, "%d^2 frame, brain %s %s, framing camera, step 1/2 h = %.3g mm, %s, %s method%s, device time",
                    side, f.lattice() == Lattice::bcc ? "BCC" : "CC", dims_text(v).c_str(), 0.5 * v.spacing,
                    dvr ? "DVR grey ramp 30/100/160" : "iso 70", method_name(renderer.method()),
                    precomputed              ? ", shaded from the precomputed gradient volume (made before the frame, in gradient_volume_seconds)"
                    : mode == "dvr-central" ? ", shaded by central differences"
                                            : "");
      std::map<std::string, double> extras = profile_counts(renderer, framing_camera(volume_box(v)), options);
      if (precomputed) extras["gradient_volume_seconds"] = gradient_volume_s;
      const std::optional<double> vtk = dvr ? peer.dvr : peer.iso;
      const std::string baseline = dvr ? "peer/vtk-fixedpoint/dvr" : "peer/vtk-flyingedges/iso";
      if (vtk) {
        extras["baseline_value"] = *vtk;
        run.report.add({row, run.device, s, "s", baseline, *vtk / s, extras, std::string(note) + "; ratio VTK time / ours"});
      } else {
        run.report.add({row, run.device, s, "s", std::nullopt, std::nullopt, extras, note});
      }
    }
  }
}

}  // namespace

void render_rows(Run& run) {
  if (!run.wants("render/") && !run.wants("render-table/") && !run.wants("render-exact/") &&
      !run.wants("render-brain/") && !run.wants("peer/"))
    return;
  const Options& o = run.options;
  const int side = o.smoke ? 64 : 512;
  const std::vector<const char*> filters =
      run.filters({"bcc1", "bcc3", "box-linear", "box-cubic", "cc1", "cc3"}, {"bcc1", "bcc3", "cc3"});

  // Isosurface f = 0.5 of Marschner–Lobb, BCC 64³×2 (CC 81³ for the cc filters).
  for (const char* name : filters) {
    const Filter f = Filter::parse(name);
    RenderOptions options;
    options.width = options.height = side;
    options.mode = RenderMode::isosurface;
    method_rows(run, name, "iso", marschner_lobb_volume(f.lattice(), o.volume_size), Camera::orbit(30.0, 35.0, 5.0),
                options, std::to_string(side) + "^2 frame, ML, iso 0.5, step h/2, device time");
  }

  // The brain: the CC volume as read for the cc filters, downsampled to BCC by a factor of 2
  // (downsample_to_bcc) for the BCC filters.
  if (!std::filesystem::exists(brain_path)) {
    std::fprintf(stderr, "bccspline-bench: no %s, render*/*/dvr, render-brain/* and peer/* left out\n", brain_path);
    return;
  }
  const Volume cc = read_volume(brain_path);
  bool bcc_wanted = false;
  for (const char* name : filters)
    if (Filter::parse(name).lattice() == Lattice::bcc)
      for (const char* family : {"render/", "render-table/", "render-exact/", "render-brain/"})
        bcc_wanted = bcc_wanted || run.wants(std::string(family) + name + "/");
  std::optional<Volume> bcc;
  if (bcc_wanted) bcc = downsample_to_bcc(run.context, cc, 2);

  // DVR through a ramp over the upper 70 % of the values, from a distant orbit.
  auto [lo, hi] = std::minmax_element(cc.samples.begin(), cc.samples.end());
  for (const char* name : filters) {
    const Filter f = Filter::parse(name);
    const bool on_bcc = f.lattice() == Lattice::bcc;
    if (on_bcc && !bcc) continue;
    const Volume& v = on_bcc ? *bcc : cc;
    RenderOptions options;
    options.width = options.height = side;
    options.mode = RenderMode::dvr;
    options.transfer = TransferFunction::ramp(*lo + 0.3 * (*hi - *lo), *hi);
    method_rows(run, name, "dvr", v, view_of(v), options,
                std::to_string(side) + "^2 frame, brain " + dims_text(v) + ", DVR, device time");
  }

  brain_rows(run, cc, bcc, o.smoke ? 64 : 512);
}

}  // namespace bccspline::bench
