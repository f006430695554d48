// Prefilters (lib/src/prefilter/prefilter*.cpp): the mirror extension of a lattice volume, the
// quasi-interpolation FIR, and the frequency-domain division of generalized interpolation.
//
// The volume is extended beyond its faces by the one boundary rule of common.clh
// (mirror_index_top): positions along an axis in half spacings q = 2i + s, mirrored about q = 0
// and q = top, period top in spacings, 2X − 2 for CC and 2X − 1 for BCC. Reconstruction reads
// the coefficients through the same rule, so the interpolation holds on the faces too.

// The sample index a half position q reads: the mirror extension of common.clh, any q.
inline int folded_index(int q, int top, int length) { return mirror_index_top((q - (q & 1)) / 2, q & 1, length, top); }

// Sample index for index e of sub-lattice s in a periodic grid of `period` ≥ top/2 + 1 samples:
// e < X is the volume itself; beyond it, the mirror image about the nearer end (the top plane,
// or the bottom plane seen through the period). When period is exactly the mirror period
// (2X − 2 or 2X − 1) the two agree; a longer period (a length clFFT transforms) leaves a seam
// half way between, as far from the data as the extension reaches.
inline int periodic_index(int e, int s, int length, int period, int top) {
  if (e < length) return e;
  int q = 2 * e + s;
  int mirrored = (q - top <= 2 * period - q) ? 2 * top - q : 2 * period - q;
  return clamp((mirrored - s) >> 1, 0, length - 1);
}

// Real samples (dims.xyz per sub-lattice, dims.w sub-lattices) → the complex periodic grid:
// sub-lattice 0 in the real part, sub-lattice 1 (BCC) in the imaginary part, so one complex
// transform carries both. tops = the mirror planes per axis (see above).
__kernel void pack_mirrored_lattice(__global const float* samples, int4 dims, int4 period, int4 tops,
                                    __global float2* grid) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  size_t sub = (size_t)dims.x * dims.y * dims.z;
  float2 v = (float2)(0.0f, 0.0f);
  for (int s = 0; s < dims.w; ++s) {
    int si = periodic_index(i, s, dims.x, period.x, tops.x);
    int sj = periodic_index(j, s, dims.y, period.y, tops.y);
    int sk = periodic_index(k, s, dims.z, period.z, tops.z);
    float f = samples[s * sub + ((size_t)sk * dims.y + sj) * dims.x + si];
    if (s == 0) v.x = f; else v.y = f;
  }
  grid[((size_t)k * period.y + j) * period.x + i] = v;
}

// The coefficients back from the grid: the volume part of the real (sub-lattice 0) and
// imaginary (sub-lattice 1) parts.
__kernel void unpack_lattice(__global const float2* grid, int4 period, int4 dims, __global float* out) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  size_t sub = (size_t)dims.x * dims.y * dims.z;
  float2 v = grid[((size_t)k * period.y + j) * period.x + i];
  size_t at = ((size_t)k * dims.y + j) * dims.x + i;
  out[at] = v.x;
  if (dims.w == 2) out[sub + at] = v.y;
}

// Quasi-interpolation: c(p) = Σ_t w_t f(p + o_t) over the taps, offsets o_t in half spacings
// (offsets.xyz; lattice vectors, so all three have the parity of the target sub-lattice),
// samples beyond the volume read through the mirror extension. dims.w sub-lattices.
__kernel void quasi_fir(__global const float* samples, int4 dims, int4 tops, __global const int4* offsets,
                        __global const float* weights, int taps, __global float* out) {
  int i = get_global_id(0), j = get_global_id(1), sk = get_global_id(2);
  int s = sk / dims.z, k = sk % dims.z;
  size_t sub = (size_t)dims.x * dims.y * dims.z;
  int3 q0 = (int3)(2 * i + s, 2 * j + s, 2 * k + s);
  float sum = 0.0f;
  for (int t = 0; t < taps; ++t) {
    int3 q = q0 + offsets[t].xyz;
    int target = q.x & 1;  // the sub-lattice of p + o (reflections keep the parity)
    int si = folded_index(q.x, tops.x, dims.x), sj = folded_index(q.y, tops.y, dims.y),
        sz = folded_index(q.z, tops.z, dims.z);
    sum += weights[t] * samples[target * sub + ((size_t)sz * dims.y + sj) * dims.x + si];
  }
  out[s * sub + ((size_t)k * dims.y + j) * dims.x + i] = sum;
}

