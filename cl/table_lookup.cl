// φ(y) at arbitrary points, as reconstruction sees it: zero where reconstruction visits no
// lattice point (in_table_support), exact for the indicators, trilinear table lookup otherwise.
__kernel void lookup_table(__global const float* table, float inv_spacing, int half_res,
                           __global const float* points, __global float* values, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 y = vload3(g, points);
  values[g] = in_table_support(y, inv_spacing) ? kernel_weight(table, y, inv_spacing, half_res) : 0.0f;
}
