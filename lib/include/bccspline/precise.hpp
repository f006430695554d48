#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/volume.hpp"

// Precise reconstruction: f̃ and ∇f̃ in double precision on the host, with kernel evaluation
// that contributes less than 1e-8 to f̃ (docs/prefilters.md, "Precise mode"). It runs on all cores
// with std::thread, not on the OpenCL device.
namespace bccspline BCCSPLINE_EXPORT {

class Context;

struct PreciseOptions {
  // Resolution R of the double-precision tables of the filters without an exact spatial form
  // (bcc2…bcc5, box-cubic): the grid of TableLayout (even, 16 … 512). The others are
  // evaluated exactly. The table's cost grows as R³; what 128 gives against 256, and the
  // measured times: docs/prefilters.md, "Precise mode".
  int table_resolution = 128;
  // Also tabulate ∂φ/∂y₀ (needed for PreciseKernel::gradient and analytic gradients).
  bool derivatives = false;
  // The tables sum the kernel's Fourier series up to |k_d| = oversampling·R/2 (the FFT tables
  // stop at R/2): the spectrum's tail is what limits a table's accuracy at its nodes.
  int spectral_oversampling = 2;
};

// φ(y) and ∇φ(y) (units of h) in double precision.
//   exact  Filter::exact_value and Filter::exact_gradient, where has_exact_spatial_form()
//   table  the others: double tables of φ (and ∂φ/∂y₀) at the nodes of the
//          resolution-R grid, summed from the Fourier series with twice the FFT tables'
//          frequencies (see spectral_oversampling), read by tricubic Lagrange interpolation
//          (4 nodes per axis, error O(Δ⁴)). Because the lattice lies on the table's nodes, a
//          reconstruction from such a table is the same tricubic interpolation, on the grid
//          of spacing Δ·h, of the exact f̃: the kernel's contribution to the error of f̃ is
//          O((Δh)⁴) for a smooth signal.
// Zero outside the support (the tabulated kernels: outside reach(), see precise.cpp). Cheap to
// copy (the tables are shared).
class PreciseKernel {
 public:
  explicit PreciseKernel(const Filter& filter, const PreciseOptions& options = {});

  const Filter& filter() const { return filter_; }
  bool exact() const { return !tables_; }
  bool has_derivatives() const { return derivatives_; }
  // Half-width of the box outside which value() and gradient() are 0: B for the exact kernels,
  // B' + 2Δ for the tabulated ones (the tricubic stencil's reach past the table's box).
  double reach() const;
  double value(const std::array<double, 3>& y) const;
  // Throws Error unless the kernel was built with options.derivatives.
  std::array<double, 3> gradient(const std::array<double, 3>& y) const;

  struct Tables;

 private:
  Filter filter_;
  bool derivatives_ = false;
  std::shared_ptr<const Tables> tables_;  // null for the exact filters
};

// Samples in double precision on a lattice (the layout and geometry of Volume).
struct PreciseVolume {
  Lattice lattice = Lattice::bcc;
  std::array<int, 3> dims{0, 0, 0};
  double spacing = 1.0;
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  std::vector<double> samples;  // sub-lattice major, then z, y, x (as Volume)

  int sublattices() const { return lattice == Lattice::bcc ? 2 : 1; }
  // The volume's samples, widened to double.
  static PreciseVolume from(const Volume& volume);
};

// f̃(x) = Σ_p f(p) φ((x − p)/h) and its gradients, over the lattice points in the support
// (mirrored beyond the faces as Reconstructor), in double precision on the host.
class PreciseReconstructor {
 public:
  PreciseReconstructor(PreciseKernel kernel, PreciseVolume volume);

  std::vector<double> values(const std::vector<Point>& points) const;
  // Central differences with offset h/2 (docs/mathematics.md), as Reconstructor::central_differences.
  std::vector<std::array<double, 3>> gradients(const std::vector<Point>& points) const;
  // Σ_p f(p) ∇φ((x − p)/h)/h; the kernel needs options.derivatives.
  std::vector<std::array<double, 3>> analytic_gradients(const std::vector<Point>& points) const;

  double value(const std::array<double, 3>& x) const;
  std::array<double, 3> analytic_gradient(const std::array<double, 3>& x) const;

 private:
  PreciseKernel kernel_;
  PreciseVolume volume_;
};

// The precise mode on the device: f̃ and its analytic gradient in double precision from the exact
// piecewise polynomials of the exact method (cl/exact/, their double form), summed over every
// lattice point of the support box (cl/reconstruct_exact_double.cl), on a device with
// cl_khr_fp64 (PoCL's CPU device has it). It stands in for PreciseReconstructor's double tables
// where a filter has an exact piecewise-polynomial form but no closed form on the host
// (device_precise_filter; a data-driven filter's from the double array of its data form).
class PreciseDeviceReconstructor {
 public:
  // Throws InvalidArgument for a filter without an exact method or a lattice mismatch, and
  // DeviceError for a device without double precision.
  PreciseDeviceReconstructor(Context& context, const Filter& filter, const PreciseVolume& volume);
  ~PreciseDeviceReconstructor();
  PreciseDeviceReconstructor(PreciseDeviceReconstructor&&) noexcept;
  PreciseDeviceReconstructor& operator=(PreciseDeviceReconstructor&&) noexcept;

  std::vector<double> values(const std::vector<Point>& points);
  // f̃ and Σ_p f(p) ∇φ((x − p)/h)/h from the same pass.
  std::pair<std::vector<double>, std::vector<std::array<double, 3>>> values_and_gradients(
      const std::vector<Point>& points);

 private:
  struct BCCSPLINE_NO_EXPORT Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether the precise mode takes PreciseDeviceReconstructor for this filter on this device: a
// filter with an exact method but no exact spatial form on a device with double precision. The
// others keep PreciseReconstructor (exact forms on the host, or double tables).
bool device_precise_filter(const Context& context, const Filter& filter);

}  // namespace bccspline
