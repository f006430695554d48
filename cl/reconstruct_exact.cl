// Reconstruction by the exact method (cl/exact/exact_reconstruct.clh): f̃ at a list of points
// (x, y, z packed), f̃ with its analytic gradient ∇f̃ = Σ_p f(p) ∇φ((x − p)/h)/h from the same
// pass over the lattice points, the number of lattice points visited, and the kernel φ itself
// (and ∇φ) at points y in units of h. origin_h = (origin, h). `exact_data` is the data form's
// array of a data-driven filter (cl/exact/exact_data.clh); the other filters ignore it. A filter
// with lanes (a point-fold form that has them, the separable cc<n>) takes EXACT_POINTS_PER_ITEM = 8
// points per work-item in
// exact_values, exact_values_gradients and exact_neighbour_counts (the host launches a work-item
// per eight).

#if EXACT_POINTS_PER_ITEM == 8
// Eight points per work-item, in the lanes of exact_reconstruct8_at; the last item repeats its
// last point in the lanes past `count` and stores only its own.
HOT_INLINE void exact_points8(__global const float* points, float4 origin_h, uint first, uint count, float8* ux,
                              float8* uy, float8* uz) {
  float x[8], y[8], z[8];
  for (int l = 0; l < 8; ++l) {
    const float3 u = (vload3(min(first + l, count - 1), points) - origin_h.xyz) / origin_h.w;
    x[l] = u.x;
    y[l] = u.y;
    z[l] = u.z;
  }
  *ux = vload8(0, x);
  *uy = vload8(0, y);
  *uz = vload8(0, z);
}

__kernel void exact_values(__global const float* volume, int4 dims, float4 origin_h, __global const float* exact_data,
                           __global const float* points, __global float* values, uint count) {
  const uint first = 8 * get_global_id(0);
  if (first >= count) return;
  float8 ux, uy, uz, unused;
  exact_points8(points, origin_h, first, count, &ux, &uy, &uz);
  float v[8];
  vstore8(exact_reconstruct8_at(volume, dims, ux, uy, uz, false, &unused, &unused, &unused), 0, v);
  for (int l = 0; l < 8; ++l)
    if (first + l < count) values[first + l] = v[l];
}

__kernel void exact_values_gradients(__global const float* volume, int4 dims, float4 origin_h,
                                     __global const float* exact_data, __global const float* points,
                                     __global float* out, uint count) {
  const uint first = 8 * get_global_id(0);
  if (first >= count) return;
  float8 ux, uy, uz, gx, gy, gz;
  exact_points8(points, origin_h, first, count, &ux, &uy, &uz);
  float v[8], x[8], y[8], z[8];
  vstore8(exact_reconstruct8_at(volume, dims, ux, uy, uz, true, &gx, &gy, &gz), 0, v);
  vstore8(gx / origin_h.w, 0, x);
  vstore8(gy / origin_h.w, 0, y);
  vstore8(gz / origin_h.w, 0, z);
  for (int l = 0; l < 8; ++l)
    if (first + l < count) vstore4((float4)(v[l], x[l], y[l], z[l]), first + l, out);
}

// The counts one point at a time (exact_reconstruct_at), for the eight points of the work-item.
__kernel void exact_neighbour_counts(__global const float* volume, int4 dims, float4 origin_h,
                                     __global const float* exact_data, __global const float* points,
                                     __global int* counts, uint count) {
  const uint first = 8 * get_global_id(0);
  for (uint g = first; g < min(first + 8, count); ++g) {
    const float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
    float3 unused;
    int visited;
    exact_reconstruct_at(volume, dims, exact_data, u, false, &unused, &visited);
    counts[g] = visited;
  }
}
#else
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
#endif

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
