#include "bccspline/filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "bccspline/error.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "filter/filter_registry.hpp"

namespace bccspline {
namespace {

constexpr double kCellVolume = 0.5;  // Ω: volume of the BCC Voronoi cell with h = 1

double sinc(double t) {
  if (std::abs(t) < 1e-4) return 1.0 - t * t / 6.0;
  return std::sin(t) / t;
}

// The four nearest-neighbour directions of BCC, the box splines' directions.
constexpr double kBoxDirections[4][3] = {
    {0.5, 0.5, 0.5}, {0.5, -0.5, -0.5}, {-0.5, 0.5, -0.5}, {-0.5, -0.5, 0.5}};

// Largest |y_i| + |y_j| over the three pairs: the gauge of the rhombic dodecahedron.
double max_pair_sum(const std::array<double, 3>& y) {
  double a = std::abs(y[0]), b = std::abs(y[1]), c = std::abs(y[2]);
  return a + b + c - std::min({a, b, c});
}

// Centred 1D B-spline of order n (degree n), by the truncated-power formula; βⁿ(±(n+1)/2)
// boundary values follow the 1/m convention for n = 0.
double bspline(int n, double t) {
  t = std::abs(t);
  double half = 0.5 * (n + 1);
  if (t > half) return 0.0;
  if (n == 0) return t < 0.5 ? 1.0 : 0.5;
  double sum = 0.0, binom = 1.0, factorial = 1.0;
  for (int i = 2; i <= n; ++i) factorial *= i;
  for (int k = 0; k <= n + 1; ++k) {
    double s = t + half - k;
    if (s > 0) sum += ((k % 2) ? -1.0 : 1.0) * binom * std::pow(s, n);
    binom = binom * (n + 1 - k) / (k + 1);
  }
  return sum / factorial;
}

// d/dt βⁿ(t) = βⁿ⁻¹(t + ½) − βⁿ⁻¹(t − ½) (n ≥ 1). At the knots of β¹ (where β⁰ takes its
// boundary value ½) this is the mean of the one-sided derivatives.
double bspline_derivative(int n, double t) { return bspline(n - 1, t + 0.5) - bspline(n - 1, t - 0.5); }

double sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

}  // namespace

std::string to_string(Lattice lattice) { return lattice == Lattice::bcc ? "bcc" : "cc"; }

Lattice parse_lattice(const std::string& name) {
  if (name == "bcc") return Lattice::bcc;
  if (name == "cc") return Lattice::cc;
  throw InvalidArgument("unknown lattice '" + name + "' (expected bcc or cc)");
}

Filter Filter::parse(const std::string& name) {
  if (name == "box-linear") return Filter(Family::box_spline, 1);
  if (name == "box-cubic") return Filter(Family::box_spline, 2);
  auto order_of = [&](std::size_t prefix, int max) {
    std::string digits = name.substr(prefix);
    if (digits.empty() || digits.size() > 2 ||
        !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }))
      throw InvalidArgument("unknown filter '" + name +
                  "' (expected bcc0…bcc5, box-linear, box-cubic or cc0…cc3)");
    int n = std::stoi(digits);
    if (n > max)
      throw InvalidArgument("filter order out of range in '" + name + "': " + name.substr(0, prefix) +
                  " takes orders 0…" + std::to_string(max));
    return n;
  };
  if (name.rfind("bcc", 0) == 0) return Filter(Family::bcc_spline, order_of(3, 5));
  if (name.rfind("cc", 0) == 0) return Filter(Family::tensor_bspline, order_of(2, 3));
  throw InvalidArgument("unknown filter '" + name + "' (expected bcc0…bcc5, box-linear, box-cubic or cc0…cc3)");
}

std::vector<Filter> Filter::all() {
  std::vector<Filter> filters;
  for (const detail::FilterEntry& e : detail::filter_registry()) filters.push_back(Filter(e.family, e.order));
  return filters;
}

std::string Filter::name() const {
  switch (family_) {
    case Family::bcc_spline:
      return "bcc" + std::to_string(order_);
    case Family::box_spline:
      return order_ == 1 ? "box-linear" : "box-cubic";
    case Family::tensor_bspline:
      return "cc" + std::to_string(order_);
  }
  return "?";
}

Lattice Filter::lattice() const {
  return family_ == Family::tensor_bspline ? Lattice::cc : Lattice::bcc;
}

double Filter::half_width() const {
  switch (family_) {
    case Family::bcc_spline:  // (n+1)·TO ⊂ [−(n+1)/2, (n+1)/2]³
    case Family::tensor_bspline:
      return 0.5 * (order_ + 1);
    case Family::box_spline:  // order × rhombic dodecahedron with vertices (±1,0,0)
      return order_;
  }
  return 0.0;
}

int Filter::neighbours() const {
  switch (family_) {
    case Family::bcc_spline:  // vol((n+1)TO) · 2 = (n+1)³
    case Family::tensor_bspline:
      return (order_ + 1) * (order_ + 1) * (order_ + 1);
    case Family::box_spline:  // vol(k·RD) · 2 = 2k³ · 2
      return 4 * order_ * order_ * order_;
  }
  return 0;
}

double Filter::integral() const { return family_ == Family::tensor_bspline ? 1.0 : kCellVolume; }
double Filter::density() const { return lattice() == Lattice::bcc ? 2.0 : 1.0; }

bool Filter::interpolating() const { return detail::registry_entry(*this).interpolating; }

bool Filter::piecewise_constant() const {
  return family_ != Family::box_spline && order_ == 0;
}

bool Filter::has_exact_spatial_form() const { return detail::registry_entry(*this).exact_spatial_form; }

