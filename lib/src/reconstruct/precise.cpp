#include "bccspline/precise.hpp"

#include <algorithm>
#include <cmath>

#include "bccspline/error.hpp"
#include "filter/lattice_check.hpp"
#include "bccspline/table_layout.hpp"
#include "core/mirror_index.hpp"
#include "core/parallel_for.hpp"

namespace bccspline {


// The double tables unfolded onto the node cube [−1, R/2 + 3]³, so that the 4-node stencil of
// any point needs no symmetry logic: by evenness for the value table and for the last two axes
// of ∂φ/∂y₀, by oddness for its first axis. Nodes past R/2 hold 0 (outside the support).
//
// The interpolant is evaluated wherever it is non-zero, up to two nodes beyond the box
// (|y_d| < B' + 2Δ, the stencil's reach), and reconstruction visits every lattice point there
// with no support test: with the lattice on the nodes, Σ_p f(p) T(x − p) over all p is then
// exactly the tricubic interpolant of the exact f̃ (see PreciseKernel in precise.hpp). Leaving
// out the interpolant's slivers outside the support cost about 1e-6 on a linear signal.
struct PreciseKernel::Tables {
  int half = 0;  // R/2
  int side = 0;  // R/2 + 5 nodes per axis
  double inv_spacing = 0.0;
  std::vector<double> value, derivative;

  std::size_t at(int i, int j, int k) const {
    return (static_cast<std::size_t>(i + 1) * side + (j + 1)) * side + (k + 1);
  }
  // The interpolant vanishes for a_d ≥ R/2 + 2 (node units): its whole stencil is past R/2.
  bool reaches(const double a[3]) const { return a[0] < half + 2 && a[1] < half + 2 && a[2] < half + 2; }

