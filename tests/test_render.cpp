#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>

#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;

namespace {

// Tables are cached per filter: tabulating bcc3 twice would dominate the tests' time.
const KernelTable& table_of(const std::string& name, int resolution = 128) {
  static std::map<std::string, KernelTable> tables;
  std::string key = name + "@" + std::to_string(resolution);
  auto it = tables.find(key);
  if (it == tables.end())
    it = tables.emplace(key, tabulate(context(), Filter::parse(name), {resolution, TableMethod::automatic})).first;
  return it->second;
}

Volume signal_volume(const std::string& signal, const std::string& filter, int n) {
  return sample_signal(context(), Signal::parse(signal), signal_grid(Filter::parse(filter), n));
}

// Looks along −z from z = 3 over the square [−v/2, v/2]² of the xy plane.
Camera top_view(Projection projection, double view_height = 1.6) {
  Camera c;
  c.projection = projection;
  c.position = {0.0, 0.0, 3.0};
  c.look_at = {0.0, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.view_height = view_height;
  c.fov_deg = 30.0;
  return c;
}

RenderOptions analytic_options(const std::string& signal, int size) {
  RenderOptions o;
  o.width = o.height = size;
  o.bounds = Box{};
  o.iso_value = Signal::parse(signal).iso_value();
  return o;
}

// The angular error of a frame rendered with surface outputs against the signal's gradient.
Image angles_of(const RenderResult& frame, const std::string& signal) {
  return angular_error_image(context(), frame, Signal::parse(signal));
}

// The world position of pixel (px, py) on the image plane of top_view(orthographic).
std::array<double, 2> plane_position(int px, int py, int size, double view_height) {
  double sx = 2.0 * (px + 0.5) / size - 1.0, sy = 1.0 - 2.0 * (py + 0.5) / size;
  return {sx * view_height / 2.0, sy * view_height / 2.0};
}

bool same_bits(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) return false;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    float x = a.pixels[i], y = b.pixels[i];
    if (std::isnan(x) != std::isnan(y) || (!std::isnan(x) && x != y)) return false;
  }
  return true;
}

std::string temp_dir() {
  static std::string dir = [] {
    char pattern[] = "/tmp/bccspline-render-XXXXXX";
    const char* d = mkdtemp(pattern);
    REQUIRE(d != nullptr);
    return std::string(d);
  }();
  return dir;
}

}  // namespace

TEST_CASE("orthographic rays hit the sphere |x| = 0.5 at its exact depth", "[render]") {
  // bcc1 at 32³×2 (h = 1/16) reconstructs |x| near r = ½ to O(h²); the depth error grows at
  // grazing incidence, so the check is confined to r < 0.45 where the slope is below 2.3.
  const int size = 48;
  const double view = 1.6;
  Volume v = signal_volume("sphere", "bcc1", 32);
  Renderer r(context(), table_of("bcc1", 256), v);
  RenderResult res = r.render(top_view(Projection::orthographic, view), analytic_options("sphere", size));
  double worst = 0.0;
  int checked = 0;
  for (int py = 0; py < size; ++py)
    for (int px = 0; px < size; ++px) {
      auto [x, y] = plane_position(px, py, size, view);
      double rr = x * x + y * y;
      float depth = res.depth.at(px, py, 0);
      if (rr < 0.45 * 0.45) {
        REQUIRE(std::isfinite(depth));
        worst = std::max(worst, std::fabs(depth - (3.0 - std::sqrt(0.25 - rr))));
        ++checked;
      } else if (rr > 0.53 * 0.53) {
        INFO("pixel " << px << "," << py << " beyond the sphere");
        REQUIRE(std::isnan(depth));
        REQUIRE(res.color.at(px, py, 3) == 0.0f);
      }
    }
  CHECK(checked > 500);
  INFO("largest depth error " << worst);
  CHECK(worst < 0.6 / (16 * 16));  // 0.54 h² measured
  // Converging at second order (4.2× at h/2, measured; a 128 table would stall at 2e-3).
  Volume fine = signal_volume("sphere", "bcc1", 64);
  Renderer r2(context(), table_of("bcc1", 256), fine);
  RenderResult res2 = r2.render(top_view(Projection::orthographic, view), analytic_options("sphere", size));
  double worst2 = 0.0;
  for (int py = 0; py < size; ++py)
    for (int px = 0; px < size; ++px) {
      auto [x, y] = plane_position(px, py, size, view);
      double rr = x * x + y * y;
      if (rr < 0.45 * 0.45) worst2 = std::max(worst2, std::fabs(res2.depth.at(px, py, 0) - (3.0 - std::sqrt(0.25 - rr))));
    }
  INFO("at 64³×2: " << worst2);
  CHECK(worst2 < worst / 3.0);
}