bool Filter::has_exact_method() const { return detail::registry_entry(*this).exact != detail::ExactForm::none; }

bool Filter::in_support(const std::array<double, 3>& y) const {
  double a = std::abs(y[0]), b = std::abs(y[1]), c = std::abs(y[2]);
  double B = half_width();
  double linf = std::max({a, b, c});
  if (piecewise_constant()) {
    if (family_ == Family::tensor_bspline) return linf <= B;
    return linf <= B && a + b + c <= 1.5 * B;
  }
  switch (family_) {
    case Family::bcc_spline:
      return linf < B && a + b + c < 1.5 * B;
    case Family::box_spline:
      return max_pair_sum(y) < B;
    case Family::tensor_bspline:
      return linf < B;
  }
  return false;
}

bool Filter::node_in_support(const std::array<long long, 3>& n, long long nodes_per_unit) const {
  long long a = std::llabs(n[0]), b = std::llabs(n[1]), c = std::llabs(n[2]);
  // 2B·nodes_per_unit is an integer: B is a multiple of ½.
  const long long two_b = std::llround(2.0 * half_width() * static_cast<double>(nodes_per_unit));
  const long long twice_linf = 2 * std::max({a, b, c});
  if (piecewise_constant()) {
    if (family_ == Family::tensor_bspline) return twice_linf <= two_b;
    return twice_linf <= two_b && 4 * (a + b + c) <= 3 * two_b;
  }
  switch (family_) {
    case Family::bcc_spline:
      return twice_linf < two_b && 4 * (a + b + c) < 3 * two_b;
    case Family::box_spline:
      return 2 * (a + b + c - std::min({a, b, c})) < two_b;
    case Family::tensor_bspline:
      return twice_linf < two_b;
  }
  return false;
}

double Filter::spectrum(const std::array<double, 3>& w) const {
  switch (family_) {
    case Family::bcc_spline:
      return kCellVolume * std::pow(truncated_octahedron::fourier(w) / kCellVolume, order_ + 1);
    case Family::box_spline: {
      double product = 1.0;
      for (const auto& d : kBoxDirections)
        product *= sinc(0.5 * (d[0] * w[0] + d[1] * w[1] + d[2] * w[2]));
      return kCellVolume * std::pow(product, order_);
    }
    case Family::tensor_bspline:
      return std::pow(sinc(0.5 * w[0]) * sinc(0.5 * w[1]) * sinc(0.5 * w[2]), order_ + 1);
  }
  return 0.0;
}

double Filter::exact_value(const std::array<double, 3>& y) const {
  if (!has_exact_spatial_form())
    throw InvalidArgument("filter " + name() + " has no exact spatial form; tabulate it by FFT");
  switch (family_) {
    case Family::bcc_spline:
      if (order_ == 0) return truncated_octahedron::indicator(y);
      return truncated_octahedron::overlap_volume(y) / kCellVolume;
    case Family::box_spline:
      return std::max(0.0, 1.0 - max_pair_sum(y));
    case Family::tensor_bspline:
      return bspline(order_, y[0]) * bspline(order_, y[1]) * bspline(order_, y[2]);
  }
  return 0.0;
}

std::array<double, 3> Filter::exact_gradient(const std::array<double, 3>& y) const {
  if (!has_exact_spatial_form())
    throw InvalidArgument("filter " + name() + " has no exact derivative; tabulate its derivative by FFT");
  if (piecewise_constant())
    throw InvalidArgument("filter " + name() + " is piecewise constant: its derivative is zero almost everywhere");
  switch (family_) {
    case Family::tensor_bspline: {
      std::array<double, 3> b{}, d{};
      for (int i = 0; i < 3; ++i) {
        b[i] = bspline(order_, y[i]);
        d[i] = bspline_derivative(order_, y[i]);
      }
      return {d[0] * b[1] * b[2], b[0] * d[1] * b[2], b[0] * b[1] * d[2]};
    }
    case Family::box_spline: {
      // φ = 1 − (|y_a| + |y_b|) for the two largest |y|: gradient −sign(y) on those two axes.
      // Where the smallest ties with the middle one, both pairs meet: the mean of the two. On
      // the support's boundary, the mean of the inside gradient and 0.
      const double gauge = max_pair_sum(y);
      if (gauge > 1.0) return {0.0, 0.0, 0.0};
      const double side = gauge == 1.0 ? 0.5 : 1.0;
      std::array<double, 3> a{std::abs(y[0]), std::abs(y[1]), std::abs(y[2])};
      std::array<double, 3> weight{1.0, 1.0, 1.0};
      int smallest = 0;
      for (int i = 1; i < 3; ++i)
        if (a[i] < a[smallest]) smallest = i;
      int tied = -1;
      for (int i = 0; i < 3; ++i)
        if (i != smallest && a[i] == a[smallest]) tied = i;
      weight[smallest] = 0.0;
      if (tied >= 0) weight[smallest] = weight[tied] = 0.5;
      return {-side * weight[0] * sign(y[0]), -side * weight[1] * sign(y[1]), -side * weight[2] * sign(y[2])};
    }
    case Family::bcc_spline: {
      const double step = 1e-5;
      std::array<double, 3> g{};
      for (int i = 0; i < 3; ++i) {
        std::array<double, 3> plus = y, minus = y;
        plus[i] += step;
        minus[i] -= step;
        g[i] = (exact_value(plus) - exact_value(minus)) / (2.0 * step);
      }
      return g;
    }
  }
  return {0.0, 0.0, 0.0};
}

}  // namespace bccspline
