#pragma once
#include <string>
#include <vector>

#include "bccspline/filter.hpp"
#include "context_impl.hpp"

namespace bccspline::detail {

// The truncated octahedron's tiling as the spectrum kernels of cl/spectrum.cl read it: the six
// generators (18 floats), then per tile the signs σ_l of its centre, its edge mask and its
// volume (13 floats).
std::vector<float> packed_tiles();

// One FFT tabulation (the path value and derivative tables share): a spectrum kernel of
// cl/spectrum.cl fills the R³ frequency grid ω = (π/B′)·k from its octant, clFFT's backward
// transform gives the periodised function, and a kernel of cl/tabulate.cl reads the table's
// nodes, scaled by 1/(2B′)³, into `table_size` floats.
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
