#include "bccspline/truncated_octahedron.hpp"

#include <cmath>
#include <cstddef>

#include "bccspline/error.hpp"

namespace bccspline {
namespace truncated_octahedron {
namespace {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double det3(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

// sin(t)/t; the series below |t| = 1e-4 avoids the cancellation in sin(t)/t (its first omitted
// term, t⁶/5040, is below 1e-27).
double sinc(double t) {
  if (std::fabs(t) < 1e-4) {
    const double t2 = t * t;
    return 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
  }
  return std::sin(t) / t;
}

struct Tiling {
  std::vector<Tile> tiles;
  // generators()[index[t][j]] == tiles[t].edges[j], so fourier() needs only six sincs.
  std::vector<std::array<int, 3>> index;
};

Tiling build_tiling() {
  const std::array<Vec3, 6>& g = generators();
  // Heights of the lift to 4D. Square roots of distinct primes are linearly independent over Q,
  // and every generator is a rational combination of any basis among the others, so no lifted
  // generator lies on the hyperplane spanned by three others: the lift is generic and its lower
  // faces project to a fine tiling with one parallelepiped per basis.
  const std::array<double, 6> height = {std::sqrt(2.0), std::sqrt(3.0),  std::sqrt(5.0),
                                        std::sqrt(7.0), std::sqrt(11.0), std::sqrt(13.0)};
  Vec3 half_sum = {0.0, 0.0, 0.0};
  for (const Vec3& gl : g) {
    for (int i = 0; i < 3; ++i) half_sum[i] += 0.5 * gl[i];
  }

  Tiling tiling;
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) {
      for (int k = j + 1; k < 6; ++k) {
        const double det = det3(g[i], g[j], g[k]);
        if (std::fabs(det) <= 1e-12) continue;  // coplanar triple: no tile
        // w with w·g_b = height_b (b = i, j, k), by Cramer's rule.
        const Vec3 cjk = cross(g[j], g[k]), cki = cross(g[k], g[i]), cij = cross(g[i], g[j]);
        Vec3 w;
        for (int c = 0; c < 3; ++c) {
          w[c] = (height[i] * cjk[c] + height[j] * cki[c] + height[k] * cij[c]) / det;
        }
        // The lower facet of the lifted zonotope with normal (w, −1) takes the full segment of
        // every other generator that lies below the hyperplane through the lifted triple.
        Vec3 centre = {0.0, 0.0, 0.0};
        for (int l = 0; l < 6; ++l) {
          double weight;
          if (l == i || l == j || l == k) {
            weight = 0.5;
          } else {
            weight = dot(w, g[l]) - height[l] > 0.0 ? 1.0 : 0.0;
          }
          for (int c = 0; c < 3; ++c) centre[c] += weight * g[l][c];
        }
        for (int c = 0; c < 3; ++c) centre[c] -= half_sum[c];
        tiling.tiles.push_back(Tile{centre, {g[i], g[j], g[k]}, std::fabs(det)});
        tiling.index.push_back({i, j, k});
      }
    }
  }
  return tiling;
}

const Tiling& the_tiling() {
  static const Tiling tiling = build_tiling();
  return tiling;
}

// --- Convex clipping for overlap_volume ---------------------------------------------------
//
// The polytope is kept as a list of face polygons, each counter-clockwise seen from outside.
// It starts as a box (6 faces) and is clipped by 8 planes, each adding at most one face, so it
// never has more than 14 faces, and a face has at most 13 edges (one per other face).
// Vertices shared by several faces are bitwise identical copies (intersection points are
// computed the same way from either face), which lets the cap polygon merge them exactly.

constexpr int kMaxFaces = 14;
constexpr int kMaxFaceVertices = 16;

struct Face {
  int n = 0;
  Vec3 v[kMaxFaceVertices];

