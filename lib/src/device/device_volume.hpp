#pragma once
#include <algorithm>

#include "bccspline/error.hpp"
#include "bccspline/filter.hpp"
#include "bccspline/volume.hpp"
#include "device/context_impl.hpp"
#include "filter/lattice_check.hpp"

namespace bccspline::detail {

// A volume on the device as the reconstruction kernels of cl/ take it (reconstruct_at and its
// kin): the samples, dims = (X, Y, Z, 0) and origin_h = (origin, h). Checks the volume and that
// `filter` reconstructs its lattice.
struct DeviceVolume {
  cl::Buffer samples;
  cl_int4 dims{};
  cl_float4 origin_h{};

  DeviceVolume() = default;
  DeviceVolume(Context::Impl& cl, const Volume& volume, const Filter& filter) {
    volume.validate();
    require_lattice(filter, volume.lattice);
    samples = cl.buffer(CL_MEM_READ_ONLY, volume.samples.size() * sizeof(float), "the volume samples",
                        volume.samples.data());
    dims = {{volume.dims[0], volume.dims[1], volume.dims[2], 0}};
    origin_h = {{static_cast<float>(volume.origin[0]), static_cast<float>(volume.origin[1]),
                 static_cast<float>(volume.origin[2]), static_cast<float>(volume.spacing)}};
  }
};

// The global size of a kernel with one work-item per point: a multiple of 64, since PoCL cannot
// run non-uniform work-groups (the kernels skip g ≥ count). Throws Error for more points than
// a kernel's uint count can address.
inline constexpr std::size_t kPointGroup = 64;
inline cl::NDRange point_range(std::size_t count, std::size_t points_per_item = 1) {
  if (count > 0xffffffffu) throw InvalidArgument("too many points for one reconstruction call");
  const std::size_t items = (count + points_per_item - 1) / points_per_item;
  return cl::NDRange(std::max<std::size_t>(kPointGroup, (items + kPointGroup - 1) / kPointGroup * kPointGroup));
}
// The work-group of those kernels, given explicitly: left to PoCL, it picks groups of thousands
// of work-items, whose private arrays (candidates, lanes; six reconstructions for a gradient) it
// keeps on a worker thread's stack, which overflowed for bcc4 at 200 000 points.
inline cl::NDRange point_group() { return cl::NDRange(kPointGroup); }

}  // namespace bccspline::detail
