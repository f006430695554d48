#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <string>
#include <vector>

#include "bccspline/filter.hpp"
#include "bccspline/precise.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume.hpp"

namespace bccspline BCCSPLINE_EXPORT {

class Context;

// Discrete prefilters that turn samples f(p) into the coefficients c(p) of a prefiltered
// reconstruction f̃(x) = Σ_p c(p) φ((x − p)/h) (docs/mathematics.md, "Reconstruction").
//   none         c = f: plain reconstruction (the paper's), error O(h²) for every filter
//   interpolate  generalized interpolation: Σ_p c(p) φ(q − p) = f(q) at every lattice point q,
//                solved in the frequency domain on the device
//   quasi        a small FIR filter on the lattice neighbours, chosen so that f̃ reproduces
//                every polynomial of degree below the filter's approximation order
// Both non-trivial prefilters extend the volume by mirroring about its outermost lattice planes
// (see prefilter()), so no periodic wrap-around enters the coefficients, or, asked for by
// Boundary::extrapolate, by polynomial extrapolation of the samples.
enum class Prefilter { none, interpolate, quasi };

// "none", "interp" or "quasi"; throws Error otherwise.
Prefilter parse_prefilter(const std::string& name);
// The inverse of parse_prefilter: "none", "interp", "quasi".
std::string to_string(Prefilter prefilter);

// The approximation order L of a filter: the reconstruction (with the right prefilter)
// reproduces polynomials of degree < L and its error falls as h^L. bcc<n>: n + 1 (χ has order 1,
// each convolution with χ adds one); box-linear 2, box-cubic 4; cc<n>: n + 1.
int approximation_order(const Filter& filter);

// One tap of a discrete filter on the lattice: the offset in units of h (a BCC or CC lattice
// vector) and its weight.
struct LatticeTap {
  std::array<double, 3> offset;
  double weight;
};

// The quasi-interpolation prefilter of a filter: centre tap plus symmetric shells of lattice
// neighbours whose weights make the DTFT Q(ω) of the taps agree with 1/(d·φ̂(ω)) (d the lattice
// density) up to O(|ω|^L), L = approximation_order. Derivation in lib/src/prefilter_taps.cpp.
// Filters of order ≤ 2 get the identity (one tap of weight 1).
std::vector<LatticeTap> quasi_taps(const Filter& filter);

// φ at the lattice points inside the support, as the reconstruction uses it: the table's nodes
// (every lattice point is a node, see TableLayout), or the exact 1/m-weighted indicator for the
// piecewise-constant filters. The interpolation prefilter divides by the DTFT of these.
std::vector<LatticeTap> lattice_samples(const KernelTable& table);

// The DTFT A(ω) = Σ_p φ(p) e^{−iω·p} of lattice samples, in double precision: A is real (φ is
// even) and periodic under the reciprocal lattice. Its smallest and largest values over a grid
// of `steps` points per axis covering a full period (both BCC frequency classes).
struct DtftRange {
  double min = 0.0;
  double max = 0.0;
};
DtftRange lattice_dtft_range(const std::vector<LatticeTap>& samples, Lattice lattice, int steps = 48);

// Interpolation divides by A(ω); a filter is refused where min A ≤ this (A(0) = 1 for every
// filter, being the partition of unity at a lattice point).
constexpr double kMinimumLatticeDtft = 1e-3;

// Extra lattice spacings of data a measurement must sample beyond a filter's support when it
// prefilters, so that the mirror extension's effect on the coefficients stays below single
// precision inside the measured region: 0 for none, 2 for quasi (the FIR reaches one spacing),
// and for interpolation the distance over which the inverse filter's impulse response decays
// below 1e-7 of its peak (measured, see lib/src/prefilter_taps.cpp), plus 2.
int prefilter_margin(const Filter& filter, Prefilter prefilter);

// The coefficient volume c for `samples` (same lattice, dims, spacing and origin, so a
// Reconstructor takes it unchanged), computed on the device. `table` is the table the
// reconstruction will use: interpolation divides by the DTFT of its lattice node values, so
// that the reconstruction actually computed meets f̃(q) = f(q) to rounding.
//
// Boundary: the volume is extended by mirroring about its outermost lattice planes along each
// axis (CC: the planes of samples 0 and X − 1; BCC: the plane of sub-lattice 0's first sample
// and that of sub-lattice 1's last one, X − ½, both reflections of the BCC lattice onto
// itself), which gives a symmetric, continuous extension of period 2X − 2 (CC) or 2X − 1 (BCC).
// The Reconstructor reads coefficients beyond the faces through the same extension
// (docs/mathematics.md, "Beyond the faces"), and the solve is refined against it where clFFT
// cannot transform the mirror period, so interpolation is exact at every sample of the volume,
// faces, edges and corners included.
//
// Throws Error for a filter/volume lattice mismatch, fewer than 2 samples along an axis, or an
// interpolation whose DTFT has a zero (|A| ≤ kMinimumLatticeDtft).
Volume prefilter(Context& context, const Volume& samples, const KernelTable& table, Prefilter prefilter);
// The same for a filter: its table is tabulated (default TableOptions, on-disk cache) when
// interpolation needs the lattice values.
Volume prefilter(Context& context, const Volume& samples, const Filter& filter, Prefilter prefilter);
// What the coefficients see beyond the volume's faces (docs/mathematics.md, "Beyond the faces").
//   mirror       the volume mirrored about its outermost lattice planes, the one rule every
//                reconstruction reads beyond the faces (the default). Interpolation meets every
//                sample, but f̃'s normal derivative is zero on the faces, so for data whose own is
//                not, the error within the filter's reach of a face falls only as h.
//   extrapolate  the samples are first extended beyond every face by polynomial extrapolation of
//                degree L − 1 (L = approximation_order; per sub-lattice, axis by axis, from the
//                L samples nearest the face), then prefiltered, and the coefficients are returned
//                with a band of kernel_reach() spacings around the volume: polynomials of degree
//                below L are reproduced up to the faces, so every prefilter keeps its order there.
//                The coefficient volume is larger than the samples (dims + 2·reach, origin shifted
//                by −reach·h); reconstruct it inside the samples' box. Extrapolation amplifies
//                noise near the faces (the weights of a cubic grow as the cube of the distance).
enum class Boundary { mirror, extrapolate };

// "mirror" or "extrapolate"; throws Error otherwise.
Boundary parse_boundary(const std::string& name);
std::string to_string(Boundary boundary);

// Lattice spacings a kernel reaches beyond a point: ⌈B⌉ for the support's half-width B, the
// band of coefficients kept around the volume by Boundary::extrapolate.
int kernel_reach(const Filter& filter);

// The samples extended by `padding` samples beyond every face by polynomial extrapolation of
// `degree` (per sub-lattice and axis, from the degree + 1 samples nearest the face; an axis of
// n ≤ degree samples extrapolates with degree n − 1), origin shifted by −padding·h. Exact for
// polynomials of total degree ≤ degree. Throws Error for a negative padding or degree.
Volume extrapolate_samples(const Volume& samples, int padding, int degree);

// prefilter() with a boundary rule: Boundary::mirror is prefilter() above; Boundary::extrapolate
// extends the samples by kernel_reach + prefilter_margin spacings before the prefilter (none
// included: the plain reconstruction then reproduces linear functions up to the faces) and
// keeps the band of kernel_reach.
Volume prefilter(Context& context, const Volume& samples, const KernelTable& table, Prefilter prefilter, Boundary boundary);
Volume prefilter(Context& context, const Volume& samples, const Filter& filter, Prefilter prefilter, Boundary boundary);

// Precise mode: coefficients in double. quasi runs on the host; interp solves on the device in
// single precision and refines the solution twice against the double residual Σ_p c(p) φ(q − p)
// − f(q), with φ(p) from the precise kernel (lib/src/prefilter_precise.cpp).
PreciseVolume prefilter(Context& context, const PreciseVolume& samples, const PreciseKernel& kernel, Prefilter prefilter);
PreciseVolume prefilter(Context& context, const PreciseVolume& samples, const PreciseKernel& kernel, Prefilter prefilter,
                        Boundary boundary);

}  // namespace bccspline