  void push(const Vec3& p) {
    if (n == kMaxFaceVertices)
      throw InvalidArgument("truncated_octahedron: clipped face has too many vertices");
    v[n++] = p;
  }
  // Copies only the used vertices (a plain assignment would copy all kMaxFaceVertices).
  void assign(const Face& other) {
    n = other.n;
    for (int i = 0; i < n; ++i) v[i] = other.v[i];
  }
};

struct Polytope {
  int n_faces = 0;
  Face faces[kMaxFaces];
};

// Monotone in the angle of (x, y) on [0, 4), cheaper than atan2 and enough for sorting.
double pseudo_angle(double x, double y) {
  const double r = y / (std::fabs(x) + std::fabs(y));
  if (x < 0.0) return 2.0 - r;
  return y < 0.0 ? 4.0 + r : r;
}

// Orders the (convex-position) points of a cap counter-clockwise around n, so that its normal
// is n, the outward normal of the clipping half-space.
void order_around(Face& cap, const Vec3& n) {
  Vec3 c = {0.0, 0.0, 0.0};
  for (int i = 0; i < cap.n; ++i) {
    for (int d = 0; d < 3; ++d) c[d] += cap.v[i][d];
  }
  for (int d = 0; d < 3; ++d) c[d] /= cap.n;
  // u ⟂ n and v = n × u: increasing angle in the (u, v) frame turns about u × v ∥ n. Neither
  // needs normalising, since a linear map preserving orientation preserves the angular order.
  int axis = 0;
  for (int d = 1; d < 3; ++d) {
    if (std::fabs(n[d]) < std::fabs(n[axis])) axis = d;
  }
  Vec3 e = {0.0, 0.0, 0.0};
  e[axis] = 1.0;
  const Vec3 u = cross(n, e);
  const Vec3 v = cross(n, u);
  double key[kMaxFaceVertices];
  for (int i = 0; i < cap.n; ++i) {
    const Vec3 r = {cap.v[i][0] - c[0], cap.v[i][1] - c[1], cap.v[i][2] - c[2]};
    key[i] = pseudo_angle(dot(r, u), dot(r, v));
  }
  for (int i = 1; i < cap.n; ++i) {
    const Vec3 p = cap.v[i];
    const double k = key[i];
    int j = i;
    for (; j > 0 && key[j - 1] > k; --j) {
      key[j] = key[j - 1];
      cap.v[j] = cap.v[j - 1];
    }
    key[j] = k;
    cap.v[j] = p;
  }
}

void add_distinct(Face& cap, const Vec3& p) {
  for (int i = 0; i < cap.n; ++i) {
    if (cap.v[i] == p) return;
  }
  cap.push(p);
}

// Clips the polytope to {p : n·p ≤ b} (Sutherland–Hodgman on every face, then a cap polygon
// through the points on the plane). Returns false when nothing of positive volume is left.
bool clip(Polytope& poly, const Vec3& n, double b) {
  Face cap;
  bool any_inside = false;
  bool any_outside = false;
  int kept = 0;
  for (int f = 0; f < poly.n_faces; ++f) {
    const Face& face = poly.faces[f];
    double d[kMaxFaceVertices];
    bool cut = false;
    for (int i = 0; i < face.n; ++i) {
      d[i] = dot(n, face.v[i]) - b;
      cut = cut || d[i] > 0.0;
      any_inside = any_inside || d[i] < 0.0;
    }
    if (!cut) {
      for (int i = 0; i < face.n; ++i) {
        if (d[i] == 0.0) add_distinct(cap, face.v[i]);
      }
      if (kept != f) poly.faces[kept].assign(face);
      ++kept;
      continue;
    }
    any_outside = true;
    Face out;
    for (int i = 0; i < face.n; ++i) {
      const int j = i + 1 == face.n ? 0 : i + 1;
      if (d[i] <= 0.0) {
        out.push(face.v[i]);
        if (d[i] == 0.0) add_distinct(cap, face.v[i]);
      }
      if ((d[i] < 0.0 && d[j] > 0.0) || (d[i] > 0.0 && d[j] < 0.0)) {
        // Always interpolate from the inside end, so the neighbouring face (which runs along
        // this edge the other way) produces the very same point.
        const int in = d[i] < 0.0 ? i : j;
        const int ex = d[i] < 0.0 ? j : i;
        const double t = d[in] / (d[in] - d[ex]);
        const Vec3& p = face.v[in];
        const Vec3& q = face.v[ex];
        const Vec3 x = {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]),
                        p[2] + t * (q[2] - p[2])};
        out.push(x);
        add_distinct(cap, x);
      }
    }
    if (out.n >= 3) poly.faces[kept++].assign(out);
  }
  poly.n_faces = kept;
  if (!any_inside) return false;
  if (any_outside && cap.n >= 3) {
    if (kept == kMaxFaces) throw InvalidArgument("truncated_octahedron: clipped polytope has too many faces");
    order_around(cap, n);
    poly.faces[poly.n_faces++].assign(cap);
  }
  return true;
}

