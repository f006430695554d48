#include "bccspline/derivative_layout.hpp"

#include "bccspline/table_layout.hpp"

namespace bccspline {

// The value table's constructor checks the resolution and picks B' (the lattice on the nodes).
DerivativeLayout::DerivativeLayout(int resolution, double support_half_width)
    : resolution_(resolution), half_width_(TableLayout(resolution, support_half_width).half_width()) {}

}  // namespace bccspline
