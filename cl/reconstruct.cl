// Reconstruction f̃(x) = Σ_p f(p) φ((x − p)/h) at a list of points (x, y, z packed), its central
// differences (docs/mathematics.md), and the number of lattice points visited. origin_h =
// (origin, h). The table method's ∇f̃ is cl/gradient.cl's, from a derivative table.

__kernel void reconstruct_values(__global const float* volume, int4 dims, float4 origin_h,
                                 __global const float* table, float inv_spacing, int half_res,
                                 __global const float* points, __global float* values, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  int visited;
  values[g] = reconstruct_at(volume, dims, u, table, inv_spacing, half_res, &visited);
}

// Central differences of f̃ along each axis: (f̃(x + s·e_d) − f̃(x − s·e_d)) / 2s. `offset` is s
// in lattice units (s/h), added to the point's lattice coordinates so that s = h/2 shifts by
// exactly ½; `step` is 2s in world units, the divisor.
__kernel void reconstruct_central_differences(__global const float* volume, int4 dims, float4 origin_h,
                                              __global const float* table, float inv_spacing, int half_res,
                                              float offset, float step, __global const float* points,
                                              __global float* gradients, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  int visited;
  float3 d;
  d.x = reconstruct_at(volume, dims, u + (float3)(offset, 0.0f, 0.0f), table, inv_spacing, half_res, &visited) -
        reconstruct_at(volume, dims, u - (float3)(offset, 0.0f, 0.0f), table, inv_spacing, half_res, &visited);
  d.y = reconstruct_at(volume, dims, u + (float3)(0.0f, offset, 0.0f), table, inv_spacing, half_res, &visited) -
        reconstruct_at(volume, dims, u - (float3)(0.0f, offset, 0.0f), table, inv_spacing, half_res, &visited);
  d.z = reconstruct_at(volume, dims, u + (float3)(0.0f, 0.0f, offset), table, inv_spacing, half_res, &visited) -
        reconstruct_at(volume, dims, u - (float3)(0.0f, 0.0f, offset), table, inv_spacing, half_res, &visited);
  vstore3(d / step, g, gradients);
}

__kernel void count_neighbours(__global const float* volume, int4 dims, float4 origin_h,
                               __global const float* table, float inv_spacing, int half_res,
                               __global const float* points, __global int* counts, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  int visited;
  reconstruct_at(volume, dims, u, table, inv_spacing, half_res, &visited);
  counts[g] = visited;
}
