#include "fft_tabulation.hpp"

#include <array>
#include <chrono>
#include <cmath>

#include "bccspline/error.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "filter_program.hpp"

namespace bccspline::detail {

// The truncated octahedron's tiling as the spectrum kernel reads it: the six generators, then
// for each tile the signs σ_l of its centre Σ_{l∉B} σ_l g_l/2, its edge mask and its volume.
std::vector<float> packed_tiles() {
  const auto& g = truncated_octahedron::generators();
  std::vector<float> packed;
  for (const auto& v : g)
    for (double c : v) packed.push_back(static_cast<float>(c));
  auto same = [](const truncated_octahedron::Vec3& a, const truncated_octahedron::Vec3& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) < 1e-12;
  };
  for (const auto& tile : truncated_octahedron::tiling()) {
    std::array<int, 6> edge{}, others{};
    int n_others = 0;
    for (int l = 0; l < 6; ++l) {
      for (const auto& e : tile.edges)
        if (same(e, g[l])) edge[l] = 1;
      if (!edge[l]) others[n_others++] = l;
    }
    if (n_others != 3) throw Error("internal: a truncated-octahedron tile is not spanned by three generators");
    std::array<float, 6> sigma{};
    bool found = false;
    for (int signs = 0; signs < 8 && !found; ++signs) {
      truncated_octahedron::Vec3 c{0, 0, 0};
      for (int o = 0; o < 3; ++o)
        for (int d = 0; d < 3; ++d) c[d] += ((signs >> o) & 1 ? 0.5 : -0.5) * g[others[o]][d];
      if (same(c, tile.centre)) {
        found = true;
        for (int o = 0; o < 3; ++o) sigma[others[o]] = (signs >> o) & 1 ? 1.0f : -1.0f;
      }
    }
    if (!found) throw Error("internal: a truncated-octahedron tile centre is not a half-sum of generators");
    for (float v : sigma) packed.push_back(v);
    for (int v : edge) packed.push_back(static_cast<float>(v));
    packed.push_back(static_cast<float>(tile.volume));
  }
  return packed;
}


std::vector<float> run_fft_tabulation(Context::Impl& cl, const Filter& filter, const FftTabulation& job,
                                      double& seconds) {
  const int R = job.resolution;
  const double B = job.half_width;
  const std::size_t grid_points = static_cast<std::size_t>(R) * R * R;
  const std::string what = std::string(job.what) + " of " + filter.name();

  // Build everything before the clock starts: compilation is reported apart.
  cl::Kernel spectrum = cl.kernel("spectrum.cl", kernels::spectrum_cl, filter_build_options(filter), job.spectrum_kernel);
  cl::Kernel tabulate = cl.kernel("tabulate.cl", kernels::tabulate_cl, "", job.tabulate_kernel);
  FftPlan& plan = cl.fft_plan({R, R, R});

  auto start = std::chrono::steady_clock::now();
  cl::Buffer grid = cl.buffer(CL_MEM_READ_WRITE, grid_points * 2 * sizeof(float),
                              "the " + std::to_string(R) + "³ spectrum grid of the " + what);
  std::vector<float> tiles = packed_tiles();
  cl::Buffer tile_buffer = cl.buffer(CL_MEM_READ_ONLY, tiles.size() * sizeof(float),
                                     "the truncated-octahedron tiles", tiles.data());
  cl::Buffer table = cl.buffer(CL_MEM_WRITE_ONLY, job.table_size * sizeof(float), "the " + what);

  // Frequency spacing: the grid's spatial period is the bounding box width 2B′.
  spectrum.setArg(0, grid);
  spectrum.setArg(1, R);
  spectrum.setArg(2, static_cast<float>(M_PI / B));
  spectrum.setArg(3, tile_buffer);
  spectrum.setArg(4, static_cast<int>(truncated_octahedron::tiling().size()));
  check(cl.queue.enqueueNDRangeKernel(spectrum, cl::NullRange, cl::NDRange(R / 2 + 1, R / 2 + 1, R / 2 + 1)),
        "evaluating the spectrum for the " + what);

  plan.backward(cl.queue, grid);

  cl_uint a = 0;
  tabulate.setArg(a++, grid);
  tabulate.setArg(a++, R);
  tabulate.setArg(a++, static_cast<float>(1.0 / std::pow(2.0 * B, 3)));
  for (int v : job.layout_arguments) tabulate.setArg(a++, v);
  tabulate.setArg(a++, table);
  check(cl.queue.enqueueNDRangeKernel(tabulate, cl::NullRange, job.tabulate_range), "tabulating the " + what);

  std::vector<float> values(job.table_size);
  check(cl.queue.enqueueReadBuffer(table, CL_TRUE, 0, values.size() * sizeof(float), values.data()),
        "reading the " + what);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return values;
}

}  // namespace bccspline::detail
