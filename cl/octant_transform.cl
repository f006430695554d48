// The inverse DFT of a spectrum that is even in y and z (and even, or odd and imaginary, in x),
// from its octant alone, one axis at a time (lib/src/fft_tabulation.cpp). Along each axis the
// data are a Hermitian half-spectrum (real and even, or imaginary and odd), whose inverse is real:
// (R/2 + 1)² lines go through clFFT's Hermitian-to-real transform of length R, and only the
// outputs 0 … R/2 are kept, the result having the same symmetry. Each pass costs about an eighth
// of a pass of the full complex R³ transform.
//
// Layouts: pass input, line (a, b) at (b·(R/2 + 1) + a)·(R/2 + 1), complex, frequencies
// 0 … R/2 of the axis being transformed (the spectrum kernels of cl/spectrum.cl write the first,
// along x); pass output, line (a, b) at (b·(R/2 + 1) + a)·R, R reals.

// Between passes: line (a, b) of the next input, at frequency n ∈ [0, R/2], is the real output
// at a·stride_a + b·stride_b + n·stride_k. One work-item per (n, a, b).
__kernel void gather_next_axis(__global const float* src, __global float2* dst, int resolution, int stride_a,
                               int stride_b, int stride_k) {
  int n = get_global_id(0), a = get_global_id(1), b = get_global_id(2);
  int nodes = resolution / 2 + 1;
  if (n >= nodes) return;
  dst[(b * nodes + a) * nodes + n] = (float2)(src[a * stride_a + b * stride_b + n * stride_k], 0.0f);
}
