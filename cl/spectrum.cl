// The filter's Fourier transform φ̂(ω) (docs/mathematics.md: f̂(ω) = ∫ f e^{−iω·x} dx) on the
// frequency grid of the tabulation, ω = step · (n mod± R) for grid index n, written as complex
// numbers in clFFT's interleaved layout.
//
// BCC-splines raise the exact transform of the truncated octahedron to the power n+1; box
// splines and cc<n> are products of sincs. Every spectrum is even in each coordinate, so only
// the octant (i, j, k) ∈ [0, R/2]³ is evaluated, in the layout of cl/octant_transform.cl: line
// (j, k), at (k·(R/2 + 1) + j)·(R/2 + 1), holds the x-frequencies 0 … R/2, the half-spectrum
// from which a Hermitian-to-real transform rebuilds the line.

// Every sine these spectra need is of a sum Σ_d ±f·ω_d with f = 1/8 (the BCC generators), 1/4
// (the box-spline directions) or 1/2 (cc<n>). `trig` holds, per grid index n along an axis
// (ω_d = step·n), cos and sin of f·ω_d for the three f, computed on the host in double; angle
// addition then builds each phase with a few multiplications. A transcendental call per phase
// cost a CPU device ten times the rest of the kernel.
#define PHASE_EIGHTH 0
#define PHASE_QUARTER 1
#define PHASE_HALF 2

// x^n for a small compile-time n by multiplication: PoCL's pown costs several times more.
inline float power(float x, int n) {
  float r = 1.0f;
  for (int i = 0; i < n; ++i) r *= x;
  return r;
}

// (cos, sin) of f·ω_d at grid index n.
inline float2 axis_phase(__global const float* trig, int n, int level) { return vload2(3 * n + level, trig); }

// The phase θ = Σ_d σ_d f ω_d = f·step·m with m = Σ_d σ_d n_d, σ_d the sign of c_d (0 leaves
// the axis out), f = 2^level/8: returns sinc θ and writes (cos θ, sin θ) to *e. m is an exact
// integer, so θ is 0 exactly where it should be and at least step/8 elsewhere: no series near 0.
inline float phase_sinc(float3 c, int3 n, float step, __global const float* trig, int level, float2* e) {
  float2 p = (float2)(1.0f, 0.0f);
  float cs[3] = {c.x, c.y, c.z};
  int ns[3] = {n.x, n.y, n.z};
  int m = 0;
  for (int d = 0; d < 3; ++d) {
    if (cs[d] == 0.0f) continue;
    float2 a = axis_phase(trig, ns[d], level);
    if (cs[d] < 0.0f) a.y = -a.y;
    m += cs[d] < 0.0f ? -ns[d] : ns[d];
    p = (float2)(p.x * a.x - p.y * a.y, p.x * a.y + p.y * a.x);
  }
  *e = p;
  float theta = (float)(1 << level) * 0.125f * step * (float)m;
  return m == 0 ? 1.0f : p.y / theta;
}

#if FILTER_FAMILY == FAMILY_BCC_SPLINE
// The truncated octahedron is the zonotope of six generators g_l, tiled by parallelepipeds
// spanned by three of them. With θ_l = ω·g_l/2, a tile spanned by B with centre
// Σ_{l∉B} σ_l g_l/2 (σ_l = ±1) contributes  vol · cos(Σ_{l∉B} σ_l θ_l) · Π_{b∈B} sinc(θ_b):
// exact, with no division by zero anywhere, from just six sin/cos pairs per frequency.
//
// The geometry is compiled in (-DTO_GEOMETRY=…, -DTO_TILES=16, from packed_tiles() in
// lib/src/fft_tabulation.cpp), so the compiler folds its zeros and ones away: 18 floats (the
// generators, components 0 or ±¼), then 13 per tile: σ_l (6), edge mask (6), volume.
__constant float geometry[] = {TO_GEOMETRY};