TEST_CASE("surface outputs: the hit positions and the gradients there", "[render]") {
  // Orthographic along −z: the hit of pixel (px, py) is its plane position at the ray distance
  // depth below z = 3, on the sphere |x| = ½, and ∇f̃ of |x| points along the position.
  const int size = 32;
  const double view = 1.6;
  Volume v = signal_volume("sphere", "bcc1", 32);
  Renderer r(context(), table_of("bcc1", 256), v);
  RenderOptions o = analytic_options("sphere", size);
  o.surface_outputs = true;
  RenderResult res = r.render(top_view(Projection::orthographic, view), o);
  REQUIRE(res.hits.width == size);
  REQUIRE(res.hits.height == size);
  REQUIRE(res.hits.channels == 3);
  REQUIRE(res.gradients.channels == 3);
  int hit = 0;
  double worst_position = 0.0, worst_radius = 0.0, worst_direction = 0.0;
  for (int py = 0; py < size; ++py)
    for (int px = 0; px < size; ++px) {
      float depth = res.depth.at(px, py, 0);
      if (std::isnan(depth)) {
        for (int c = 0; c < 3; ++c) {
          CHECK(std::isnan(res.hits.at(px, py, c)));
          CHECK(std::isnan(res.gradients.at(px, py, c)));
        }
        continue;
      }
      ++hit;
      auto [x, y] = plane_position(px, py, size, view);
      std::array<double, 3> p{res.hits.at(px, py, 0), res.hits.at(px, py, 1), res.hits.at(px, py, 2)};
      std::array<double, 3> g{res.gradients.at(px, py, 0), res.gradients.at(px, py, 1), res.gradients.at(px, py, 2)};
      worst_position = std::max({worst_position, std::fabs(p[0] - x), std::fabs(p[1] - y), std::fabs(p[2] - (3.0 - depth))});
      double radius = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      worst_radius = std::max(worst_radius, std::fabs(radius - 0.5));
      if (x * x + y * y < 0.45 * 0.45) {
        double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        double cosine = (g[0] * p[0] + g[1] * p[1] + g[2] * p[2]) / (gn * radius);
        worst_direction = std::max(worst_direction, 1.0 - cosine);
        CHECK(gn == Approx(1.0).margin(0.05));  // |∇|x|| = 1, in world units
      }
    }
  CHECK(hit > 280);  // π·0.25 of the 1.6² view: 314 of the 1024 pixels
  INFO("position " << worst_position << ", radius " << worst_radius << ", 1 − cos " << worst_direction);
  CHECK(worst_position < 1e-5);
  CHECK(worst_radius < 0.01);
  CHECK(worst_direction < 1e-3);

  // Off by default; NaN everywhere in DVR mode.
  RenderResult plain = r.render(top_view(Projection::orthographic, view), analytic_options("sphere", size));
  CHECK(plain.hits.pixels.empty());
  CHECK(plain.gradients.pixels.empty());
  CHECK(same_bits(plain.color, res.color));
  CHECK(same_bits(plain.depth, res.depth));
  RenderOptions dvr = o;
  dvr.mode = RenderMode::dvr;
  dvr.transfer = TransferFunction::ramp(0.3, 0.6);
  RenderResult volume = r.render(top_view(Projection::orthographic, view), dvr);
  REQUIRE(volume.hits.pixels.size() == static_cast<std::size_t>(3 * size * size));
  for (float h : volume.hits.pixels) CHECK(std::isnan(h));
  // So is every angle of such a frame; a frame without surface outputs has none.
  for (float angle : angles_of(volume, "sphere").pixels) CHECK(std::isnan(angle));
  CHECK_THROWS_MATCHES(angles_of(plain, "sphere"), InvalidArgument, testing::Says(Catch::Contains("surface_outputs")));
}

TEST_CASE("the angular error image: the angle between the gradients at the hits", "[render]") {
  // The exact gradient of |x| is x/|x|: the angle between the hit's position and ∇f̃ there,
  // computed here in double from the surface outputs.
  const int size = 32;
  Volume v = signal_volume("sphere", "bcc3", 16);
  Renderer r(context(), table_of("bcc3"), v);
  RenderOptions o = analytic_options("sphere", size);
  o.surface_outputs = true;
  RenderResult res = r.render(default_camera(), o);
  Image angles = angles_of(res, "sphere");
  REQUIRE(angles.width == size);
  REQUIRE(angles.height == size);
  REQUIRE(angles.channels == 1);
  double worst = 0.0, largest = 0.0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      float angle = angles.at(x, y, 0);
      REQUIRE(std::isnan(angle) == std::isnan(res.depth.at(x, y, 0)));
      if (std::isnan(angle)) continue;
      double p[3], g[3];
      for (int c = 0; c < 3; ++c) {
        p[c] = res.hits.at(x, y, c);
        g[c] = res.gradients.at(x, y, c);
      }
      double cross = std::sqrt(std::pow(p[1] * g[2] - p[2] * g[1], 2) + std::pow(p[2] * g[0] - p[0] * g[2], 2) +
                               std::pow(p[0] * g[1] - p[1] * g[0], 2));
      double expected = std::atan2(cross, p[0] * g[0] + p[1] * g[1] + p[2] * g[2]) * 180.0 / 3.14159265358979323846;
      worst = std::max(worst, std::fabs(angle - expected));
      largest = std::max(largest, expected);
    }
  INFO("largest angle " << largest << "°, largest deviation " << worst << "°");
  CHECK(largest > 0.1);  // a measurable error at 16³×2
  CHECK(worst < 1e-3);
}

TEST_CASE("perspective rays hit the sphere at the ray-sphere intersection", "[render]") {
  const int size = 40;
  Camera cam = top_view(Projection::perspective);
  Volume v = signal_volume("sphere", "bcc1", 32);
  Renderer r(context(), table_of("bcc1", 256), v);
  RenderResult res = r.render(cam, analytic_options("sphere", size));
  double half = std::tan(cam.fov_deg * 3.14159265358979 / 360.0), worst = 0.0;
  int checked = 0;
  for (int py = 0; py < size; ++py)
    for (int px = 0; px < size; ++px) {
      double sx = (2.0 * (px + 0.5) / size - 1.0) * half, sy = (1.0 - 2.0 * (py + 0.5) / size) * half;
      // Ray from (0, 0, 3) along normalize(sx, sy, −1) (right = +x, up = +y for this view).
      double len = std::sqrt(sx * sx + sy * sy + 1.0);
      double dz = -1.0 / len;
      double b = 3.0 * dz, c = 9.0 - 0.25;  // |o + t d|² = r²: t² + 2(o·d)t + |o|² − r² = 0
      double disc = b * b - c;
      // Keep to rays well inside the silhouette (the perpendicular distance below 0.43).
      if (disc > 0.25 - 0.43 * 0.43) {
        double t = -b - std::sqrt(disc);
        worst = std::max(worst, std::fabs(res.depth.at(px, py, 0) - t));
        ++checked;
      }
    }
  CHECK(checked > 300);
  INFO("largest distance error " << worst);
  CHECK(worst < 0.6 / (16 * 16));
}

