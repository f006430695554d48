// The ray caster's images against references composed on the host from the same samples by the
// formulas the kernels replaced: the step's opacity correction 1 − (1 − α)^step at every sample
// (the kernel takes it from the transfer-function table the host corrected once per frame) and
// the specular term by std::pow (the kernel raises an integer shininess by repeated squaring).
// The samples' values come from Reconstructor, which shares the reconstruction with the ray
// caster but none of its marching, skipping, transfer or shading code. The tolerance is the one
// a change of the ray caster may spend on the default images: 1/255 mean, 4/255 at most, per
// channel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

constexpr int kSize = 64;
constexpr double kMeanTolerance = 1.0 / 255.0, kMaxTolerance = 4.0 / 255.0;

const KernelTable& table_of(const std::string& name) {
  static std::map<std::string, KernelTable> tables;
  auto it = tables.find(name);
  if (it == tables.end())
    it = tables.emplace(name, tabulate(context(), Filter::parse(name), {128, TableMethod::automatic})).first;
  return it->second;
}

// An oblique orthographic view, so that rays cross the empty-space blocks at every angle.
Camera oblique_view() {
  Camera c;
  c.projection = Projection::orthographic;
  c.position = {2.2, 1.4, 2.9};
  c.look_at = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.view_height = 2.6;
  return c;
}

RenderOptions signal_options(RenderMode mode, const std::string& signal = "ml") {
  RenderOptions o;
  o.width = o.height = kSize;
  o.mode = mode;
  o.bounds = Box{};
  o.iso_value = Signal::parse(signal).iso_value();
  // Transparent below 0.25, so that DVR skips blocks; a ramp in colour and opacity above.
  o.transfer = TransferFunction::parse("0.25 0.2 0.3 1 0\n0.5 1 0.6 0.2 0.12\n0.8 1 1 1 0.6\n", "test");
  o.gradient = ShadingGradient::central;  // the reference's gradient: central differences of f̃
  return o;
}

using F3 = std::array<float, 3>;
using D3 = std::array<double, 3>;

// Blinn–Phong with a headlight, two-sided, as before: the specular term by std::pow.
D3 reference_shade(const D3& base, D3 normal, const F3& d, const Shading& s) {
  double nd = normal[0] * d[0] + normal[1] * d[1] + normal[2] * d[2];
  if (nd > 0.0) {
    for (double& c : normal) c = -c;
    nd = -nd;
  }
  const double lambert = std::max(-nd, 0.0);
  const double specular = s.specular * std::pow(lambert, static_cast<double>(s.shininess));
  D3 r;
  for (int c = 0; c < 3; ++c) r[c] = base[c] * (s.ambient + s.diffuse * lambert) + specular;
  return r;
}

D3 normalised(const Point& g, bool* nonzero) {
  const double l = std::sqrt(double(g[0]) * g[0] + double(g[1]) * g[1] + double(g[2]) * g[2]);
  *nonzero = l > 0.0;
  return l > 0.0 ? D3{g[0] / l, g[1] / l, g[2] / l} : D3{0.0, 0.0, 0.0};
}

// The ray of pixel (px, py) of an orthographic camera, in float as the kernel has it.
void orthographic_ray(const Camera& camera, const RenderOptions& o, int px, int py, F3* origin, F3* direction) {
  const Camera::Frame frame = camera.frame();
  const double half_h = camera.view_height / 2.0, half_w = half_h * o.width / o.height;
  const float sx = 2.0f * (static_cast<float>(px) + 0.5f) / static_cast<float>(o.width) - 1.0f;
  const float sy = 1.0f - 2.0f * (static_cast<float>(py) + 0.5f) / static_cast<float>(o.height);
  for (int a = 0; a < 3; ++a) {
    (*origin)[a] = static_cast<float>(camera.position[a]) + sx * static_cast<float>(frame.right[a] * half_w) +
                   sy * static_cast<float>(frame.up[a] * half_h);
    (*direction)[a] = static_cast<float>(frame.forward[a]);
  }
}

