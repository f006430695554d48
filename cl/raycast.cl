// Ray casting of a reconstructed volume (lib/include/bccspline/render.hpp). The program is
// built with the filter's options, so every value comes from reconstruct_at of common.clh, the
// code the resampler uses.
//
// Positions are marched in lattice units u = (x − origin)/h, where the volume is indexed; the ray
// parameter t stays in world units, so depth is a world distance. Samples sit at
// t_k = t_enter + k·step·h, t_enter the entry of the sample box (RenderOptions::sample_box; by
// default the box that clips), and a ray casts the k whose t_k lies in the box that clips; a hit
// is the first sign change of f̃ − iso between t_{k−1} and t_k.
//
// Empty-space skipping: blocks[] holds, per block of block_dims.w³ lattice cells (2³), what the
// host found from the samples under the filter's support (every filter here is non-negative, up
// to the tables' accuracy, so f̃ lies between their minimum and maximum):
//   isosurface: +1 f̃ > iso everywhere in the block, −1 f̃ < iso, 0 evaluate
//   dvr:        1 the transfer function is transparent over the block's range, 0 evaluate
// coarse_blocks[] holds the same per coarse block of coarse_dims.w³ cells (4³ blocks): the blocks'
// common state where all of them have it, 0 otherwise (render/block_range.hpp).
// A skipped sample is given the block's sign without a lookup, and the march jumps to the last
// sample inside the block; the samples are the same t_k as without skipping, so is the image.
// A block is tested once, at the first sample of the ray inside it: the march then knows the last
// sample before the block's exit and tests again only past it. Each level's blocks are walked as
// a 3D DDA (BlockWalk): the next block and its exit come from comparisons and one product per
// face crossed, not from a floor and a division per axis at every test. The coarse block is tested first,
// and where it is 0 the block; inside a coarse block of state 0 only the blocks are tested, up
// to its exit. A sample that rounding puts one block too far is evaluated rather than skipped,
// which changes nothing (evaluating is always right; skipping only saves the work).
//
// Profile counters (-DSAMPLE_COUNTERS=1, RenderOptions::count_samples): each work-item counts in
// private integers and adds them once, at its end, into counters[] (64-bit atomics):
//   0 rays (that enter the box)  1 samples marched  2 skipped  3 reconstructed  4 composited
// (reconstructed: evaluations of f̃ by the march and, for isosurfaces, the refinement; composited:
// DVR samples shaded and blended, isosurface hits shaded). Built without it, the counts compile
// to nothing.

// The derivative table (derivative_table.hpp) is read only when the program is built with
// -DANALYTIC_GRADIENT=1, the gradient volume only with -DGRADIENT_VOLUME=1; otherwise the host
// passes any buffer and zeros. Built with -DEXACT_METHOD=1, the program reconstructs by the exact
// method (value_at).
#define VOLUME_PARAMS __global const float *volume, int4 dims, __global const float *table, float inv_spacing, int half_res, \
                      __global const float *derivative, float d_inv_spacing, int d_half_res, int d_plane_size, \
                      __global const float *gradient_volume
#define VOLUME_ARGS volume, dims, table, inv_spacing, half_res, derivative, d_inv_spacing, d_half_res, d_plane_size, \
                    gradient_volume
#ifndef GRADIENT_VOLUME
#define GRADIENT_VOLUME 0
#endif

// f̃ at u (lattice units): the table's lookups, or with EXACT_METHOD the exact piecewise
// polynomials of cl/exact/ (the program then holds the filter's exact header and
// exact_reconstruct.clh; its `table` is then the data form's array for a data-driven filter,
// cl/exact/exact_data.clh, and otherwise a stand-in, never read).
// reconstruct_samples_at reconstructs any samples of the volume's layout so (value_at: the
// volume's own; the gradient volume's channels).
inline float reconstruct_samples_at(__global const float *samples, VOLUME_PARAMS, float3 u) {
  int visited;
#if EXACT_METHOD
  float3 unused;
  return exact_reconstruct_at(samples, dims, table, u, false, &unused, &visited);
#else
  return reconstruct_at(samples, dims, u, table, inv_spacing, half_res, &visited);
#endif
}
inline float value_at(VOLUME_PARAMS, float3 u) { return reconstruct_samples_at(volume, VOLUME_ARGS, u); }

