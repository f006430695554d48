#pragma once
#include "bccspline/export.hpp"

namespace bccspline BCCSPLINE_EXPORT {

// The smallest length ≥ n (n < 1 counts as 1) that the library's FFTs transform as it is: prime
// factors among 2, 3, 5, 7, 11 and 13, clFFT's radices. The library pads every other length to
// this one, by mirroring (downsampling, the interpolating prefilter); a caller that splits such a
// transform into pieces (bccspline.dask's chunked downsampling) pads the same way with it.
int fft_length_at_least(int n);

}  // namespace bccspline
