// Reconstruction by the exact method (cl/exact/exact_reconstruct.clh): f̃ at a list of points
// (x, y, z packed), f̃ with its analytic gradient ∇f̃ = Σ_p f(p) ∇φ((x − p)/h)/h from the same
// pass over the lattice points, the number of lattice points visited, and the kernel φ itself
// (and ∇φ) at points y in units of h. origin_h = (origin, h). `exact_data` is the data form's
// array of a data-driven filter (cl/exact/exact_data.clh); the other filters ignore it. A filter
// with lanes (a point-fold form that has them, the separable cc<n>) takes EXACT_POINTS_PER_ITEM
// points per work-item (8; bcc2's point-fold form and bcc3's as data more, sorted by case) in exact_values,
// exact_values_gradients and exact_neighbour_counts, and the host launches a work-item per
// EXACT_POINTS_PER_ITEM (ExactProgram::points_per_item).

#if EXACT_POINTS_PER_ITEM >= 8
// EXACT_POINTS_PER_ITEM points per work-item (a multiple of eight), in groups of eight in the
// lanes of exact_reconstruct8_at. With EXACT_SORTS_BY_CASE the groups take the item's points in
// the order of their cases (a counting sort by exact_case_of), so that a group meets few of the
// cases its lane form evaluates; otherwise in their own order. A group short of eight points (at
// the end of `count`) repeats its last point in the lanes past it, and each lane stores only its
// own point.
#if EXACT_POINTS_PER_ITEM % 8 != 0
#error "EXACT_POINTS_PER_ITEM must be a multiple of eight"
#endif

HOT_INLINE float3 exact_point(__global const float* points, float4 origin_h, uint g) {
  return (vload3(g, points) - origin_h.xyz) / origin_h.w;
}

// The item's n points (from `first`) in the order its groups take them: order[i] is the offset
// from `first` of the i-th point. Without EXACT_SORTS_BY_CASE it is left unset and unread: the
// groups take the points in their own order (EXACT_ITEM_POINT).
HOT_INLINE void exact_item_order(__global const float* exact_data, __global const float* points, float4 origin_h,
                                 uint first, int n, ushort* order) {
#if EXACT_SORTS_BY_CASE
  uchar kase[EXACT_POINTS_PER_ITEM];
  int start[EXACT_CASES + 1];
  for (int c = 0; c <= EXACT_CASES; ++c) start[c] = 0;
  for (int i = 0; i < n; ++i) {
    kase[i] = (uchar)exact_case_of(exact_data, exact_point(points, origin_h, first + i));
    ++start[kase[i] + 1];
  }
  for (int c = 1; c <= EXACT_CASES; ++c) start[c] += start[c - 1];
  for (int i = 0; i < n; ++i) order[start[kase[i]]++] = (ushort)i;
#endif
}

// The offset from `first` of the item's i-th point in its groups' order.
#if EXACT_SORTS_BY_CASE
#define EXACT_ITEM_POINT(order, i) ((int)(order)[i])
#else
#define EXACT_ITEM_POINT(order, i) (i)
#endif

// The lanes of group `group`: the points order[8·group + l], the last one repeated past n.
HOT_INLINE void exact_group8(__global const float* points, float4 origin_h, uint first, int n, const ushort* order,
                             int group, float8* ux, float8* uy, float8* uz) {
  float x[8], y[8], z[8];
  for (int l = 0; l < 8; ++l) {
    const float3 u = exact_point(points, origin_h, first + EXACT_ITEM_POINT(order, min(8 * group + l, n - 1)));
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
  const uint first = EXACT_POINTS_PER_ITEM * get_global_id(0);
  if (first >= count) return;
  const int n = (int)min(count - first, (uint)EXACT_POINTS_PER_ITEM);
  ushort order[EXACT_POINTS_PER_ITEM];
  exact_item_order(exact_data, points, origin_h, first, n, order);
  for (int group = 0; 8 * group < n; ++group) {
    float8 ux, uy, uz, unused;
    exact_group8(points, origin_h, first, n, order, group, &ux, &uy, &uz);
    float v[8];
    vstore8(exact_reconstruct8_at(volume, dims, exact_data, ux, uy, uz, false, &unused, &unused, &unused), 0, v);
    for (int l = 0; l < 8 && 8 * group + l < n; ++l) values[first + EXACT_ITEM_POINT(order, 8 * group + l)] = v[l];
  }
}

__kernel void exact_values_gradients(__global const float* volume, int4 dims, float4 origin_h,
                                     __global const float* exact_data, __global const float* points,
                                     __global float* out, uint count) {
  const uint first = EXACT_POINTS_PER_ITEM * get_global_id(0);
  if (first >= count) return;
  const int n = (int)min(count - first, (uint)EXACT_POINTS_PER_ITEM);
  ushort order[EXACT_POINTS_PER_ITEM];
  exact_item_order(exact_data, points, origin_h, first, n, order);
  for (int group = 0; 8 * group < n; ++group) {
    float8 ux, uy, uz, gx, gy, gz;
    exact_group8(points, origin_h, first, n, order, group, &ux, &uy, &uz);
    float v[8], x[8], y[8], z[8];
    vstore8(exact_reconstruct8_at(volume, dims, exact_data, ux, uy, uz, true, &gx, &gy, &gz), 0, v);
    vstore8(gx / origin_h.w, 0, x);
    vstore8(gy / origin_h.w, 0, y);
    vstore8(gz / origin_h.w, 0, z);
    for (int l = 0; l < 8 && 8 * group + l < n; ++l)
      vstore4((float4)(v[l], x[l], y[l], z[l]), first + EXACT_ITEM_POINT(order, 8 * group + l), out);
  }
}

// The counts one point at a time (exact_reconstruct_at), for the points of the work-item.
__kernel void exact_neighbour_counts(__global const float* volume, int4 dims, float4 origin_h,
                                     __global const float* exact_data, __global const float* points,
                                     __global int* counts, uint count) {
  const uint first = EXACT_POINTS_PER_ITEM * get_global_id(0);
  for (uint g = first; g < min(first + EXACT_POINTS_PER_ITEM, count); ++g) {
    float3 unused;
    int visited;
    exact_reconstruct_at(volume, dims, exact_data, exact_point(points, origin_h, g), false, &unused, &visited);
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
