#pragma once
#include "bccspline/study/export.hpp"
#include <array>
#include <string>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/precise.hpp"
#include "bccspline/prefilter.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

class Context;
class TiledRenderer;

// Analytic test signals on [−1, 1]³ with their exact gradients (docs/mathematics.md).
//   ml      Marschner–Lobb, f_M = 6, α = 0.25; isosurface f = 0.5
//   gauss   exp(−4|x|²); isosurface f = 0.5
//   sphere  |x| (the distance to the origin); isosurface f = 0.5, a sphere of radius ½
//   linear  0.5 + 0.2x − 0.3y + 0.4z: reproduced exactly by every filter but bcc0 and cc0
class Signal {
 public:
  enum class Kind { marschner_lobb = 0, gauss = 1, sphere = 2, linear = 3 };

  explicit Signal(Kind kind) : kind_(kind) {}
  // Parses "ml", "gauss", "sphere" or "linear"; throws Error otherwise.
  static Signal parse(const std::string& name);
  static std::vector<Signal> all();

  Kind kind() const { return kind_; }
  std::string name() const;
  // The isovalue at which the signal is rendered.
  double iso_value() const { return 0.5; }
  // The smallest and largest value on a grid of 33³ points over [−1, 1]³: the range a default
  // transfer function spans (TransferFunction::for_range).
  std::array<double, 2> range() const;

  double value(const std::array<double, 3>& x) const;
  std::array<double, 3> gradient(const std::array<double, 3>& x) const;

 private:
  Kind kind_;
};

// Where an analytic signal is sampled for a measurement at resolution N (BCC N³×2 or CC M³ over
// [−1, 1]³, h = 2/N). The lattice is treated as infinite (docs/mathematics.md): the volume extends
// `margin` spacings beyond the cube on every side, so that reconstruction anywhere in the cube,
// and at the h/2 offsets of its central-difference gradient, never reaches the faces' extension.
struct SignalGrid {
  Lattice lattice = Lattice::bcc;
  int resolution = 0;
  int margin = 0;

  double spacing() const { return 2.0 / resolution; }
  // Points per axis of each sub-lattice: the N + 1 positions of [−1, 1] plus the margins.
  int points_per_axis() const { return resolution + 1 + 2 * margin; }
  double origin() const { return -1.0 - margin * spacing(); }
  // Samples of the lattice per unit cube of [−1, 1]³: 2N³ for BCC, M³ for CC.
  long long nominal_samples() const;
};

// The margin a filter needs: its support's half-width plus the h/2 of the gradient offsets.
int sampling_margin(const Filter& filter);
// The grid for sampling `signal` for reconstruction with `filter` at resolution N.
SignalGrid signal_grid(const Filter& filter, int resolution);

// Samples the signal on the grid on the device (single precision; cl/study/signals.cl). Throws
// Error for a resolution below 2 or above 1024.
Volume sample_signal(Context& context, const Signal& signal, const SignalGrid& grid);
// The signal sampled on the grid in double precision on the host (the same points as
// sample_signal, without its float rounding), for the precise path (precise.hpp).
PreciseVolume sample_signal_precise(const Signal& signal, const SignalGrid& grid);

// The signal sampled for reconstruction with `table` at resolution N and prefiltered:
// signal_grid(filter, N) widened by prefilter_margin, so that neither the support nor the mirror
// extension's effect reaches [−1, 1]³ (prefilter.hpp). With Prefilter::none, just the sampled
// signal.
Volume sample_coefficients(Context& context, const Signal& signal, const KernelTable& table, int resolution,
                           Prefilter prefilter);
// The same for the exact method: the interpolation divides by the DTFT of the exact kernel's
// lattice values (prefilter() for a Filter).
Volume sample_coefficients(Context& context, const Signal& signal, const Filter& filter, int resolution,
                           Prefilter prefilter);
// The same as the data of a tiled render: sampled on its first device and loaded on every one
// (TiledRenderer::load_volume, which prefilters on each device).
void load_signal(TiledRenderer& renderer, const Signal& signal, int resolution, Prefilter prefilter = Prefilter::none);

// M = round(2^{1/3} N): the CC resolution with as many samples as BCC N³×2.
int equal_sample_count_resolution(int bcc_resolution);

}  // namespace bccspline
