// The angular error of a rendered isosurface (lib/include/bccspline/study/angular_error.hpp):
// the angle between ∇f̃ and the analytic signal's exact gradient (signals.clh) at each hit, in
// degrees. hits and gradients are RenderResult's surface outputs, three floats a pixel, NaN
// where the ray missed; so is the angle there. One work-item per pixel.

__kernel void angular_error(int kind, __global const float *hits, __global const float *gradients,
                            __global float *angle, uint count) {
  size_t i = get_global_id(0);
  if (i >= count) return;
  float3 hit = vload3(i, hits);
  if (isnan(hit.x)) {
    angle[i] = NAN;
    return;
  }
  float3 grad = vload3(i, gradients);
  float3 exact = signal_gradient(kind, hit);
  // atan2(|a×b|, a·b) keeps its accuracy at small angles, where acos of the cosine does not.
  angle[i] = degrees(atan2(length(cross(grad, exact)), dot(grad, exact)));
}
