#pragma once
#include <array>
#include <complex>
#include <vector>

#include "bccspline/table.hpp"
#include "bccspline/volume.hpp"

// The plain C++ path: double precision, no OpenCL. The tests check the OpenCL results
// against it; the benchmark uses it as a baseline.
namespace bccspline::reference {

using Vec3 = std::array<double, 3>;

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

// Kernel value as reconstruction uses it: exact indicator for the piecewise-constant
// filters, table lookup for the others, zero outside the support.
double kernel_value(const Table& table, const Vec3& y);

// f̃(x) and its central-difference gradient (offset h/2), as Reconstructor computes them.
double reconstruct(const Table& table, const Volume& volume, const Vec3& x);
Vec3 gradient(const Table& table, const Volume& volume, const Vec3& x);
int neighbour_count(const Table& table, const Volume& volume, const Vec3& x);

}  // namespace bccspline::reference
