// Uses an installed libbccspline through its umbrella header only; built both through
// find_package(bccspline) and through pkg-config by ../run_consumer.sh. It samples a linear
// function on a BCC lattice and reconstructs it with bcc1 on the default device (PoCL's CPU
// device in the test suite), which bcc1 reproduces to the accuracy of its table.
#include <bccspline/bccspline.hpp>

#include <cmath>
#include <exception>
#include <iostream>

namespace {

double linear(double x, double y, double z) { return 0.5 + 0.2 * x - 0.3 * y + 0.4 * z; }

}  // namespace

int main() {
  try {
    std::cout << "bccspline " << bccspline::version() << '\n';
    const bccspline::Filter filter = bccspline::Filter::parse("bcc1");
    bccspline::Context context;
    // BCC 21³×2 with spacing 1/8 from −1.25: [−1, 1]³ and two spacings of margin on each side,
    // beyond the reach of bcc1's support from any point of the cube.
    const bccspline::Volume volume =
        bccspline::Volume::sample(bccspline::Lattice::bcc, {21, 21, 21}, 0.125, {-1.25, -1.25, -1.25}, linear);
    bccspline::KernelTable table = bccspline::tabulate(context, filter);
    bccspline::Reconstructor reconstructor(context, table, volume);
    const bccspline::Point p{0.1f, -0.2f, 0.3f};
    const double value = reconstructor.values({p})[0];
    const double expected = linear(p[0], p[1], p[2]);
    std::cout << "bcc1 at (0.1, -0.2, 0.3): " << value << " (exact " << expected << ")\n";
    if (!(std::fabs(value - expected) < 1e-2)) {
      std::cerr << "bcc1 does not reproduce the linear function\n";
      return 1;
    }
  } catch (const bccspline::DeviceError& e) {
    std::cerr << "device error (status " << e.status() << "): " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
