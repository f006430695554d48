// The analytic gradient ∇f̃ = Σ_p f(p) ∇φ((x − p)/h)/h at a list of points (x, y, z packed),
// from a derivative table (reconstruct_gradient_at in common.clh). origin_h = (origin, h).

__kernel void reconstruct_analytic_gradients(__global const float* volume, int4 dims, float4 origin_h,
                                             __global const float* derivative, float inv_spacing, int half_res,
                                             int plane_size, __global const float* points,
                                             __global float* gradients, uint count) {
  uint g = get_global_id(0);
  if (g >= count) return;
  float3 u = (vload3(g, points) - origin_h.xyz) / origin_h.w;
  float3 d = reconstruct_gradient_at(volume, dims, u, derivative, inv_spacing, half_res, plane_size);
  vstore3(d / origin_h.w, g, gradients);
}
