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

// Raw trilinear lookups in a table (bench/lookup_raw.cl), pattern "coherent" or "random";
// lanes: eight at a time in vector lanes, as reconstruction makes them, else one at a time.
class RawLookups {
 public:
  RawLookups(Context& context, const KernelTable& table, const std::string& pattern, bool lanes,
             long long lookups);
  ~RawLookups();
  // Seconds of one pass (the kernel is built on construction; the first pass is not special).
  double seconds_once();
  // Median lookups/s over `repeats` passes after an untimed one.
  double rate(int repeats);
  double lookups_per_pass() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The library's reconstruct_values kernel (or exact_values) over resident points.
class DeviceReconstruction {
 public:
  // box_loop: run bench/box_loop.cl's loop over the whole candidate box, a branch per
  // candidate and scalar lookups, instead of the library's.
  DeviceReconstruction(Context& context, const KernelTable& table, const Volume& volume,
                       const std::vector<Point>& points, bool box_loop = false);
  // The exact method's exact_values kernel (cl/reconstruct_exact.cl), as Reconstructor sets it;
  // data_form: from the filter's data form (cl/exact/exact_data.clh) even where its exact method
  // uses a generated header (bcc2), to compare the two.
  // per_neighbour: the per-neighbour sum where the filter has a point-fold form (the tests' oracle).
  DeviceReconstruction(Context& context, const Filter& filter, const Volume& volume, const std::vector<Point>& points,
                       bool data_form = false, bool per_neighbour = false);
  ~DeviceReconstruction();
  // Median seconds of one pass over all points (the kernel is built and run once before).
  double seconds(int repeats);
  // Seconds of one pass, with no untimed pass first: for measurements interleaved with another.
  double seconds_once();
  // The values of the last pass.
  std::vector<float> values();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Median seconds of clFFT's in-place complex backward n³ transform (the plan baked first).
double clfft_backward_seconds(Context& context, int n, int repeats);

}  // namespace bccspline::bench
