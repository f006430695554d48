// A frame cast in parts (RenderOptions::sample_box: the whole frame's box anchors the samples,
// bounds clips each part to its own box) and composited on the host in depth order equals the
// frame cast whole: DVR front to back, isosurfaces by the nearest hit. This is what a sort-last
// render of a chunked volume rests on (bccspline.dask.render, docs/scaling.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

constexpr int kSize = 64;

Volume signal_volume(const std::string& filter, int n) {
  return sample_signal(context(), Signal::parse("ml"), signal_grid(Filter::parse(filter), n));
}

RenderOptions frame_options(RenderMode mode) {
  RenderOptions o;
  o.width = o.height = kSize;
  o.mode = mode;
  o.bounds = Box{};  // [−1, 1]³
  o.iso_value = Signal::parse("ml").iso_value();
  // White at the top: shaded colours past 1 (the specular term), so the clamp matters.
  o.transfer = TransferFunction::parse("0.25 0.2 0.3 1 0\n0.5 1 0.6 0.2 0.12\n0.8 1 1 1 0.6\n", "test");
  return o;
}

// The boxes of a grid of parts of [−1, 1]³ cut at these planes per axis (each list from −1 to 1).
std::vector<Box> parts_of(const std::array<std::vector<double>, 3>& cuts) {
  std::vector<Box> boxes;
  for (std::size_t i = 0; i + 1 < cuts[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < cuts[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < cuts[2].size(); ++k)
        boxes.push_back(Box{{cuts[0][i], cuts[1][j], cuts[2][k]}, {cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]}});
  return boxes;
}

// Each part cast with the whole frame's samples: bounds its box, the sample box the frame's, a
// black background and DVR's colour unclamped, as a compositor needs them.
std::vector<RenderResult> render_parts(Renderer& r, const Camera& camera, const RenderOptions& whole,
                                       const std::vector<Box>& boxes) {
  std::vector<RenderResult> parts;
  for (const Box& box : boxes) {
    RenderOptions o = whole;
    o.sample_box = whole.bounds;
    o.bounds = box;
    o.background = {0.0f, 0.0f, 0.0f};
    o.clamp_color = false;
    parts.push_back(r.render(camera, o));
  }
  return parts;
}

// The parts composited per pixel in the order of their depths (NaN, nothing there, last): DVR
// front to back, C = C + (1 − A)·c and A likewise, then clamped to [0, 1] (the background is
// black); isosurfaces take the nearest hit. Each pixel's depth is the nearest part's.
RenderResult composite(const std::vector<RenderResult>& parts, RenderMode mode) {
  RenderResult out;
  out.color = Image(kSize, kSize, 4, 0.0f);
  out.depth = Image(kSize, kSize, 1, std::numeric_limits<float>::quiet_NaN());
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      std::vector<std::size_t> order;
      for (std::size_t p = 0; p < parts.size(); ++p)
        if (!std::isnan(parts[p].depth.at(x, y, 0))) order.push_back(p);
      std::sort(order.begin(), order.end(),
                [&](std::size_t a, std::size_t b) { return parts[a].depth.at(x, y, 0) < parts[b].depth.at(x, y, 0); });
      if (order.empty()) continue;
      out.depth.at(x, y, 0) = parts[order[0]].depth.at(x, y, 0);
      if (mode == RenderMode::isosurface) {
        for (int c = 0; c < 4; ++c) out.color.at(x, y, c) = parts[order[0]].color.at(x, y, c);
        continue;
      }
      double rgba[4] = {0.0, 0.0, 0.0, 0.0};
      for (std::size_t p : order) {
        const double t = 1.0 - rgba[3];
        for (int c = 0; c < 4; ++c) rgba[c] += t * parts[p].color.at(x, y, c);
      }
      for (int c = 0; c < 4; ++c)
        out.color.at(x, y, c) = static_cast<float>(c < 3 ? std::clamp(rgba[c], 0.0, 1.0) : rgba[c]);
    }
  return out;
}

// The largest per-channel difference of composite − whole (signed extremes over the image).
struct Difference {
  double below = 0.0, above = 0.0;  // the most negative and the most positive
  double largest() const { return std::max(-below, above); }
};
Difference difference(const Image& composite, const Image& whole) {
  Difference d;
  for (std::size_t i = 0; i < whole.pixels.size(); ++i) {
    const double e = static_cast<double>(composite.pixels[i]) - whole.pixels[i];
    d.below = std::min(d.below, e);
    d.above = std::max(d.above, e);
  }
  return d;
}

