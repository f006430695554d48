// The precise mode's reconstruction on the device (precise.hpp, PreciseDeviceReconstructor):
// f̃(x) = Σ_p f(p) φ((x − p)/h) and ∇f̃ = Σ_p f(p) ∇φ((x − p)/h)/h in double precision, φ from the
// double form of the filter's exact header (exact_<ident>_value_gradient_double, cl/exact/), for
// devices with cl_khr_fp64. Every lattice point in the kernel's support box is visited, one at a
// time: the precise mode wants the exact sum, not the ranked lanes of the float path. Samples
// outside the volume read the mirror extension, as everywhere (common.clh). Built with the exact method's options
// and headers (exact_program), like reconstruct_exact.cl.
#pragma OPENCL EXTENSION cl_khr_fp64 : enable

// φ and ∇φ in double at y: the generated header's, or for a data-driven filter (EXACT_DATA) the
// data evaluator's over the double array `data` (cl/exact/exact_data.clh; the others ignore it).
#if EXACT_DATA
inline double exact_double_value_gradient(__global const double* data, double3 y, double3* gradient) {
  return exact_data_value_gradient_double(data, y, gradient);
}
#else
inline double exact_double_value_gradient(__global const double* data, double3 y, double3* gradient) {
  return EXACT_CAT(EXACT_CAT(exact_, EXACT_IDENT), _value_gradient_double)(y, gradient);
}
#endif

// The sum at world point x; the gradient (world units) when `gradient` is not null.
inline double exact_sum_double(__global const double* volume, int4 dims, double4 origin_h,
                               __global const double* exact_data, double3 x, double3* gradient) {
  const int sub_size = dims.x * dims.y * dims.z;
  const double B = HALF_WIDTH;
  double sum = 0.0;
  double3 g = (double3)(0.0);
  for (int s = 0; s < SUBLATTICES; ++s) {
    const double3 u = (x - origin_h.xyz) / origin_h.w - (double)s * 0.5;
    // The indices i with |u − i| < B along each axis.
    const int3 lo = convert_int3(floor(u - B)) + 1, hi = convert_int3(ceil(u + B)) - 1;
    for (int k = lo.z; k <= hi.z; ++k)
      for (int j = lo.y; j <= hi.y; ++j)
        for (int i = lo.x; i <= hi.x; ++i) {
          const double3 y = u - (double3)((double)i, (double)j, (double)k);
          double3 gi;
          const double w = exact_double_value_gradient(exact_data, y, &gi);
          if (w == 0.0 && gi.x == 0.0 && gi.y == 0.0 && gi.z == 0.0) continue;
          const int3 m = mirror_index3((int3)(i, j, k), s, dims);
          const double f = volume[s * sub_size + (m.z * dims.y + m.y) * dims.x + m.x];
          sum += f * w;
          g += f * gi;
        }
  }
  if (gradient) *gradient = g / origin_h.w;
  return sum;
}

__kernel void exact_values_double(__global const double* volume, int4 dims, double4 origin_h,
                                  __global const double* exact_data, __global const float* points,
                                  __global double* values, uint count) {
  uint n = get_global_id(0);
  if (n >= count) return;
  values[n] = exact_sum_double(volume, dims, origin_h, exact_data, convert_double3(vload3(n, points)), 0);
}

// Four doubles per point: f̃, then ∇f̃ (world units).
__kernel void exact_values_gradients_double(__global const double* volume, int4 dims, double4 origin_h,
                                            __global const double* exact_data, __global const float* points,
                                            __global double* out, uint count) {
  uint n = get_global_id(0);
  if (n >= count) return;
  double3 gradient;
  const double value =
      exact_sum_double(volume, dims, origin_h, exact_data, convert_double3(vload3(n, points)), &gradient);
  vstore4((double4)(value, gradient), n, out);
}
