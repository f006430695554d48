#include <chrono>
#include <array>
#include <cmath>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "bccspline/reference.hpp"
#include "bccspline/table.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "bccspline/version.hpp"
#include "context_impl.hpp"
#include "filter_program.hpp"
#include "packed_tiles.hpp"
#include "table_cache.hpp"
#include "trilinear.hpp"

namespace bccspline {

std::string to_string(TableMethod method) {
  switch (method) {
    case TableMethod::automatic:
      return "automatic";
    case TableMethod::exact:
      return "exact";
    case TableMethod::fft:
      return "fft";
  }
  return "?";
}

TableMethod parse_table_method(const std::string& name) {
  if (name == "automatic" || name == "auto") return TableMethod::automatic;
  if (name == "exact") return TableMethod::exact;
  if (name == "fft") return TableMethod::fft;
  throw Error("unknown table method '" + name + "' (expected automatic, exact or fft)");
}

void validate(const TableOptions& options) { TableLayout(options.resolution, 1.0); }

TableMethod resolve_table_method(const Filter& filter, const TableOptions& options) {
  validate(options);
  switch (options.method) {
    case TableMethod::automatic:
      return filter.has_exact_spatial_form() ? TableMethod::exact : TableMethod::fft;
    case TableMethod::exact:
      if (!filter.has_exact_spatial_form())
        throw Error("filter " + filter.name() +
                    " has no exact spatial form (only bcc0, bcc1, box-linear and cc<n> do); use --method fft");
      return TableMethod::exact;
    case TableMethod::fft:
      return TableMethod::fft;
  }
  return TableMethod::fft;
}

double KernelTable::lookup(const std::array<double, 3>& y) const {
  return detail::trilinear_lookup(layout, values, y);
}

namespace detail {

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

}  // namespace detail

namespace {

using detail::packed_tiles;

KernelTable tabulate_by_fft(Context::Impl& cl, const Filter& filter, const TableLayout& layout) {
  const int R = layout.resolution();
  const double B = layout.half_width();
  const std::size_t grid_points = static_cast<std::size_t>(R) * R * R;
  const std::string options = detail::filter_build_options(filter);

  // Build everything before the clock starts: compilation is reported apart.
  cl::Kernel spectrum = cl.kernel("spectrum.cl", kernels::spectrum_cl, options, "filter_spectrum");
  cl::Kernel tabulate = cl.kernel("tabulate.cl", kernels::tabulate_cl, "", "tabulate_from_grid");
  detail::FftPlan& plan = cl.fft_plan({R, R, R});

  auto start = std::chrono::steady_clock::now();
  cl::Buffer grid = cl.buffer(CL_MEM_READ_WRITE, grid_points * 2 * sizeof(float),
                              "the " + std::to_string(R) + "³ spectrum grid of " + filter.name());
  std::vector<float> tiles = packed_tiles();
  cl::Buffer tile_buffer = cl.buffer(CL_MEM_READ_ONLY, tiles.size() * sizeof(float),
                                     "the truncated-octahedron tiles", tiles.data());
  cl::Buffer table = cl.buffer(CL_MEM_WRITE_ONLY, layout.size() * sizeof(float),
                               "the kernel table of " + filter.name());

  // Frequency spacing: the grid's spatial period is the bounding box width 2B.
  const float step = static_cast<float>(M_PI / B);
  spectrum.setArg(0, grid);
  spectrum.setArg(1, R);
  spectrum.setArg(2, step);
  spectrum.setArg(3, tile_buffer);
  spectrum.setArg(4, static_cast<int>(truncated_octahedron::tiling().size()));
  detail::check(cl.queue.enqueueNDRangeKernel(spectrum, cl::NullRange, cl::NDRange(R / 2 + 1, R / 2 + 1, R / 2 + 1)),
                "evaluating the spectrum of " + filter.name());

  plan.backward(cl.queue, grid);

  const int half = R / 2;
  const float scale = static_cast<float>(1.0 / std::pow(2.0 * B, 3));
  tabulate.setArg(0, grid);
  tabulate.setArg(1, R);
  tabulate.setArg(2, scale);
  tabulate.setArg(3, table);
  detail::check(cl.queue.enqueueNDRangeKernel(tabulate, cl::NullRange, cl::NDRange(half + 1, half + 2, half + 3)),
                "tabulating " + filter.name());

  KernelTable result{filter, TableMethod::fft, layout, std::vector<float>(layout.size()), 0.0};
  detail::check(cl.queue.enqueueReadBuffer(table, CL_TRUE, 0, layout.size() * sizeof(float), result.values.data()),
                "reading the kernel table of " + filter.name());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

namespace {

KernelTable compute_table(Context& context, const Filter& filter, TableMethod method, const TableLayout& layout) {
  if (method == TableMethod::fft) return tabulate_by_fft(context.impl(), filter, layout);

  // Exact spatial forms are evaluated on the host in double precision (the bcc1 overlap volume
  // needs polytope clipping, which has no place in a kernel), then rounded to float.
  auto start = std::chrono::steady_clock::now();
  reference::Table exact = reference::tabulate(filter, {layout.resolution(), TableMethod::exact});
  KernelTable result{filter, TableMethod::exact, layout,
                     std::vector<float>(exact.values.begin(), exact.values.end()), 0.0};
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

KernelTable tabulate(Context& context, const Filter& filter, const TableOptions& options) {
  TableMethod method = resolve_table_method(filter, options);
  TableLayout layout(options.resolution, filter.half_width());
  // The cache is looked at before any program is built or FFT plan baked: a warm start
  // skips the compilation too.
  std::optional<std::filesystem::path> file;
  if (options.use_cache) {
    if (auto directory = detail::table_cache_directory())
      file = detail::table_cache_file(*directory, filter, method, options.resolution, version());
  }
  if (file) {
    auto start = std::chrono::steady_clock::now();
    if (auto cached = detail::read_cached_table(*file, filter, method, layout, version())) {
      cached->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return std::move(*cached);
    }
  }
  KernelTable table = compute_table(context, filter, method, layout);
  if (file) detail::write_cached_table(*file, table, version());
  return table;
}

}  // namespace bccspline