TEST_CASE("the linear signal: exact plane and a black error image for every filter but bcc0 and cc0", "[render]") {
  // 0.2x − 0.3y + 0.4z = 0 is the isosurface f = ½; along −z from z = 3 it is hit at depth
  // 3 − (0.3y − 0.2x)/0.4. Every filter of order ≥ 1 reproduces linear functions, so the
  // gradient's direction is exact up to the tables' accuracy.
  const int size = 24;
  const double view = 1.6;
  for (const char* name : {"bcc1", "bcc2", "bcc3", "box-linear", "box-cubic", "cc1", "cc2", "cc3"}) {
    INFO(name);
    Volume v = signal_volume("linear", name, 12);
    // Tables from exact spatial forms are cheap at 256; box-linear needs it (docs/known-limits.md: its table
    // errs by up to Δ/4 where trilinear cells straddle its interior kinks, Δ the table spacing).
    Filter f = Filter::parse(name);
    Renderer r(context(), table_of(name, f.has_exact_spatial_form() ? 256 : 128), v);
    RenderOptions o = analytic_options("linear", size);
    o.surface_outputs = true;
    RenderResult res = r.render(top_view(Projection::orthographic, view), o);
    Image angles = angles_of(res, "linear");
    REQUIRE(error_statistics(angles).hits == static_cast<std::size_t>(size * size));
    double worst_depth = 0.0, worst_angle = 0.0;
    for (int py = 0; py < size; ++py)
      for (int px = 0; px < size; ++px) {
        auto [x, y] = plane_position(px, py, size, view);
        worst_depth = std::max(worst_depth, std::fabs(res.depth.at(px, py, 0) - (3.0 - (0.3 * y - 0.2 * x) / 0.4)));
        worst_angle = std::max(worst_angle, static_cast<double>(angles.at(px, py, 0)));
      }
    INFO("depth error " << worst_depth << ", angle " << worst_angle << "°");
    // box-linear's exact table still errs by about 2e-3 of the peak where trilinear cells
    // straddle its interior kinks (docs/known-limits.md); the others reproduce the plane to
    // single precision.
    bool kinked = f.name() == "box-linear";
    CHECK(worst_depth < (kinked ? 8e-3 : 1e-4));
    CHECK(worst_angle < (kinked ? 0.11 : 0.005));
    // In the 8-bit view (30° = white) that is below one step of 255: black.
    Image view_image = angular_error_view(angles);
    float brightest = *std::max_element(view_image.pixels.begin(), view_image.pixels.end());
    CHECK(brightest < 1.0f / 255.0f);
  }
}

TEST_CASE("the same frame twice, with and without empty-space skipping, and split over two contexts", "[render]") {
  const int size = 40;
  Volume v = signal_volume("ml", "bcc1", 16);
  Renderer r(context(), table_of("bcc1"), v);
  RenderOptions o = analytic_options("ml", size);
  o.surface_outputs = true;
  Camera cam = default_camera();
  RenderResult a = r.render(cam, o), b = r.render(cam, o);
  Image error_a = angles_of(a, "ml");
  REQUIRE(error_statistics(error_a).hits > 200);
  CHECK(same_bits(a.color, b.color));
  CHECK(same_bits(a.depth, b.depth));
  CHECK(same_bits(error_a, angles_of(b, "ml")));
  CHECK(same_bits(a.hits, b.hits));
  CHECK(same_bits(a.gradients, b.gradients));

  RenderOptions no_skip = o;
  no_skip.empty_space_skipping = false;
  RenderResult c = r.render(cam, no_skip);
  CHECK(same_bits(a.color, c.color));
  CHECK(same_bits(a.depth, c.depth));
  CHECK(same_bits(error_a, angles_of(c, "ml")));
  CHECK(same_bits(a.hits, c.hits));
  CHECK(same_bits(a.gradients, c.gradients));

  // The device opened twice: each context has its own queue, table and volume.
  TiledRenderer tiled({"", ""}, Filter::parse("bcc1"), {128, TableMethod::automatic});
  REQUIRE(tiled.devices() == 2);
  CHECK(&tiled.context(0) != &tiled.context(1));
  CHECK(tiled.table(1).filter.name() == "bcc1");
  CHECK_THROWS_MATCHES(tiled.context(2), InvalidArgument, testing::Says(Catch::Contains("device 2 of a tiled render over 2")));
  load_signal(tiled, Signal::parse("ml"), 16);
  RenderResult t = tiled.render(cam, o);
  CHECK(same_bits(a.color, t.color));
  CHECK(same_bits(a.depth, t.depth));
  // The angles of the merged frame, on either of its contexts.
  CHECK(same_bits(error_a, angles_of(t, "ml")));
  CHECK(same_bits(error_a, angular_error_image(tiled.context(1), t, Signal::parse("ml"))));
  CHECK(same_bits(a.hits, t.hits));
  CHECK(same_bits(a.gradients, t.gradients));
  CHECK(tiled.rows_rendered()[0] + tiled.rows_rendered()[1] == size);

  RenderResult band = r.render_rows(cam, o, 10, 17);
  REQUIRE(band.color.height == 7);
  REQUIRE(band.hits.height == 7);
  for (int x = 0; x < size; ++x) {
    CHECK(band.color.at(x, 3, 0) == a.color.at(x, 13, 0));
    for (int ch = 0; ch < 3; ++ch) {
      float h = band.hits.at(x, 3, ch), g = band.gradients.at(x, 3, ch);
      CHECK((h == a.hits.at(x, 13, ch) || (std::isnan(h) && std::isnan(a.hits.at(x, 13, ch)))));
      CHECK((g == a.gradients.at(x, 13, ch) || (std::isnan(g) && std::isnan(a.gradients.at(x, 13, ch)))));
    }
  }
}

TEST_CASE("direct volume rendering: opacity, early termination and skipping", "[render]") {
  const int size = 32;
  Volume v = signal_volume("gauss", "bcc1", 16);
  Renderer r(context(), table_of("bcc1"), v);
  RenderOptions o = analytic_options("gauss", size);
  o.mode = RenderMode::dvr;
  o.transfer = TransferFunction::parse("0.2 1 0.5 0 0\n0.9 1 1 1 0.3\n", "test");
  Camera cam = default_camera();
  RenderResult a = r.render(cam, o);
  // The centre ray crosses the bright core: mostly opaque; a corner ray misses the box.
  CHECK(a.color.at(size / 2, size / 2, 3) > 0.8f);
  CHECK(a.color.at(0, 0, 3) == 0.0f);
  RenderOptions no_skip = o;
  no_skip.empty_space_skipping = false;
  CHECK(same_bits(a.color, r.render(cam, no_skip).color));
  // A transfer function that is transparent everywhere leaves the background.
  o.transfer = TransferFunction::parse("0 1 1 1 0\n1 1 1 1 0\n", "test");
  RenderResult empty = r.render(cam, o);
  for (float alpha : empty.color.pixels) CHECK(alpha >= 0.0f);
  for (int i = 0; i < size * size; ++i) CHECK(empty.color.pixels[4 * i + 3] == 0.0f);
}

