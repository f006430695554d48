// The gradient volume of RenderOptions::gradient precomputed (lib/src/render/gradient_volume.hpp):
// the shading gradient at every sample is linear in the samples and the same function of the
// neighbourhood everywhere, so it is a discrete convolution of the samples with a fixed stencil
// (taken on the host from the ray caster's own gradient at an impulse). Applying the stencil
// costs a few hundred multiply-adds a sample, where evaluating the gradient there (six
// reconstructions for central differences) costs thousands.
//
// taps[t] = (di, dj, dk, s'): sample p = (s, i, j, k) reads sample (s', i + di, j + dj, k + dk),
// each index read through the mirror extension as reconstruct_at reads it, with the weights
// weights[t].xyz. The taps of output sub-lattice s are [first[s], first[s + 1]). The output is
// three planar volumes of the samples' layout, one after another (x, y, z), or with interleaved
// one float4 a sample, (f, g.x, g.y, g.z): the sample's value beside its gradient, so that a
// reconstruction taking both with the same weights reads one 16-byte element a lattice point
// where the planar layout has it read four floats from four arrays.
__kernel void stencil_gradients(__global const float* volume, int4 dims, int sublattices,
                                __global const int4* taps, __global const float4* weights,
                                __global const int* first, int interleaved, __global float* gradients) {
  const int sub_size = dims.x * dims.y * dims.z, total = sublattices * sub_size;
  const int n = (int)get_global_id(0);
  if (n >= total) return;
  const int s = n / sub_size, r = n % sub_size;
  // The mirror planes (common.clh, mirror_index_top) of the volume's lattice.
  const int3 tops = sublattices == 2 ? 2 * dims.xyz - 1 : 2 * dims.xyz - 2;
  const int i = r % dims.x, j = (r / dims.x) % dims.y, k = r / (dims.x * dims.y);
  float3 g = (float3)(0.0f);
  for (int t = first[s]; t < first[s + 1]; ++t) {
    const int4 tap = taps[t];
    const int x = mirror_index_top(i + tap.x, tap.w, dims.x, tops.x),
              y = mirror_index_top(j + tap.y, tap.w, dims.y, tops.y),
              z = mirror_index_top(k + tap.z, tap.w, dims.z, tops.z);
    g += weights[t].xyz * volume[tap.w * sub_size + (z * dims.y + y) * dims.x + x];
  }
  if (interleaved) {
    vstore4((float4)(volume[n], g), n, gradients);
  } else {
    gradients[n] = g.x;
    gradients[total + n] = g.y;
    gradients[2 * total + n] = g.z;
  }
}
