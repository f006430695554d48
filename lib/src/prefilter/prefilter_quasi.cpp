// Quasi-interpolation on the device: the FIR of quasi_taps() over the mirror-extended volume.
#include <cmath>

#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "device/context_impl.hpp"
#include "device/launch.hpp"
#include "prefilter/prefilter_detail.hpp"

namespace bccspline::detail {

Volume quasi_interpolate(Context& context, const Volume& samples, const Filter& filter) {
  std::vector<LatticeTap> taps = quasi_taps(filter);
  Volume out = samples;
  if (taps.size() == 1) return out;  // order ≤ 2: the identity

  std::vector<cl_int4> offsets;
  std::vector<float> weights;
  for (const LatticeTap& t : taps) {
    // Offsets in half spacings: lattice vectors are multiples of ½.
    offsets.push_back({{static_cast<int>(std::lround(2 * t.offset[0])), static_cast<int>(std::lround(2 * t.offset[1])),
                        static_cast<int>(std::lround(2 * t.offset[2])), 0}});
    weights.push_back(static_cast<float>(t.weight));
  }
  Context::Impl& cl = detail::impl_of(context);
  cl::Kernel k = cl.kernel(kernels::prefilter_cl, "", "quasi_fir");
  const std::size_t bytes = samples.samples.size() * sizeof(float);
  cl::Buffer in = cl.buffer(CL_MEM_READ_ONLY, bytes, "the samples to prefilter", samples.samples.data());
  cl::Buffer result = cl.buffer(CL_MEM_WRITE_ONLY, bytes, "the quasi-interpolation coefficients");
  cl::Buffer offset_buffer = cl.buffer(CL_MEM_READ_ONLY, offsets.size() * sizeof(cl_int4), "the prefilter taps", offsets.data());
  cl::Buffer weight_buffer = cl.buffer(CL_MEM_READ_ONLY, weights.size() * sizeof(float), "the prefilter weights", weights.data());
  const auto& d = samples.dims;
  set_args(k, in, cl_int4{{d[0], d[1], d[2], samples.sublattices()}},
           cl_int4{{mirror_top(samples.lattice, d[0]), mirror_top(samples.lattice, d[1]),
                    mirror_top(samples.lattice, d[2]), 0}},
           offset_buffer, weight_buffer, static_cast<int>(taps.size()), result);
  run(cl, k, cl::NDRange(d[0], d[1], static_cast<std::size_t>(d[2]) * samples.sublattices()));
  read(cl, result, out.samples, "the quasi-interpolation coefficients");
  return out;
}

}  // namespace bccspline::detail
