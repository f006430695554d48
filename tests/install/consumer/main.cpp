// Uses an installed libbccspline through its umbrella header only; built both through
// find_package(bccspline) and through pkg-config by ../run_consumer.sh. It reconstructs the
// linear signal from BCC samples with bcc1 on the default device (PoCL's CPU device in the
// test suite), which bcc1 reproduces to the accuracy of its table.
#include <bccspline/bccspline.hpp>

#include <cmath>
#include <exception>
#include <iostream>

int main() {
  try {
    std::cout << "bccspline " << bccspline::version() << '\n';
    const bccspline::Filter filter = bccspline::Filter::parse("bcc1");
    const bccspline::Signal signal = bccspline::Signal::parse("linear");
    bccspline::Context context;
    bccspline::Volume volume = bccspline::sample_signal(context, signal, bccspline::signal_grid(filter, 16));
    bccspline::KernelTable table = bccspline::tabulate(context, filter);
    bccspline::Reconstructor reconstructor(context, table, volume);
    const bccspline::Point p{0.1f, -0.2f, 0.3f};
    const double value = reconstructor.values({p})[0];
    const double expected = signal.value({p[0], p[1], p[2]});
    std::cout << "bcc1 at (0.1, -0.2, 0.3): " << value << " (signal " << expected << ")\n";
    if (!(std::fabs(value - expected) < 1e-2)) {
      std::cerr << "bcc1 does not reproduce the linear signal\n";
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