TEST_CASE("golden images: isosurface and volume rendering", "[render]") {
  // Generated once with the commands in tests/data/README.md; a difference beyond the tolerance
  // means the renderer's output changed (or a device computes markedly differently).
  struct Case {
    const char* file;
    RenderMode mode;
  };
  for (Case c : {Case{"golden_iso_ml_bcc1_16.png", RenderMode::isosurface}, Case{"golden_dvr_gauss_bcc1_16.png", RenderMode::dvr}}) {
    INFO(c.file);
    Image golden = read_image(std::string(BCCSPLINE_TEST_DATA) + "/" + c.file);
    REQUIRE(golden.width == 64);
    REQUIRE(golden.height == 64);
    REQUIRE(golden.channels == 3);
    bool iso = c.mode == RenderMode::isosurface;
    Volume v = signal_volume(iso ? "ml" : "gauss", "bcc1", 16);
    Renderer r(context(), table_of("bcc1", 256), v);
    RenderOptions o = analytic_options(iso ? "ml" : "gauss", 64);
    o.mode = c.mode;
    if (!iso) o.transfer = TransferFunction::read(std::string(BCCSPLINE_TEST_DATA) + "/golden_dvr.tf");
    RenderResult res = r.render(default_camera(), o);
    double total = 0.0, worst = 0.0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x)
        for (int ch = 0; ch < 3; ++ch) {
          double mine = std::lround(std::min(1.0f, std::max(0.0f, res.color.at(x, y, ch))) * 255.0f) / 255.0;
          double d = std::fabs(mine - golden.at(x, y, ch));
          total += d;
          worst = std::max(worst, d);
        }
    double mean = total / (64 * 64 * 3);
    INFO("mean difference " << mean << ", largest " << worst);
    CHECK(mean < 1.0 / 255.0);
    CHECK(worst < 0.25);
  }
}

TEST_CASE("images written and read back through OpenImageIO", "[render][image]") {
  Image rgb(37, 21, 3);
  for (std::size_t i = 0; i < rgb.pixels.size(); ++i) rgb.pixels[i] = static_cast<float>(i % 256) / 255.0f;
  std::string png = temp_dir() + "/rgb.png";
  write_image(png, rgb);
  Image back = read_image(png);
  REQUIRE(back.width == 37);
  REQUIRE(back.height == 21);
  REQUIRE(back.channels == 3);
  for (std::size_t i = 0; i < rgb.pixels.size(); ++i) REQUIRE(back.pixels[i] == Approx(rgb.pixels[i]).margin(1e-6));

  Image data(5, 3, 1);
  for (std::size_t i = 0; i < data.pixels.size(); ++i) data.pixels[i] = 1.5f * static_cast<float>(i) - 4.25f;
  data.pixels[7] = NAN;
  std::string exr = temp_dir() + "/data.EXR";
  write_image(exr, data);
  Image f = read_image(exr);
  REQUIRE(f.channels == 1);
  REQUIRE(f.width == 5);
  for (std::size_t i = 0; i < data.pixels.size(); ++i) {
    if (i == 7) CHECK(std::isnan(f.pixels[i]));
    else CHECK(f.pixels[i] == data.pixels[i]);
  }

  // A rendered frame: the sizes come out as asked, the error view in its own colours.
  Volume v = signal_volume("ml", "bcc1", 16);
  Renderer r(context(), table_of("bcc1"), v);
  RenderOptions o = analytic_options("ml", 24);
  o.height = 16;
  o.surface_outputs = true;
  RenderResult res = r.render(default_camera(), o);
  write_image(temp_dir() + "/frame.png", angular_error_view(angles_of(res, "ml")));
  Image frame = read_image(temp_dir() + "/frame.png");
  CHECK(frame.width == 24);
  CHECK(frame.height == 16);
  CHECK(frame.at(0, 0, 2) == Approx(std::lround(0.42f * 255) / 255.0).margin(1e-6));  // a miss: background blue

  CHECK_THROWS_MATCHES(write_image(temp_dir() + "/x.jpg", rgb), InvalidArgument, testing::Says(Catch::Contains("unknown extension '.jpg'")));
  CHECK_THROWS_MATCHES(write_image(temp_dir() + "/no/such/dir/x.png", rgb), FileError, testing::Says(Catch::Contains("cannot write image")));
  CHECK_THROWS_MATCHES(write_image(temp_dir() + "/empty.png", Image()), InvalidArgument, testing::Says(Catch::Contains("empty")));
  CHECK_THROWS_MATCHES(read_image(temp_dir() + "/missing.png"), FileError, testing::Says(Catch::Contains("cannot read image")));
  // Nothing but the finished files is left behind (no temporary files).
  std::string listing = temp_dir() + "/listing.txt";
  REQUIRE(std::system(("ls -A " + temp_dir() + " > " + listing).c_str()) == 0);
  std::ifstream in(listing);
  std::string name;
  while (in >> name) CHECK(name.find(".tmp") == std::string::npos);
}