// The ray of pixel (px, py) as raycast.cl's camera_ray casts it (double precision), and where it
// enters and leaves a box (slab method; NaN when it misses).
struct Ray {
  Vec3 o, d;
};
Ray pixel_ray(const Camera& camera, int px, int py) {
  const Camera::Frame f = camera.frame();
  const double half_h = std::tan(camera.fov_deg * M_PI / 360.0);
  const double sx = 2.0 * (px + 0.5) / kSize - 1.0, sy = 1.0 - 2.0 * (py + 0.5) / kSize;
  Ray r{camera.position, {}};
  double norm = 0.0;
  for (int a = 0; a < 3; ++a) {
    r.d[a] = f.forward[a] + half_h * (sx * f.right[a] + sy * f.up[a]);
    norm += r.d[a] * r.d[a];
  }
  for (double& c : r.d) c /= std::sqrt(norm);
  return r;
}
std::array<double, 2> chord(const Ray& r, const Box& b) {
  double enter = 0.0, leave = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double t1 = (b.lo[a] - r.o[a]) / r.d[a], t2 = (b.hi[a] - r.o[a]) / r.d[a];
    enter = std::max(enter, std::min(t1, t2));
    leave = std::min(leave, std::max(t1, t2));
  }
  if (enter > leave) return {NAN, NAN};
  return {enter, leave};
}

// Uneven 2×2×2 parts of [−1, 1]³.
const std::array<std::vector<double>, 3> kUneven = {{{-1.0, 0.13, 1.0}, {-1.0, -0.37, 1.0}, {-1.0, 0.41, 1.0}}};

}  // namespace

TEST_CASE("render in parts: DVR composited in depth order is the whole frame with termination 1", "[render][parts]") {
  for (const char* name : {"cc1", "bcc1", "bcc3"}) {
    for (std::uint32_t jitter : {0u, 11u}) {
      INFO(name << ", jitter " << jitter);
      Volume v = signal_volume(name, 16);
      Renderer r(context(), Filter::parse(name), v);
      RenderOptions o = frame_options(RenderMode::dvr);
      o.termination_opacity = 1.0;
      o.jitter_seed = jitter;
      const Camera camera = default_camera();
      const RenderResult whole = r.render(camera, o);
      const RenderResult parts = composite(render_parts(r, camera, o, parts_of(kUneven)), RenderMode::dvr);
      const double diff = difference(parts.color, whole.color).largest();
      INFO("largest difference " << diff);
      CHECK(diff < 1e-5);
      // The depth of the first composited sample is the nearest part's.
      CHECK(difference(parts.depth, whole.depth).largest() < 1e-6);
      double opacity = 0.0;
      for (int i = 0; i < kSize * kSize; ++i) opacity += whole.color.pixels[4 * i + 3];
      CHECK(opacity / (kSize * kSize) > 0.2);  // a frame with something in it
    }
  }
}

TEST_CASE("render in parts: faces that fall on samples take each sample once", "[render][parts]") {
  // An orthographic view down −z: a ray enters [−1, 1]³ at t = 2 and samples every 1/16 (h = 1/8,
  // step ½), so the face z = 0.5 (t = 2.5) falls exactly on sample 8. Taken by both parts it
  // would be composited twice.
  Volume v = signal_volume("bcc1", 16);
  Renderer r(context(), Filter::parse("bcc1"), v);
  Camera camera;
  camera.projection = Projection::orthographic;
  camera.position = {0.0, 0.0, 3.0};
  camera.look_at = {0.0, 0.0, 0.0};
  camera.up = {0.0, 1.0, 0.0};
  camera.view_height = 1.6;
  RenderOptions o = frame_options(RenderMode::dvr);
  o.termination_opacity = 1.0;
  o.empty_space_skipping = false;
  const RenderResult whole = r.render(camera, o);
  const auto boxes = parts_of({{{-1.0, 1.0}, {-1.0, 1.0}, {-1.0, -0.25, 0.5, 1.0}}});
  const RenderResult parts = composite(render_parts(r, camera, o, boxes), RenderMode::dvr);
  CHECK(difference(parts.color, whole.color).largest() < 1e-5);
}

TEST_CASE("render in parts: early termination exceeds the whole frame by at most the documented bound",
          "[render][parts]") {
  for (const char* name : {"cc1", "bcc1", "bcc3"}) {
    INFO(name);
    Volume v = signal_volume(name, 16);
    Renderer r(context(), Filter::parse(name), v);
    RenderOptions o = frame_options(RenderMode::dvr);  // termination 0.99, the default
    const Camera camera = default_camera();
    const RenderResult whole = r.render(camera, o);
    const RenderResult parts = composite(render_parts(r, camera, o, parts_of(kUneven)), RenderMode::dvr);
    // render.hpp: each part stops at its own opacity, at or after the point where the whole ray
    // stops, so the composite has the whole ray's light and at most the light behind that point:
    // (1 − termination) times the largest shaded colour, here white (ambient + diffuse) plus the
    // specular term, and 1 − termination in opacity.
    const Shading& s = o.shading;
    const double brightest = s.ambient + s.diffuse + s.specular;
    const double bound = (1.0 - o.termination_opacity) * std::max(1.0, brightest);
    const Difference d = difference(parts.color, whole.color);
    INFO("composite − whole in [" << d.below << ", " << d.above << "], bound " << bound);
    CHECK(d.below > -1e-5);
    CHECK(d.above <= bound + 1e-5);
    CHECK(d.above > 1e-4);  // the termination acted: the bound is not met trivially
  }
}