// ∂f̃/∂u by central differences with offset ½ in lattice units (h/2, docs/mathematics.md); the world
// gradient is this divided by h (the quotient's denominator 2·(h/2)). With ANALYTIC_GRADIENT,
// the exact ∂f̃/∂u = Σ_p f(p)∇φ(u − p) from the derivative table instead (same units).
inline float3 gradient_at(VOLUME_PARAMS, float3 u) {
#if ANALYTIC_GRADIENT
  return reconstruct_gradient_at(volume, dims, u, derivative, d_inv_spacing, d_half_res, d_plane_size);
#else
  float3 d;
  d.x = value_at(VOLUME_ARGS, u + (float3)(0.5f, 0.0f, 0.0f)) - value_at(VOLUME_ARGS, u - (float3)(0.5f, 0.0f, 0.0f));
  d.y = value_at(VOLUME_ARGS, u + (float3)(0.0f, 0.5f, 0.0f)) - value_at(VOLUME_ARGS, u - (float3)(0.0f, 0.5f, 0.0f));
  d.z = value_at(VOLUME_ARGS, u + (float3)(0.0f, 0.0f, 0.5f)) - value_at(VOLUME_ARGS, u - (float3)(0.0f, 0.0f, 0.5f));
  return d;
#endif
}

// ONE_PASS_GRADIENT (the host's choice, RenderOptions::gradient): the exact method of a
// continuous filter takes f̃ and its analytic ∂f̃/∂u from one pass over the lattice points, so
// shading costs one evaluation instead of seven.
//
// GRADIENT_VOLUME (RenderOptions::gradient precomputed): the shading gradient comes from the
// gradient volume, three planar volumes of ∂f̃/∂u at the samples (lattice_gradients below, once
// per renderer, quasi-interpolated), reconstructed by the filter at u: G(u) = Σ_p (Q ∗ g)(p) φ(u − p). The table method
// and the exact method of cc<n> take their weights once for f̃ and the three channels
// (reconstruct_channels_at, exact_reconstruct_channels_at), the point-fold forms with a channels
// form their polynomial once for all four in float4; the other exact filters and the indicators
// reconstruct the channels as three more values.

#if GRADIENT_VOLUME
// CHANNELS_WITH_VALUE: whether one pass reconstructs G's channels with the value (the table
// method; the exact method where it has exact_reconstruct_channels_at: cc<n>, box-linear, bcc1,
// box-cubic). Otherwise G is three more reconstructions, which DVR takes only for the samples it
// composites (gradient_volume_at).
// Its gradient volume is then interleaved, one float4 (f, ∂f̃/∂u) a sample
// (GRADIENT_VOLUME_INTERLEAVED, which the host decides by the same rule, render.cpp), and planar
// otherwise.
#if (EXACT_METHOD && defined(EXACT_HAS_CHANNELS)) || (!EXACT_METHOD && !PIECEWISE_CONSTANT)
#define CHANNELS_WITH_VALUE 1
#else
#define CHANNELS_WITH_VALUE 0
#endif
#ifndef GRADIENT_VOLUME_INTERLEAVED
#define GRADIENT_VOLUME_INTERLEAVED 0
#endif
#if GRADIENT_VOLUME_INTERLEAVED != CHANNELS_WITH_VALUE
#error "the host's layout of the gradient volume disagrees with CHANNELS_WITH_VALUE"
#endif

// G at u (lattice units), as three reconstructions of its channels.
inline float3 gradient_volume_at(VOLUME_PARAMS, float3 u) {
  const int total = SUBLATTICES * dims.x * dims.y * dims.z;
  return (float3)(reconstruct_samples_at(gradient_volume, VOLUME_ARGS, u),
                  reconstruct_samples_at(gradient_volume + total, VOLUME_ARGS, u),
                  reconstruct_samples_at(gradient_volume + 2 * total, VOLUME_ARGS, u));
}

// f̃ and G at u (lattice units).
inline float value_gradient_at(VOLUME_PARAMS, float3 u, float3 *gradient) {
#if EXACT_METHOD && defined(EXACT_HAS_CHANNELS)
  return exact_reconstruct_channels_at(volume, dims, u, gradient_volume, gradient);
#elif !CHANNELS_WITH_VALUE
  *gradient = gradient_volume_at(VOLUME_ARGS, u);
  return value_at(VOLUME_ARGS, u);
#else
  int visited;
  return reconstruct_channels_at(volume, dims, u, table, inv_spacing, half_res, true, gradient_volume, gradient,
                                 &visited);
#endif
}
#elif ONE_PASS_GRADIENT
// f̃ and ∂f̃/∂u at u (lattice units) from one pass.
inline float value_gradient_at(VOLUME_PARAMS, float3 u, float3 *gradient) {
  int visited;
  return exact_reconstruct_at(volume, dims, table, u, true, gradient, &visited);
}
#endif