TEST_CASE("bad cameras, options and transfer functions fail clearly", "[render]") {
  CHECK_THROWS_MATCHES(Camera::orbit(0, 95, 5), InvalidArgument, testing::Says(Catch::Contains("elevation")));
  CHECK_THROWS_MATCHES(Camera::orbit(0, 10, -1), InvalidArgument, testing::Says(Catch::Contains("distance")));
  Camera c;
  c.position = c.look_at;
  CHECK_THROWS_MATCHES(c.validate(), InvalidArgument, testing::Says(Catch::Contains("coincide")));
  c = Camera();
  c.up = {0.0, 0.0, 2.0};  // parallel to the view from (0, 0, 6) to the origin
  CHECK_THROWS_MATCHES(c.validate(), InvalidArgument, testing::Says(Catch::Contains("parallel")));
  c = Camera();
  c.fov_deg = 180;
  CHECK_THROWS_MATCHES(c.validate(), InvalidArgument, testing::Says(Catch::Contains("field of view")));

  RenderOptions o;
  o.width = 0;
  CHECK_THROWS_MATCHES(o.validate(), InvalidArgument, testing::Says(Catch::Contains("image size 0x512")));
  o = RenderOptions();
  o.step = 0;
  CHECK_THROWS_MATCHES(o.validate(), InvalidArgument, testing::Says(Catch::Contains("ray step")));
  o = RenderOptions();
  o.mode = RenderMode::dvr;
  CHECK_THROWS_MATCHES(o.validate(), InvalidArgument, testing::Says(Catch::Contains("no control points")));
  CHECK_THROWS_MATCHES(parse_render_mode("mip"), InvalidArgument, testing::Says(Catch::Contains("unknown render mode 'mip'")));

  CHECK_THROWS_MATCHES(TransferFunction::parse("0 1 1 1\n", "tf"), InvalidArgument, testing::Says(Catch::Contains("line 1: expected 5 numbers")));
  CHECK_THROWS_MATCHES(TransferFunction::parse("0 1 1 1 0\n1 1 x 1 0\n", "tf"), InvalidArgument, testing::Says(Catch::Contains("line 2: 'x' is not a number")));
  CHECK_THROWS_MATCHES(TransferFunction::parse("1 1 1 1 0\n0 1 1 1 0\n", "tf"), InvalidArgument, testing::Says(Catch::Contains("does not increase")));
  CHECK_THROWS_MATCHES(TransferFunction::parse("0 1 1 1 1.5\n", "tf"), InvalidArgument, testing::Says(Catch::Contains("opacity 1.5")));
  CHECK_THROWS_MATCHES(TransferFunction::parse("{\"points\": [[0, 1, 1]]}", "tf"), InvalidArgument, testing::Says(Catch::Contains("point 1")));
  CHECK_THROWS_MATCHES(TransferFunction::parse("[{\"value\": 0}]", "tf"), InvalidArgument, testing::Says(Catch::Contains("point 1")));
  CHECK_THROWS_MATCHES(TransferFunction::parse("{\"points\": [", "tf"), InvalidArgument, testing::Says(Catch::Contains("not valid JSON")));
  CHECK_THROWS_MATCHES(TransferFunction::read("/nonexistent/tf.txt"), FileError, testing::Says(Catch::Contains("cannot open")));

  TransferFunction j = TransferFunction::parse(
      "{\"points\": [{\"value\": 0, \"color\": [1, 0, 0], \"opacity\": 0}, {\"value\": 2, \"color\": [0, 0, 1], "
      "\"opacity\": 0.5}]}",
      "tf");
  auto mid = j.at(1.0);
  CHECK(mid[0] == Approx(0.5));
  CHECK(mid[2] == Approx(0.5));
  CHECK(mid[3] == Approx(0.25));
  CHECK(j.at(-5)[3] == 0.0);
  CHECK(j.at(5)[3] == 0.5);

  Volume cc = signal_volume("ml", "cc1", 8);
  CHECK_THROWS_MATCHES(Renderer(context(), table_of("bcc1"), cc), InvalidArgument, testing::Says(Catch::Contains("but the volume is cc")));
}

TEST_CASE("jittered ray starts: a fraction of a step per pixel, reproducible from the seed", "[render]") {
  const int size = 32;
  Volume v = signal_volume("gauss", "bcc1", 16);
  Renderer r(context(), table_of("bcc1"), v);
  Camera cam = default_camera();
  RenderOptions o = analytic_options("gauss", size);
  o.mode = RenderMode::dvr;
  const double dt = o.step * v.spacing;  // the step in world units

  // Opaque everywhere: the first composited sample is the ray's first, so DVR's depth is where a
  // ray starts. The jitter moves it into the box by a fraction of a step in [0, 1), and the
  // fractions spread over that interval.
  o.transfer = TransferFunction::parse("-10 1 1 1 0.05\n10 1 1 1 0.05\n", "test");
  RenderResult plain = r.render(cam, o);
  RenderOptions jittered = o;
  jittered.jitter_seed = 7;
  RenderResult j = r.render(cam, jittered);
  double lo = 1.0, hi = 0.0, sum = 0.0;
  int rays = 0, grazing = 0;
  for (int i = 0; i < size * size; ++i) {
    const float a = plain.depth.pixels[i], b = j.depth.pixels[i];
    // A ray that only grazes the box, over less than a step, may be jittered past its chord.
    if (std::isnan(a) || std::isnan(b)) {
      CHECK(std::isnan(b));
      grazing += !std::isnan(a);
      continue;
    }
    const double f = (b - a) / dt;
    CHECK(f >= -1e-4);
    CHECK(f < 1.0 + 1e-4);
    lo = std::min(lo, f), hi = std::max(hi, f), sum += f, ++rays;
  }
  REQUIRE(rays > size * size / 4);
  CHECK(grazing <= rays / 50);
  CHECK(lo < 0.05);
  CHECK(hi > 0.95);
  CHECK(sum / rays == Approx(0.5).margin(0.05));

  // A transfer function with transparent ranges, so that skipping and early termination act.
  o.transfer = TransferFunction::parse("0.2 1 0.5 0 0\n0.9 1 1 1 0.3\n", "test");
  jittered.transfer = o.transfer;
  RenderResult a = r.render(cam, jittered);
  CHECK(same_bits(a.color, r.render(cam, jittered).color));  // the same seed, the same image
  RenderOptions no_skip = jittered;
  no_skip.empty_space_skipping = false;
  CHECK(same_bits(a.color, r.render(cam, no_skip).color));
  RenderOptions banded = jittered;  // cast in bands of rows: the offsets follow the whole image's pixels
  banded.progress = [](double) {};
  CHECK(same_bits(a.color, r.render(cam, banded).color));
  RenderOptions other = jittered;
  other.jitter_seed = 8;
  RenderResult b = r.render(cam, other), none = r.render(cam, o);
  CHECK_FALSE(same_bits(a.color, b.color));
  CHECK_FALSE(same_bits(a.color, none.color));
  // Noise, not a different picture: the mean opacity moves by little.
  double mean_a = 0.0, mean_none = 0.0;
  for (int i = 0; i < size * size; ++i) mean_a += a.color.pixels[4 * i + 3], mean_none += none.color.pixels[4 * i + 3];
  CHECK(mean_a / (size * size) == Approx(mean_none / (size * size)).margin(0.01));

  // Isosurfaces: the refined crossing does not depend on where the march started (within the
  // refinement's tolerance), except where a jittered march finds a crossing the other missed.
  RenderOptions iso = analytic_options("gauss", size);
  RenderResult s0 = r.render(cam, iso);
  iso.jitter_seed = 12345;
  RenderResult s1 = r.render(cam, iso);
  RenderOptions iso_no_skip = iso;
  iso_no_skip.empty_space_skipping = false;
  CHECK(same_bits(s1.color, r.render(cam, iso_no_skip).color));
  int hits = 0, moved = 0;
  for (int i = 0; i < size * size; ++i) {
    if (std::isnan(s0.depth.pixels[i]) || std::isnan(s1.depth.pixels[i])) continue;
    ++hits;
    if (std::fabs(s0.depth.pixels[i] - s1.depth.pixels[i]) > 1e-3 * v.spacing) ++moved;
  }
  REQUIRE(hits > 0);
  CHECK(moved <= hits / 50);
}

