// The filter's Fourier transform φ̂(ω) (CONVENTIONS.md: f̂(ω) = ∫ f e^{−iω·x} dx) on the
// frequency grid of the tabulation, ω = step · (n mod± R) for grid index n, written as complex
// numbers (imaginary part 0) in clFFT's interleaved layout, x fastest.
//
// BCC-splines raise the exact transform of the truncated octahedron to the power n+1; box
// splines and cc<n> are products of sincs. Every spectrum is even in each coordinate, so a
// work-item evaluates one octant node and writes its (up to) 8 mirror images.

#if FILTER_FAMILY == FAMILY_BCC_SPLINE
// The truncated octahedron is the zonotope of six generators g_l, tiled by parallelepipeds
// spanned by three of them. With θ_l = ω·g_l/2, a tile spanned by B with centre
// Σ_{l∉B} σ_l g_l/2 (σ_l = ±1) contributes  vol · cos(Σ_{l∉B} σ_l θ_l) · Π_{b∈B} sinc(θ_b):
// exact, with no division by zero anywhere, from just six sin/cos pairs per frequency.
//
// geometry: 18 floats (the generators), then 13 per tile: σ_l (6), edge mask (6), volume.
inline float truncated_octahedron_fourier(float3 w, __constant const float* geometry, int tile_count) {
  float c[6], s[6], sn[6];
  for (int l = 0; l < 6; ++l) {
    float theta = 0.5f * dot(w, (float3)(geometry[3 * l], geometry[3 * l + 1], geometry[3 * l + 2]));
    s[l] = sincos(theta, &c[l]);
    sn[l] = fabs(theta) < 1e-3f ? 1.0f - theta * theta * (1.0f / 6.0f) : s[l] / theta;
  }
  float sum = 0.0f;
  for (int t = 0; t < tile_count; ++t) {
    __constant const float* tile = geometry + 18 + 13 * t;
    float re = 1.0f, im = 0.0f, amplitude = tile[12];
    for (int l = 0; l < 6; ++l) {
      float sigma = tile[l];
      if (tile[6 + l] != 0.0f) amplitude *= sn[l];
      if (sigma != 0.0f) {  // multiply by e^{iσθ}
        float nre = re * c[l] - im * sigma * s[l];
        im = re * sigma * s[l] + im * c[l];
        re = nre;
      }
    }
    sum += amplitude * re;
  }
  return sum;
}
#endif

inline float spectrum_at(float3 w, __constant const float* geometry, int tile_count) {
#if FILTER_FAMILY == FAMILY_BCC_SPLINE
  // Ω (χ̂/Ω)^{n+1}, Ω = ½
  return 0.5f * pown(2.0f * truncated_octahedron_fourier(w, geometry, tile_count), FILTER_ORDER + 1);
#elif FILTER_FAMILY == FAMILY_BOX_SPLINE
  // ½ Π_k sinc^order(d_k·ω/2), d = ½(1,1,1), ½(1,−1,−1), ½(−1,1,−1), ½(−1,−1,1)
  float p = sinc(0.25f * (w.x + w.y + w.z)) * sinc(0.25f * (w.x - w.y - w.z)) *
            sinc(0.25f * (-w.x + w.y - w.z)) * sinc(0.25f * (-w.x - w.y + w.z));
  return 0.5f * pown(p, FILTER_ORDER);
#else
  return pown(sinc(0.5f * w.x) * sinc(0.5f * w.y) * sinc(0.5f * w.z), FILTER_ORDER + 1);
#endif
}

// One work-item per octant node (i, j, k) ∈ [0, R/2]³.
__kernel void filter_spectrum(__global float2* grid, int resolution, float step,
                              __constant const float* geometry, int tile_count) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  float v = spectrum_at(step * (float3)((float)i, (float)j, (float)k), geometry, tile_count);
  int mi = (resolution - i) % resolution, mj = (resolution - j) % resolution, mk = (resolution - k) % resolution;
  int xs[2] = {i, mi}, ys[2] = {j, mj}, zs[2] = {k, mk};
  for (int c = 0; c < 8; ++c)
    grid[(zs[c >> 2] * resolution + ys[(c >> 1) & 1]) * resolution + xs[c & 1]] = (float2)(v, 0.0f);
}

// The spectrum of ∂φ/∂x, iω_x·φ̂(ω), for the derivative tables: purely imaginary, odd in ω_x
// and even in ω_y, ω_z, so the mirror image across x changes its sign. The Nyquist plane
// i = R/2 is its own mirror image, where an odd sequence must vanish: it is set to 0, which
// makes the inverse transform real (its real part is the derivative).
__kernel void filter_derivative_spectrum(__global float2* grid, int resolution, float step,
                                         __constant const float* geometry, int tile_count) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  float3 w = step * (float3)((float)i, (float)j, (float)k);
  float v = 2 * i == resolution ? 0.0f : w.x * spectrum_at(w, geometry, tile_count);
  int mi = (resolution - i) % resolution, mj = (resolution - j) % resolution, mk = (resolution - k) % resolution;
  int xs[2] = {i, mi}, ys[2] = {j, mj}, zs[2] = {k, mk};
  for (int c = 0; c < 8; ++c)
    grid[(zs[c >> 2] * resolution + ys[(c >> 1) & 1]) * resolution + xs[c & 1]] =
        (float2)(0.0f, (c & 1) ? -v : v);
}
