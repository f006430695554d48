#pragma once
#include <memory>
#include <string>
#include <vector>

#include "bccspline/context.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume.hpp"

// Device timings with every buffer resident on the device, so that only the kernels are timed
// (what a ray caster, which calls reconstruct_at inside its own kernel, would see).
namespace bccspline::bench {

// Median lookups/s of raw trilinear lookups in the table (pattern "coherent" or "random").
double raw_lookup_rate(Context& context, const KernelTable& table, const std::string& pattern, long long lookups,
                       int repeats);

// The library's reconstruct_values kernel over resident points.
class DeviceReconstruction {
 public:
  // box_loop: run the pre-support_row loop of bench/box_loop.cl instead of the library's.
  DeviceReconstruction(Context& context, const KernelTable& table, const Volume& volume,
                       const std::vector<Point>& points, bool box_loop = false);
  ~DeviceReconstruction();
  // Median seconds of one pass over all points (the kernel is built and run once before).
  double seconds(int repeats);
  // The values of the last pass.
  std::vector<float> values();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Median seconds of clFFT's in-place complex backward n³ transform (the plan baked first).
double clfft_backward_seconds(Context& context, int n, int repeats);

}  // namespace bccspline::bench
