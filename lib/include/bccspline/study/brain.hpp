#pragma once
#include "bccspline/study/export.hpp"
#include "bccspline/transfer_function.hpp"

namespace bccspline BCCSPLINE_STUDY_EXPORT {

// The Colin27 T1 MRI (CC 181×217×181, 1 mm) as the figures and the bench render it.
// Where Debian's mricron-data installs it.
inline constexpr const char* kColin27Path = "/usr/share/mricron/templates/ch2.nii.gz";
// The isovalue of the skin.
inline constexpr double kColin27Iso = 70.0;
// The DVR transfer function of its comparison sheet and of the bench's render-brain rows: a grey
// ramp (grey 0.3, 0.7, 1.0) with opacity 0 → 0.3 → 0.8 per millimetre at the values 30, 100,
// 160, converted to a volume of spacing `spacing_mm` (TransferFunction::with_opacity_per), so
// that the CC original (1 mm) and its BCC downsampling (2 mm) absorb alike, and as VTK does with
// a scalar-opacity unit distance of 1 mm.
TransferFunction colin27_transfer_function(double spacing_mm);

}  // namespace bccspline