// ∂f̃/∂u for the shading: analytic by the exact method, G from the gradient volume, otherwise
// gradient_at.
inline float3 shading_gradient_at(VOLUME_PARAMS, float3 u) {
#if ONE_PASS_GRADIENT || GRADIENT_VOLUME
  float3 gradient;
  value_gradient_at(VOLUME_ARGS, u, &gradient);
  return gradient;
#else
  return gradient_at(VOLUME_ARGS, u);
#endif
}

// Work-items walk the image in 8×8 tiles, so a work-group's rays are neighbours in both
// directions and share the volume and table entries they read. g is the pixel's index in the
// output (row-major within the band of rows).
inline bool tile_pixel(size_t id, int width, int rows, int row0, int *px, int *py, int *g) {
  int tiles_x = (width + 7) / 8;
  int tile = (int)(id / 64), in = (int)(id % 64);
  int x = (tile % tiles_x) * 8 + in % 8, y = (tile / tiles_x) * 8 + in / 8;
  if (x >= width || y >= rows) return false;
  *px = x;
  *py = row0 + y;
  *g = y * width + x;
  return true;
}

// The primary ray of pixel (px, py). right and up are scaled on the host to half the image's
// extent: at unit distance for perspective views, in world units for orthographic ones.
inline void camera_ray(int px, int py, int width, int height, float4 position, float4 forward, float4 right,
                       float4 up, int perspective, float3 *o, float3 *d) {
  float sx = 2.0f * ((float)px + 0.5f) / (float)width - 1.0f;
  float sy = 1.0f - 2.0f * ((float)py + 0.5f) / (float)height;
  if (perspective) {
    *o = position.xyz;
    *d = normalize(forward.xyz + sx * right.xyz + sy * up.xyz);
  } else {
    *o = position.xyz + sx * right.xyz + sy * up.xyz;
    *d = forward.xyz;
  }
}

// The part [t0, t1] of the ray inside the box (slab method); false when it misses or lies behind.
inline bool clip_ray(float3 o, float3 d, float3 lo, float3 hi, float *t0, float *t1) {
  float3 inv = 1.0f / d;  // ±inf for axis-parallel rays: the slab test still works
  float3 ta = (lo - o) * inv, tb = (hi - o) * inv;
  float3 tn = fmin(ta, tb), tf = fmax(ta, tb);
  // 0·inf is NaN when o lies on a slab plane of an axis-parallel ray; fmax/fmin drop NaNs.
  float enter = fmax(fmax(tn.x, tn.y), fmax(tn.z, 0.0f));
  float leave = fmin(fmin(tf.x, tf.y), tf.z);
  *t0 = enter;
  *t1 = leave;
  return enter <= leave;
}

// Jittered ray starts (RenderOptions::jitter_seed): a fraction in [0, 1) of a step per pixel,
// from an integer hash of the seed and the pixel's position in the whole image (not in the band
// of rows), so that a frame cast in bands or over several devices is the same frame. Integer
// arithmetic (mix32, common.clh) and 24 bits to the float: the same offsets on every device.
inline float jitter_fraction(uint seed, int px, int py) {
  uint h = mix32(seed + mix32((uint)px + mix32((uint)py)));
  return (float)(h >> 8) * (1.0f / 16777216.0f);
}

// A pixel's primary ray, clipped to the box and in lattice units: u(t) = uo + t·ud, sampled at
// t0 + k·dt for k = first…last. t0 is the sample box's entry (with jitter, plus the pixel's jitter
// fraction of a step: neighbouring rays sample at different depths, which turns the wood-grain
// banding of a fixed step into fine noise); first…last are the k whose t_k lies in the box that
// clips. Without a sample box the two boxes are one, and first = 0.
typedef struct {
  int g;          // the pixel's index in the band of rows
  float3 d;       // the world direction (unit)
  float3 uo, ud;  // origin and direction in lattice units
  float3 inv_ud;  // 1/ud (±inf on the axes the ray does not move along): block exits by products
  float t0, dt;   // the samples' anchor and step, world units
  float inv_dt;   // 1/dt
  int first, last;
} Ray;

