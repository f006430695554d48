#include "cpu_reconstruct.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "bccspline/error.hpp"
#include "bccspline/reference.hpp"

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

// in_table_support of cl/common.clh, in float: the cells of the table's interpolant that hold
// a non-zero weight (for cc<n>, the open support itself). inv = 1/Δ.
template <Filter::Family F, int TwoB>
inline bool in_table_support(float y0, float y1, float y2, float inv) {
  constexpr float B = TwoB * 0.5f;
  float a0 = std::abs(y0), a1 = std::abs(y1), a2 = std::abs(y2);
  if constexpr (F == Filter::Family::tensor_bspline) {
    return std::max(std::max(a0, a1), a2) < B;
  } else {
    // Truncation is floor for these non-negative values.
    int c0 = static_cast<int>(a0 * inv), c1 = static_cast<int>(a1 * inv), c2 = static_cast<int>(a2 * inv);
    int nodes = static_cast<int>(B * inv);
    if constexpr (F == Filter::Family::bcc_spline)
      return std::max(std::max(c0, c1), c2) < nodes && 2 * (c0 + c1 + c2) < 3 * nodes;
    else
      return c0 + c1 + c2 - std::min(std::min(c0, c1), c2) < nodes;
  }
}

template <Filter::Family F, int TwoB, int Sublattices>
void run(const KernelTable& table, const Volume& volume, const std::vector<Point>& points, std::vector<float>& out) {
  // Candidates m with t − m in (−B, B) for t ∈ [0, 1): floor(−B) + 1 … ceil(B).
  constexpr int lo = TwoB % 2 == 0 ? 1 - TwoB / 2 : -(TwoB / 2), hi = (TwoB + 1) / 2;
  const float* t = table.values.data();
  const float* samples = volume.samples.data();
  const float inv = static_cast<float>(1.0 / table.layout.spacing());
  const int half = table.layout.resolution() / 2;
  const int nx = volume.dims[0], ny = volume.dims[1], nz = volume.dims[2];
  const long sub = static_cast<long>(nx) * ny * nz;
  const float ox = static_cast<float>(volume.origin[0]), oy = static_cast<float>(volume.origin[1]),
              oz = static_cast<float>(volume.origin[2]), h = static_cast<float>(volume.spacing);
  const long n = static_cast<long>(points.size());
  out.resize(points.size());
#pragma omp parallel for schedule(static)
  for (long p = 0; p < n; ++p) {
    const float u0 = (points[p][0] - ox) / h, u1 = (points[p][1] - oy) / h, u2 = (points[p][2] - oz) / h;
    float sum = 0.0f;
    for (int s = 0; s < Sublattices; ++s) {
      float v0 = u0 - 0.5f * s, v1 = u1 - 0.5f * s, v2 = u2 - 0.5f * s;
      float b0 = std::floor(v0), b1 = std::floor(v1), b2 = std::floor(v2);
      float t0 = v0 - b0, t1 = v1 - b1, t2 = v2 - b2;
      int i0 = static_cast<int>(b0), i1 = static_cast<int>(b1), i2 = static_cast<int>(b2);
      const float* base = samples + s * sub;
      for (int mz = lo; mz <= hi; ++mz) {
        int iz = std::clamp(i2 + mz, 0, nz - 1);
        for (int my = lo; my <= hi; ++my) {
          int iy = std::clamp(i1 + my, 0, ny - 1);
          const float* row = base + (static_cast<long>(iz) * ny + iy) * nx;
          for (int mx = lo; mx <= hi; ++mx) {
            float y0 = t0 - mx, y1 = t1 - my, y2 = t2 - mz;
            if (!in_table_support<F, TwoB>(y0, y1, y2, inv)) continue;
            int ix = std::clamp(i0 + mx, 0, nx - 1);
            sum += row[ix] * table_lookup(t, y0, y1, y2, inv, half);
          }
        }
      }
    }
    out[p] = sum;
  }
}

}  // namespace

int cpu_threads() { return omp_get_max_threads(); }

void reference_reconstruct(const KernelTable& table, const Volume& volume, const std::vector<Point>& points,
                           std::vector<double>& values) {
  const reference::Table ref{table.filter, table.method, table.layout,
                             std::vector<double>(table.values.begin(), table.values.end())};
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
  const std::string name = f.name();
  if (name == "bcc1") return run<Fam::bcc_spline, 2, 2>(table, volume, points, values);
  if (name == "bcc2") return run<Fam::bcc_spline, 3, 2>(table, volume, points, values);
  if (name == "bcc3") return run<Fam::bcc_spline, 4, 2>(table, volume, points, values);
  if (name == "box-linear") return run<Fam::box_spline, 2, 2>(table, volume, points, values);
  if (name == "box-cubic") return run<Fam::box_spline, 4, 2>(table, volume, points, values);
  if (name == "cc1") return run<Fam::tensor_bspline, 2, 1>(table, volume, points, values);
  if (name == "cc2") return run<Fam::tensor_bspline, 3, 1>(table, volume, points, values);
  if (name == "cc3") return run<Fam::tensor_bspline, 4, 1>(table, volume, points, values);
  throw Error("the C++ baseline has no path for " + name);
}

}  // namespace bccspline::bench
