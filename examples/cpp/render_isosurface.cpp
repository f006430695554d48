// A shaded isosurface: the Marschner–Lobb-like sphere r = 0.6 of f = 1 − |x| sampled on
// BCC 32³×2, reconstructed by bcc3, cast at 256² and written as a PNG.
//   render_isosurface OUT.png
#include <bccspline/bccspline.hpp>
#include <cmath>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: render_isosurface OUT.png\n");
    return 2;
  }
  try {
    using namespace bccspline;
    Context context;
    const Volume volume = Volume::sample(Lattice::bcc, {32, 32, 32}, 2.0 / 32, {-1, -1, -1},
                                         [](double x, double y, double z) { return 1 - std::sqrt(x * x + y * y + z * z); });
    Renderer renderer(context, Filter::parse("bcc3"), volume);
    RenderOptions options;
    options.width = options.height = 256;
    options.mode = RenderMode::isosurface;
    options.iso_value = 0.4;  // the sphere of radius 0.6
    const RenderResult frame = renderer.render(Camera::orbit(30.0, 20.0, 4.0), options);
    write_image(argv[1], frame.color);
    // The sphere fills the middle of the picture: its centre ray hits.
    const float alpha = frame.color.pixels[frame.color.offset(128, 128) + 3];
    std::printf("%s: %dx%d, %.3f s on the device, centre ray %s\n", argv[1], frame.color.width, frame.color.height,
                frame.seconds, alpha == 1.0f ? "hit" : "missed");
    return alpha == 1.0f ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_isosurface: %s\n", e.what());
    return 1;
  }
}
