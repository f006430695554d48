// The ray caster by the exact kernel method (render.hpp, cl/raycast.cl with EXACT_METHOD): its
// hits and one-pass gradients against the exact Reconstructor, against the table method, the
// linear signal reproduced exactly, and the image unchanged by skipping and by tiling.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

Volume signal_volume(const std::string& signal, const std::string& filter, int n) {
  return sample_signal(context(), Signal::parse(signal), signal_grid(Filter::parse(filter), n));
}

RenderOptions analytic_options(const std::string& signal, int size) {
  RenderOptions o;
  o.width = o.height = size;
  o.bounds = Box{};
  o.iso_value = Signal::parse(signal).iso_value();
  return o;
}

// Looks along −z from z = 3 over the square [−0.8, 0.8]² of the xy plane.
Camera top_view() {
  Camera c;
  c.projection = Projection::orthographic;
  c.position = {0.0, 0.0, 3.0};
  c.look_at = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.view_height = 1.6;
  return c;
}

bool same_bits(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) return false;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    float x = a.pixels[i], y = b.pixels[i];
    if (std::isnan(x) != std::isnan(y) || (!std::isnan(x) && x != y)) return false;
  }
  return true;
}

double length(const Point& p) { return std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]); }

}  // namespace

TEST_CASE("exact ray casting: the hits lie on the isosurface and their gradients are the exact Reconstructor's",
          "[render][exact]") {
  const int size = 24;
  // bcc3: the ray caster's point-fold form as data one point at a time against the Reconstructor's
  // in lanes of eight sorted points.
  for (const char* name : {"cc1", "cc3", "box-linear", "bcc1", "box-cubic", "bcc2", "bcc3"}) {
    INFO(name);
    Filter filter = Filter::parse(name);
    Volume v = signal_volume("ml", name, 12);
    Renderer renderer(context(), filter, v, KernelMethod::exact);
    REQUIRE(renderer.method() == KernelMethod::exact);
    RenderOptions o = analytic_options("ml", size);
    o.surface_outputs = true;
    o.gradient = ShadingGradient::analytic;  // for the C⁰ filters too (automatic: central differences)
    RenderResult frame = renderer.render(default_camera(), o);
    std::vector<Point> hits, rendered;
    for (int py = 0; py < size; ++py)
      for (int px = 0; px < size; ++px)
        if (!std::isnan(frame.depth.at(px, py, 0))) {
          hits.push_back({frame.hits.at(px, py, 0), frame.hits.at(px, py, 1), frame.hits.at(px, py, 2)});
          rendered.push_back({frame.gradients.at(px, py, 0), frame.gradients.at(px, py, 1), frame.gradients.at(px, py, 2)});
        }
    REQUIRE(hits.size() > 100);
    Reconstructor exact(context(), filter, v, KernelMethod::exact);
    auto [values, gradients] = exact.values_and_gradients(hits);
    const double h = v.spacing;
    std::size_t agree = 0;
    double worst_value = 0.0;
    for (std::size_t i = 0; i < hits.size(); ++i) {
      // The crossing is refined to 1e-4 h: f̃ there is the isovalue to that times the slope.
      worst_value = std::max(worst_value, std::fabs(values[i] - 0.5) / (length(gradients[i]) * h));
      const double d = length({rendered[i][0] - gradients[i][0], rendered[i][1] - gradients[i][1],
                               rendered[i][2] - gradients[i][2]});
      if (d <= 1e-4 * length(gradients[i])) ++agree;
    }
    INFO(agree << " of " << hits.size() << " gradients agree; worst |f̃ − iso| " << worst_value << " h·|∇f̃|");
    CHECK(worst_value < 2e-4);
    // The hit is handed over rounded to float in world units; where that moves it across a kink
    // of a C⁰ kernel (cc1, box-linear, bcc1) the one-sided gradient there is another piece's.
    const bool kinked = filter.order() == 1;
    CHECK(agree >= (kinked ? hits.size() * 95 / 100 : hits.size()));
  }
}

TEST_CASE("exact ray casting reproduces the linear signal's plane for every exact filter", "[render][exact]") {
  // 0.2x − 0.3y + 0.4z = 0 is the isosurface f = ½, hit along −z from z = 3 at depth
  // 3 − (0.3y − 0.2x)/0.4; with no table, box-linear is exact here too (its table errs by 8e-3).
  const int size = 16;
  for (const char* name : {"cc1", "cc2", "cc3", "box-linear", "bcc1", "box-cubic", "bcc2", "bcc3"}) {
    INFO(name);
    Renderer renderer(context(), Filter::parse(name), signal_volume("linear", name, 12), KernelMethod::exact);
    RenderOptions o = analytic_options("linear", size);
    o.surface_outputs = true;
    RenderResult frame = renderer.render(top_view(), o);
    Image angles = angular_error_image(context(), frame, Signal::parse("linear"));
    REQUIRE(error_statistics(angles).hits == static_cast<std::size_t>(size * size));
    double worst_depth = 0.0, worst_angle = 0.0;
    for (int py = 0; py < size; ++py)
      for (int px = 0; px < size; ++px) {
        const double x = 0.8 * (2.0 * (px + 0.5) / size - 1.0), y = 0.8 * (1.0 - 2.0 * (py + 0.5) / size);
        worst_depth = std::max(worst_depth, std::fabs(frame.depth.at(px, py, 0) - (3.0 - (0.3 * y - 0.2 * x) / 0.4)));
        worst_angle = std::max(worst_angle, static_cast<double>(angles.at(px, py, 0)));
      }
    INFO("depth error " << worst_depth << ", angle " << worst_angle << "°");
    CHECK(worst_depth < 1e-4);
    CHECK(worst_angle < 0.005);
  }
}

