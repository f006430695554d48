// Raw trilinear lookups in a wedge table, the ceiling of what reconstruction can reach. Each
// work-item makes up its own points (no point buffer to read) and sums LOOKUPS lookups, writing
// one float, so that the lookups are nearly all it does. The points lie in the table's box
// [−box, box]³. Each pattern comes twice: eight lookups at once in vector lanes
// (table_lookup_nodes8, as reconstruction makes them) and one at a time (table_lookup).

#define LOOKUPS 8

// Coherent: work-item g takes raster cell (g mod 256, g/256 mod 256, g/65536) of the box and
// looks up LOOKUPS points along z in it; neighbouring work-items read neighbouring table
// entries. layers = work-items / 65536.
inline float3 coherent_start(uint g, float box, int layers, float* zpitch) {
  float pitch = 2.0f * box / 256.0f;
  *zpitch = 2.0f * box / (float)(layers * LOOKUPS);
  return (float3)(-box + ((float)(g & 255u) + 0.5f) * pitch, -box + ((float)((g >> 8) & 255u) + 0.5f) * pitch,
                  -box + ((float)((g >> 16) * LOOKUPS) + 0.5f) * *zpitch);
}

__kernel void lookup_coherent(__global const float* table, float inv_spacing, int half_res, float box,
                              int layers, __global float* out) {
  uint g = get_global_id(0);
  float zpitch;
  float3 y = coherent_start(g, box, layers, &zpitch);
  float8 z = y.z + zpitch * (float8)(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f);
  float8 v = table_lookup_nodes8(table, (float8)(fabs(y.x) * inv_spacing), (float8)(fabs(y.y) * inv_spacing),
                                 fabs(z) * inv_spacing, half_res);
  out[g] = ((v.s0 + v.s1) + (v.s2 + v.s3)) + ((v.s4 + v.s5) + (v.s6 + v.s7));
}

__kernel void lookup_coherent_scalar(__global const float* table, float inv_spacing, int half_res, float box,
                                     int layers, __global float* out) {
  uint g = get_global_id(0);
  float zpitch;
  float3 y = coherent_start(g, box, layers, &zpitch);
  float sum = 0.0f;
  for (int k = 0; k < LOOKUPS; ++k) {
    sum += table_lookup(table, y, inv_spacing, half_res);
    y.z += zpitch;
  }
  out[g] = sum;
}

// Random: each lookup at an independent uniform point of the box (10 bits per coordinate:
// 1024 positions per axis, finer than the table's cells), from mix32 (common.clh): consecutive
// inputs give unrelated outputs, so every lookup lands in an unrelated table cell.
inline float3 random_point(uint g, int k, float box) {
  uint h = mix32(g * LOOKUPS + (uint)k);
  float3 y = (float3)((float)(h & 1023u), (float)((h >> 10) & 1023u), (float)((h >> 20) & 1023u));
  return (y + 0.5f) * (2.0f * box / 1024.0f) - box;
}

__kernel void lookup_random(__global const float* table, float inv_spacing, int half_res, float box,
                            int layers, __global float* out) {
  uint g = get_global_id(0);
  float x[LOOKUPS], y[LOOKUPS], z[LOOKUPS];
  for (int k = 0; k < LOOKUPS; ++k) {
    float3 p = fabs(random_point(g, k, box)) * inv_spacing;
    x[k] = p.x;
    y[k] = p.y;
    z[k] = p.z;
  }
  float8 v = table_lookup_nodes8(table, vload8(0, x), vload8(0, y), vload8(0, z), half_res);
  out[g] = ((v.s0 + v.s1) + (v.s2 + v.s3)) + ((v.s4 + v.s5) + (v.s6 + v.s7));
}

__kernel void lookup_random_scalar(__global const float* table, float inv_spacing, int half_res, float box,
                                   int layers, __global float* out) {
  uint g = get_global_id(0);
  float sum = 0.0f;
  for (int k = 0; k < LOOKUPS; ++k) sum += table_lookup(table, random_point(g, k, box), inv_spacing, half_res);
  out[g] = sum;
}