  // Tricubic Lagrange interpolation of `data` at a = |y|/Δ (node units, each < R/2).
  double tricubic(const std::vector<double>& data, const double a[3]) const {
    int base[3];
    double w[3][4];
    for (int d = 0; d < 3; ++d) {
      base[d] = static_cast<int>(a[d]);
      const double t = a[d] - base[d];
      // The cubic through nodes −1, 0, 1, 2 of the cell.
      w[d][0] = -t * (t - 1.0) * (t - 2.0) / 6.0;
      w[d][1] = (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0;
      w[d][2] = -(t + 1.0) * t * (t - 2.0) / 2.0;
      w[d][3] = (t + 1.0) * t * (t - 1.0) / 6.0;
    }
    double sum = 0.0;
    for (int di = 0; di < 4; ++di) {
      double plane = 0.0;
      for (int dj = 0; dj < 4; ++dj) {
        const double* line = &data[at(base[0] - 1 + di, base[1] - 1 + dj, base[2] - 1)];
        plane += w[1][dj] * (w[2][0] * line[0] + w[2][1] * line[1] + w[2][2] * line[2] + w[2][3] * line[3]);
      }
      sum += w[0][di] * plane;
    }
    return sum;
  }

  // ∂φ/∂y₀ at y (any signs).
  double partial(const Vec3& y) const {
    const double a[3] = {std::abs(y[0]) * inv_spacing, std::abs(y[1]) * inv_spacing, std::abs(y[2]) * inv_spacing};
    if (!reaches(a)) return 0.0;
    const double v = tricubic(derivative, a);
    return y[0] < 0 ? -v : v;
  }
};

namespace {

// φ (and ∂φ/∂y₀) at the octant nodes n·Δ, n ∈ [0, R/2]³, from the Fourier series of the kernel
// periodised with period 2B' (which equals φ in the box, B' ≥ B):
//   φ(x) = (2B')⁻³ Σ_{k ∈ Z³} φ̂(kπ/B') e^{iπk·x/B'},
// truncated to |k_d| ≤ K = oversampling·R/2. The FFT tables stop at |k_d| = R/2, and their
// truncation error (the spectrum's tail, O(K⁻³) for the C² kernels) is what limits them; here
// the node count and K are independent. φ̂ is even in each coordinate, so the sum is a product
// of cosine series (sine in y₀ for the derivative), done axis by axis as matrix products.
struct OctantTables {
  std::vector<double> value, derivative;  // [i][j][k], k fastest, (R/2 + 1)³
};

OctantTables octant_tables(const Filter& filter, const TableLayout& layout, int oversampling, bool derivatives) {
  const int N = layout.resolution() / 2 + 1;
  const int K = oversampling * (layout.resolution() / 2);
  const int M = K + 1;
  const double step = M_PI / layout.half_width();
  // A[kx][ky][kz] = w(k) φ̂(kΔω)/(2B')³, w = Π_d (k_d = 0 ? 1 : 2) folding ±k_d together.
  std::vector<double> A(static_cast<std::size_t>(M) * M * M);
  const double scale = 1.0 / std::pow(2.0 * layout.half_width(), 3);
  detail::parallel_for(M, [&](int kx) {
    for (int ky = 0; ky < M; ++ky)
      for (int kz = 0; kz < M; ++kz) {
        double w = (kx ? 2.0 : 1.0) * (ky ? 2.0 : 1.0) * (kz ? 2.0 : 1.0);
        A[(static_cast<std::size_t>(kx) * M + ky) * M + kz] = w * scale * filter.spectrum({kx * step, ky * step, kz * step});
      }
  });
  // cos(k Δω · nΔ) = cos(2π k n / R); for ∂/∂x: −kΔω sin(2π k n / R).
  std::vector<double> C(static_cast<std::size_t>(N) * M), S(static_cast<std::size_t>(N) * M);
  for (int n = 0; n < N; ++n)
    for (int k = 0; k < M; ++k) {
      const double angle = 2.0 * M_PI * static_cast<double>(k) * n / layout.resolution();
      C[static_cast<std::size_t>(n) * M + k] = std::cos(angle);
      S[static_cast<std::size_t>(n) * M + k] = -k * step * std::sin(angle);
    }
  // z, then y: B2[kx][ny][nz], shared by both tables.
  std::vector<double> B1(static_cast<std::size_t>(M) * M * N), B2(static_cast<std::size_t>(M) * N * N);
  detail::parallel_for(M, [&](int kx) {
    for (int ky = 0; ky < M; ++ky) {
      const double* a = &A[(static_cast<std::size_t>(kx) * M + ky) * M];
      double* out = &B1[(static_cast<std::size_t>(kx) * M + ky) * N];
      for (int nz = 0; nz < N; ++nz) {
        const double* c = &C[static_cast<std::size_t>(nz) * M];
        double sum = 0.0;
        for (int kz = 0; kz < M; ++kz) sum += c[kz] * a[kz];
        out[nz] = sum;
      }
    }
    for (int ny = 0; ny < N; ++ny) {
      double* out = &B2[(static_cast<std::size_t>(kx) * N + ny) * N];
      std::fill(out, out + N, 0.0);
      for (int ky = 0; ky < M; ++ky) {
        const double c = C[static_cast<std::size_t>(ny) * M + ky];
        const double* in = &B1[(static_cast<std::size_t>(kx) * M + ky) * N];
        for (int nz = 0; nz < N; ++nz) out[nz] += c * in[nz];
      }
    }
  });
  auto along_x = [&](const std::vector<double>& matrix) {
    std::vector<double> out(static_cast<std::size_t>(N) * N * N, 0.0);
    const std::size_t plane = static_cast<std::size_t>(N) * N;
    detail::parallel_for(N, [&](int nx) {
      double* o = &out[nx * plane];
      for (int kx = 0; kx < M; ++kx) {
        const double c = matrix[static_cast<std::size_t>(nx) * M + kx];
        const double* in = &B2[kx * plane];
        for (std::size_t q = 0; q < plane; ++q) o[q] += c * in[q];
      }
    });
    return out;
  };
  OctantTables t;
  t.value = along_x(C);
  if (derivatives) t.derivative = along_x(S);
  return t;
}

}  // namespace

PreciseKernel::PreciseKernel(const Filter& filter, const PreciseOptions& options)
    : filter_(filter), derivatives_(options.derivatives) {
  if (options.derivatives && filter.piecewise_constant())
    throw InvalidArgument("filter " + filter.name() + " is piecewise constant: its derivative is zero almost everywhere");
  if (filter.has_exact_spatial_form()) return;
  if (options.spectral_oversampling < 1 || options.spectral_oversampling > 8)
    throw InvalidArgument("the precise tables' spectral oversampling must be 1 … 8 (got " +
                std::to_string(options.spectral_oversampling) + ")");
  const TableLayout layout(options.table_resolution, filter.half_width());  // checks the resolution
  OctantTables octant = octant_tables(filter, layout, options.spectral_oversampling, options.derivatives);
  auto tables = std::make_shared<Tables>();
  Tables& t = *tables;
  t.half = layout.resolution() / 2;
  t.side = t.half + 5;
  t.inv_spacing = 1.0 / layout.spacing();
  const int N = t.half + 1;
  const std::size_t cube = static_cast<std::size_t>(t.side) * t.side * t.side;
  auto octant_at = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(std::abs(i)) * N + std::abs(j)) * N + std::abs(k);
  };
  auto inside = [&](int i, int j, int k) { return std::abs(i) <= t.half && std::abs(j) <= t.half && std::abs(k) <= t.half; };
  t.value.assign(cube, 0.0);
  if (options.derivatives) t.derivative.assign(cube, 0.0);
  for (int i = -1; i <= t.half; ++i)
    for (int j = -1; j <= t.half; ++j)
      for (int k = -1; k <= t.half; ++k) {
        if (!inside(i, j, k)) continue;
        t.value[t.at(i, j, k)] = octant.value[octant_at(i, j, k)];
        if (options.derivatives) {
          const double v = octant.derivative[octant_at(i, j, k)];
          t.derivative[t.at(i, j, k)] = i < 0 ? -v : v;
        }
      }
  tables_ = std::move(tables);
}

