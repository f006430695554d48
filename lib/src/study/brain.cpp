#include "bccspline/study/brain.hpp"

namespace bccspline {

TransferFunction colin27_transfer_function(double spacing_mm) {
  TransferFunction per_mm;
  per_mm.points = {{30.0, {0.3, 0.3, 0.3}, 0.0}, {100.0, {0.7, 0.7, 0.7}, 0.3}, {160.0, {1.0, 1.0, 1.0}, 0.8}};
  return per_mm.with_opacity_per(1.0, spacing_mm);
}

}  // namespace bccspline
