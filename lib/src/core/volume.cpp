#include "bccspline/volume.hpp"

#include "core/allocate.hpp"

#include <cmath>

#include "bccspline/error.hpp"

namespace bccspline {

std::array<double, 3> Volume::position(int s, int i, int j, int k) const {
  double offset = 0.5 * s;
  return {origin[0] + spacing * (i + offset), origin[1] + spacing * (j + offset),
          origin[2] + spacing * (k + offset)};
}

void Volume::validate() const {
  for (int d : dims)
    if (d <= 0)
      throw InvalidArgument("volume dimensions must be positive (got " + std::to_string(dims[0]) + "×" +
                  std::to_string(dims[1]) + "×" + std::to_string(dims[2]) + ")");
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw InvalidArgument("volume spacing must be a positive finite number");
  if (samples.size() != size())
    throw InvalidArgument("volume holds " + std::to_string(samples.size()) + " samples but its dimensions need " +
                std::to_string(size()));
}

Volume Volume::sample(Lattice lattice, std::array<int, 3> dims, double spacing,
                      std::array<double, 3> origin,
                      const std::function<double(double, double, double)>& f) {
  Volume v;
  v.lattice = lattice;
  v.dims = dims;
  v.spacing = spacing;
  v.origin = origin;
  v.samples.assign(0, 0.0f);
  for (int d : dims)
    if (d <= 0) {
      v.validate();  // throws with the message for bad dimensions
    }
  detail::resize(v.samples, v.size(), "the volume's samples");
  for (int s = 0; s < v.sublattices(); ++s)
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          auto p = v.position(s, i, j, k);
          v.samples[v.index(s, i, j, k)] = static_cast<float>(f(p[0], p[1], p[2]));
        }
  v.validate();
  return v;
}

}  // namespace bccspline
