// The precomputed gradient volume of the ray caster (RenderOptions::gradient precomputed,
// lib/src/render/gradient_volume.hpp): the gradients it shades with against the filter's own
// reconstruction of the lattice gradients computed independently (by the Reconstructor), the
// linear signal's gradient reproduced, its angular error against the exact ∇f̃ bounded, and the
// image unchanged by empty-space skipping.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

Volume signal_volume(const std::string& signal, const std::string& filter, int n) {
  return sample_signal(context(), Signal::parse(signal), signal_grid(Filter::parse(filter), n));
}

RenderOptions iso_options(const std::string& signal, int size) {
  RenderOptions o;
  o.width = o.height = size;
  o.bounds = Box{};
  o.iso_value = Signal::parse(signal).iso_value();
  o.surface_outputs = true;
  return o;
}

struct Hits {
  std::vector<Point> at, gradients;  // world positions and the rendered ∇ there (world units)
};

Hits hits_of(const RenderResult& frame) {
  Hits h;
  for (int py = 0; py < frame.depth.height; ++py)
    for (int px = 0; px < frame.depth.width; ++px)
      if (!std::isnan(frame.depth.at(px, py, 0))) {
        h.at.push_back({frame.hits.at(px, py, 0), frame.hits.at(px, py, 1), frame.hits.at(px, py, 2)});
        h.gradients.push_back({frame.gradients.at(px, py, 0), frame.gradients.at(px, py, 1), frame.gradients.at(px, py, 2)});
      }
  return h;
}

double length(const Point& p) { return std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]); }

