// Reconstruction f̃(x) = Σ_p f(p) φ((x − p)/h) at a list of points (x, y, z packed), its
// central-difference gradient (offset h/2 on each side, docs/mathematics.md), and the number of
// lattice points visited. origin_h = (origin, h).

__kernel void reconstruct_values(__global const float* volume, int4 dims, float4 origin_h,
                                 __global const float* table, float inv_spacing, int half_res,
                                 __global const float* points, __global float* values, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  int visited;
  values[g] = reconstruct_at(volume, dims, u, table, inv_spacing, half_res, &visited);
}

__kernel void reconstruct_gradients(__global const float* volume, int4 dims, float4 origin_h,
                                    __global const float* table, float inv_spacing, int half_res,
                                    __global const float* points, __global float* gradients,
                                    uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  int visited;
  // An offset of h/2 is ½ in lattice units; the difference quotient divides by 2·(h/2) = h.
  float3 d;
  d.x = reconstruct_at(volume, dims, u + (float3)(0.5f, 0.0f, 0.0f), table, inv_spacing, half_res, &visited) -
        reconstruct_at(volume, dims, u - (float3)(0.5f, 0.0f, 0.0f), table, inv_spacing, half_res, &visited);
  d.y = reconstruct_at(volume, dims, u + (float3)(0.0f, 0.5f, 0.0f), table, inv_spacing, half_res, &visited) -
        reconstruct_at(volume, dims, u - (float3)(0.0f, 0.5f, 0.0f), table, inv_spacing, half_res, &visited);
  d.z = reconstruct_at(volume, dims, u + (float3)(0.0f, 0.0f, 0.5f), table, inv_spacing, half_res, &visited) -
        reconstruct_at(volume, dims, u - (float3)(0.0f, 0.0f, 0.5f), table, inv_spacing, half_res, &visited);
  vstore3(d / origin_h.w, g, gradients);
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
