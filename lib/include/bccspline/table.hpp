#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <string>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/table_layout.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

// How a table's samples are obtained.
//   fft    spectrum on the device, inverse 3D FFT (clFFT), shift/scale/real part
//   exact  the exact spatial form, for a filter with one (Filter::has_exact_spatial_form)
//   automatic  exact where the filter has one, fft otherwise
enum class TableMethod { automatic, exact, fft };
std::string to_string(TableMethod method);
TableMethod parse_table_method(const std::string& name);

struct TableOptions {
  int resolution = 256;                       // R: even, 16 … 512
  TableMethod method = TableMethod::automatic;
  // Read and write the on-disk table cache (see tabulate). False always tabulates, e.g. to
  // time the tabulation itself.
  bool use_cache = true;
};

// A tabulated reconstruction kernel (single precision, fundamental wedge: see TableLayout).
// Nodes outside the filter's open support (faces included) hold 0, whatever the method: an FFT
// table's ringing there is dropped, so the trilinear interpolant vanishes beyond the band
// described at Neighbours.
struct KernelTable {
  Filter filter;
  TableMethod method;  // never automatic
  TableLayout layout;
  std::vector<float> values;
  double seconds = 0.0;  // wall time of the tabulation (programs already built), or of the cache read
  bool from_cache = false;  // read from the on-disk cache instead of tabulated

  std::size_t bytes() const { return values.size() * sizeof(float); }
  // Trilinear lookup on the host (double arithmetic on the float samples); zero outside the box.
  double lookup(const std::array<double, 3>& y) const;
};

// Checks a TableOptions/filter pair; throws Error naming the problem.
TableMethod resolve_table_method(const Filter& filter, const TableOptions& options);
void validate(const TableOptions& options);

// Tabulates the filter on the context's device, or reads it from the on-disk cache of earlier
// processes: the folder $BCCSPLINE_CACHE_DIR, else $XDG_CACHE_HOME/bccspline, else
// ~/.cache/bccspline; BCCSPLINE_CACHE_DIR=off disables it. Files are keyed by filter, method,
// resolution and library version; a corrupt or mismatching file is ignored and rewritten.
KernelTable tabulate(Context& context, const Filter& filter, const TableOptions& options = {});

}  // namespace bccspline
