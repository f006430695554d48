#include "bccspline/study/reference.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "bccspline/error.hpp"
#include "core/mirror_index.hpp"
#include "core/parallel_for.hpp"
#include "table/node_loops.hpp"
#include "table/support_mask.hpp"
#include "table/trilinear.hpp"

namespace bccspline::reference {
namespace {

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

void fft1d(std::complex<double>* a, int n, std::size_t stride, int sign) {
  // Iterative radix-2 Cooley–Tukey on a strided line.
  for (int i = 1, j = 0; i < n; ++i) {
    int bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i * stride], a[j * stride]);
  }
  for (int len = 2; len <= n; len <<= 1) {
    double angle = sign * 2.0 * M_PI / len;
    std::complex<double> wl(std::cos(angle), std::sin(angle));
    for (int i = 0; i < n; i += len) {
      std::complex<double> w(1.0, 0.0);
      for (int j = 0; j < len / 2; ++j) {
        std::complex<double> u = a[(i + j) * stride], v = a[(i + j + len / 2) * stride] * w;
        a[(i + j) * stride] = u + v;
        a[(i + j + len / 2) * stride] = u - v;
        w *= wl;
      }
    }
  }
}

Table tabulate_exact(const Filter& filter, const TableLayout& layout) {
  Table table{filter, TableMethod::exact, layout, std::vector<double>(layout.size(), 0.0)};
  const int half = layout.resolution() / 2;
  const double delta = layout.spacing();
  detail::for_each_wedge_node(layout, [&](int i, int j, int k, std::size_t index) {
    if (i > half || j > half || k > half) return;
    table.values[index] = filter.exact_value({i * delta, j * delta, k * delta});
  });
  return table;
}

Table tabulate_fft(const Filter& filter, const TableLayout& layout) {
  const int R = layout.resolution();
  if (!power_of_two(R))
    throw InvalidArgument("the reference FFT needs a power-of-two resolution (got " + std::to_string(R) + ")");
  const int half = R / 2;
  const double B = layout.half_width();
  const double step = M_PI / B;
  std::vector<std::complex<double>> grid(static_cast<std::size_t>(R) * R * R);
  auto at = [&](int i, int j, int k) -> std::complex<double>& {
    return grid[(static_cast<std::size_t>(k) * R + j) * R + i];
  };
  // The spectrum is even in every coordinate: evaluate the octant, mirror the rest.
  detail::parallel_for(half + 1, [&](int k) {
    for (int j = 0; j <= half; ++j)
      for (int i = 0; i <= half; ++i) {
        double v = filter.spectrum({i * step, j * step, k * step});
        for (int sk : {k, (R - k) % R})
          for (int sj : {j, (R - j) % R})
            for (int si : {i, (R - i) % R}) at(si, sj, sk) = v;
      }
  });
  fft3d(grid, R, +1);

  Table table{filter, TableMethod::fft, layout, std::vector<double>(layout.size(), 0.0)};
  const double scale = 1.0 / std::pow(2.0 * B, 3);
  detail::for_each_wedge_node(layout, [&](int i, int j, int k, std::size_t index) {
    if (i > half || j > half || k > half) return;
    table.values[index] = at(i, j, k).real() * scale;
  });
  detail::zero_outside_support(filter, layout, table.values);
  return table;
}

}  // namespace

void fft3d(std::vector<std::complex<double>>& data, int n, int sign) {
  if (!power_of_two(n) || data.size() != static_cast<std::size_t>(n) * n * n)
    throw InvalidArgument("fft3d needs n³ values with n a power of two");
  const std::size_t nn = static_cast<std::size_t>(n) * n;
  for (std::size_t line = 0; line < nn; ++line) fft1d(&data[line * n], n, 1, sign);  // x
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) fft1d(&data[k * nn + i], n, n, sign);  // y
  for (std::size_t line = 0; line < nn; ++line) fft1d(&data[line], n, nn, sign);  // z
}

double Table::lookup(const Vec3& y) const { return detail::trilinear_lookup(layout, values, y); }