// The DVR frame composed on the host: every sample t_k = t_enter + k·step·h of each ray (no
// empty-space skipping), the transfer function at the value exactly (not its 1024 entries), the
// opacity corrected for the step by pow at each sample, central differences for the normal.
// With correct_step false, the per-h opacity is composited as it is: an image that is wrong,
// for the check that the comparison notices a wrong opacity.
std::vector<double> reference_dvr(Reconstructor& values, const Volume& v, const Camera& camera, const RenderOptions& o,
                                  bool correct_step = true) {
  const Box box = *o.bounds;
  const float h = static_cast<float>(v.spacing), dt = static_cast<float>(o.step) * h;
  struct RaySamples {
    std::size_t first = 0, count = 0;
    F3 d{};
  };
  std::vector<RaySamples> rays(static_cast<std::size_t>(o.width) * o.height);
  std::vector<Point> points;
  for (int py = 0; py < o.height; ++py)
    for (int px = 0; px < o.width; ++px) {
      F3 origin, d;
      orthographic_ray(camera, o, px, py, &origin, &d);
      float enter = 0.0f, leave = INFINITY;  // the slab method
      for (int a = 0; a < 3; ++a) {
        const float inv = 1.0f / d[a];
        const float ta = (static_cast<float>(box.lo[a]) - origin[a]) * inv,
                    tb = (static_cast<float>(box.hi[a]) - origin[a]) * inv;
        if (std::isnan(ta) || std::isnan(tb)) continue;
        enter = std::max(enter, std::min(ta, tb));
        leave = std::min(leave, std::max(ta, tb));
      }
      RaySamples& r = rays[static_cast<std::size_t>(py) * o.width + px];
      r.d = d;
      r.first = points.size();
      if (!(enter <= leave)) continue;
      const int n = static_cast<int>(std::floor((leave - enter) / dt));
      for (int k = 0; k <= n; ++k) {
        const float t = enter + static_cast<float>(k) * dt;
        points.push_back({origin[0] + t * d[0], origin[1] + t * d[1], origin[2] + t * d[2]});
      }
      r.count = points.size() - r.first;
    }
  const std::vector<float> f = values.values(points);
  const std::vector<Point> gradients = values.central_differences(points, 0.5 * v.spacing);
  std::vector<double> image(3 * rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    D3 sum{0.0, 0.0, 0.0};
    double alpha_sum = 0.0;
    for (std::size_t s = rays[i].first; s < rays[i].first + rays[i].count; ++s) {
      const std::array<double, 4> c = o.transfer.at(f[s]);
      const double per_h = std::clamp(c[3], 0.0, 1.0);
      const double a = correct_step ? 1.0 - std::pow(1.0 - per_h, o.step) : per_h;
      if (a <= 1e-5) continue;
      bool nonzero = false;
      const D3 normal = normalised(gradients[s], &nonzero);
      D3 lit = nonzero ? reference_shade({c[0], c[1], c[2]}, normal, rays[i].d, o.shading)
                       : D3{c[0] * o.shading.ambient, c[1] * o.shading.ambient, c[2] * o.shading.ambient};
      for (int ch = 0; ch < 3; ++ch) sum[ch] += (1.0 - alpha_sum) * a * lit[ch];
      alpha_sum += (1.0 - alpha_sum) * a;
      if (alpha_sum >= o.termination_opacity) break;
    }
    for (int ch = 0; ch < 3; ++ch) image[3 * i + ch] = std::clamp(sum[ch] + (1.0 - alpha_sum) * o.background[ch], 0.0, 1.0);
  }
  return image;
}

// The isosurface frame re-shaded on the host from the renderer's own hits and gradients (its
// surface outputs): the march and the refinement are the kernel's; the shading is std::pow's.
std::vector<double> reference_iso(const RenderResult& frame, const Camera& camera, const RenderOptions& o) {
  std::vector<double> image(3 * static_cast<std::size_t>(o.width) * o.height);
  for (int py = 0; py < o.height; ++py)
    for (int px = 0; px < o.width; ++px) {
      const std::size_t i = static_cast<std::size_t>(py) * o.width + px;
      F3 origin, d;
      orthographic_ray(camera, o, px, py, &origin, &d);
      const Point g{frame.gradients.at(px, py, 0), frame.gradients.at(px, py, 1), frame.gradients.at(px, py, 2)};
      D3 c{o.background[0], o.background[1], o.background[2]};
      if (!std::isnan(g[0])) {
        bool nonzero = false;
        D3 normal = normalised(g, &nonzero);
        if (!nonzero) normal = {-d[0], -d[1], -d[2]};
        c = reference_shade({o.shading.color[0], o.shading.color[1], o.shading.color[2]}, normal, d, o.shading);
      }
      for (int ch = 0; ch < 3; ++ch) image[3 * i + ch] = std::clamp(c[ch], 0.0, 1.0);
    }
  return image;
}

struct Difference {
  double mean = 0.0, max = 0.0;
};

Difference difference(const Image& color, const std::vector<double>& reference) {
  Difference d;
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x)
      for (int ch = 0; ch < 3; ++ch) {
        const double e = std::fabs(color.at(x, y, ch) - reference[3 * (static_cast<std::size_t>(y) * color.width + x) + ch]);
        d.mean += e;
        d.max = std::max(d.max, e);
      }
  d.mean /= 3.0 * color.width * color.height;
  return d;
}

