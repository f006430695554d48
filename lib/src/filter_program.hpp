#pragma once
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "bccspline/filter.hpp"

namespace bccspline::detail {

// Build options that specialise the kernels of cl/common.clh for one filter.
inline std::string filter_build_options(const Filter& filter) {
  double B = filter.half_width();
  // Candidates m with t − m in (−B, B) for t ∈ [0, 1): floor(−B) + 1 … ceil(B).
  int lo = static_cast<int>(std::floor(-B)) + 1;
  int hi = static_cast<int>(std::ceil(B));
  std::ostringstream o;
  o << "-DFILTER_FAMILY=" << static_cast<int>(filter.family()) << " -DFILTER_ORDER=" << filter.order()
    << " -DHALF_WIDTH=" << std::fixed << std::setprecision(6) << B << "f -DCANDIDATE_LO=" << lo << " -DCANDIDATE_HI=" << hi
    << " -DSUBLATTICES=" << (filter.lattice() == Lattice::bcc ? 2 : 1)
    << " -DPIECEWISE_CONSTANT=" << (filter.piecewise_constant() ? 1 : 0);
  return o.str();
}

}  // namespace bccspline::detail