// The samples of the sample box's chord [t0 − jitter, t_exit] that lie in the clipping box's
// chord [ta, tb]: from the first at or past ta, to the last before tb. Parts of a frame whose
// boxes share a face compute its t bit for bit alike (clip_ray), so of two neighbours along a ray
// one ends where the other begins and no sample is cast twice or missed. The part that ends
// where the sample box does keeps its last sample even on the exit, as the whole frame does.
inline void sample_range(float ta, float tb, float t_exit, Ray *r) {
  r->first = max(0, (int)ceil((ta - r->t0) / r->dt));
  r->last = tb < t_exit ? (int)ceil((tb - r->t0) / r->dt) - 1 : (int)floor((t_exit - r->t0) / r->dt);
}

// The set-up both ray casters share: the pixel of work-item `id`, written as a miss (background,
// NaN depth) until the caster finds better, and its ray. False when the work-item has
// no pixel (r->g is then −1) or the ray misses the box.
inline bool begin_ray(size_t id, int width, int height, int row0, int rows, float4 cam_position,
                      float4 cam_forward, float4 cam_right, float4 cam_up, int perspective, float4 box_lo,
                      float4 box_hi, float4 sample_lo, float4 sample_hi, float4 origin_h, float step,
                      uint jitter_seed, float4 background, __global float4 *color, __global float *depth, Ray *r) {
  int px, py;
  r->g = -1;
  if (!tile_pixel(id, width, rows, row0, &px, &py, &r->g)) return false;
  float3 o;
  camera_ray(px, py, width, height, cam_position, cam_forward, cam_right, cam_up, perspective, &o, &r->d);
  color[r->g] = (float4)(background.xyz, 0.0f);
  depth[r->g] = NAN;
  float ta, tb, t_exit;
  if (!clip_ray(o, r->d, box_lo.xyz, box_hi.xyz, &ta, &tb)) return false;
  // The sample box holds the box that clips (the host checks), so the ray enters it too.
  clip_ray(o, r->d, sample_lo.xyz, sample_hi.xyz, &r->t0, &t_exit);
  float h = origin_h.w;
  r->uo = (o - origin_h.xyz) / h;
  r->ud = r->d / h;
  r->inv_ud = 1.0f / r->ud;
  r->dt = step * h;
  r->inv_dt = 1.0f / r->dt;
  if (jitter_seed != 0u) r->t0 += jitter_fraction(jitter_seed, px, py) * r->dt;
  sample_range(ta, tb, t_exit, r);  // last < first when the jitter steps past a short chord
  return true;
}

#ifndef SAMPLE_COUNTERS
#define SAMPLE_COUNTERS 0
#endif
#if SAMPLE_COUNTERS
#pragma OPENCL EXTENSION cl_khr_int64_base_atomics : enable
typedef struct {
  uint rays, marched, skipped, reconstructed, composited;
} Counts;
#define COUNT(field, n) (counts.field += (uint)(n))
// One work-item's counts into the frame's totals.
inline void add_counts(volatile __global ulong *counters, Counts counts) {
  atom_add(&counters[0], (ulong)counts.rays);
  atom_add(&counters[1], (ulong)counts.marched);
  atom_add(&counters[2], (ulong)counts.skipped);
  atom_add(&counters[3], (ulong)counts.reconstructed);
  atom_add(&counters[4], (ulong)counts.composited);
}
#define BEGIN_COUNTS Counts counts = {0u, 0u, 0u, 0u, 0u}
#define END_COUNTS add_counts(counters, counts)
#else
#define COUNT(field, n) ((void)0)
#define BEGIN_COUNTS
#define END_COUNTS
#endif

// A ray's walk through the blocks of one level (3D DDA): the block holding it and where it
// crosses that block's far face on each axis. Placed once from a position (one floor per axis),
// it then moves from block to block by comparisons and one product per face crossed, where
// finding the block of every new position would take a division and a floor per axis.
typedef struct {
  int3 cell;      // the block, in blocks (x, y, z)
  float3 t_next;  // the ray parameter (world) at the block's far face per axis; INFINITY where ud is 0
  int3 step;      // −1, 0 or +1: the ray's direction per axis
  bool placed;
} BlockWalk;

// The far face's t on one axis of a block, for the ray's direction on that axis.
inline float walk_face(int cell, int step, float size, float uo, float inv_ud) {
  return step == 0 ? INFINITY : ((float)(step > 0 ? cell + 1 : cell) * size - uo) * inv_ud;
}

