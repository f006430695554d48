// convolve_lattice (lattice_convolution.hpp): one loop for float and double samples, kept out
// of the header so that its instantiations stay internal to the library.
#include "prefilter/lattice_convolution.hpp"

#include <cmath>
#include <cstddef>

#include "core/mirror_index.hpp"
#include "core/parallel_for.hpp"

namespace bccspline::detail {
namespace {

template <class Sample>
std::vector<double> convolve(Lattice lattice, const std::array<int, 3>& d, const std::vector<Sample>& v,
                                     const std::vector<LatticeTap>& taps) {
  std::vector<std::array<int, 3>> offsets;  // half spacings: lattice vectors are multiples of ½
  for (const LatticeTap& t : taps)
    offsets.push_back({static_cast<int>(std::lround(2 * t.offset[0])), static_cast<int>(std::lround(2 * t.offset[1])),
                       static_cast<int>(std::lround(2 * t.offset[2]))});
  const int sublattices = lattice == Lattice::bcc ? 2 : 1;
  const std::size_t sub = static_cast<std::size_t>(d[0]) * d[1] * d[2];
  const std::array<int, 3> top{mirror_top(lattice, d[0]), mirror_top(lattice, d[1]), mirror_top(lattice, d[2])};
  std::vector<double> out(v.size());
  parallel_for(sublattices * d[2], [&](int sk) {
    const int s = sk / d[2], k = sk % d[2];
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        double sum = 0.0;
        for (std::size_t t = 0; t < taps.size(); ++t) {
          const int qx = 2 * i + s + offsets[t][0], qy = 2 * j + s + offsets[t][1], qz = 2 * k + s + offsets[t][2];
          const std::size_t at = static_cast<std::size_t>(qx & 1) * sub +
                                 (static_cast<std::size_t>(mirror_half_position(qz, top[2], d[2])) * d[1] +
                                  mirror_half_position(qy, top[1], d[1])) * d[0] +
                                 mirror_half_position(qx, top[0], d[0]);
          sum += taps[t].weight * static_cast<double>(v[at]);
        }
        out[s * sub + (static_cast<std::size_t>(k) * d[1] + j) * d[0] + i] = sum;
      }
  });
  return out;
}

}  // namespace

std::vector<double> convolve_lattice(Lattice lattice, const std::array<int, 3>& dims, const std::vector<float>& v,
                                     const std::vector<LatticeTap>& taps) {
  return convolve(lattice, dims, v, taps);
}

std::vector<double> convolve_lattice(Lattice lattice, const std::array<int, 3>& dims, const std::vector<double>& v,
                                     const std::vector<LatticeTap>& taps) {
  return convolve(lattice, dims, v, taps);
}

}  // namespace bccspline::detail
