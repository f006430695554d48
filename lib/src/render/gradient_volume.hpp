#pragma once
#include <functional>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/volume.hpp"
#include "device/context_impl.hpp"
#include "device/device_volume.hpp"

namespace bccspline::detail {

// The gradient volume of RenderOptions::gradient precomputed: at every sample p, the gradient
// g(p) the ray caster shades with there, three planar volumes of the samples' layout one after
// another (x, y, z), lattice units; with `interleaved` one float4 a sample instead, (f(p), g(p)),
// for the reconstructions that take the value and the gradient with the same weights
// (cl/gradient_volume.cl).
//
// g is linear in the samples and the same function of the neighbourhood at every sample, so it is
// the samples convolved with a fixed stencil. The stencil is taken from `lattice_gradients`, the
// ray caster's own gradient at every sample of a volume (cl/raycast.cl), run on a small volume
// holding one impulse per sub-lattice, and then applied to the whole volume by
// cl/gradient_volume.cl: the same gradient as evaluating it at every sample, up to the order of
// the float sums, at a small fraction of the cost (central differences cost six reconstructions
// a sample).
//
// lattice_gradients(impulse) returns the 3 × impulse.size() gradients of that volume, made with
// the renderer's program. Clamping to the edge is the reconstruction's: the stencil reads sample
// indices clamped per axis, as reconstruct_at does.
cl::Buffer make_gradient_volume(Context::Impl& cl, const Filter& filter, const DeviceVolume& samples,
                                const Volume& volume, const std::string& build_options,
                                const std::function<std::vector<float>(const Volume& impulse)>& lattice_gradients,
                                bool interleaved);

}  // namespace bccspline::detail