inline void walk_place(BlockWalk *w, float size, float3 u, const Ray *r) {
  const float3 ud = r->ud;
  w->step = (int3)(ud.x > 0.0f ? 1 : (ud.x < 0.0f ? -1 : 0), ud.y > 0.0f ? 1 : (ud.y < 0.0f ? -1 : 0),
                   ud.z > 0.0f ? 1 : (ud.z < 0.0f ? -1 : 0));
  w->cell = convert_int3(clamp(floor(u / size), -1.0e9f, 1.0e9f));
  w->t_next = (float3)(walk_face(w->cell.x, w->step.x, size, r->uo.x, r->inv_ud.x),
                       walk_face(w->cell.y, w->step.y, size, r->uo.y, r->inv_ud.y),
                       walk_face(w->cell.z, w->step.z, size, r->uo.z, r->inv_ud.z));
  w->placed = true;
}

// Moves the walk on to the block holding the ray at t (at or past its last position) and returns
// the t where the ray leaves that block.
inline float walk_to(BlockWalk *w, float size, float t, const Ray *r) {
  for (;;) {
    const float3 n = w->t_next;
    const float e = n.x < n.y ? (n.x < n.z ? n.x : n.z) : (n.y < n.z ? n.y : n.z);
    if (!(e <= t)) return e;
    if (n.x == e) {
      w->cell.x += w->step.x;
      w->t_next.x = walk_face(w->cell.x, w->step.x, size, r->uo.x, r->inv_ud.x);
    } else if (n.y == e) {
      w->cell.y += w->step.y;
      w->t_next.y = walk_face(w->cell.y, w->step.y, size, r->uo.y, r->inv_ud.y);
    } else {
      w->cell.z += w->step.z;
      w->t_next.z = walk_face(w->cell.z, w->step.z, size, r->uo.z, r->inv_ud.z);
    }
  }
}

// The state of the walk's block (0 outside the grid).
inline int walk_state(__global const char *states, int4 bdims, const BlockWalk *w) {
  const int3 b = w->cell;
  if (b.x < 0 || b.y < 0 || b.z < 0 || b.x >= bdims.x || b.y >= bdims.y || b.z >= bdims.z) return 0;
  return states[(b.z * bdims.y + b.y) * bdims.x + b.x];
}

// The last sample before the ray leaves a block at t = exit (kept clear of it by 1e-3 of a step
// against rounding).
inline int last_sample_before(float exit, const Ray *r) { return (int)floor((exit - r->t0) * r->inv_dt - 1e-3f); }

// A ray's empty-space skipping: its walks through both levels and how far each test holds.
typedef struct {
  BlockWalk fine, coarse;
  int block_last;   // the last sample inside the block tested last (no test up to it)
  int coarse_last;  // the same for the coarse block
} Skipping;

inline void skipping_begin(Skipping *s) {
  s->fine.placed = s->coarse.placed = false;
  s->block_last = s->coarse_last = -1;
}

// The skipping test at sample k (position u, parameter t), past s->block_last: the coarse block's
// state if it is not 0, else the block's; s->block_last becomes the last sample inside the block
// that state holds for, and s->coarse_last the last one inside the coarse block tested (not
// tested again up to it). After a coarse block is skipped the fine walk is placed again, at the
// next position it is asked for, rather than walked through the coarse block's blocks.
inline int skip_state(__global const char *blocks, int4 block_dims, __global const char *coarse_blocks,
                      int4 coarse_dims, float3 u, float t, const Ray *r, int k, Skipping *s) {
  if (k > s->coarse_last) {
    if (!s->coarse.placed) walk_place(&s->coarse, (float)coarse_dims.w, u, r);
    s->coarse_last = last_sample_before(walk_to(&s->coarse, (float)coarse_dims.w, t, r), r);
    const int state = walk_state(coarse_blocks, coarse_dims, &s->coarse);
    if (state != 0) {
      s->block_last = s->coarse_last;
      s->fine.placed = false;
      return state;
    }
  }
  if (!s->fine.placed) walk_place(&s->fine, (float)block_dims.w, u, r);
  s->block_last = last_sample_before(walk_to(&s->fine, (float)block_dims.w, t, r), r);
  return walk_state(blocks, block_dims, &s->fine);
}

