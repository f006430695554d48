#include "cpu_reconstruct.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "bccspline/error.hpp"
#include "bccspline/study/reference.hpp"
#include "core/mirror_index.hpp"
#include "filter/filter_program.hpp"

namespace bccspline::bench {
namespace {

inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

inline long row_start(long i) { return (i * (i - 1) * (2 * i - 1) / 6 + 7 * i * (i - 1) / 2 + 10 * i) / 2; }
inline long column(long j) { return j * (j + 3) / 2; }

// The wedge lookup of cl/common.clh, in C++.
inline float table_lookup(const float* table, float y0, float y1, float y2, float inv, int half) {
  float a0 = std::abs(y0) * inv, a1 = std::abs(y1) * inv, a2 = std::abs(y2) * inv;
  float t0 = std::max(a0, a1), t1 = std::min(a0, a1);
  float x0 = std::max(t0, a2), m = std::min(t0, a2);
  float x1 = std::max(t1, m), x2 = std::min(t1, m);
  if (x0 >= static_cast<float>(half)) return 0.0f;
  long i = static_cast<long>(x0), j = static_cast<long>(x1), k = static_cast<long>(x2);
  float fx = x0 - i, fy = x1 - j, fz = x2 - k;
  long r0 = row_start(i), r1 = row_start(i + 1);
  long c0 = column(j) + k, c1 = column(j + 1) + k;
  float v00 = lerp(table[r0 + c0], table[r0 + c0 + 1], fz);
  float v01 = lerp(table[r0 + c1], table[r0 + c1 + 1], fz);
  float v10 = lerp(table[r1 + c0], table[r1 + c0 + 1], fz);
  float v11 = lerp(table[r1 + c1], table[r1 + c1 + 1], fz);
  return lerp(lerp(v00, v01, fy), lerp(v10, v11, fy), fx);
}

// The band test of cl/common.clh on the table cells c (node indices); nodes = B/Δ.
template <Filter::Family F>
inline bool cells_inside(int cx, int cy, int cz, int nodes) {
  if constexpr (F == Filter::Family::bcc_spline)
    return std::max(std::max(cx, cy), cz) < nodes && 2 * (cx + cy + cz) < 3 * nodes;
  else if constexpr (F == Filter::Family::box_spline)
    return cx + cy + cz - std::min(std::min(cx, cy), cz) < nodes;
  else
    return std::max(std::max(cx, cy), cz) < nodes;
}

template <Filter::Family F, int TwoB, int Sublattices>
void run(const KernelTable& table, const Volume& volume, const std::vector<Point>& points, std::vector<float>& out) {
  // Candidates m with t − m in (−B, B) for t ∈ [0, 1): floor(−B) + 1 … ceil(B), taken in order
  // of distance per axis as reconstruct_at of cl/common.clh does (cc<n>: all of them).
  constexpr int lo = TwoB % 2 == 0 ? 1 - TwoB / 2 : -(TwoB / 2), hi = (TwoB + 1) / 2;
  constexpr int C = hi - lo + 1;
  const float* tab = table.values.data();
  const float* samples = volume.samples.data();
  const float inv = static_cast<float>(1.0 / table.layout.spacing());
  const int half = table.layout.resolution() / 2;
  const int nodes = static_cast<int>(TwoB * 0.5f * inv);
  const int dims[3] = {volume.dims[0], volume.dims[1], volume.dims[2]};
  const long sub = static_cast<long>(dims[0]) * dims[1] * dims[2];
  const float origin[3] = {static_cast<float>(volume.origin[0]), static_cast<float>(volume.origin[1]),
                           static_cast<float>(volume.origin[2])};
  const float h = static_cast<float>(volume.spacing);
  const long n = static_cast<long>(points.size());
  out.resize(points.size());
#pragma omp parallel for schedule(static)
  for (long p = 0; p < n; ++p) {
    float sum = 0.0f;
    for (int s = 0; s < Sublattices; ++s) {
      float d[C][3];
      int c[C][3], m[C][3];
      for (int axis = 0; axis < 3; ++axis) {
        const float v = (points[p][axis] - origin[axis]) / h - 0.5f * s;
        const float base = std::floor(v), t = v - base;
        const int b = static_cast<int>(base), near = t >= 0.5f;
        for (int r = 0; r < C; ++r) {
          int k = (r & 1) ? (r + 1) / 2 : -(r / 2);
          if constexpr (F == Filter::Family::tensor_bspline) k = lo + r;  // no ranking: every candidate
          const int mr = F == Filter::Family::tensor_bspline ? k : (near ? 1 - k : k);
          d[r][axis] = std::abs(t - static_cast<float>(mr));
          c[r][axis] = static_cast<int>(d[r][axis] * inv);
          m[r][axis] = bccspline::detail::mirror_index(b + mr, s, dims[axis], Sublattices == 2 ? Lattice::bcc : Lattice::cc);
        }
      }
      const float* base = samples + s * sub;
      for (int rz = 0; rz < C; ++rz)
        for (int ry = 0; ry < C; ++ry) {
          const float* row = base + (static_cast<long>(m[rz][2]) * dims[1] + m[ry][1]) * dims[0];
          for (int rx = 0; rx < C; ++rx) {
            if (detail::rank_triple_outside(F, TwoB, rx, ry, rz)) continue;
            if (!cells_inside<F>(c[rx][0], c[ry][1], c[rz][2], nodes)) continue;
            sum += row[m[rx][0]] * table_lookup(tab, d[rx][0], d[ry][1], d[rz][2], inv, half);
          }
        }
    }
    out[p] = sum;
  }
}

}  // namespace

int cpu_threads() { return omp_get_max_threads(); }

reference::Table to_reference_table(const KernelTable& table) {
  return {table.filter, table.method, table.layout, std::vector<double>(table.values.begin(), table.values.end())};
}

void reference_reconstruct(const reference::Table& ref, const Volume& volume, const std::vector<Point>& points,
                           std::vector<double>& values) {
  const long n = static_cast<long>(points.size());
  values.resize(points.size());
#pragma omp parallel for schedule(static)
  for (long p = 0; p < n; ++p)
    values[p] = reference::reconstruct(ref, volume, {points[p][0], points[p][1], points[p][2]});
}

void cpu_reconstruct(const KernelTable& table, const Volume& volume, const std::vector<Point>& points,
                     std::vector<float>& values) {
  using Fam = Filter::Family;
  const Filter& f = table.filter;
  if (f.lattice() != volume.lattice) throw Error("the C++ baseline got a " + f.name() + " table for other data");
  // One loop per family, specialised by the support's width 2B (the registry's filters have
  // 1 … 6; the loop takes the continuous ones up to 4: bcc1 … bcc3, both box splines, cc1 … cc3).
  const int two_b = static_cast<int>(std::lround(2.0 * f.half_width()));
  if (!f.piecewise_constant()) {
    if (f.family() == Fam::bcc_spline) {
      if (two_b == 2) return run<Fam::bcc_spline, 2, 2>(table, volume, points, values);
      if (two_b == 3) return run<Fam::bcc_spline, 3, 2>(table, volume, points, values);
      if (two_b == 4) return run<Fam::bcc_spline, 4, 2>(table, volume, points, values);
    } else if (f.family() == Fam::box_spline) {
      if (two_b == 2) return run<Fam::box_spline, 2, 2>(table, volume, points, values);
      if (two_b == 4) return run<Fam::box_spline, 4, 2>(table, volume, points, values);
    } else {
      if (two_b == 2) return run<Fam::tensor_bspline, 2, 1>(table, volume, points, values);
      if (two_b == 3) return run<Fam::tensor_bspline, 3, 1>(table, volume, points, values);
      if (two_b == 4) return run<Fam::tensor_bspline, 4, 1>(table, volume, points, values);
    }
  }
  throw Error("the C++ baseline has no path for " + f.name());
}

}  // namespace bccspline::bench
