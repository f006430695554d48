#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bccspline/filter.hpp"

namespace bccspline::detail {

// Candidates m along one axis with t − m in (−B, B) for t ∈ [0, 1): floor(−B) + 1 … ceil(B),
// that is 2·ceil(B) of them.
inline int candidates_per_axis(const Filter& filter) {
  double B = filter.half_width();
  return static_cast<int>(std::ceil(B)) - static_cast<int>(std::floor(-B));
}

// Whether rank triple (r_x, r_y, r_z) can be left out for a filter of `family` with half-width
// B = two_b/2. Rank r along an axis is the r-th nearest candidate, at distance at least r/2 (see
// reconstruct_at in cl/common.clh); the triple is left out when even those smallest distances
// leave the support, so no lattice point with a non-zero weight is lost:
//   bcc<n>: some r_i ≥ 2B or Σ r_i ≥ 3B;  box: r_i + r_j ≥ 2B for a pair;  cc<n>: never.
constexpr bool rank_triple_outside(Filter::Family family, double two_b, int rx, int ry, int rz) {
  const int largest = std::max({rx, ry, rz}), sum = rx + ry + rz;
  switch (family) {
    case Filter::Family::bcc_spline: return largest >= two_b || sum >= 1.5 * two_b;
    case Filter::Family::box_spline: return sum - std::min({rx, ry, rz}) >= two_b;
    case Filter::Family::tensor_bspline: return false;
  }
  return false;
}

// The rank triples that reconstruction visits, for the continuous filters: bcc1 keeps 7 of 8,
// box-linear 4 of 8, bcc3 44 of 64, box-cubic 23 of 64, cc<n> all.
inline std::vector<std::array<int, 3>> ranked_candidates(const Filter& filter) {
  const int n = candidates_per_axis(filter);
  const double two_b = 2.0 * filter.half_width();
  std::vector<std::array<int, 3>> kept;
  for (int rz = 0; rz < n; ++rz)
    for (int ry = 0; ry < n; ++ry)
      for (int rx = 0; rx < n; ++rx)
        if (!rank_triple_outside(filter.family(), two_b, rx, ry, rz)) kept.push_back({rx, ry, rz});
  return kept;
}

// The kernels' names for the filter families (compared with FILTER_FAMILY in cl/common.clh and
// cl/spectrum.cl); their numbers are the enum's, passed in the build options below.
inline constexpr std::pair<Filter::Family, const char*> kFamilyMacros[] = {
    {Filter::Family::bcc_spline, "FAMILY_BCC_SPLINE"},
    {Filter::Family::box_spline, "FAMILY_BOX_SPLINE"},
    {Filter::Family::tensor_bspline, "FAMILY_TENSOR_BSPLINE"},
};

// Build options that specialise the kernels of cl/common.clh for one filter. The continuous
// filters also get their rank triples (RANKED_COUNT, RANKED_LIST) for reconstruct_at.
inline std::string filter_build_options(const Filter& filter) {
  double B = filter.half_width();
  int lo = static_cast<int>(std::floor(-B)) + 1;
  int hi = lo + candidates_per_axis(filter) - 1;
  std::ostringstream o;
  for (const auto& [family, macro] : kFamilyMacros) o << "-D" << macro << "=" << static_cast<int>(family) << " ";
  o << "-DFILTER_FAMILY=" << static_cast<int>(filter.family()) << " -DFILTER_ORDER=" << filter.order()
    << " -DHALF_WIDTH=" << std::fixed << std::setprecision(6) << B << "f -DCANDIDATE_LO=" << lo << " -DCANDIDATE_HI=" << hi
    << " -DSUBLATTICES=" << (filter.lattice() == Lattice::bcc ? 2 : 1)
    << " -DPIECEWISE_CONSTANT=" << (filter.piecewise_constant() ? 1 : 0);
  if (!filter.piecewise_constant()) {
    const auto ranks = ranked_candidates(filter);
    o << " -DRANKED_COUNT=" << ranks.size() << " -DRANKED_LIST=";
    for (std::size_t i = 0; i < ranks.size(); ++i)
      o << (i ? "," : "") << ranks[i][0] << "," << ranks[i][1] << "," << ranks[i][2];
  }
  return o.str();
}

}  // namespace bccspline::detail