// The DTFT of the kernel's lattice samples at bin m of the periodic grid, ω_a = 2π m_a/P_a:
// A = A0 + A1 with A_s = Σ_t w_t Π_a cos(ω_a p_a) over the taps of sub-lattice s in the first
// octant (weights times their 2^(non-zero coordinates) mirror images; φ is even in each axis,
// so the sines cancel). cosines[offset_a + m·J + j] = cos(π m j / P_a) = cos(ω_a · j/2), the
// taps' tap_index.xyz = 2p (j), tap_index.w = sub-lattice.
inline float2 lattice_dtft(int3 m, __global const float* cosines, int4 cos_offset, int cos_stride,
                           __global const int4* tap_index, __global const float* tap_weight, int taps) {
  __global const float* cx = cosines + cos_offset.x + m.x * cos_stride;
  __global const float* cy = cosines + cos_offset.y + m.y * cos_stride;
  __global const float* cz = cosines + cos_offset.z + m.z * cos_stride;
  float a0 = 0.0f, a1 = 0.0f;
  for (int t = 0; t < taps; ++t) {
    int4 j = tap_index[t];
    float term = tap_weight[t] * cx[j.x] * cy[j.y] * cz[j.z];
    if (j.w == 0) a0 += term; else a1 += term;
  }
  return (float2)(a0, a1);
}

inline float2 cmul(float2 a, float2 b) { return (float2)(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
inline float2 conj2(float2 a) { return (float2)(a.x, -a.y); }

// CC interpolation, in place: C = F / A, times scale = 1/(P_x P_y P_z) for the raw inverse sum.
__kernel void divide_cc(__global float2* grid, int4 period, __global const float* cosines, int4 cos_offset,
                        int cos_stride, __global const int4* tap_index, __global const float* tap_weight,
                        int taps, float scale) {
  int3 m = (int3)(get_global_id(0), get_global_id(1), get_global_id(2));
  float2 a = lattice_dtft(m, cosines, cos_offset, cos_stride, tap_index, tap_weight, taps);
  size_t at = ((size_t)m.z * period.y + m.y) * period.x + m.x;
  grid[at] *= scale / a.x;
}

// BCC interpolation. z = DFT(f0 + i·f1) (raw sums); out = (C0 + i·C1)·scale, so that the raw
// inverse sum of out is c0 + i·c1.
//   F0(m) = (Z(m) + conj Z(−m))/2,  F1(m) = (Z(m) − conj Z(−m))/(2i)   (f0, f1 real)
// The BCC lattice with these periods has 2·P_x P_y P_z frequencies: ω = 2πm/P and ω + 2π·e_x,
// where F = F0 + t·F1 and F0 − t·F1, t = e^{−iω·(½,½,½)} = e^{−iπ(m_x/P_x + m_y/P_y + m_z/P_z)},
// and A = A0 + A1 and A0 − A1. Dividing each and splitting back into the sub-lattices,
//   C0 = ((α+β)/2)·F0 + ((α−β)/2)·t·F1,  C1 = ((α−β)/2)·conj(t)·F0 + ((α+β)/2)·F1,
// with α = 1/(A0 + A1), β = 1/(A0 − A1).
__kernel void divide_bcc(__global const float2* z, __global float2* out, int4 period,
                         __global const float* cosines, int4 cos_offset, int cos_stride,
                         __global const int4* tap_index, __global const float* tap_weight, int taps,
                         float scale) {
  int3 m = (int3)(get_global_id(0), get_global_id(1), get_global_id(2));
  int3 n = (int3)(m.x == 0 ? 0 : period.x - m.x, m.y == 0 ? 0 : period.y - m.y, m.z == 0 ? 0 : period.z - m.z);
  float2 zm = z[((size_t)m.z * period.y + m.y) * period.x + m.x];
  float2 zn = conj2(z[((size_t)n.z * period.y + n.y) * period.x + n.x]);
  float2 f0 = 0.5f * (zm + zn);
  float2 d = 0.5f * (zm - zn);
  float2 f1 = (float2)(d.y, -d.x);  // d / i
  float theta = (float)m.x / (float)period.x + (float)m.y / (float)period.y + (float)m.z / (float)period.z;
  float2 t = (float2)(cospi(theta), -sinpi(theta));
  float2 a = lattice_dtft(m, cosines, cos_offset, cos_stride, tap_index, tap_weight, taps);
  float alpha = 1.0f / (a.x + a.y), beta = 1.0f / (a.x - a.y);
  float sum = 0.5f * (alpha + beta), diff = 0.5f * (alpha - beta);
  float2 c0 = sum * f0 + diff * cmul(t, f1);
  float2 c1 = diff * cmul(conj2(t), f0) + sum * f1;
  out[((size_t)m.z * period.y + m.y) * period.x + m.x] = scale * (c0 + (float2)(-c1.y, c1.x));
}
