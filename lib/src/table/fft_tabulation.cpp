#include "table/fft_tabulation.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bccspline/error.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "device/launch.hpp"
#include "filter/filter_program.hpp"

namespace bccspline::detail {

// The truncated octahedron's tiling as the spectrum kernel reads it: the six generators, then
// for each tile the signs σ_l of its centre Σ_{l∉B} σ_l g_l/2, its edge mask and its volume.
std::vector<float> packed_tiles() {
  const auto& g = truncated_octahedron::generators();
  std::vector<float> packed;
  for (const auto& v : g)
    for (double c : v) {
      // The spectrum kernel builds the phases ω·g_l/2 from the axis phases of ω_d/8.
      if (c != 0.0 && std::abs(c) != 0.25) throw InvalidArgument("internal: a generator component is not 0 or ±¼");
      packed.push_back(static_cast<float>(c));
    }
  auto same = [](const Vec3& a, const Vec3& b) {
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
    if (n_others != 3) throw InvalidArgument("internal: a truncated-octahedron tile is not spanned by three generators");
    std::array<float, 6> sigma{};
    bool found = false;
    for (int signs = 0; signs < 8 && !found; ++signs) {
      Vec3 c{0, 0, 0};
      for (int o = 0; o < 3; ++o)
        for (int d = 0; d < 3; ++d) c[d] += ((signs >> o) & 1 ? 0.5 : -0.5) * g[others[o]][d];
      if (same(c, tile.centre)) {
        found = true;
        for (int o = 0; o < 3; ++o) sigma[others[o]] = (signs >> o) & 1 ? 1.0f : -1.0f;
      }
    }
    if (!found) throw InvalidArgument("internal: a truncated-octahedron tile centre is not a half-sum of generators");
    for (float v : sigma) packed.push_back(v);
    for (int v : edge) packed.push_back(static_cast<float>(v));
    packed.push_back(static_cast<float>(tile.volume));
  }
  return packed;
}

std::string spectrum_build_options(const Filter& filter) {
  std::string options = filter_build_options(filter);
  if (filter.family() != Filter::Family::bcc_spline) return options;
  // The tiling, compiled into the BCC spectrum kernels (cl/spectrum.cl).
  options += " -DTO_TILES=" + std::to_string(truncated_octahedron::tiling().size()) + " -DTO_GEOMETRY=";
  const std::vector<float> tiles = packed_tiles();
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    char number[32];
    std::snprintf(number, sizeof number, "%s%.9ef", i ? "," : "", tiles[i]);
    options += number;
  }
  return options;
}

std::vector<float> run_fft_tabulation(Context::Impl& cl, const Filter& filter, const FftTabulation& job,
                                      double& seconds) {
  const int R = job.resolution, H = R / 2;
  const double B = job.half_width;
  // Every pass of the octant transform (cl/octant_transform.cl) takes (R/2 + 1)² half-spectra of
  // R/2 + 1 complex values to as many lines of R reals.
  const int lines = (H + 1) * (H + 1);
  const std::string what = std::string(job.what) + " of " + filter.name();

  // Build everything before the clock starts: compilation is reported apart.
  cl::Kernel spectrum = cl.kernel(kernels::spectrum_cl, spectrum_build_options(filter), job.spectrum_kernel);
  cl::Kernel gather = cl.kernel(kernels::octant_transform_cl, "", "gather_next_axis");
  cl::Kernel tabulate = cl.kernel(kernels::tabulate_cl, "", job.tabulate_kernel);
  FftPlan& plan = cl.fft_line_plan(R, lines);

  auto start = std::chrono::steady_clock::now();
  const std::string lines_text = std::to_string(lines) + " lines for the " + what;
  cl::Buffer spectra = cl.buffer(CL_MEM_READ_WRITE, static_cast<std::size_t>(lines) * (H + 1) * 2 * sizeof(float),
                                 "the half-spectra of " + lines_text);
  cl::Buffer real = cl.buffer(CL_MEM_READ_WRITE, static_cast<std::size_t>(lines) * R * sizeof(float),
                              "the real " + lines_text);
  const double step = M_PI / B;
  std::vector<float> trig;  // see cl/spectrum.cl: cos, sin of f·step·n for f = 1/8, 1/4, 1/2
  for (int n = 0; n <= H; ++n)
    for (double f : {0.125, 0.25, 0.5}) {
      trig.push_back(static_cast<float>(std::cos(f * step * n)));
      trig.push_back(static_cast<float>(std::sin(f * step * n)));
    }
  cl::Buffer trig_buffer = cl.buffer(CL_MEM_READ_ONLY, trig.size() * sizeof(float), "the axis phases", trig.data());
  cl::Buffer table = cl.buffer(CL_MEM_WRITE_ONLY, job.table_size * sizeof(float), "the " + what);

  // Frequency spacing: the grid's spatial period is the bounding box width 2B′.
  set_args(spectrum, spectra, R, static_cast<float>(step), trig_buffer);
  // R/2 + 1 is odd: round the ranges up (PoCL would otherwise pick tiny work-groups).
  const int octant_x = (H + 1 + 15) / 16 * 16;
  run(cl, spectrum, cl::NDRange(octant_x, H + 1, H + 1), "evaluating the spectrum for the " + what);
  plan.backward(cl.queue, spectra, real);  // along x: line (ky, kz), output m_x

  // Along y: line (m_x, kz) from (kz, ky, m_x); then along z: line (m_x, m_y) from (kz, m_x, m_y).
  const int line_stride = R, plane_stride = (H + 1) * R;
  auto next_axis = [&](int stride_a, int stride_b, int stride_k, const char* axis) {
    set_args(gather, real, spectra, R, stride_a, stride_b, stride_k);  // all of them: a pass is cheap
    run(cl, gather, cl::NDRange(octant_x, H + 1, H + 1), std::string("gathering the ") + axis + " lines of the " + what);
    plan.backward(cl.queue, spectra, real);
  };
  next_axis(1, plane_stride, line_stride, "y");
  next_axis(line_stride, 1, plane_stride, "z");

  cl_uint a = set_args(tabulate, real, R, static_cast<float>(1.0 / std::pow(2.0 * B, 3)));
  for (int v : job.layout_arguments) set_arg(tabulate, a++, v);
  set_arg(tabulate, a, table);
  run(cl, tabulate, job.tabulate_range, "tabulating the " + what);

  std::vector<float> values(job.table_size);
  read(cl, table, values, "the " + what);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return values;
}

}  // namespace bccspline::detail