double angle_deg(const Point& a, const Point& b) {
  const double d = (double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2]) / (length(a) * length(b));
  return std::acos(std::clamp(d, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

// The world positions of every sample of v, in its layout.
std::vector<Point> sample_positions(const Volume& v) {
  std::vector<Point> p(v.size());
  for (int s = 0; s < v.sublattices(); ++s)
    for (int k = 0; k < v.dims[2]; ++k)
      for (int j = 0; j < v.dims[1]; ++j)
        for (int i = 0; i < v.dims[0]; ++i) {
          const auto x = v.position(s, i, j, k);
          p[v.index(s, i, j, k)] = {float(x[0]), float(x[1]), float(x[2])};
        }
  return p;
}

// The gradient the ray caster shades with by default, at the points, computed here through the
// Reconstructor: the exact method's analytic ∇f̃ for a filter of order ≥ 2, otherwise central
// differences of f̃ with offset h/2.
std::vector<Point> shading_gradients(const Filter& filter, const Volume& v, KernelMethod method,
                                     const std::vector<Point>& points) {
  Reconstructor r(context(), filter, v, method);
  if (method == KernelMethod::exact && filter.order() >= 2) return r.gradients(points);
  const float d = float(0.5 * v.spacing);
  std::vector<Point> g(points.size());
  for (int a = 0; a < 3; ++a) {
    std::vector<Point> plus = points, minus = points;
    for (std::size_t i = 0; i < points.size(); ++i) {
      plus[i][a] += d;
      minus[i][a] -= d;
    }
    const std::vector<float> fp = r.values(plus), fm = r.values(minus);
    for (std::size_t i = 0; i < points.size(); ++i) g[i][a] = (fp[i] - fm[i]) / float(v.spacing);
  }
  return g;
}

// The quasi-interpolation prefilter (quasi_taps) applied to one channel of v's layout, sample
// indices clamped to the edge: a plain loop, independent of the device's composed stencil.
std::vector<float> quasi_filtered(const Filter& filter, const Volume& v, const std::vector<float>& channel) {
  const std::vector<LatticeTap> taps = quasi_taps(filter);
  std::vector<float> out(channel.size());
  for (int s = 0; s < v.sublattices(); ++s)
    for (int k = 0; k < v.dims[2]; ++k)
      for (int j = 0; j < v.dims[1]; ++j)
        for (int i = 0; i < v.dims[0]; ++i) {
          double sum = 0.0;
          for (const LatticeTap& t : taps) {
            // p + o in doubled coordinates; its sub-lattice and index.
            const int x2 = 2 * i + s + int(std::lround(2 * t.offset[0])), y2 = 2 * j + s + int(std::lround(2 * t.offset[1])),
                      z2 = 2 * k + s + int(std::lround(2 * t.offset[2]));
            const int q = v.sublattices() == 2 ? (x2 & 1) : 0;
            auto at = [&](int twice, int n) { return std::clamp((twice - q) / 2, 0, n - 1); };
            sum += t.weight * channel[v.index(q, at(x2, v.dims[0]), at(y2, v.dims[1]), at(z2, v.dims[2]))];
          }
          out[v.index(s, i, j, k)] = float(sum);
        }
  return out;
}

}  // namespace

TEST_CASE("precomputed gradients: the filter's reconstruction of the shading gradients at the samples",
          "[render][gradient-volume]") {
  struct Case {
    const char* filter;
    KernelMethod method;
  };
  // The table method (its channels share the value's weights), the exact method with analytic
  // (cc3) and with central-difference (box-linear, bcc1) lattice gradients; box-linear's and
  // bcc1's channels come with the value from their point-fold polynomial in float4 (one case and
  // five).
  for (const Case c : {Case{"bcc1", KernelMethod::table}, Case{"cc3", KernelMethod::exact},
                       Case{"box-linear", KernelMethod::exact}, Case{"bcc1", KernelMethod::exact},
                       Case{"bcc3", KernelMethod::table}}) {
    INFO(c.filter);
    const Filter filter = Filter::parse(c.filter);
    const Volume v = signal_volume("ml", c.filter, 12);
    Renderer renderer(context(), filter, v, c.method);
    RenderOptions o = iso_options("ml", 48);
    o.bounds = Box{{-0.6, -0.6, -0.6}, {0.6, 0.6, 0.6}};  // the prefilter's taps stay off the clamped edge
    o.gradient = ShadingGradient::precomputed;
    const RenderResult frame = renderer.render(default_camera(), o);
    CHECK(frame.gradient_volume_seconds > 0.0);
    const Hits hits = hits_of(frame);
    REQUIRE(hits.at.size() > 100);

    // G(x) = Σ_p (Q * g)(p) φ(x − p): the lattice gradients as three volumes, quasi-interpolated,
    // reconstructed at the hits.
    const std::vector<Point> g = shading_gradients(filter, v, c.method, sample_positions(v));
    std::array<std::vector<float>, 3> expected;
    for (int a = 0; a < 3; ++a) {
      Volume channel = v;
      for (std::size_t i = 0; i < g.size(); ++i) channel.samples[i] = g[i][a];
      channel.samples = quasi_filtered(filter, v, channel.samples);
      expected[a] = Reconstructor(context(), filter, channel, c.method).values(hits.at);
    }
    double worst = 0.0;
    for (std::size_t i = 0; i < hits.at.size(); ++i) {
      const Point e{expected[0][i], expected[1][i], expected[2][i]};
      const Point d{hits.gradients[i][0] - e[0], hits.gradients[i][1] - e[1], hits.gradients[i][2] - e[2]};
      worst = std::max(worst, length(d) / std::max(length(e), 1e-3));
    }
    INFO("largest relative difference " << worst);
    CHECK(worst < 2e-4);

    // A second frame reuses the volume.
    CHECK(renderer.render(default_camera(), o).gradient_volume_seconds == 0.0);
  }
}

TEST_CASE("precomputed gradients: the linear signal's gradient is reproduced", "[render][gradient-volume]") {
  // f = x + 2y + 3z (study's `linear` signal direction): every filter reproduces linear
  // functions, its central differences are exact, and G sums constant lattice gradients with a
  // partition of unity, so G = ∇f wherever the support stays inside the volume.
  for (const char* name : {"bcc1", "box-cubic", "cc3"}) {
    INFO(name);
    const Filter filter = Filter::parse(name);
    const Volume v = signal_volume("linear", name, 16);
    Renderer renderer(context(), filter, v);
    RenderOptions o = iso_options("linear", 64);
    o.bounds = Box{{-0.4, -0.4, -0.4}, {0.4, 0.4, 0.4}};  // away from the clamped edge
    o.gradient = ShadingGradient::precomputed;
    const RenderResult frame = renderer.render(default_camera(), o);
    const Hits hits = hits_of(frame);
    REQUIRE(hits.at.size() > 50);
    Reconstructor exact(context(), filter, v, KernelMethod::exact);
    const std::vector<Point> truth = exact.gradients(std::vector<Point>{hits.at.front()});
    double worst = 0.0;
    for (const Point& gr : hits.gradients) worst = std::max(worst, angle_deg(gr, truth[0]));
    CHECK(worst < 1e-2);
  }
}

TEST_CASE("precomputed gradients: angular error against the exact gradient of f̃", "[render][gradient-volume]") {
  // Marschner–Lobb at 64³×2 (CC 81³), its isosurface from the figures' camera: the angle between
  // G and the exact ∇f̃ at the hits, printed beside that of central differences of f̃ (the default
  // shading of the C⁰ filters). Bounds about 1.5× the measured figures (docs/rendering.md): the
  // quasi-interpolated G of the cubic filters is closer to ∇f̃ than central differences are;
  // bcc1's exact ∇f̃ jumps across its kinks, which a continuous G cannot follow.
  struct Case {
    const char* filter;
    double mean, p99;  // bounds, degrees
  };
  for (const Case c : {Case{"bcc1", 12.0, 75.0}, Case{"box-cubic", 1.2, 6.5}, Case{"bcc2", 2.0, 11.0},
                       Case{"cc3", 4.5, 20.0}}) {
    INFO(c.filter);
    const Filter filter = Filter::parse(c.filter);
    const Volume v = signal_volume("ml", c.filter, 64);
    Renderer renderer(context(), filter, v, KernelMethod::exact);
    Reconstructor exact(context(), filter, v, KernelMethod::exact);
    RenderOptions o = iso_options("ml", 64);
    auto angles_to_exact = [&](ShadingGradient gradient) {
      o.gradient = gradient;
      const Hits hits = hits_of(renderer.render(default_camera(), o));
      const std::vector<Point> truth = exact.gradients(hits.at);
      std::vector<double> angles;
      for (std::size_t i = 0; i < hits.at.size(); ++i) angles.push_back(angle_deg(hits.gradients[i], truth[i]));
      std::sort(angles.begin(), angles.end());
      return angles;
    };
    auto mean = [](const std::vector<double>& a) {
      double m = 0.0;
      for (double x : a) m += x / a.size();
      return m;
    };
    const std::vector<double> g = angles_to_exact(ShadingGradient::precomputed);
    const std::vector<double> central = angles_to_exact(ShadingGradient::central);
    REQUIRE(g.size() > 1000);
    const double p99 = g[g.size() * 99 / 100];
    std::printf("gradient volume, %s, ML 64: angle to the exact gradient of f~: mean %.2f deg, 99th percentile %.2f deg, "
                "largest %.2f deg over %zu hits (central differences: mean %.2f deg, 99th percentile %.2f deg)\n",
                c.filter, mean(g), p99, g.back(), g.size(), mean(central), central[central.size() * 99 / 100]);
    CHECK(mean(g) < c.mean);
    CHECK(p99 < c.p99);
  }
}

TEST_CASE("precomputed gradients: DVR unchanged by empty-space skipping, and reproducible with jitter",
          "[render][gradient-volume]") {
  for (const char* name : {"bcc1", "cc3"}) {
    INFO(name);
    const Filter filter = Filter::parse(name);
    const Volume v = signal_volume("ml", name, 12);
    Renderer renderer(context(), filter, v);
    RenderOptions o;
    o.width = o.height = 32;
    o.mode = RenderMode::dvr;
    o.bounds = Box{};
    o.transfer = TransferFunction::ramp(0.4, 1.0);
    o.gradient = ShadingGradient::precomputed;
    o.jitter_seed = 7;
    const RenderResult skipped = renderer.render(default_camera(), o);
    o.empty_space_skipping = false;
    const RenderResult full = renderer.render(default_camera(), o);
    REQUIRE(skipped.color.pixels.size() == full.color.pixels.size());
    CHECK(skipped.color.pixels == full.color.pixels);
    // Shaded: a frame by central differences differs somewhere.
    o.gradient = ShadingGradient::central;
    CHECK(renderer.render(default_camera(), o).color.pixels != full.color.pixels);
  }
  CHECK(parse_shading_gradient("precomputed") == ShadingGradient::precomputed);
  CHECK(to_string(ShadingGradient::precomputed) == "precomputed");
  CHECK_THROWS_AS(parse_shading_gradient("precomputd"), InvalidArgument);
}

TEST_CASE("precomputed gradients: made once by prepare(), and apart from the frame when tiled",
          "[render][gradient-volume]") {
  const Filter bcc1 = Filter::parse("bcc1");
  const Volume v = signal_volume("ml", "bcc1", 12);
  RenderOptions o = iso_options("ml", 32);
  o.mode = RenderMode::dvr;
  o.surface_outputs = false;
  o.transfer = TransferFunction::for_range(0.0, 1.0);
  const KernelTable table = tabulate(context(), bcc1, {64, TableMethod::automatic});
  // A single Renderer: prepare() makes the volume (DVR by the table, gradient automatic), once.
  Renderer renderer(context(), table, v);
  CHECK(renderer.prepare(o) > 0.0);
  CHECK(renderer.prepare(o) == 0.0);
  const RenderResult single = renderer.render(default_camera(), o);
  CHECK(single.gradient_volume_seconds == 0.0);
  RenderOptions central = o;
  central.gradient = ShadingGradient::central;
  CHECK(Renderer(context(), table, v).prepare(central) == 0.0);  // nothing to make
  // Tiled over the device opened twice: each device's volume made before the frame's clock, the
  // first frame reporting it, the image the single Renderer's.
  TiledRenderer tiled({"", ""}, bcc1, {64, TableMethod::automatic});
  tiled.load_volume(v);
  const RenderResult first = tiled.render(default_camera(), o);
  CHECK(first.gradient_volume_seconds > 0.0);
  CHECK(first.color.pixels == single.color.pixels);
  CHECK(tiled.render(default_camera(), o).gradient_volume_seconds == 0.0);
  CHECK_THROWS_AS(renderer.prepare(RenderOptions{0}), InvalidArgument);  // validated like a frame
}

TEST_CASE("precomputed gradients: DVR's automatic shading wherever no one-pass analytic gradient is",
          "[render][gradient-volume]") {
  struct Case {
    const char* filter;
    KernelMethod method;
    bool volume;  // whether automatic DVR shades from the gradient volume
  };
  // The C⁰ filters by the exact method (cc1's channels share the value's weights, bcc1's and
  // box-linear's are three more reconstructions of the composited samples), a table, and cc3,
  // whose exact method has the analytic gradient from the value's pass.
  for (const Case c : {Case{"cc1", KernelMethod::exact, true}, Case{"bcc1", KernelMethod::exact, true},
                       Case{"box-linear", KernelMethod::exact, true}, Case{"bcc1", KernelMethod::table, true},
                       Case{"cc3", KernelMethod::exact, false}}) {
    INFO(c.filter << " by " << to_string(c.method));
    const Volume v = signal_volume("ml", c.filter, 12);
    RenderOptions o;
    o.width = o.height = 32;
    o.mode = RenderMode::dvr;
    o.bounds = Box{};
    o.transfer = TransferFunction::ramp(0.4, 1.0);
    Renderer renderer(context(), Filter::parse(c.filter), v, c.method);
    CHECK((renderer.prepare(o) > 0.0) == c.volume);
    const RenderResult automatic = renderer.render(default_camera(), o);
    RenderOptions precomputed = o;
    precomputed.gradient = ShadingGradient::precomputed;
    CHECK((renderer.render(default_camera(), precomputed).color.pixels == automatic.color.pixels) == c.volume);
    // Isosurfaces shade one hit a ray: automatic makes no volume for them.
    RenderOptions iso = o;
    iso.mode = RenderMode::isosurface;
    iso.iso_value = 0.5;
    CHECK(Renderer(context(), Filter::parse(c.filter), v, c.method).prepare(iso) == 0.0);
  }
}