TEST_CASE("exact and table ray casting agree where the table is accurate", "[render][exact]") {
  // cc3's table is an exact tabulation of a smooth kernel: its values are within about 1e-5 of the
  // exact ones, so both methods find the same surface; shaded by central differences both ways.
  const int size = 32;
  Filter filter = Filter::parse("cc3");
  Volume v = signal_volume("ml", "cc3", 16);
  Renderer table(context(), filter, v, KernelMethod::table, {256, TableMethod::automatic});
  Renderer exact(context(), filter, v, KernelMethod::exact);
  CHECK(table.method() == KernelMethod::table);
  RenderOptions o = analytic_options("ml", size);
  o.gradient = ShadingGradient::central;
  RenderResult a = table.render(default_camera(), o), b = exact.render(default_camera(), o);
  int both = 0;
  double worst_depth = 0.0, worst_color = 0.0;
  for (int py = 0; py < size; ++py)
    for (int px = 0; px < size; ++px) {
      const float da = a.depth.at(px, py, 0), db = b.depth.at(px, py, 0);
      if (std::isnan(da) || std::isnan(db)) continue;
      ++both;
      worst_depth = std::max(worst_depth, double(std::fabs(da - db)));
      for (int c = 0; c < 3; ++c) worst_color = std::max(worst_color, double(std::fabs(a.color.at(px, py, c) - b.color.at(px, py, c))));
    }
  INFO(both << " pixels hit by both; depth " << worst_depth << ", colour " << worst_color);
  CHECK(both > 200);
  CHECK(worst_depth < 1e-3 * v.spacing);
  CHECK(worst_color < 1e-2);

  // The analytic one-pass normal against central differences of the same exact f̃: for a C² kernel
  // they differ by the difference quotient's O(h²) error only.
  RenderOptions analytic = o;
  analytic.gradient = ShadingGradient::automatic;
  RenderResult c = exact.render(default_camera(), analytic);
  CHECK(same_bits(b.depth, c.depth));  // the march and the refinement do not change
  double mean = 0.0;
  for (int py = 0; py < size; ++py)
    for (int px = 0; px < size; ++px)
      if (!std::isnan(b.depth.at(px, py, 0))) mean += std::fabs(b.color.at(px, py, 0) - c.color.at(px, py, 0));
  CHECK(mean / both < 0.03);
}

TEST_CASE("exact ray casting: skipping, bands and several devices leave the image unchanged", "[render][exact]") {
  const int size = 32;
  Filter filter = Filter::parse("box-cubic");
  Volume v = signal_volume("ml", "box-cubic", 12);
  Renderer renderer(context(), filter, v, KernelMethod::exact);
  for (RenderMode mode : {RenderMode::isosurface, RenderMode::dvr}) {
    RenderOptions o = analytic_options("ml", size);
    o.mode = mode;
    o.transfer = TransferFunction::parse("0.3 1 0.8 0.5 0\n0.8 1 1 1 0.4\n", "test");
    o.surface_outputs = mode == RenderMode::isosurface;
    RenderResult a = renderer.render(default_camera(), o);
    RenderOptions no_skip = o;
    no_skip.empty_space_skipping = false;
    RenderResult b = renderer.render(default_camera(), no_skip);
    CHECK(same_bits(a.color, b.color));
    CHECK(same_bits(a.depth, b.depth));
    CHECK(same_bits(a.gradients, b.gradients));

    TiledRenderer tiled({"", ""}, filter, {}, KernelMethod::exact);
    CHECK(tiled.method() == KernelMethod::exact);
    CHECK_THROWS_MATCHES(tiled.table(0), InvalidArgument, testing::Says(Catch::Contains("no kernel table")));
    load_signal(tiled, Signal::parse("ml"), 12);
    RenderResult t = tiled.render(default_camera(), o);
    CHECK(same_bits(a.color, t.color));
    CHECK(same_bits(a.depth, t.depth));
  }
}