Table tabulate(const Filter& filter, const TableOptions& options) {
  TableMethod method = resolve_table_method(filter, options);
  TableLayout layout(options.resolution, filter.half_width());
  return method == TableMethod::exact ? tabulate_exact(filter, layout) : tabulate_fft(filter, layout);
}

bool visits(const Table& table, const Vec3& y, Neighbours neighbours) {
  const Filter& f = table.filter;
  if (neighbours == Neighbours::filter || f.piecewise_constant()) return f.in_support(y);
  const long long per_unit = table.layout.nodes_per_unit();
  std::array<long long, 3> corner{};  // the node of y's table cell nearest the origin
  for (int d = 0; d < 3; ++d) corner[d] = static_cast<long long>(std::floor(std::abs(y[d]) * per_unit));
  return f.node_in_support(corner, per_unit);
}

namespace {

// The weight of a visited point: exact for the indicators, the table lookup otherwise.
double visited_weight(const Table& table, const Vec3& y) {
  if (table.filter.piecewise_constant()) return table.filter.exact_value(y);
  return table.lookup(y);
}

}  // namespace

double kernel_value(const Table& table, const Vec3& y, Neighbours neighbours) {
  return visits(table, y, neighbours) ? visited_weight(table, y) : 0.0;
}

namespace {

// Σ over the lattice points p that reconstruction visits; visit(f(p), y) for each, y = (x − p)/h.
template <class Visit>
void for_each_neighbour(const Table& table, Neighbours neighbours, const Volume& volume, const Vec3& x, Visit visit) {
  const double B = table.filter.half_width();
  const int lo = static_cast<int>(std::floor(-B)) + 1, hi = static_cast<int>(std::ceil(B));
  for (int s = 0; s < volume.sublattices(); ++s) {
    double u[3], t[3];
    int b[3];
    for (int d = 0; d < 3; ++d) {
      u[d] = (x[d] - volume.origin[d]) / volume.spacing - 0.5 * s;
      b[d] = static_cast<int>(std::floor(u[d]));
      t[d] = u[d] - b[d];
    }
    for (int mz = lo; mz <= hi; ++mz)
      for (int my = lo; my <= hi; ++my)
        for (int mx = lo; mx <= hi; ++mx) {
          Vec3 y{t[0] - mx, t[1] - my, t[2] - mz};
          if (!visits(table, y, neighbours)) continue;
          // Beyond the faces, the mirror extension (core/mirror_index.hpp).
          int i = detail::mirror_index(b[0] + mx, s, volume.dims[0], volume.lattice);
          int j = detail::mirror_index(b[1] + my, s, volume.dims[1], volume.lattice);
          int k = detail::mirror_index(b[2] + mz, s, volume.dims[2], volume.lattice);
          visit(static_cast<double>(volume.samples[volume.index(s, i, j, k)]), y);
        }
  }
}

}  // namespace

double reconstruct(const Table& table, const Volume& volume, const Vec3& x, Neighbours neighbours) {
  double sum = 0.0;
  for_each_neighbour(table, neighbours, volume, x,
                     [&](double f, const Vec3& y) { sum += f * visited_weight(table, y); });
  return sum;
}

Vec3 gradient(const Table& table, const Volume& volume, const Vec3& x, Neighbours neighbours) {
  const double s = 0.5 * volume.spacing;
  Vec3 g{};
  for (int d = 0; d < 3; ++d) {
    Vec3 plus = x, minus = x;
    plus[d] += s;
    minus[d] -= s;
    g[d] = (reconstruct(table, volume, plus, neighbours) - reconstruct(table, volume, minus, neighbours)) / (2.0 * s);
  }
  return g;
}

int neighbour_count(const Table& table, const Volume& volume, const Vec3& x, Neighbours neighbours) {
  int n = 0;
  for_each_neighbour(table, neighbours, volume, x, [&](double, const Vec3&) { ++n; });
  return n;
}

}  // namespace bccspline::reference
