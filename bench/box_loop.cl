// Reconstruction over the whole candidate box CANDIDATE_LO … CANDIDATE_HI of each sub-lattice,
// a branch per candidate (in_table_support) and a scalar lookup for those inside: the plain
// loop, kept here so that the rows reconstruct-boxloop/… can measure the library's lane loop
// (reconstruct_at in cl/common.clh) against it. Same arguments as reconstruct_values in
// cl/reconstruct.cl.

inline float reconstruct_box_loop(__global const float* volume, int4 dims, float3 u0, __global const float* table,
                                  float inv_spacing, int half_res) {
  float sum = 0.0f;
  const int sub_size = dims.x * dims.y * dims.z;
  for (int s = 0; s < SUBLATTICES; ++s) {
    float3 u = u0 - (float)s * 0.5f;
    float3 base = floor(u);
    float3 t = u - base;
    int3 b = convert_int3(base);
    __global const float* samples = volume + s * sub_size;
    for (int mz = CANDIDATE_LO; mz <= CANDIDATE_HI; ++mz) {
      int iz = clamp(b.z + mz, 0, dims.z - 1);
      for (int my = CANDIDATE_LO; my <= CANDIDATE_HI; ++my) {
        int iy = clamp(b.y + my, 0, dims.y - 1);
        __global const float* row = samples + (iz * dims.y + iy) * dims.x;
        for (int mx = CANDIDATE_LO; mx <= CANDIDATE_HI; ++mx) {
          float3 y = t - (float3)((float)mx, (float)my, (float)mz);
          if (in_table_support(y, inv_spacing)) sum += row[clamp(b.x + mx, 0, dims.x - 1)] * kernel_weight(table, y, inv_spacing, half_res);
        }
      }
    }
  }
  return sum;
}

__kernel void reconstruct_values_box_loop(__global const float* volume, int4 dims, float4 origin_h,
                                          __global const float* table, float inv_spacing, int half_res,
                                          __global const float* points, __global float* values, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  values[g] = reconstruct_box_loop(volume, dims, u, table, inv_spacing, half_res);
}