TEST_CASE("exact ray casting refuses what it cannot do", "[render][exact][errors]") {
  Volume bcc = signal_volume("ml", "bcc4", 8);
  CHECK_THROWS_MATCHES(Renderer(context(), Filter::parse("bcc4"), bcc, KernelMethod::exact), InvalidArgument,
                       testing::Says(Catch::Contains("bcc4 has no exact method")));
  CHECK_THROWS_MATCHES(TiledRenderer({""}, Filter::parse("bcc4"), {}, KernelMethod::exact), InvalidArgument,
                       testing::Says(Catch::Contains("bcc4 has no exact method")));
  // bcc0 renders by the exact method, shaded by central differences of its exact values; an
  // analytic gradient of an indicator is refused by either method.
  Renderer indicator(context(), Filter::parse("bcc0"), signal_volume("ml", "bcc0", 8), KernelMethod::exact);
  RenderOptions o = analytic_options("ml", 16);
  RenderResult frame = indicator.render(default_camera(), o);
  CHECK(std::count_if(frame.depth.pixels.begin(), frame.depth.pixels.end(), [](float d) { return !std::isnan(d); }) > 20);
  o.gradient = ShadingGradient::analytic;
  CHECK_THROWS_MATCHES(indicator.render(default_camera(), o), InvalidArgument, testing::Says(Catch::Contains("piecewise constant")));
  CHECK(parse_shading_gradient("central") == ShadingGradient::central);
  CHECK(to_string(ShadingGradient::analytic) == "analytic");
  // automatic shades analytically only where the gradient is continuous.
  CHECK(analytic_shading(Filter::parse("box-cubic"), ShadingGradient::automatic));
  CHECK(analytic_shading(Filter::parse("cc3"), ShadingGradient::automatic));
  CHECK_FALSE(analytic_shading(Filter::parse("bcc1"), ShadingGradient::automatic));
  CHECK_FALSE(analytic_shading(Filter::parse("cc1"), ShadingGradient::automatic));
  CHECK(analytic_shading(Filter::parse("bcc1"), ShadingGradient::analytic));
  CHECK_FALSE(analytic_shading(Filter::parse("bcc0"), ShadingGradient::analytic));
  CHECK_THROWS_MATCHES(parse_shading_gradient("sobel"), InvalidArgument,
                       testing::Says(Catch::Contains("expected automatic, central, analytic or precomputed")));
}

TEST_CASE("resolve_render_method: DVR by the exact method where its one pass measured faster",
          "[render][exact]") {
  const auto dvr = RenderMode::dvr, iso = RenderMode::isosurface;
  for (const char* name : {"bcc1", "box-linear", "box-cubic", "bcc3", "cc1", "cc2", "cc3"}) {
    const Filter f = Filter::parse(name);
    CAPTURE(name);
    // automatic: the exact method where its one-pass DVR measured faster than the table's
    // gradient volume (cc2, cc3, box-cubic, bcc3 by its point-fold form); otherwise, the C⁰
    // filters (the gradient volume by either method) among them, the choice by values.
    const std::string n = name;
    const bool measured_faster = n == "cc2" || n == "cc3" || n == "box-cubic" || n == "bcc3";
    CHECK(resolve_render_method(f, KernelMethod::automatic, dvr) ==
          (measured_faster ? KernelMethod::exact : resolve_kernel_method(f, KernelMethod::automatic)));
    CHECK(resolve_render_method(f, KernelMethod::automatic, dvr, ShadingGradient::analytic) == KernelMethod::exact);
    // Central differences make seven value reconstructions either way: the choice by values.
    CHECK(resolve_render_method(f, KernelMethod::automatic, dvr, ShadingGradient::central) ==
          resolve_kernel_method(f, KernelMethod::automatic));
    // Isosurfaces by the measured frames where there are some: bcc3's table, though its values
    // are faster by the exact method; by values elsewhere (the same choice for these filters).
    CHECK(resolve_render_method(f, KernelMethod::automatic, iso) ==
          (n == "bcc3" ? KernelMethod::table : resolve_kernel_method(f, KernelMethod::automatic)));
    CHECK(resolve_render_method(f, KernelMethod::table, dvr) == KernelMethod::table);
  }
  // bcc2's DVR frame measured faster by its table, its values by the exact method.
  CHECK(resolve_kernel_method(Filter::parse("bcc2"), KernelMethod::automatic) == KernelMethod::exact);
  CHECK(resolve_render_method(Filter::parse("bcc2"), KernelMethod::automatic, dvr) == KernelMethod::table);
  // bcc0 and cc0 have no gradient pass to gain.
  for (const char* name : {"bcc0", "cc0"}) {
    const Filter f = Filter::parse(name);
    CAPTURE(name);
    CHECK(resolve_render_method(f, KernelMethod::automatic, dvr) == resolve_kernel_method(f, KernelMethod::automatic));
  }
  CHECK(resolve_kernel_method(Filter::parse("bcc3"), KernelMethod::automatic) == KernelMethod::exact);
  CHECK(resolve_render_method(testing::context(), Filter::parse("bcc3"), KernelMethod::automatic, iso) ==
        KernelMethod::table);  // PoCL's CPU device: the reference figures
  CHECK(resolve_render_method(Filter::parse("bcc3"), KernelMethod::exact, iso) == KernelMethod::exact);
  CHECK(resolve_render_method(Filter::parse("bcc3"), KernelMethod::table, dvr) == KernelMethod::table);
  CHECK(resolve_render_method(Filter::parse("bcc3"), KernelMethod::exact, dvr) == KernelMethod::exact);
  CHECK_THROWS_AS(resolve_render_method(Filter::parse("bcc4"), KernelMethod::exact, dvr), InvalidArgument);
}
