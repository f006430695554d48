#pragma once
// f̃ at points that stay on the device, one kernel launch a pass: what the kernel methods are
// timed with (the method choice, method/method_measurement.hpp, and the bench), so that the
// figure is the kernel's alone, as a ray caster calling reconstruct_at inside its own kernel sees
// it, and not the transfer of points and values that Reconstructor::values() adds.
#include <memory>
#include <vector>

#include "bccspline/reconstruct.hpp"
#include "device/context_impl.hpp"
#include "exact/exact_data.hpp"

namespace bccspline::detail {

class ResidentReconstruction {
 public:
  // The table method: reconstruct_values of cl/reconstruct.cl as Reconstructor sets it (or
  // `kernel` of `source`, which takes the same arguments: the bench's candidate-box loop).
  ResidentReconstruction(Context::Impl& cl, const KernelTable& table, const Volume& volume,
                         const std::vector<Point>& points, const KernelSource* source = nullptr,
                         const char* kernel = "reconstruct_values");
  // The exact method: exact_values of cl/reconstruct_exact.cl as Reconstructor sets it, from
  // `data` where given (a filter's data form in place of its generated header, to compare them);
  // per_neighbour: the per-neighbour sum where the filter has a point-fold form (ExactSum).
  ResidentReconstruction(Context::Impl& cl, const Filter& filter, const Volume& volume,
                         const std::vector<Point>& points, const ExactData* data = nullptr,
                         bool per_neighbour = false);
  ~ResidentReconstruction();

  // Seconds of one pass over all points, finished (no untimed pass first: interleave passes of
  // two of these so that the load of the machine moves both alike).
  double seconds_once();
  // The values of the last pass.
  std::vector<float> values();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bccspline::detail
