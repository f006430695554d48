// Reconstruction by the exact method (cl/exact/exact_reconstruct.clh): f̃ at a list of points
// (x, y, z packed), f̃ with its analytic gradient ∇f̃ = Σ_p f(p) ∇φ((x − p)/h)/h from the same
// pass over the lattice points, the number of lattice points visited, and the kernel φ itself
// (and ∇φ) at points y in units of h. origin_h = (origin, h). `exact_data` is the data form's
// array of a data-driven filter (cl/exact/exact_data.clh); the other filters ignore it.

__kernel void exact_values(__global const float* volume, int4 dims, float4 origin_h, __global const float* exact_data,
                           __global const float* points, __global float* values, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  float3 unused;
  int visited;
  values[g] = exact_reconstruct_at(volume, dims, exact_data, u, false, &unused, &visited);
}

// Four floats per point: f̃, then ∇f̃ (world units).
__kernel void exact_values_gradients(__global const float* volume, int4 dims, float4 origin_h,
                                     __global const float* exact_data, __global const float* points,
                                     __global float* out, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  float3 gradient;
  int visited;
  float value = exact_reconstruct_at(volume, dims, exact_data, u, true, &gradient, &visited);
  vstore4((float4)(value, gradient / origin_h.w), g, out);
}

__kernel void exact_neighbour_counts(__global const float* volume, int4 dims, float4 origin_h,
                                     __global const float* exact_data, __global const float* points,
                                     __global int* counts, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  float3 unused;
  int visited;
  exact_reconstruct_at(volume, dims, exact_data, u, false, &unused, &visited);
  counts[g] = visited;
}

__kernel void exact_kernel_values(__global const float* exact_data, __global const float* points,
                                  __global float* values, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  values[g] = exact_phi(exact_data, vload3(g, points));
}

__kernel void exact_kernel_gradients(__global const float* exact_data, __global const float* points,
                                     __global float* gradients, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 gradient;
  exact_phi_gradient(exact_data, vload3(g, points), &gradient);
  vstore3(gradient, g, gradients);
}
