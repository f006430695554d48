#include "closed_form.hpp"

#include <algorithm>
#include <cmath>

#include "bccspline/error.hpp"

namespace bccspline::bench {
namespace {

struct Grid {
  const float* f;
  int nx, ny, nz;
  float origin[3], inv_h;
  explicit Grid(const Volume& v)
      : f(v.samples.data()), nx(v.dims[0]), ny(v.dims[1]), nz(v.dims[2]),
        origin{static_cast<float>(v.origin[0]), static_cast<float>(v.origin[1]), static_cast<float>(v.origin[2])},
        inv_h(static_cast<float>(1.0 / v.spacing)) {
    if (v.lattice != Lattice::cc) throw InvalidArgument("the closed-form CC baselines take a CC volume");
  }
  float at(int i, int j, int k) const {
    i = std::clamp(i, 0, nx - 1);
    j = std::clamp(j, 0, ny - 1);
    k = std::clamp(k, 0, nz - 1);
    return f[(static_cast<std::size_t>(k) * ny + j) * nx + i];
  }
};

// The lattice cell of point p: its corner index (floor) and the offsets in it, per axis.
struct Cell {
  int index[3];
  float t[3];
};
inline Cell cell_of(const Grid& g, const Point& p) {
  Cell c;
  for (int a = 0; a < 3; ++a) {
    const float u = (p[a] - g.origin[a]) * g.inv_h, f = std::floor(u);
    c.index[a] = static_cast<int>(f);
    c.t[a] = u - f;
  }
  return c;
}

// The cubic B-spline's four weights at t ∈ [0, 1) (nodes −1, 0, 1, 2 relative to floor).
inline void cubic_weights(float t, float w[4]) {
  const float t2 = t * t, t3 = t2 * t, s = 1.0f - t;
  w[0] = s * s * s * (1.0f / 6.0f);
  w[1] = (3.0f * t3 - 6.0f * t2 + 4.0f) * (1.0f / 6.0f);
  w[2] = (-3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f) * (1.0f / 6.0f);
  w[3] = t3 * (1.0f / 6.0f);
}

}  // namespace

void closed_trilinear(const Volume& volume, const std::vector<Point>& points, std::vector<float>& values) {
  const Grid g(volume);
  values.resize(points.size());
  const long long n = static_cast<long long>(points.size());
#pragma omp parallel for schedule(static)
  for (long long p = 0; p < n; ++p) {
    const Cell cell = cell_of(g, points[p]);
    const int i = cell.index[0], j = cell.index[1], k = cell.index[2];
    const float a = cell.t[0], b = cell.t[1], c = cell.t[2];
    const float c00 = g.at(i, j, k) + a * (g.at(i + 1, j, k) - g.at(i, j, k));
    const float c10 = g.at(i, j + 1, k) + a * (g.at(i + 1, j + 1, k) - g.at(i, j + 1, k));
    const float c01 = g.at(i, j, k + 1) + a * (g.at(i + 1, j, k + 1) - g.at(i, j, k + 1));
    const float c11 = g.at(i, j + 1, k + 1) + a * (g.at(i + 1, j + 1, k + 1) - g.at(i, j + 1, k + 1));
    const float c0 = c00 + b * (c10 - c00), c1 = c01 + b * (c11 - c01);
    values[p] = c0 + c * (c1 - c0);
  }
}

void closed_tricubic(const Volume& volume, const std::vector<Point>& points, std::vector<float>& values) {
  const Grid g(volume);
  values.resize(points.size());
  const long long n = static_cast<long long>(points.size());
#pragma omp parallel for schedule(static)
  for (long long p = 0; p < n; ++p) {
    const Cell cell = cell_of(g, points[p]);
    const int i = cell.index[0] - 1, j = cell.index[1] - 1, k = cell.index[2] - 1;
    float wx[4], wy[4], wz[4];
    cubic_weights(cell.t[0], wx);
    cubic_weights(cell.t[1], wy);
    cubic_weights(cell.t[2], wz);
    float sum = 0.0f;
    for (int c = 0; c < 4; ++c) {
      float plane = 0.0f;
      for (int b = 0; b < 4; ++b) {
        float line = 0.0f;
        for (int a = 0; a < 4; ++a) line += wx[a] * g.at(i + a, j + b, k + c);
        plane += wy[b] * line;
      }
      sum += wz[c] * plane;
    }
    values[p] = sum;
  }
}

}  // namespace bccspline::bench