TEST_CASE("error statistics over the hit pixels", "[render]") {
  Image a(4, 1, 1);
  a.pixels = {1.0f, NAN, 3.0f, 8.0f};
  ErrorStatistics s = error_statistics(a);
  CHECK(s.hits == 3);
  CHECK(s.mean_deg == Approx(4.0));
  CHECK(s.p95_deg == Approx(8.0));  // rank ⌈0.95·3⌉ = 3 of 1, 3, 8
}

TEST_CASE("contact sheets: panels in rows, a label under each", "[render][image]") {
  Image red(40, 30, 3), blue(40, 30, 3);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      red.at(x, y, 0) = 1.0f;
      blue.at(x, y, 2) = 1.0f;
    }
  SheetOptions o;
  o.columns = 2;
  o.gap = 4;
  o.label_height = 20;
  o.font_size = 12;
  Image sheet = contact_sheet({{red, "bcc1 32^3x2"}, {blue, "b"}, {red, "c"}}, o);
  REQUIRE(sheet.width == 4 + 2 * (40 + 4));
  REQUIRE(sheet.height == 4 + 2 * (30 + 20 + 4));
  // Panels where the layout puts them; the third on the second row, first column.
  CHECK(sheet.at(4 + 20, 4 + 15, 0) == 1.0f);
  CHECK(sheet.at(4 + 44 + 20, 4 + 15, 2) == 1.0f);
  CHECK(sheet.at(4 + 20, 4 + 54 + 15, 0) == 1.0f);
  // Some text was drawn in the first label strip (dark pixels on the white background).
  float darkest = 1.0f;
  for (int y = 4 + 30; y < 4 + 30 + 20; ++y)
    for (int x = 4; x < 4 + 40; ++x) darkest = std::min(darkest, sheet.at(x, y, 1));
  CHECK(darkest < 0.5f);
  CHECK_THROWS_MATCHES(contact_sheet({}), InvalidArgument, testing::Says(Catch::Contains("at least one panel")));
  SheetOptions bad = o;
  bad.font = "/nonexistent/font.ttf";
  CHECK_THROWS_MATCHES(contact_sheet({{red, "x"}}, bad), FileError, testing::Says(Catch::Contains("/nonexistent/font.ttf")));
}

TEST_CASE("messages about transfer functions and cameras say what is wrong", "[render][errors]") {
  // A folder or a binary file given as a transfer function.
  CHECK_THROWS_MATCHES(TransferFunction::read(temp_dir()), FileError, testing::Says(Catch::Contains("it is a directory")));
  const std::string binary = temp_dir() + "/binary.tf";
  {
    std::ofstream out(binary, std::ios::binary);
    out << "0 0 0 0 0\n" << '\0' << "\x01\x02 junk";
  }
  CHECK_THROWS_MATCHES(TransferFunction::read(binary), FileError, testing::Says(Catch::Contains("is binary, not text or JSON")));
  std::remove(binary.c_str());
  // The default ramp of a constant volume blames the volume, not a transfer function.
  CHECK_THROWS_MATCHES(TransferFunction::ramp(7.0, 7.0), InvalidArgument,
                       testing::Says(Catch::Contains("the volume is constant (every sample is 7)")));
  // Huge numbers are printed compactly.
  try {
    Camera::orbit(0.0, 1e308, 5.0);
    FAIL("an elevation of 1e308 degrees was accepted");
  } catch (const InvalidArgument& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("1e+308"));
    CHECK(std::string(e.what()).size() < 120);
  }
}

TEST_CASE("framing_camera: any box fills the view", "[render][camera]") {
  // A box far from the origin with the extent of a head in millimetres.
  Box box{{0.0, 0.0, 0.0}, {180.0, 216.0, 180.0}};
  Camera c = framing_camera(box);
  CHECK(c.look_at[0] == Approx(90.0));
  CHECK(c.look_at[1] == Approx(108.0));
  CHECK(c.look_at[2] == Approx(90.0));
  double r = std::sqrt(90.0 * 90.0 + 108.0 * 108.0 + 90.0 * 90.0);
  double d = std::sqrt(std::pow(c.position[0] - 90.0, 2) + std::pow(c.position[1] - 108.0, 2) + std::pow(c.position[2] - 90.0, 2));
  // The bounding sphere touches the cone of the field of view: sin(fov / 2) = r / d.
  CHECK(std::sin(c.fov_deg * M_PI / 360.0) == Approx(r / d));
  CHECK(c.view_height == Approx(2.0 * r));
  CHECK_THROWS_AS(framing_camera(Box{{1, 1, 1}, {1, 1, 1}}), InvalidArgument);
  // volume_box is the box of the samples.
  Volume v;
  v.lattice = Lattice::cc;
  v.dims = {3, 4, 5};
  v.spacing = 2.0;
  v.origin = {1.0, -1.0, 0.5};
  Box b = volume_box(v);
  CHECK(b.lo == Vec3{1.0, -1.0, 0.5});
  CHECK(b.hi == Vec3{5.0, 5.0, 8.5});
}

