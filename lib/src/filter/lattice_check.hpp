#pragma once
#include <string>

#include "bccspline/error.hpp"
#include "bccspline/filter.hpp"

namespace bccspline::detail {

// Throws Error unless `filter` reconstructs data on `lattice`; `prefix` names the caller in the
// message (e.g. "prefilter: ").
inline void require_lattice(const Filter& filter, Lattice lattice, const std::string& prefix = "") {
  if (filter.lattice() != lattice)
    throw InvalidArgument(prefix + "filter " + filter.name() + " reconstructs " + to_string(filter.lattice()) +
                " data, but the volume is " + to_string(lattice));
}

}  // namespace bccspline::detail
