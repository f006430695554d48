#include <OpenImageIO/imageio.h>
#include <cstdio>
#include <cstdlib>
#include <vector>
// Writes the reference images oiio-*.png and oiio-*.exr of test_image_files.py through
// OpenImageIO, with the settings of lib/src/io/image_io.cpp (8-bit PNG, values clamped and
// rounded; ZIP-compressed float EXR). Not built by CMake; made once by hand:
//   c++ -O1 make_oiio_images.cpp -o make_oiio_images $(pkg-config --cflags --libs OpenImageIO)
//   make_oiio_images RAW WIDTH HEIGHT CHANNELS OUT.{png,exr}
// with RAW the float32 samples of test_image_files.golden(CHANNELS) (19 × 7); the
// oiio-*.png.npy files hold what OpenImageIO's read_image gives for each PNG.
int main(int argc, char** argv) {
  int W = atoi(argv[2]), H = atoi(argv[3]), C = atoi(argv[4]);
  std::string path = argv[5]; bool png = path.substr(path.size() - 4) == ".png";
  std::vector<float> p(size_t(W) * H * C);
  FILE* f = std::fopen(argv[1], "rb"); std::fread(p.data(), 4, p.size(), f); std::fclose(f);
  OIIO::ImageSpec spec(W, H, C, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  if (!png) spec.attribute("compression", "zip");
  auto out = OIIO::ImageOutput::create(path); out->open(path, spec);
  if (png) {
    std::vector<unsigned char> b(p.size());
    for (size_t i = 0; i < p.size(); ++i) { float v = std::isnan(p[i]) ? 0.f : std::min(1.f, std::max(0.f, p[i])); b[i] = (unsigned char)std::lround(v * 255.0f); }
    out->write_scanlines(0, H, 0, OIIO::TypeDesc::UINT8, b.data());
  } else out->write_scanlines(0, H, 0, OIIO::TypeDesc::FLOAT, p.data());
  out->close();
}