// The fraction of pixels whose opacity (alpha) is above `level`: the frame shows something.
double covered(const Image& color, float level) {
  std::size_t n = 0;
  for (int y = 0; y < color.height; ++y)
    for (int x = 0; x < color.width; ++x) n += color.at(x, y, 3) > level ? 1 : 0;
  return static_cast<double>(n) / (color.width * color.height);
}

// The DVR frame of `renderer` against the host's composite of the same samples: within the
// tolerance, and farther than it from the composite with the per-h opacity uncorrected (the
// comparison sees a wrong opacity).
void check_dvr_against_host(Renderer& renderer, Reconstructor& values, const Volume& v, const Camera& camera,
                            const RenderOptions& o) {
  const RenderResult frame = renderer.render(camera, o);
  REQUIRE(covered(frame.color, 0.3f) > 0.05);
  const Difference d = difference(frame.color, reference_dvr(values, v, camera, o));
  INFO("mean " << d.mean * 255.0 << "/255, largest " << d.max * 255.0 << "/255");
  CHECK(d.mean <= kMeanTolerance);
  CHECK(d.max <= kMaxTolerance);
  CHECK(difference(frame.color, reference_dvr(values, v, camera, o, false)).max > kMaxTolerance);
}

}  // namespace

TEST_CASE("ray-cast DVR against the host's composite with the step's pow at every sample", "[render][raycast]") {
  // Marschner–Lobb, and the Gaussian, whose empty blocks the kernel skips and the host does not.
  for (const char* signal : {"ml", "gauss"})
  for (const char* name : {"cc1", "bcc1", "bcc3"}) {
    INFO(signal << ", " << name);
    const Volume v = sample_signal(context(), Signal::parse(signal), signal_grid(Filter::parse(name), 16));
    Renderer renderer(context(), table_of(name), v);
    Reconstructor values(context(), table_of(name), v);
    const Camera camera = oblique_view();
    for (double step : {0.5, 0.8}) {
      INFO("step " << step);
      RenderOptions o = signal_options(RenderMode::dvr, signal);
      o.step = step;
      check_dvr_against_host(renderer, values, v, camera, o);
    }
  }
}

TEST_CASE("ray-cast DVR of the brain against the host's composite", "[render][raycast][brain]") {
  // Real data, as the figures and the bench render it: the Colin27 brain (Debian's mricron-data)
  // on its CC grid for cc1 and on BCC by the FCC low-pass for bcc1 and bcc3, through the bench's
  // grey ramp (colin27_transfer_function) in an oblique orthographic
  // view that frames the whole head; most of its blocks are empty and skipped.
  const Volume cc = read_volume(kColin27Path);
  const Volume bcc = downsample_to_bcc(context(), cc, 2);
  for (const char* name : {"cc1", "bcc1", "bcc3"}) {
    INFO(name);
    const Volume& v = Filter::parse(name).lattice() == Lattice::cc ? cc : bcc;
    Renderer renderer(context(), table_of(name), v);
    Reconstructor values(context(), table_of(name), v);
    Camera camera = framing_camera(volume_box(v), 30.0, 35.0);
    camera.projection = Projection::orthographic;
    RenderOptions o = signal_options(RenderMode::dvr);
    o.bounds = volume_box(v);
    o.transfer = colin27_transfer_function(v.spacing);
    check_dvr_against_host(renderer, values, v, camera, o);
  }
}

TEST_CASE("ray-cast isosurfaces against the host's shading with std::pow", "[render][raycast]") {
  for (const char* name : {"cc1", "bcc1", "bcc3"}) {
    INFO(name);
    const Volume v = sample_signal(context(), Signal::parse("ml"), signal_grid(Filter::parse(name), 16));
    Renderer renderer(context(), table_of(name), v);
    const Camera camera = oblique_view();
    // The default shininess (an integer: repeated squaring) and one that is not (pow).
    for (float shininess : {40.0f, 12.5f}) {
      INFO("shininess " << shininess);
      RenderOptions o = signal_options(RenderMode::isosurface);
      o.shading.shininess = shininess;
      o.surface_outputs = true;
      const RenderResult frame = renderer.render(camera, o);
      REQUIRE(covered(frame.color, 0.5f) > 0.2);
      const Difference d = difference(frame.color, reference_iso(frame, camera, o));
      INFO("mean " << d.mean * 255.0 << "/255, largest " << d.max * 255.0 << "/255");
      CHECK(d.mean <= kMeanTolerance);
      CHECK(d.max <= kMaxTolerance);
    }
  }
}

// Marschner–Lobb reaches into the transfer function's and the isovalue's range in every block
// at this resolution; the Gaussian leaves blocks wholly transparent, inside and outside.
const char* skipping_signal(RenderMode) { return "gauss"; }