TEST_CASE("render in parts: the nearest part's isosurface hit is the whole frame's", "[render][parts]") {
  for (const char* name : {"cc1", "bcc1", "bcc3"}) {
    for (std::uint32_t jitter : {0u, 5u}) {
      INFO(name << ", jitter " << jitter);
      Volume v = signal_volume(name, 16);
      Renderer r(context(), Filter::parse(name), v);
      RenderOptions o = frame_options(RenderMode::isosurface);
      o.jitter_seed = jitter;
      const Camera camera = default_camera();
      const RenderResult whole = r.render(camera, o);
      const auto boxes = parts_of(kUneven);
      const RenderResult parts = composite(render_parts(r, camera, o, boxes), RenderMode::isosurface);
      int hits = 0, misses = 0;
      for (int i = 0; i < kSize * kSize; ++i) {
        const bool hit = !std::isnan(whole.depth.pixels[i]);
        CHECK(hit == !std::isnan(parts.depth.pixels[i]));
        hits += hit;
        misses += !hit;
      }
      CHECK(hits > kSize * kSize / 8);
      CHECK(misses > 0);
      CHECK(difference(parts.color, whole.color).largest() <= 1.0 / 255.0);
      CHECK(difference(parts.depth, whole.depth).largest() < 1e-5);
      if (jitter != 0) continue;
      // The crossings whose bracket [t_{k−1}, t_k] begins in the part in front of the hit's: the
      // part finds them by marching from the sample before its first. Without jitter the samples
      // are t0 + k·dt from the entry t0 of [−1, 1]³.
      const double dt = o.step * v.spacing;
      int straddling = 0;
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          const double t_hit = whole.depth.at(x, y, 0);
          if (std::isnan(t_hit)) continue;
          const Ray ray = pixel_ray(camera, x, y);
          const double t0 = chord(ray, Box{})[0];
          const double before = t0 + (std::ceil((t_hit - t0) / dt) - 1.0) * dt;
          for (const Box& b : boxes) {
            const auto [enter, leave] = chord(ray, b);
            if (enter > t0 + 1e-6 && before < enter - 1e-6 && t_hit > enter + 1e-6 && t_hit < leave) ++straddling;
          }
        }
      INFO(straddling << " crossings begin in the part in front of their own");
      CHECK(straddling > 0);
    }
  }
}

TEST_CASE("render in parts: bad sample boxes fail clearly", "[render][parts][errors]") {
  RenderOptions o = frame_options(RenderMode::isosurface);
  o.sample_box = Box{{-1.0, -1.0, -1.0}, {1.0, -1.0, 1.0}};
  CHECK_THROWS_MATCHES(o.validate(), InvalidArgument,
                       testing::Says(Catch::Contains("the sample box is empty or not finite on axis y")));
  o.sample_box = Box{{-1.0, -1.0, -1.0}, {1.0, 1.0, std::numeric_limits<double>::infinity()}};
  CHECK_THROWS_MATCHES(o.validate(), InvalidArgument,
                       testing::Says(Catch::Contains("the sample box is empty or not finite on axis z")));
  o.sample_box = Box{{-1.0, -1.0, -1.0}, {NAN, 1.0, 1.0}};
  CHECK_THROWS_MATCHES(o.validate(), InvalidArgument, testing::Says(Catch::Contains("on axis x")));
  o.sample_box = Box{{-0.5, -1.0, -1.0}, {1.0, 1.0, 1.0}};  // bounds [−1, 1]³ reach past it
  CHECK_THROWS_MATCHES(o.validate(), InvalidArgument,
                       testing::Says(Catch::Contains(
                           "the sample box [-0.5, 1] on axis x does not hold render bounds [-1, 1]")));
  // Without bounds, the volume's box is cast: the sample box must hold it.
  Volume v = signal_volume("bcc1", 8);
  Renderer r(context(), Filter::parse("bcc1"), v);
  o.bounds.reset();
  o.sample_box = Box{};
  CHECK_THROWS_MATCHES(r.render(default_camera(), o), InvalidArgument,
                       testing::Says(Catch::Contains("does not hold the volume's box (the default bounds)")));
  o.sample_box = volume_box(v);
  CHECK_NOTHROW(r.render(default_camera(), o));
}
