#pragma once

namespace bccspline::bench {

// Median seconds of FFTW's in-place, single-precision, complex backward 3D transform of n³
// values on `threads` threads: the transform the FFT tabulation path runs with clFFT. The plan
// (FFTW_MEASURE) is made before timing, as the clFFT plan is baked before tabulation is timed.
double fftw_backward_seconds(int n, int threads, int repeats);

// The same for the transform the tabulation actually needs: the spectrum is real and even, so
// its inverse is FFTW's DCT-I (REDFT00) of the octant, (n/2 + 1)³ reals. This is FFTW doing what
// the library's octant transform does, the like-for-like baseline.
double fftw_even_backward_seconds(int n, int threads, int repeats);

}  // namespace bccspline::bench
