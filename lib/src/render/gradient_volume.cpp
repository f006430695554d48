#include "render/gradient_volume.hpp"

#include <array>
#include <cmath>
#include <map>

#include "bccspline/prefilter.hpp"

#include "device/launch.hpp"
#include "kernel_sources.hpp"

namespace bccspline::detail {

cl::Buffer make_gradient_volume(Context::Impl& cl, const Filter& filter, const DeviceVolume& samples,
                                const Volume& volume, const std::string& build_options,
                                const std::function<std::vector<float>(const Volume& impulse)>& lattice_gradients,
                                bool interleaved) {
  // An impulse's response reaches the filter's half width, plus ½ for the central differences'
  // offset and one more for a table's band: R lattice units each way, and the impulse at the
  // centre of a volume of 2R + 1 samples a side, whose edges the response never reaches (so the
  // clamping there changes nothing).
  const int reach = static_cast<int>(std::ceil(filter.half_width())) + 2;
  const int side = 2 * reach + 1;
  const int sublattices = volume.sublattices();
  Volume impulse;
  impulse.lattice = volume.lattice;
  impulse.dims = {side, side, side};
  impulse.spacing = volume.spacing;
  impulse.origin = volume.origin;

  // The stencil as offsets o (units of h, lattice vectors) from an output sample p to the samples
  // p + o it weighs, per output sub-lattice. The gradient stencil S comes from the impulses; it is
  // then convolved with the filter's quasi-interpolation prefilter Q (quasi_taps: the identity for
  // filters of order ≤ 2), so that G = Σ (Q * g)(p) φ(x − p) reproduces the lattice gradients'
  // polynomials instead of smoothing them by φ once more: a sharper G for the cubic filters.
  using Offset = std::array<int, 4>;  // 2·o (integers on both lattices) and the output sub-lattice
  std::map<Offset, std::array<double, 3>> gradient_taps;
  const std::size_t n = impulse.size(), sub = impulse.points_per_sublattice();
  for (int source = 0; source < sublattices; ++source) {
    impulse.samples.assign(n, 0.0f);
    impulse.samples[impulse.index(source, reach, reach, reach)] = 1.0f;
    const std::vector<float> g = lattice_gradients(impulse);
    for (std::size_t p = 0; p < n; ++p) {
      if (g[p] == 0.0f && g[n + p] == 0.0f && g[2 * n + p] == 0.0f) continue;
      const int s = static_cast<int>(p / sub), r = static_cast<int>(p % sub);
      const int i = r % side, j = (r / side) % side, k = r / (side * side);
      // Output sample (s, i, j, k) weighs the impulse's sample (source, reach, reach, reach).
      const Offset o{2 * (reach - i) + source - s, 2 * (reach - j) + source - s, 2 * (reach - k) + source - s, s};
      gradient_taps[o] = {g[p], g[n + p], g[2 * n + p]};
    }
  }
  std::map<Offset, std::array<double, 3>> composed;
  for (const LatticeTap& q : quasi_taps(filter)) {
    const std::array<int, 3> dq{static_cast<int>(std::lround(2 * q.offset[0])), static_cast<int>(std::lround(2 * q.offset[1])),
                                static_cast<int>(std::lround(2 * q.offset[2]))};
    for (const auto& [o, w] : gradient_taps) {
      // Q reads g at p + o_q, whose stencil is that of its own sub-lattice o[3]: p's sub-lattice
      // differs from it where o_q is half-integral.
      const int s = sublattices == 2 ? (o[3] + (dq[0] & 1)) % 2 : 0;
      std::array<double, 3>& c = composed[Offset{o[0] + dq[0], o[1] + dq[1], o[2] + dq[2], s}];
      for (int a = 0; a < 3; ++a) c[a] += q.weight * w[a];
    }
  }
  std::vector<std::vector<cl_int4>> taps(sublattices);
  std::vector<std::vector<cl_float4>> weights(sublattices);
  for (const auto& [o, w] : composed) {
    const int s = o[3], source = sublattices == 2 ? (s + (o[0] & 1)) % 2 : 0;  // half-integral: the other one
    // The source's index: p's position (i, j, k) + s/2, plus o, less source/2.
    auto index_offset = [&](int twice) { return (twice + s - source) / 2; };
    taps[s].push_back(cl_int4{{index_offset(o[0]), index_offset(o[1]), index_offset(o[2]), source}});
    weights[s].push_back(cl_float4{{static_cast<float>(w[0]), static_cast<float>(w[1]), static_cast<float>(w[2]), 0.0f}});
  }
  std::vector<cl_int4> all_taps;
  std::vector<cl_float4> all_weights;
  std::vector<cl_int> first{0};
  for (int s = 0; s < sublattices; ++s) {
    all_taps.insert(all_taps.end(), taps[s].begin(), taps[s].end());
    all_weights.insert(all_weights.end(), weights[s].begin(), weights[s].end());
    first.push_back(static_cast<cl_int>(all_taps.size()));
  }
  if (all_taps.empty()) {  // a constant-zero gradient (never for a continuous filter): one zero tap
    all_taps.push_back(cl_int4{{0, 0, 0, 0}});
    all_weights.push_back(cl_float4{{0.0f, 0.0f, 0.0f, 0.0f}});
  }

  const std::size_t total = volume.size();
  cl::Buffer tap_buffer = cl.buffer(CL_MEM_READ_ONLY, all_taps.size() * sizeof(cl_int4), "the gradient stencil's taps",
                                    all_taps.data());
  cl::Buffer weight_buffer = cl.buffer(CL_MEM_READ_ONLY, all_weights.size() * sizeof(cl_float4),
                                       "the gradient stencil's weights", all_weights.data());
  cl::Buffer first_buffer =
      cl.buffer(CL_MEM_READ_ONLY, first.size() * sizeof(cl_int), "the gradient stencil's ranges", first.data());
  cl::Buffer out = cl.buffer(CL_MEM_READ_WRITE, (interleaved ? 4 : 3) * total * sizeof(float), "the gradient volume");
  cl::Kernel k = cl.kernel(kernels::gradient_volume_cl, build_options, "stencil_gradients");
  set_args(k, samples.samples, samples.dims, static_cast<cl_int>(sublattices), tap_buffer, weight_buffer, first_buffer,
           static_cast<cl_int>(interleaved ? 1 : 0), out);
  run(cl, k, point_range(total), point_group(), "making the gradient volume");
  check(cl.queue.finish(), "making the gradient volume");
  return out;
}

}  // namespace bccspline::detail