// x^e for the specular term, x in [0, 1]. An integer exponent (the default shininess, 40) by
// repeated squaring: one multiplication per bit of e and one per set bit, within a few ulps of
// pow, where pow costs a logarithm, an exponential and their range reductions at every shaded
// sample. Any other exponent by pow. The test is on a kernel argument, the same for every ray.
inline float specular_power(float x, float e) {
  if (!(e >= 0.0f && e <= 65536.0f && e == floor(e))) return pow(x, e);
  float r = 1.0f;
  for (uint n = (uint)e; n != 0u; n >>= 1) {
    if (n & 1u) r *= x;
    x *= x;
  }
  return r;
}

// Blinn–Phong with a headlight: light, view and half vector all point back along the ray.
// shading = (ambient, diffuse, specular, shininess).
inline float3 shade(float3 base, float3 normal, float3 d, float4 shading) {
  float3 n = dot(normal, d) > 0.0f ? -normal : normal;  // two-sided
  float lambert = fmax(dot(n, -d), 0.0f);
  return base * (shading.x + shading.y * lambert) + (float3)(shading.z * specular_power(lambert, shading.w));
}

// The host sets the arguments of both kernels by these names (render.cpp, through
// lib/src/device/kernel_arguments.hpp, which checks each name and type against the kernel):
// renaming a parameter here means renaming it there; the order is free.
__kernel void raycast_iso(VOLUME_PARAMS, float4 origin_h, __global const char *blocks, int4 block_dims,
                          __global const char *coarse_blocks, int4 coarse_dims, int skipping, float4 box_lo,
                          float4 box_hi, float4 sample_lo, float4 sample_hi, float4 cam_position, float4 cam_forward,
                          float4 cam_right, float4 cam_up, int perspective, int width, int height, int row0,
                          int rows, uint jitter_seed, float iso, float step, float tolerance, int surface_outputs, float4 surface,
                          float4 shading, float4 background, __global float4 *color, __global float *depth,
                          __global float *hits, __global float *gradients, volatile __global ulong *counters) {
  BEGIN_COUNTS;
  Ray r;
  bool traced = begin_ray(get_global_id(0), width, height, row0, rows, cam_position, cam_forward, cam_right, cam_up,
                          perspective, box_lo, box_hi, sample_lo, sample_hi, origin_h, step, jitter_seed, background,
                          color, depth, &r);
  // The surface outputs (render.hpp): three floats a pixel, NaN for a miss.
  if (surface_outputs && r.g >= 0) {
    vstore3((float3)(NAN), r.g, hits);
    vstore3((float3)(NAN), r.g, gradients);
  }
  if (!traced) {
    END_COUNTS;
    return;
  }
  COUNT(rays, 1);
  int g = r.g, last_k = r.last;
  float h = origin_h.w, t0 = r.t0, dt = r.dt;
  float3 d = r.d, uo = r.uo, ud = r.ud;
  // A crossing at k lies between t_{k−1} and t_k, so the march begins a sample before the ray's
  // first, where there is one: a part of a frame then finds the crossing that begins in the part
  // in front of it, and accepts only crossings at its own k (each crossing belongs to one part).
  // The whole frame's k = 0 has no sample before it and no crossing at it.
  const int begin = max(r.first - 1, 0);
  int prev_sign = 0;
  float prev_value = 0.0f;
  bool prev_known = false;
  int hit_k = -1;
  float cur_value = 0.0f;
  bool cur_known = false;
  Skipping skip;
  skipping_begin(&skip);
  for (int k = begin; k <= last_k; ++k) {
    float t = t0 + (float)k * dt;
    float3 u = uo + t * ud;
    int state = 0, last = k;
    if (skipping && k > skip.block_last) {
      state = skip_state(blocks, block_dims, coarse_blocks, coarse_dims, u, t, &r, k, &skip);
      last = skip.block_last;
    }
    COUNT(marched, 1);
    int sign;
    float v = 0.0f;
    if (state == 0) {
      v = value_at(VOLUME_ARGS, u) - iso;
      COUNT(reconstructed, 1);
      sign = v >= 0.0f ? 1 : -1;
    } else {
      sign = state;
      COUNT(skipped, 1);
    }
    if (k > begin && sign != prev_sign) {
      hit_k = k;
      cur_value = v;
      cur_known = state == 0;
      break;
    }
    prev_sign = sign;
    prev_value = v;
    prev_known = state == 0;
    if (state != 0 && last > k) {
      // Every sample up to the block's exit has the block's sign: jump to the last of them.
      COUNT(marched, min(last, last_k) - k);
      COUNT(skipped, min(last, last_k) - k);
      k = min(last, last_k);
    }
  }
  if (hit_k < 0) {
    END_COUNTS;
    return;
  }

  // Refinement within [t_{k−1}, t_k], in offsets from t_{k−1} (small numbers, fine resolution).
  float ta = t0 + (float)(hit_k - 1) * dt;
  float3 ua = uo + ta * ud;
  float f_lo = prev_known ? prev_value : value_at(VOLUME_ARGS, ua) - iso;
  float f_hi = cur_known ? cur_value : value_at(VOLUME_ARGS, uo + (t0 + (float)hit_k * dt) * ud) - iso;
  COUNT(reconstructed, (prev_known ? 0 : 1) + (cur_known ? 0 : 1));
  // The Illinois variant of regula falsi: a secant step inside the bracket [lo, hi] (offsets from
  // t_{k−1}) that keeps the sign change; when the same end moves twice in a row, the value at the
  // other end is halved, so both ends close in (superlinear, about 5 evaluations from ½h to
  // 1e-4 h, where bisection needs 13). It stops once the bracket is below the tolerance.
  float lo = 0.0f, hi = dt, tol = tolerance * h;
  int moved = 0;  // which end moved last: −1 lo, +1 hi
  for (int it = 0; it < 64 && hi - lo > tol; ++it) {
    float x = lo + (hi - lo) * (f_lo / (f_lo - f_hi));
    // Every eighth step bisects, and a secant point stuck at an end is pulled inside: the bracket
    // shrinks whatever the function does.
    if ((it & 7) == 7 || !(x > lo && x < hi)) x = 0.5f * (lo + hi);
    float f_x = value_at(VOLUME_ARGS, ua + x * ud) - iso;
    COUNT(reconstructed, 1);
    if (f_x == 0.0f) {
      lo = hi = x;
      f_lo = f_hi = 0.0f;
      break;
    }
    if ((f_x >= 0.0f) == (f_lo >= 0.0f)) {  // the signs of the march (v ≥ 0 counts as above)
      lo = x;
      f_lo = f_x;
      if (moved == -1) f_hi *= 0.5f;
      moved = -1;
    } else {
      hi = x;
      f_hi = f_x;
      if (moved == 1) f_lo *= 0.5f;
      moved = 1;
    }
  }
  // The final secant step inside the bracket (its values may be halved ones: a point in
  // [lo, hi] either way, within the tolerance).
  float w = f_lo != f_hi ? clamp(f_lo / (f_lo - f_hi), 0.0f, 1.0f) : 0.5f;
  float offset = lo + w * (hi - lo);
  float3 uh = ua + offset * ud;
  float3 grad = shading_gradient_at(VOLUME_ARGS, uh) / h;
  COUNT(composited, 1);
  float3 normal = length(grad) > 0.0f ? normalize(grad) : -d;
  // A colour, in [0, 1]: the specular term adds past 1 where the diffuse one is bright.
  color[g] = (float4)(clamp(shade(surface.xyz, normal, d, shading), 0.0f, 1.0f), 1.0f);
  depth[g] = ta + offset;
  if (surface_outputs) {
    // The world position of the hit and ∇f̃ there, for measurements on the surface (the study
    // library's angular error is computed from them, cl/study/angular_error.cl).
    vstore3(origin_h.xyz + h * uh, g, hits);
    vstore3(grad, g, gradients);
  }
  END_COUNTS;
}

