// Resampling a CC volume by an ideal low-pass in the frequency domain (lib/src/resample.cpp):
// pack the samples into a complex grid of a size clFFT transforms, forward FFT, keep the pass
// band, come back to space and take the samples of the coarser lattice.
//
// Grid layout: dims.x fastest, as in Volume. Bin m of a grid of length P along an axis is the
// signed frequency s = m for m ≤ P/2, m − P above (s/P cycles per input sample); the bin P/2 of
// an even length is its own mirror image.

inline int signed_bin(int m, int length) { return 2 * m <= length ? m : m - length; }

// Whole-sample mirror about the last sample: n, …, L−1, L−2, … . Padding a length L that clFFT
// cannot transform up to P ≤ 2L − 1 this way continues the data without a jump at L − 1 (the
// periodic wrap from P − 1 back to 0 remains, as for every size).
inline int mirrored(int n, int length) { return n < length ? n : 2 * (length - 1) - n; }

// Real samples (dims) → complex grid (padded ≥ dims), imaginary part zero, the padding mirrored.
__kernel void pack_mirrored(__global const float* volume, int4 dims, __global float2* grid, int4 padded) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  int si = mirrored(i, dims.x), sj = mirrored(j, dims.y), sk = mirrored(k, dims.z);
  grid[(k * padded.y + j) * padded.x + i] = (float2)(volume[(sk * dims.y + sj) * dims.x + si], 0.0f);
}

// Multiplies the spectrum by the indicator of the FCC Voronoi cell for BCC spacing h = factor·H,
// the rhombic dodecahedron |ω_i| + |ω_j| ≤ 2π/h (i ≠ j), ω = 2π s/(P H). In bins that is
// |s_i|/P_i + |s_j|/P_j ≤ 1/factor, tested as factor·(|s_i| P_j + |s_j| P_i) ≤ P_i P_j in 64-bit
// integers: exact, so bins on the boundary (weight 1: the closed cell is kept) do not depend on
// rounding. The grid is left as it is inside the band and zeroed outside.
__kernel void fcc_lowpass(__global float2* grid, int4 padded, int factor) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  long sx = abs(signed_bin(i, padded.x)), sy = abs(signed_bin(j, padded.y)), sz = abs(signed_bin(k, padded.z));
  long px = padded.x, py = padded.y, pz = padded.z;
  bool inside = factor * (sx * py + sy * px) <= px * py && factor * (sx * pz + sz * px) <= px * pz &&
                factor * (sy * pz + sz * py) <= py * pz;
  if (!inside) grid[(k * padded.y + j) * padded.x + i] = (float2)(0.0f, 0.0f);
}

// The BCC samples of spacing h = factor·H from the filtered grid (spacing H, raw inverse sums):
// sub-lattice 0 at grid nodes factor·(i, j, k), sub-lattice 1 at factor·(i, j, k) + factor/2.
// scale = 1/(P_x P_y P_z) turns the raw sums into the inverse DFT; the real part is kept (the
// band is symmetric under ω ↦ −ω, so the imaginary part is rounding only).
__kernel void gather_bcc(__global const float2* grid, int4 padded, int factor, float scale,
                         __global float* out, int4 out_dims) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  int sub = out_dims.x * out_dims.y * out_dims.z;
  int half_factor = factor / 2;
  for (int s = 0; s < 2; ++s) {
    int gi = factor * i + s * half_factor, gj = factor * j + s * half_factor, gk = factor * k + s * half_factor;
    out[s * sub + (k * out_dims.y + j) * out_dims.x + i] = grid[(gk * padded.y + gj) * padded.x + gi].x * scale;
  }
}

// The cube pass band |ω_i| ≤ π/H' as a compact spectrum: out bin (a, b, c) of size
// (2K_x+1)×(2K_y+1)×(2K_z+1) holds the grid bin of signed frequency (a − K_x, b − K_y, c − K_z).
// When the band reaches the Nyquist bin of an even length (2K = P, a target no coarser than the
// source), that bin appears at both ends with weight ½ each: the real trigonometric interpolant.
__kernel void crop_cube(__global const float2* grid, int4 padded, int4 half_band, __global float2* out) {
  int a = get_global_id(0), b = get_global_id(1), c = get_global_id(2);
  int sx = a - half_band.x, sy = b - half_band.y, sz = c - half_band.z;
  int mx = sx < 0 ? sx + padded.x : sx, my = sy < 0 ? sy + padded.y : sy, mz = sz < 0 ? sz + padded.z : sz;
  float w = (2 * abs(sx) == padded.x ? 0.5f : 1.0f) * (2 * abs(sy) == padded.y ? 0.5f : 1.0f) *
            (2 * abs(sz) == padded.z ? 0.5f : 1.0f);
  int4 d = 2 * half_band + 1;
  out[(c * d.y + b) * d.x + a] = grid[(mz * padded.y + my) * padded.x + mx] * w;
}

// One axis of a separable evaluation of a trigonometric sum at arbitrary points:
// out[…, n, …] = Σ_m in[…, m, …] · twiddle[n · in_dims[axis] + m], along axis 0, 1 or 2; the other
// two indices pass through (in_dims and out_dims agree there). Three passes evaluate the
// cropped spectrum on the target grid at a cost of about N'·(bins) per pass and output point
// instead of a full transform, which is what lets the target spacing be any ratio of the source's.
__kernel void evaluate_axis(__global const float2* in, int4 in_dims, __global float2* out, int4 out_dims,
                            __global const float2* twiddle, int axis) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  int n, length, stride, base;
  if (axis == 0) {
    n = i; length = in_dims.x; stride = 1; base = (k * in_dims.y + j) * in_dims.x;
  } else if (axis == 1) {
    n = j; length = in_dims.y; stride = in_dims.x; base = k * in_dims.y * in_dims.x + i;
  } else {
    n = k; length = in_dims.z; stride = in_dims.x * in_dims.y; base = j * in_dims.x + i;
  }
  __global const float2* row = twiddle + n * length;
  float2 sum = (float2)(0.0f, 0.0f);
  for (int m = 0; m < length; ++m) {
    float2 v = in[base + m * stride], t = row[m];
    sum += (float2)(v.x * t.x - v.y * t.y, v.x * t.y + v.y * t.x);
  }
  out[(k * out_dims.y + j) * out_dims.x + i] = sum;
}

// The real part of a complex array (the imaginary part of a Hermitian sum is rounding only).
__kernel void real_part(__global const float2* in, __global float* out) {
  int i = get_global_id(0);
  out[i] = in[i].x;
}
