// φ(y) at arbitrary points, as reconstruction sees it: zero outside the support, exact for
// the indicators, trilinear table lookup otherwise.
__kernel void lookup_table(__global const float* table, float inv_spacing, int half_res,
                           __global const float* points, __global float* values, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 y = vload3(g, points);
  values[g] = in_support(y) ? kernel_weight(table, y, inv_spacing, half_res) : 0.0f;
}