inline float truncated_octahedron_fourier(int3 n, float step, __global const float* trig) {
  float c[6], s[6], sn[6];
#pragma unroll
  for (int l = 0; l < 6; ++l) {
    float2 e;
    sn[l] = phase_sinc((float3)(geometry[3 * l], geometry[3 * l + 1], geometry[3 * l + 2]), n, step, trig,
                       PHASE_EIGHTH, &e);
    c[l] = e.x;
    s[l] = e.y;
  }
  float sum = 0.0f;
#pragma unroll
  for (int t = 0; t < TO_TILES; ++t) {
    __constant const float* tile = geometry + 18 + 13 * t;
    float re = 1.0f, im = 0.0f, amplitude = tile[12];
    // Without branches (edge ∈ {0, 1}, σ ∈ {−1, 0, 1}): once unrolled, straight-line code.
#pragma unroll
    for (int l = 0; l < 6; ++l) {
      float sigma = tile[l], edge = tile[6 + l];
      amplitude *= 1.0f + edge * (sn[l] - 1.0f);
      float cl = 1.0f + sigma * sigma * (c[l] - 1.0f), sl = sigma * s[l];  // e^{iσθ}
      float nre = re * cl - im * sl;
      im = re * sl + im * cl;
      re = nre;
    }
    sum += amplitude * re;
  }
  return sum;
}
#endif

// φ̂ at ω = step·n.
inline float spectrum_at(float step, int3 n, __global const float* trig) {
#if FILTER_FAMILY == FAMILY_BCC_SPLINE
  // Ω (χ̂/Ω)^{n+1}, Ω = ½
  return 0.5f * power(2.0f * truncated_octahedron_fourier(n, step, trig), FILTER_ORDER + 1);
#elif FILTER_FAMILY == FAMILY_BOX_SPLINE
  // ½ Π_k sinc^order(d_k·ω/2), d = ½(1,1,1), ½(1,−1,−1), ½(−1,1,−1), ½(−1,−1,1)
  float p = 1.0f;
  const float3 d[4] = {(float3)(0.25f, 0.25f, 0.25f), (float3)(0.25f, -0.25f, -0.25f),
                       (float3)(-0.25f, 0.25f, -0.25f), (float3)(-0.25f, -0.25f, 0.25f)};
  float2 e;
  for (int k = 0; k < 4; ++k) p *= phase_sinc(d[k], n, step, trig, PHASE_QUARTER, &e);
  return 0.5f * power(p, FILTER_ORDER);
#else
  float2 e;
  float p = phase_sinc((float3)(1.0f, 0.0f, 0.0f), n, step, trig, PHASE_HALF, &e) *
            phase_sinc((float3)(0.0f, 1.0f, 0.0f), n, step, trig, PHASE_HALF, &e) *
            phase_sinc((float3)(0.0f, 0.0f, 1.0f), n, step, trig, PHASE_HALF, &e);
  return power(p, FILTER_ORDER + 1);
#endif
}

// Where octant node (i, j, k) goes.
inline int spectrum_index(int resolution, int i, int j, int k) {
  const int nodes = resolution / 2 + 1;
  return (k * nodes + j) * nodes + i;
}

// One work-item per octant node (i, j, k) ∈ [0, R/2]³ (the range along x rounded up).
__kernel void filter_spectrum(__global float2* lines, int resolution, float step, __global const float* trig) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  if (2 * i > resolution) return;
  float v = spectrum_at(step, (int3)(i, j, k), trig);
  lines[spectrum_index(resolution, i, j, k)] = (float2)(v, 0.0f);
}

// The spectrum of ∂φ/∂x, iω_x·φ̂(ω), for the derivative tables: purely imaginary, odd in ω_x
// and even in ω_y, ω_z: along x it is Hermitian (F(−k) = −F(k) = F(k)*), so its inverse is real
// (the derivative) and the same Hermitian-to-real transform applies. The Nyquist term i = R/2
// is its own mirror image, where an odd sequence must vanish: it is set to 0.
__kernel void filter_derivative_spectrum(__global float2* lines, int resolution, float step,
                                         __global const float* trig) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  if (2 * i > resolution) return;
  float v = 2 * i == resolution ? 0.0f : step * (float)i * spectrum_at(step, (int3)(i, j, k), trig);
  lines[spectrum_index(resolution, i, j, k)] = (float2)(0.0f, v);
}
