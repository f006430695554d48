// bccspline: the command-line program of libbccspline.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bccspline/bccspline.hpp"
#include "commands.hpp"

namespace {

const char* const kUsage =
    "usage: bccspline <command> [options]\n"
    "\n"
    "commands:\n"
    "  devices                         list every OpenCL platform and device\n"
    "  filters [--table-size N]        every filter: support, neighbours, table bytes and time,\n"
    "                                  integral, partition of unity, table accuracy\n"
    "  kernel --filter F [--table-size N] [--method automatic|exact|fft] x,y,z [x,y,z ...]\n"
    "                                  the filter's value at each point, from its table\n"
    "  error --signal S --filter F --resolution N [--lattice bcc|cc] [--json]\n"
    "                                  error figures of one reconstruction (CONVENTIONS.md)\n"
    "  error --table [--signal S] [--json]\n"
    "                                  the paper's comparison: bcc1, box-linear, bcc3, box-cubic\n"
    "                                  at N = 32, 64, 96 and cc1, cc3 at equal sample count\n"
    "      (also: --points P, --seed S; defaults 200000 and 20081;\n"
    "       --gradient central|analytic: ∇f̃ by central differences (default) or from the\n"
    "       derivative table; --precise: double precision on the host, kernel error < 1e-8;\n"
    "       --prefilter none|interp|quasi: plain, interpolating or quasi-interpolating\n"
    "       reconstruction, default none; --neighbours table|filter: visit every lattice\n"
    "       point with a non-zero table weight (default) or only those in the support)\n"
    "  error --filter F1,F2,... --resolution N1,N2,... [--json]\n"
    "                                  a convergence series: every filter at every N, with orders;\n"
    "                                  CC filters at M = round(2^(1/3) N), the equal sample count\n"
    "  reconstruct --signal S --resolution N --filter F [--lattice bcc|cc] [--precise]\n"
    "              [--neighbours table|filter] x,y,z [x,y,z ...]\n"
    "                                  f̃ at each point: x y z value\n"
    "  info FILE [raw options]         lattice, dims, spacing, origin, sample count, min, max, mean\n"
    "  convert IN -o OUT.nrrd [raw options]\n"
    "                                  read any supported volume, write it as NRRD\n"
    "  downsample IN --to bcc [--factor F] -o OUT.nrrd [raw options]\n"
    "                                  ideal FCC low-pass, then the BCC samples of spacing F·H\n"
    "                                  (F even, default 2): X/F×Y/F×Z/F×2\n"
    "  downsample IN --to cc --size X,Y,Z -o OUT.nrrd [raw options]\n"
    "                                  ideal cube low-pass onto a coarser CC grid, same extent\n"
    "      volume files: .nii, .nii.gz (NIfTI-1), .nrrd, .nhdr; raw options:\n"
    "      --dims X,Y,Z --type uint8|uint16|int16|float32 [--endian little|big] [--spacing H]\n"
    "  render (--signal S --resolution N | --volume FILE [raw options]) --filter F\n"
    "         [--mode iso|dvr] [--iso V] [--size W[xH]] [--step S] [--transfer FILE]\n"
    "         [camera options] -o IMAGE [--error-image IMAGE] [--depth-image IMAGE.exr]\n"
    "         [--prefilter none|interp|quasi] [--gradient central|analytic] [--no-skipping]\n"
    "         [--devices all]\n"
    "                                  ray-cast an isosurface or a volume rendering (.png/.exr)\n"
    "      camera: [--projection perspective|orthographic] [--fov DEG] [--view-height H]\n"
    "      --position X,Y,Z [--look-at X,Y,Z] [--up X,Y,Z] | --azimuth A --elevation E --distance D\n"
    "  figures -o DIR [--size N] [--points P] [--prefilter P] [--brain-iso V] [--no-brain]\n"
    "                                  the paper's Figures 4-6, the CC sheet, table.md/json\n"
    "  version                         print the library version\n"
    "\n"
    "common options:\n"
    "  --device SEL   <platform substring>[:<device index or name substring>]\n"
    "                 (default: $BCCSPLINE_DEVICE, else PoCL's CPU device, else the first)\n"
    "  --quiet        no progress display\n"
    "  --table-size N kernel table resolution (even, 16 ... 512; default 256)\n"
    "  --method M     table method: automatic, exact or fft\n"
    "\n"
    "filters: bcc0 ... bcc5, box-linear, box-cubic, cc0 ... cc3\n"
    "signals: ml (Marschner-Lobb), gauss, sphere, linear\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  std::string command = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "devices") return bccspline::cli::run_devices(args);
    if (command == "filters") return bccspline::cli::run_filters(args);
    if (command == "kernel") return bccspline::cli::run_kernel(args);
    if (command == "info") return bccspline::cli::run_info(args);
    if (command == "convert") return bccspline::cli::run_convert(args);
    if (command == "downsample") return bccspline::cli::run_downsample(args);
    if (command == "error") return bccspline::cli::run_error(args);
    if (command == "reconstruct") return bccspline::cli::run_reconstruct(args);
    if (command == "render") return bccspline::cli::run_render(args);
    if (command == "figures") return bccspline::cli::run_figures(args);
    if (command == "version" || command == "--version") {
      std::printf("bccspline %s\n", bccspline::version().c_str());
      return 0;
    }
    std::fprintf(stderr, "bccspline: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const bccspline::Error& e) {
    std::fprintf(stderr, "bccspline %s: error: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bccspline %s: unexpected error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