double PreciseKernel::value(const Vec3& y) const {
  if (!tables_) return filter_.in_support(y) ? filter_.exact_value(y) : 0.0;
  const Tables& t = *tables_;
  const double a[3] = {std::abs(y[0]) * t.inv_spacing, std::abs(y[1]) * t.inv_spacing, std::abs(y[2]) * t.inv_spacing};
  if (!t.reaches(a)) return 0.0;
  return t.tricubic(t.value, a);
}

double PreciseKernel::reach() const {
  return tables_ ? (tables_->half + 2) / tables_->inv_spacing : filter_.half_width();
}

Vec3 PreciseKernel::gradient(const Vec3& y) const {
  if (!derivatives_)
    throw InvalidArgument("this precise kernel of " + filter_.name() + " was built without derivatives (PreciseOptions::derivatives)");
  if (!tables_) return filter_.in_support(y) ? filter_.exact_gradient(y) : Vec3{0.0, 0.0, 0.0};
  const Tables& t = *tables_;
  return {t.partial(y), t.partial({y[1], y[0], y[2]}), t.partial({y[2], y[0], y[1]})};
}

PreciseVolume PreciseVolume::from(const Volume& volume) {
  volume.validate();
  return {volume.lattice, volume.dims, volume.spacing, volume.origin,
          std::vector<double>(volume.samples.begin(), volume.samples.end())};
}

namespace {

// True where a tabulated kernel's interpolant can be non-zero: within w = 2Δ (per coordinate)
// of the closed support, whose shape is that of Filter::in_support.
bool near_support(const Filter& filter, const Vec3& y, double w) {
  const double a = std::abs(y[0]), b = std::abs(y[1]), c = std::abs(y[2]);
  const double B = filter.half_width();
  switch (filter.family()) {
    case Filter::Family::bcc_spline:
      return std::max({a, b, c}) < B + w && a + b + c < 1.5 * B + 3 * w;
    case Filter::Family::box_spline:
      return a + b + c - std::min({a, b, c}) < B + 2 * w;
    case Filter::Family::tensor_bspline:
      return std::max({a, b, c}) < B + w;
  }
  return true;
}

// visit(f(p), y) for every lattice point p with y = (x − p)/h where the kernel can be non-zero:
// the support for the exact kernels (the candidate loop of reconstruct_at in cl/common.clh, in
// double), the interpolant's reach |y_d| < B' + 2Δ for the tabulated ones.
template <class Visit>
void for_each_neighbour(const PreciseKernel& kernel, const PreciseVolume& volume, const Vec3& x, Visit visit) {
  const Filter& filter = kernel.filter();
  const bool exact = kernel.exact();
  const double B = kernel.reach();
  const double band = B - filter.half_width();  // 0 for the exact kernels
  const int lo = static_cast<int>(std::floor(-B)) + 1, hi = static_cast<int>(std::ceil(B));
  const auto& n = volume.dims;
  for (int s = 0; s < volume.sublattices(); ++s) {
    double t[3];
    int b[3];
    for (int d = 0; d < 3; ++d) {
      const double u = (x[d] - volume.origin[d]) / volume.spacing - 0.5 * s;
      b[d] = static_cast<int>(std::floor(u));
      t[d] = u - b[d];
    }
    for (int mz = lo; mz <= hi; ++mz) {
      const int k = detail::mirror_index(b[2] + mz, s, n[2], volume.lattice);
      for (int my = lo; my <= hi; ++my) {
        const int j = detail::mirror_index(b[1] + my, s, n[1], volume.lattice);
        const double* row = &volume.samples[((static_cast<std::size_t>(s) * n[2] + k) * n[1] + j) * n[0]];
        for (int mx = lo; mx <= hi; ++mx) {
          const Vec3 y{t[0] - mx, t[1] - my, t[2] - mz};
          const bool near = exact ? filter.in_support(y) : near_support(filter, y, band);
          if (near) visit(row[detail::mirror_index(b[0] + mx, s, n[0], volume.lattice)], y);
        }
      }
    }
  }
}

Vec3 to_vec(const Point& p) { return {p[0], p[1], p[2]}; }

// out[i] = fn(points[i]) on all cores, in blocks.
template <class T, class Fn>
std::vector<T> map_points(const std::vector<Point>& points, Fn fn) {
  std::vector<T> out(points.size());
  const int block = 256;
  const int blocks = static_cast<int>((points.size() + block - 1) / block);
  detail::parallel_for(blocks, [&](int b) {
    const std::size_t end = std::min(points.size(), static_cast<std::size_t>(b + 1) * block);
    for (std::size_t i = static_cast<std::size_t>(b) * block; i < end; ++i) out[i] = fn(to_vec(points[i]));
  });
  return out;
}

}  // namespace

