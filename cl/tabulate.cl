// From the raw inverse DFT of the sampled spectrum (cl/octant_transform.cl) to the kernel
// table: output index n of each axis is the spatial node Δ·n, so the octant nodes are read
// directly; the scale (Δω/2π)³ = 1/(2B)³ turns the sum into the inverse Fourier integral.

// The transformed value at octant node (i, j, k): the z pass leaves line (i, j) along z.
inline float transformed_node(__global const float* grid, int resolution, int i, int j, int k) {
  return grid[(j * (resolution / 2 + 1) + i) * resolution + k];
}

// One work-item per wedge node (i, j, k), padding included; nodes past R/2 hold 0.
__kernel void tabulate_from_grid(__global const float* grid, int resolution, float scale,
                                 __global float* table) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  if (j > i + 1 || k > j + 1) return;
  int half_res = resolution / 2;
  float v = 0.0f;
  if (i <= half_res && j <= half_res && k <= half_res)
    v = transformed_node(grid, resolution, i, j, k) * scale;
  table[wedge_index(i, j, k)] = v;
}

// The same for a derivative table (lib/include/bccspline/derivative_layout.hpp): node
// (i, j, k), 0 ≤ i, j ≤ R/2 + 1, k ≤ j + 1, stored at i·plane_size + j(j+3)/2 + k; the grid
// holds the raw inverse DFT of iω_x·φ̂, which (scaled) is ∂φ/∂x. Nodes past R/2 lie
// outside the support and hold 0 (the grid there is the periodic image of the far side).
__kernel void tabulate_derivative_from_grid(__global const float* grid, int resolution, float scale,
                                            int plane_size, __global float* table) {
  int i = get_global_id(0), j = get_global_id(1), k = get_global_id(2);
  if (k > j + 1) return;
  int half_res = resolution / 2;
  float v = 0.0f;
  if (i <= half_res && j <= half_res && k <= half_res) v = transformed_node(grid, resolution, i, j, k) * scale;
  table[i * plane_size + wedge_column(j) + k] = v;
}