// Volume of a closed polytope whose faces are outward counter-clockwise: the sum of the signed
// tetrahedra (origin, fan triangle) over all faces.
double volume(const Polytope& poly) {
  double sum = 0.0;
  for (int f = 0; f < poly.n_faces; ++f) {
    const Face& face = poly.faces[f];
    for (int i = 1; i + 1 < face.n; ++i) sum += det3(face.v[0], face.v[i], face.v[i + 1]);
  }
  return sum / 6.0;
}

}  // namespace

const std::array<Vec3, 6>& generators() {
  static const std::array<Vec3, 6> g = {{{0.25, 0.25, 0.0},
                                         {0.25, -0.25, 0.0},
                                         {0.25, 0.0, 0.25},
                                         {0.25, 0.0, -0.25},
                                         {0.0, 0.25, 0.25},
                                         {0.0, 0.25, -0.25}}};
  return g;
}

const std::vector<Tile>& tiling() { return the_tiling().tiles; }

double indicator(const Vec3& x) {
  int active = 0;
  for (int i = 0; i < 3; ++i) {
    const double a = std::fabs(x[i]);
    if (a > 0.5) return 0.0;
    if (a == 0.5) ++active;
  }
  for (int s = 0; s < 8; ++s) {
    const double v = ((s & 1) ? -x[0] : x[0]) + ((s & 2) ? -x[1] : x[1]) + ((s & 4) ? -x[2] : x[2]);
    if (v > 0.75) return 0.0;
    if (v == 0.75) ++active;
  }
  return 1.0 / (1 + active);
}

double fourier(const Vec3& omega) {
  const Tiling& t = the_tiling();
  const std::array<Vec3, 6>& g = generators();
  double s[6];
  for (int l = 0; l < 6; ++l) s[l] = sinc(0.5 * dot(omega, g[l]));
  double sum = 0.0;
  for (std::size_t k = 0; k < t.tiles.size(); ++k) {
    // The imaginary parts cancel over the tiling, since TO is centrally symmetric.
    const std::array<int, 3>& b = t.index[k];
    sum +=
        t.tiles[k].volume * std::cos(dot(omega, t.tiles[k].centre)) * s[b[0]] * s[b[1]] * s[b[2]];
  }
  return sum;
}

double overlap_volume(const Vec3& x) {
  // TO ∩ (TO + x) − x/2 = {|z_i| ≤ ½ − |x_i|/2, |s·z| ≤ ¾ − |s·x|/2}, with s running over the
  // four diagonals; it is centrally symmetric, so it contains the origin.
  Vec3 a;
  for (int i = 0; i < 3; ++i) {
    a[i] = 0.5 - 0.5 * std::fabs(x[i]);
    if (a[i] <= 0.0) return 0.0;
  }
  static const Vec3 diagonals[4] = {
      {1.0, 1.0, 1.0}, {1.0, 1.0, -1.0}, {1.0, -1.0, 1.0}, {-1.0, 1.0, 1.0}};
  double bound[4];
  for (int k = 0; k < 4; ++k) {
    bound[k] = 0.75 - 0.5 * std::fabs(dot(diagonals[k], x));
    if (bound[k] <= 0.0) return 0.0;
  }

  Polytope poly;
  static const double corner_u[4] = {-1.0, 1.0, 1.0, -1.0};
  static const double corner_v[4] = {-1.0, -1.0, 1.0, 1.0};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    for (const double side : {1.0, -1.0}) {
      // Corners counter-clockwise in the (e_j, e_k) plane give normal e_j × e_k = e_i; the face
      // at −a_i runs the other way round.
      Face& face = poly.faces[poly.n_faces++];
      for (int c = 0; c < 4; ++c) {
        const int cc = side > 0.0 ? c : 3 - c;
        Vec3 p;
        p[i] = side * a[i];
        p[j] = corner_u[cc] * a[j];
        p[k] = corner_v[cc] * a[k];
        face.push(p);
      }
    }
  }
  for (int k = 0; k < 4; ++k) {
    const Vec3& s = diagonals[k];
    if (!clip(poly, s, bound[k])) return 0.0;
    if (!clip(poly, {-s[0], -s[1], -s[2]}, bound[k])) return 0.0;
  }
  return volume(poly);
}

}  // namespace truncated_octahedron
}  // namespace bccspline