PreciseReconstructor::PreciseReconstructor(PreciseKernel kernel, PreciseVolume volume)
    : kernel_(std::move(kernel)), volume_(std::move(volume)) {
  const Filter& f = kernel_.filter();
  detail::require_lattice(f, volume_.lattice);
  if (volume_.dims[0] < 1 || volume_.dims[1] < 1 || volume_.dims[2] < 1 || !(volume_.spacing > 0.0))
    throw InvalidArgument("a precise volume needs positive dims and spacing");
  const std::size_t expected = static_cast<std::size_t>(volume_.dims[0]) * volume_.dims[1] * volume_.dims[2] *
                               volume_.sublattices();
  if (volume_.samples.size() != expected)
    throw InvalidArgument("a precise volume of " + std::to_string(volume_.dims[0]) + "×" + std::to_string(volume_.dims[1]) + "×" +
                std::to_string(volume_.dims[2]) + " needs " + std::to_string(expected) + " samples, not " +
                std::to_string(volume_.samples.size()));
}

double PreciseReconstructor::value(const Vec3& x) const {
  double sum = 0.0;
  for_each_neighbour(kernel_, volume_, x, [&](double f, const Vec3& y) { sum += f * kernel_.value(y); });
  return sum;
}

Vec3 PreciseReconstructor::analytic_gradient(const Vec3& x) const {
  Vec3 sum{0.0, 0.0, 0.0};
  for_each_neighbour(kernel_, volume_, x, [&](double f, const Vec3& y) {
    const Vec3 g = kernel_.gradient(y);
    for (int d = 0; d < 3; ++d) sum[d] += f * g[d];
  });
  for (double& c : sum) c /= volume_.spacing;
  return sum;
}

std::vector<double> PreciseReconstructor::values(const std::vector<Point>& points) const {
  return map_points<double>(points, [&](const Vec3& x) { return value(x); });
}

std::vector<Vec3> PreciseReconstructor::gradients(const std::vector<Point>& points) const {
  const double s = 0.5 * volume_.spacing;
  return map_points<Vec3>(points, [&](const Vec3& x) {
    Vec3 g{};
    for (int d = 0; d < 3; ++d) {
      Vec3 plus = x, minus = x;
      plus[d] += s;
      minus[d] -= s;
      g[d] = (value(plus) - value(minus)) / (2.0 * s);
    }
    return g;
  });
}

std::vector<Vec3> PreciseReconstructor::analytic_gradients(const std::vector<Point>& points) const {
  if (!kernel_.has_derivatives())
    throw InvalidArgument("analytic gradients need a precise kernel built with derivatives (PreciseOptions::derivatives)");
  return map_points<Vec3>(points, [&](const Vec3& x) { return analytic_gradient(x); });
}

}  // namespace bccspline
