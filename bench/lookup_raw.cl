// Raw trilinear lookups in a wedge table (table_lookup of cl/common.clh), the ceiling of what
// reconstruction can reach. Each work-item makes up its own points (no point buffer to read)
// and sums LOOKUPS lookups, writing one float, so that the lookups are nearly all it does.
// The points lie in the table's box [−box, box]³.

#define LOOKUPS 8

// Coherent: work-item g takes raster cell (g mod 256, g/256 mod 256, g/65536) of the box and
// looks up LOOKUPS points along z in it; neighbouring work-items read neighbouring table
// entries. layers = work-items / 65536.
__kernel void lookup_coherent(__global const float* table, float inv_spacing, int half_res, float box,
                              int layers, __global float* out) {
  uint g = get_global_id(0);
  float pitch = 2.0f * box / 256.0f;
  float zpitch = 2.0f * box / (float)(layers * LOOKUPS);
  float3 y = (float3)(-box + ((float)(g & 255u) + 0.5f) * pitch, -box + ((float)((g >> 8) & 255u) + 0.5f) * pitch,
                      -box + ((float)((g >> 16) * LOOKUPS) + 0.5f) * zpitch);
  float sum = 0.0f;
  for (int k = 0; k < LOOKUPS; ++k) {
    sum += table_lookup(table, y, inv_spacing, half_res);
    y.z += zpitch;
  }
  out[g] = sum;
}

// An integer mix (the finaliser of a multiplicative hash): consecutive inputs give unrelated
// outputs, so every lookup lands in an unrelated table cell.
inline uint mix_bits(uint x) {
  x ^= x >> 16;
  x *= 0x85ebca6bu;
  x ^= x >> 13;
  x *= 0xc2b2ae35u;
  x ^= x >> 16;
  return x;
}

// Random: each lookup at an independent uniform point of the box (10 bits per coordinate:
// 1024 positions per axis, finer than the table's cells).
__kernel void lookup_random(__global const float* table, float inv_spacing, int half_res, float box,
                            int layers, __global float* out) {
  uint g = get_global_id(0);
  float scale = 2.0f * box / 1024.0f;
  float sum = 0.0f;
  for (int k = 0; k < LOOKUPS; ++k) {
    uint h = mix_bits(g * LOOKUPS + (uint)k);
    float3 y = (float3)((float)(h & 1023u), (float)((h >> 10) & 1023u), (float)((h >> 20) & 1023u));
    sum += table_lookup(table, (y + 0.5f) * scale - box, inv_spacing, half_res);
  }
  out[g] = sum;
}