TEST_CASE("a render with a progress callback: the same pixels, in bands, fractions rising to 1", "[render]") {
  Volume v = signal_volume("ml", "bcc1", 16);
  Renderer r(context(), table_of("bcc1"), v);
  RenderOptions o = analytic_options("ml", 40);
  o.height = 100;  // 13 bands of 8 rows
  o.surface_outputs = true;
  Camera cam = default_camera();
  RenderResult whole = r.render(cam, o);
  std::vector<double> calls;
  o.progress = [&](double f) { calls.push_back(f); };
  RenderResult banded = r.render(cam, o);
  CHECK(same_bits(whole.color, banded.color));
  CHECK(same_bits(whole.depth, banded.depth));
  CHECK(same_bits(whole.hits, banded.hits));
  CHECK(same_bits(whole.gradients, banded.gradients));
  REQUIRE(calls.size() == 13);
  CHECK(std::is_sorted(calls.begin(), calls.end()));
  CHECK(calls.front() == Approx(0.08));
  CHECK(calls.back() == 1.0);

  // Over two contexts, one call a band.
  calls.clear();
  TiledRenderer tiled({"", ""}, Filter::parse("bcc1"), {128, TableMethod::automatic});
  load_signal(tiled, Signal::parse("ml"), 16);
  RenderResult t = tiled.render(cam, o);
  CHECK(same_bits(whole.color, t.color));
  REQUIRE(calls.size() >= 2);
  CHECK(std::is_sorted(calls.begin(), calls.end()));
  CHECK(calls.back() == 1.0);
}

TEST_CASE("TransferFunction::from_histogram: transparent background, a faint veil, an opaque structure",
          "[render][transfer]") {
  // Three materials with noise: air at 0 (60 % of the samples), a light one near 40 (30 %), a
  // dense one near 100 (10 %). Otsu's thresholds must fall between them.
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 3.0f);
  std::vector<float> samples;
  for (int i = 0; i < 60000; ++i) samples.push_back(std::fabs(noise(rng)));
  for (int i = 0; i < 30000; ++i) samples.push_back(40.0f + noise(rng));
  for (int i = 0; i < 10000; ++i) samples.push_back(100.0f + noise(rng));
  const TransferFunction tf = TransferFunction::from_histogram(samples.data(), samples.size());
  tf.validate();
  REQUIRE(tf.points.size() == 3);
  CHECK(tf.points[0].value > 8.0);
  CHECK(tf.points[0].value < 32.0);
  CHECK(tf.points[1].value > 48.0);
  CHECK(tf.points[1].value < 92.0);
  CHECK(tf.points[2].value > 100.0);  // the 99th percentile of the object: the dense one's tail
  CHECK(tf.at(0.0)[3] == 0.0);
  CHECK(tf.at(40.0)[3] < 0.08);
  CHECK(tf.at(40.0)[3] > 0.0);
  CHECK(tf.at(tf.points[2].value)[3] == Approx(0.6));
  // Two levels only: no second class to split, the ramp over the upper 70 %.
  const std::vector<float> two{0.0f, 0.0f, 10.0f, 10.0f};
  const TransferFunction fallback = TransferFunction::from_histogram(two.data(), two.size());
  REQUIRE(fallback.points.size() == 2);
  CHECK(fallback.points[0].value == Approx(3.0));
  // Bad input: a clear error.
  const std::vector<float> constant(10, 4.0f);
  CHECK_THROWS_AS(TransferFunction::from_histogram(constant.data(), constant.size()), InvalidArgument);
  CHECK_THROWS_AS(TransferFunction::from_histogram(nullptr, 0), InvalidArgument);
  const std::vector<float> nan{0.0f, std::nanf("")};
  CHECK_THROWS_AS(TransferFunction::from_histogram(nan.data(), nan.size()), InvalidArgument);

  // From the histogram alone, counted in two pieces as a chunked volume's would be: the same
  // function, point for point.
  const double lo = *std::min_element(samples.begin(), samples.end());
  const double hi = *std::max_element(samples.begin(), samples.end());
  const std::size_t bins = TransferFunction::kHistogramBins;
  std::vector<double> counts(bins, 0.0);
  for (std::size_t half : {0, 1})
    for (std::size_t i = half * samples.size() / 2; i < (half + 1) * samples.size() / 2; ++i)
      counts[std::min(bins - 1, static_cast<std::size_t>((samples[i] - lo) * (bins / (hi - lo))))] += 1.0;
  // The library's own counting, piece by piece, bin for bin the same.
  std::vector<double> pieces(bins, 0.0);
  TransferFunction::count_histogram(samples.data(), samples.size() / 2, lo, hi, pieces);
  TransferFunction::count_histogram(samples.data() + samples.size() / 2, samples.size() - samples.size() / 2, lo, hi,
                                    pieces);
  CHECK(pieces == counts);
  std::vector<double> none(bins, 0.0);
  TransferFunction::count_histogram(samples.data(), samples.size(), 5.0, 5.0, none);  // no range: nothing counted
  CHECK(std::count(none.begin(), none.end(), 0.0) == static_cast<long>(bins));
  CHECK_THROWS_MATCHES(TransferFunction::count_histogram(samples.data(), samples.size(), lo + 1.0, hi, none),
                       InvalidArgument, testing::Says(Catch::Contains("outside the range counted")));
  std::vector<double> short_counts(3, 0.0);
  CHECK_THROWS_AS(TransferFunction::count_histogram(samples.data(), 1, lo, hi, short_counts), InvalidArgument);
  const TransferFunction counted = TransferFunction::from_histogram(counts, lo, hi);
  REQUIRE(counted.points.size() == tf.points.size());
  for (std::size_t p = 0; p < tf.points.size(); ++p) {
    CHECK(counted.points[p].value == tf.points[p].value);
    CHECK(counted.points[p].opacity == tf.points[p].opacity);
  }
  CHECK_THROWS_MATCHES(TransferFunction::from_histogram(std::vector<double>(10, 1.0), lo, hi), InvalidArgument,
                       testing::Says(Catch::Contains("has 256 bins, got 10")));
  CHECK_THROWS_MATCHES(TransferFunction::from_histogram(counts, 4.0, 4.0), InvalidArgument,
                       testing::Says(Catch::Contains("the volume is constant")));
  CHECK_THROWS_AS(TransferFunction::from_histogram(counts, 0.0, std::numeric_limits<double>::infinity()),
                  InvalidArgument);
}