// Front-to-back emission–absorption: C += (1 − A)·α·c, A += (1 − A)·α, until A ≥ termination.
// The transfer function comes as tf_size RGBA entries over [tf_range.x, tf_range.y], linearly
// interpolated. Its α is already the opacity of one step: the host corrects each entry's opacity
// per h as 1 − (1 − α)^step once per frame (render.cpp), so no sample pays for a pow; between
// entries the corrected opacity is interpolated instead of the per-h one, a difference of order
// the square of one entry's change in α (1024 entries), far below a grey level.
__kernel void raycast_dvr(VOLUME_PARAMS, float4 origin_h, __global const char *blocks, int4 block_dims,
                          __global const char *coarse_blocks, int4 coarse_dims, int skipping, float4 box_lo,
                          float4 box_hi, float4 sample_lo, float4 sample_hi, float4 cam_position, float4 cam_forward,
                          float4 cam_right, float4 cam_up, int perspective, int width, int height, int row0,
                          int rows, uint jitter_seed, float step, __global const float4 *tf, int tf_size, float2 tf_range,
                          float termination, int clamp_color, float4 shading, float4 background, __global float4 *color,
                          __global float *depth, volatile __global ulong *counters) {
  BEGIN_COUNTS;
  Ray r;
  if (!begin_ray(get_global_id(0), width, height, row0, rows, cam_position, cam_forward, cam_right, cam_up,
                 perspective, box_lo, box_hi, sample_lo, sample_hi, origin_h, step, jitter_seed, background, color,
                 depth, &r)) {
    END_COUNTS;
    return;
  }
  COUNT(rays, 1);
  int g = r.g, last_k = r.last;
  float h = origin_h.w, t0 = r.t0, dt = r.dt;
  float3 d = r.d, uo = r.uo, ud = r.ud;
  float3 sum = (float3)(0.0f);
  float alpha_sum = 0.0f;
  float first = NAN;
  float scale = (float)(tf_size - 1) / (tf_range.y - tf_range.x);
  Skipping skip;
  skipping_begin(&skip);
  for (int k = r.first; k <= last_k; ++k) {
    float t = t0 + (float)k * dt;
    float3 u = uo + t * ud;
    if (skipping && k > skip.block_last) {
      if (skip_state(blocks, block_dims, coarse_blocks, coarse_dims, u, t, &r, k, &skip) != 0) {
        // Transparent up to the exit: on past the block's last sample.
        int to = max(k, min(skip.block_last, last_k));
        COUNT(marched, to - k + 1);
        COUNT(skipped, to - k + 1);
        k = to;
        continue;
      }
    }
    COUNT(marched, 1);
    COUNT(reconstructed, 1);
#if ONE_PASS_GRADIENT || (GRADIENT_VOLUME && CHANNELS_WITH_VALUE)
    float3 grad;
    float v = value_gradient_at(VOLUME_ARGS, u, &grad);
#else
    float v = value_at(VOLUME_ARGS, u);
#endif
    float x = clamp((v - tf_range.x) * scale, 0.0f, (float)(tf_size - 1));
    int i = min((int)x, tf_size - 2);
    float4 c = mix(tf[i], tf[i + 1], x - (float)i);
    float a = c.w;  // corrected for the step on the host
    if (a <= 1e-5f) continue;
    COUNT(composited, 1);
#if GRADIENT_VOLUME && !CHANNELS_WITH_VALUE
    float3 grad = gradient_volume_at(VOLUME_ARGS, u);  // three more reconstructions, for opaque samples only
#elif !ONE_PASS_GRADIENT && !GRADIENT_VOLUME
    float3 grad = gradient_at(VOLUME_ARGS, u);  // six more reconstructions, for opaque samples only
#endif
    float3 lit = length(grad) > 0.0f ? shade(c.xyz, normalize(grad), d, shading) : c.xyz * shading.x;
    if (isnan(first)) first = t;
    sum += (1.0f - alpha_sum) * a * lit;
    alpha_sum += (1.0f - alpha_sum) * a;
    if (alpha_sum >= termination) break;
  }
  // Unclamped for a part of a frame that is composited with others (RenderOptions::clamp_color).
  const float3 rgb = sum + (1.0f - alpha_sum) * background.xyz;
  color[g] = (float4)(clamp_color ? clamp(rgb, 0.0f, 1.0f) : rgb, alpha_sum);
  depth[g] = first;
  END_COUNTS;
}

#if !GRADIENT_VOLUME
// The gradient volume of RenderOptions::gradient precomputed: at every sample p, the gradient
// the shading would take there without it (shading_gradient_at: the exact method's one-pass
// analytic ∂f̃/∂u, or central differences of f̃), in lattice units; written as three planar
// volumes of the samples' layout, one after another (x, y, z). Sample n of sub-lattice s sits at
// u = (i, j, k) + s·½.
__kernel void lattice_gradients(VOLUME_PARAMS, __global float *gradients) {
  const int sub_size = dims.x * dims.y * dims.z, total = SUBLATTICES * sub_size;
  const int n = (int)get_global_id(0);
  if (n >= total) return;
  const int s = n / sub_size, r = n % sub_size;
  const float3 u = (float3)((float)(r % dims.x), (float)((r / dims.x) % dims.y), (float)(r / (dims.x * dims.y))) +
                   (float)s * 0.5f;
  const float3 g = shading_gradient_at(VOLUME_ARGS, u);
  gradients[n] = g.x;
  gradients[total + n] = g.y;
  gradients[2 * total + n] = g.z;
}
#endif
