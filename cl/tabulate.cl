// From the raw inverse DFT of the sampled spectrum to the kernel table: the grid index is the
// spatial node (index n ↦ position Δ·(n mod± R)), so the octant nodes are read directly; the
// scale (Δω/2π)³ = 1/(2B)³ turns the sum into the inverse Fourier integral; the real part is
// kept (the spectrum is even, so the imaginary part is rounding and the unpaired Nyquist term).
// One work-item per wedge node (i, j, k), padding included; nodes past R/2 hold 0.
__kernel void tabulate_from_grid(__global const float2* grid, int resolution, float scale,
                                 __global float* table) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  if (j > i + 1 || k > j + 1) return;
  int half_res = resolution / 2;
  float v = 0.0f;
  if (i <= half_res && j <= half_res && k <= half_res)
    v = grid[(k * resolution + j) * resolution + i].x * scale;
  table[wedge_index(i, j, k)] = v;
}

// The same for a derivative table (lib/include/bccspline/derivative_layout.hpp): node
// (i, j, k), 0 ≤ i, j ≤ R/2 + 1, k ≤ j + 1, stored at i·plane_size + j(j+3)/2 + k; the grid
// holds the raw inverse DFT of iω_x·φ̂, whose real part (scaled) is ∂φ/∂x. Nodes past R/2 lie
// outside the support and hold 0 (the grid there is the periodic image of the far side).
__kernel void tabulate_derivative_from_grid(__global const float2* grid, int resolution, float scale,
                                            int plane_size, __global float* table) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  if (k > j + 1) return;
  int half_res = resolution / 2;
  float v = 0.0f;
  if (i <= half_res && j <= half_res && k <= half_res) v = grid[(k * resolution + j) * resolution + i].x * scale;
  table[i * plane_size + wedge_column(j) + k] = v;
}