TEST_CASE("place_camera: the rules of render's camera options, for the CLI and Python alike", "[render][camera]") {
  auto same = [](const Camera& a, const Camera& b) {
    for (int i = 0; i < 3; ++i) {
      CHECK(a.position[i] == Approx(b.position[i]).margin(1e-12));
      CHECK(a.look_at[i] == Approx(b.look_at[i]).margin(1e-12));
      CHECK(a.up[i] == Approx(b.up[i]).margin(1e-12));
    }
    CHECK(a.fov_deg == b.fov_deg);
    CHECK(a.projection == b.projection);
  };
  // Nothing given: the figures' view.
  same(place_camera({}), default_camera());
  // An orbit around look_at.
  CameraPlacement orbit;
  orbit.azimuth = 60.0;
  orbit.distance = 3.0;
  orbit.look_at = Vec3{0.5, 0.0, 0.0};
  same(place_camera(orbit), Camera::orbit(60.0, 35.0, 3.0, {0.5, 0.0, 0.0}));
  // A box frames itself unless a distance or a position is given; look_at moves the framed view.
  const Box box{{0.0, 0.0, 0.0}, {180.0, 216.0, 180.0}};
  same(place_camera({}, box), framing_camera(box));
  CameraPlacement centred;
  centred.look_at = Vec3{10.0, 20.0, 30.0};
  const Camera framed = framing_camera(box), moved = place_camera(centred, box);
  for (int i = 0; i < 3; ++i)
    CHECK(moved.position[i] - moved.look_at[i] == Approx(framed.position[i] - framed.look_at[i]));
  CHECK(moved.look_at == Vec3{10.0, 20.0, 30.0});
  // An explicit camera, orthographic.
  CameraPlacement fixed;
  fixed.position = Vec3{3.0, 1.0, 2.0};
  fixed.projection = "ortho";
  fixed.view_height = 2.5;
  const Camera c = place_camera(fixed, box);
  CHECK(c.position == Vec3{3.0, 1.0, 2.0});
  CHECK(c.look_at == Vec3{0.0, 0.0, 0.0});
  CHECK(c.up == Vec3{0.0, 0.0, 1.0});
  CHECK(c.projection == Projection::orthographic);
  CHECK(c.view_height == 2.5);
  // Contradictions and bad values, named with the caller's prefix.
  CameraPlacement both = fixed;
  both.elevation = 10.0;
  CHECK_THROWS_MATCHES(place_camera(both, std::nullopt, "--"), InvalidArgument,
                       testing::Says(Catch::StartsWith("--position and --azimuth/--elevation/--distance both place the camera")));
  CHECK_THROWS_MATCHES(place_camera(both), InvalidArgument,
                       testing::Says(Catch::StartsWith("position and azimuth/elevation/distance both place the camera")));
  CameraPlacement up_alone;
  up_alone.up = Vec3{0.0, 1.0, 0.0};
  CHECK_THROWS_MATCHES(place_camera(up_alone, std::nullopt, "--"), InvalidArgument,
                       testing::Says(Catch::Equals("--up needs --position (orbit cameras keep z up)")));
  CameraPlacement fisheye;
  fisheye.projection = "fisheye";
  CHECK_THROWS_MATCHES(place_camera(fisheye), InvalidArgument,
                       testing::Says(Catch::Equals("projection expects perspective or orthographic, got 'fisheye'")));
  CameraPlacement wide;
  wide.fov = 200.0;
  CHECK_THROWS_AS(place_camera(wide, box), Error);  // validate() names the field of view
}

TEST_CASE("apply_render_defaults: the CLI's and Python's defaults for a signal and for data", "[render]") {
  const Signal ml = Signal::parse("ml");
  RenderOptions options;
  options.mode = RenderMode::dvr;
  apply_render_defaults(options, &ml, nullptr, false, false, "--iso V");
  CHECK(options.iso_value == ml.iso_value());
  REQUIRE(options.bounds);
  CHECK(options.bounds->lo == Vec3{-1.0, -1.0, -1.0});
  CHECK(options.bounds->hi == Vec3{1.0, 1.0, 1.0});
  const auto [lo, hi] = ml.range();
  CHECK(options.transfer.points.size() == TransferFunction::for_range(lo, hi).points.size());
  CHECK(options.transfer.points.back().value == TransferFunction::for_range(lo, hi).points.back().value);
  // What the user gave stays.
  RenderOptions given;
  given.iso_value = 0.25;
  given.transfer = TransferFunction::ramp(0.0, 0.5);
  given.mode = RenderMode::dvr;
  apply_render_defaults(given, &ml, nullptr, true, true, "--iso V");
  CHECK(given.iso_value == 0.25);
  CHECK(given.transfer.points.back().value == 0.5);
  // Data: DVR from the histogram; an isosurface needs the isovalue.
  const Volume v = Volume::sample(Lattice::cc, {8, 8, 8}, 0.25, {-1, -1, -1},
                                  [](double x, double, double) { return x < 0 ? 0.0 : (x < 0.5 ? 1.0 : 2.0); });
  RenderOptions data;
  data.mode = RenderMode::dvr;
  apply_render_defaults(data, nullptr, &v, false, false, "--iso V");
  CHECK_FALSE(data.bounds);
  CHECK(data.transfer.points.back().value ==
        TransferFunction::from_histogram(v.samples.data(), v.samples.size()).points.back().value);
  RenderOptions iso;
  CHECK_THROWS_MATCHES(apply_render_defaults(iso, nullptr, &v, false, false, "iso="), InvalidArgument,
                       testing::Says(Catch::Contains("needs iso= (the isovalue)")));
}
