// Samples an analytic signal (signals.clh, signal_value) on a lattice volume (sample_signal of
// lib/include/bccspline/study/signal.hpp).
// dims = (X, Y, Z, sub-lattices); origin_h = (origin, h). One work-item per sample; the third
// global dimension runs over z within each sub-lattice, matching the storage [s][z][y][x].

__kernel void sample_signal(int kind, int4 dims, float4 origin_h, __global float* samples) {
  int i = get_global_id(0), j = get_global_id(1), sk = get_global_id(2);
  int s = sk / dims.z, k = sk % dims.z;
  float offset = 0.5f * (float)s;
  float3 x = origin_h.xyz + origin_h.w * ((float3)((float)i, (float)j, (float)k) + offset);
  samples[((size_t)sk * dims.y + j) * dims.x + i] = signal_value(kind, x);
}