TEST_CASE("ray casting skips blocks once per block: the same bits as without skipping", "[render][raycast]") {
  for (const char* name : {"cc1", "bcc1", "bcc3"}) {
    INFO(name);
    for (RenderMode mode : {RenderMode::dvr, RenderMode::isosurface}) {
      const char* signal = skipping_signal(mode);
      const Volume v = sample_signal(context(), Signal::parse(signal), signal_grid(Filter::parse(name), 16));
      Renderer renderer(context(), table_of(name), v);
      RenderOptions o = signal_options(mode, signal);
      o.jitter_seed = 7;  // samples at every offset within the blocks
      RenderOptions unskipped = o;
      unskipped.empty_space_skipping = false;
      const RenderResult a = renderer.render(oblique_view(), o), b = renderer.render(oblique_view(), unskipped);
      bool same = a.color.pixels.size() == b.color.pixels.size();
      for (std::size_t i = 0; same && i < a.color.pixels.size(); ++i) same = a.color.pixels[i] == b.color.pixels[i];
      CHECK(same);
    }
  }
}

TEST_CASE("profile counts: every marched sample skipped or reconstructed, the same image", "[render][raycast]") {
  for (RenderMode mode : {RenderMode::dvr, RenderMode::isosurface}) {
    const char* signal = skipping_signal(mode);
    const Volume v = sample_signal(context(), Signal::parse(signal), signal_grid(Filter::parse("bcc1"), 16));
    Renderer renderer(context(), table_of("bcc1"), v);
    RenderOptions o = signal_options(mode, signal);
    const RenderResult plain = renderer.render(oblique_view(), o);
    CHECK(plain.counts.rays == 0);
    CHECK(plain.counts.samples_marched == 0);
    o.count_samples = true;
    const RenderResult counted = renderer.render(oblique_view(), o);
    CHECK(counted.color.pixels == plain.color.pixels);
    const RenderCounts& c = counted.counts;
    INFO((mode == RenderMode::dvr ? "dvr" : "iso") << ": rays " << c.rays << ", marched " << c.samples_marched
                                                    << ", skipped " << c.samples_skipped << ", reconstructed "
                                                    << c.samples_reconstructed << ", composited " << c.samples_composited);
    CHECK(c.rays > 0);
    CHECK(c.rays <= static_cast<std::uint64_t>(kSize) * kSize);
    CHECK(c.samples_skipped > 0);
    CHECK(c.samples_composited > 0);
    if (mode == RenderMode::dvr) {
      CHECK(c.samples_marched == c.samples_skipped + c.samples_reconstructed);
      CHECK(c.samples_composited <= c.samples_reconstructed);
    } else {
      // The refinement reconstructs besides the march; one shaded hit per ray at most.
      CHECK(c.samples_marched <= c.samples_skipped + c.samples_reconstructed);
      CHECK(c.samples_composited <= c.rays);
    }
    // Without skipping nothing is skipped, and the march reaches the same samples.
    o.empty_space_skipping = false;
    const RenderCounts all = renderer.render(oblique_view(), o).counts;
    CHECK(all.samples_skipped == 0);
    CHECK(all.samples_marched == c.samples_marched);
    CHECK(all.samples_composited == c.samples_composited);
  }
}

TEST_CASE("profile counts of a frame in bands and over two devices: the one frame's", "[render][raycast]") {
  const Volume v = sample_signal(context(), Signal::parse("gauss"), signal_grid(Filter::parse("bcc1"), 16));
  Renderer renderer(context(), table_of("bcc1"), v);
  // Two contexts on the same device, by the same table as `renderer`.
  TiledRenderer tiled({"", ""}, Filter::parse("bcc1"), {128, TableMethod::automatic}, KernelMethod::table);
  tiled.load_volume(v);
  auto same = [](const RenderCounts& a, const RenderCounts& b) {
    return a.rays == b.rays && a.samples_marched == b.samples_marched && a.samples_skipped == b.samples_skipped &&
           a.samples_reconstructed == b.samples_reconstructed && a.samples_composited == b.samples_composited;
  };
  for (RenderMode mode : {RenderMode::dvr, RenderMode::isosurface}) {
    RenderOptions o = signal_options(mode, "gauss");
    o.count_samples = true;
    const RenderCounts whole = renderer.render(oblique_view(), o).counts;
    REQUIRE(whole.rays > 0);
    RenderOptions banded = o;
    banded.progress = [](double) {};
    CHECK(same(renderer.render(oblique_view(), banded).counts, whole));
    CHECK(same(tiled.render(oblique_view(), o).counts, whole));
  }
}
