#pragma once
#include "bccspline/study/export.hpp"
#include <array>
#include <complex>
#include <vector>

#include "bccspline/derivative_layout.hpp"
#include "bccspline/derivative_table.hpp"
#include "bccspline/neighbours.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume.hpp"

// The plain C++ path: double precision, no OpenCL. The tests check the OpenCL results
// against it; the benchmark uses it as a baseline.
namespace bccspline BCCSPLINE_STUDY_EXPORT {
namespace reference {


// A table in double precision with the same layout as KernelTable.
struct Table {
  Filter filter;
  TableMethod method;
  TableLayout layout;
  std::vector<double> values;
  double lookup(const Vec3& y) const;  // trilinear, zero outside the box
};

// The same tabulation as bccspline::tabulate, on the host: the spectrum in double and an
// inverse FFT of our own (radix 2, so the resolution must be a power of two), or the exact
// spatial form.
Table tabulate(const Filter& filter, const TableOptions& options = {});

// In-place 3D FFT of an n×n×n array (x fastest), n a power of two. sign = +1 computes
// Σ a e^{+2πi k·m/n} (the unscaled inverse), sign = −1 the forward transform.
void fft3d(std::vector<std::complex<double>>& data, int n, int sign);

// True when reconstruction visits the lattice point p for y = (x − p)/h: Filter::in_support,
// or for Neighbours::table the band of the table's trilinear interpolant around it (the test of
// cl/common.clh, here on the node indices in 64-bit integers).
bool visits(const Table& table, const Vec3& y, Neighbours neighbours = Neighbours::table);

// Kernel value as reconstruction uses it: exact indicator for the piecewise-constant
// filters, table lookup for the others, zero where reconstruction visits no point.
double kernel_value(const Table& table, const Vec3& y, Neighbours neighbours = Neighbours::table);

// f̃(x) and its central differences (offset h/2), as Reconstructor computes them.
double reconstruct(const Table& table, const Volume& volume, const Vec3& x, Neighbours neighbours = Neighbours::table);
Vec3 gradient(const Table& table, const Volume& volume, const Vec3& x, Neighbours neighbours = Neighbours::table);
int neighbour_count(const Table& table, const Volume& volume, const Vec3& x, Neighbours neighbours = Neighbours::table);

// A derivative table (bccspline::tabulate_derivative) in double precision, computed on the host:
// the spectrum in double and the radix-2 FFT above (power-of-two resolutions), or the exact derivative.
struct DerivativeTable {
  Filter filter;
  TableMethod method;
  DerivativeLayout layout;
  std::vector<double> values;
  double lookup(const std::array<double, 3>& y) const;  // trilinear, zero outside the box
};

DerivativeTable tabulate_derivative(const Filter& filter, const TableOptions& options = {});

}  // namespace reference
}  // namespace bccspline
