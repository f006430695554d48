#pragma once
#include <string>
#include <vector>

#include "bccspline/filter.hpp"
#include "device/context_impl.hpp"

namespace bccspline::detail {

// The truncated octahedron's tiling as the spectrum kernels of cl/spectrum.cl read it: the six
// generators (18 floats), then per tile the signs σ_l of its centre, its edge mask and its
// volume (13 floats).
std::vector<float> packed_tiles();
// The build options of cl/spectrum.cl for `filter`: the filter's, and for the BCC-splines the
// tiling compiled in.
std::string spectrum_build_options(const Filter& filter);

// One FFT tabulation (the path value and derivative tables share): a spectrum kernel of
// cl/spectrum.cl samples the octant of the frequency grid ω = (π/B′)·k, the inverse DFT is
// taken one axis at a time from the octant alone (cl/octant_transform.cl, batches of 1D clFFT
// backward transforms: the spectrum's mirror symmetry makes the full R³ transform four times
// more work than needed), and a kernel of cl/tabulate.cl reads the table's nodes, scaled by
// 1/(2B′)³, into `table_size` floats.
struct FftTabulation {
  const char* spectrum_kernel;   // e.g. "filter_spectrum"
  const char* tabulate_kernel;   // e.g. "tabulate_from_grid"
  const char* what;              // "kernel table", "derivative table" (for messages)
  int resolution;                // R
  double half_width;             // B′
  std::size_t table_size;
  cl::NDRange tabulate_range;
  // Integer arguments the tabulate kernel takes between the scale and the table (the
  // derivative layout's plane size).
  std::vector<int> layout_arguments;
};

// Runs it for `filter`; programs and the FFT plan are built before the clock starts, and
// `seconds` receives the wall time of the work itself.
std::vector<float> run_fft_tabulation(Context::Impl& cl, const Filter& filter, const FftTabulation& job,
                                      double& seconds);

}  // namespace bccspline::detail
