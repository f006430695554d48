#pragma once
#include "bccspline/export.hpp"
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bccspline/filter.hpp"

// Frequency responses of the reconstruction filters (docs/frequency-response.md): how much each
// one smooths inside the pass band and how much it lets through outside it (postaliasing), as
// two numbers per filter, computed on the host in double precision from Filter::spectrum.
//
//   H(ω) = d·φ̂(ω), d the lattice density (2 for BCC, 1 for CC), so H(0) = 1;
//   V*   the pass band, the Voronoi cell of the dual lattice: for BCC the rhombic dodecahedron
//        {|ω_i| + |ω_j| ≤ 2π}, |V*| = 2(2π)³; for CC the cube [−π, π]³, |V*| = (2π)³;
//   S    = (1/|V*|) ∫_{V*} (1 − H)² dω            (smoothing)
//   P    = (1/|V*|) ∫_{ℝ³∖V*} H² dω = T − E       (postaliasing)
//   E    = (1/|V*|) ∫_{V*} H² dω,   T = (1/|V*|) ∫_{ℝ³} H² dω = d ∫ φ² dx  (Parseval).
namespace bccspline BCCSPLINE_EXPORT {

using Frequency = std::array<double, 3>;

// H(ω) = d·φ̂(ω).
double normalised_response(const Filter& filter, const Frequency& omega);
// |V*|: 2(2π)³ for BCC, (2π)³ for CC.
double passband_volume(Lattice lattice);
// ω ∈ V* (closed).
bool in_passband(Lattice lattice, const Frequency& omega);
// The distance from the origin to the pass band's boundary along `direction` (any non-zero
// vector, normalised here): BCC 2π / max_{i<j}(|u_i| + |u_j|), CC π / max_i |u_i| for the unit u.
// [100]: 2π and π; [110]: √2·π for both; [111]: √3·π for both.
double passband_edge(Lattice lattice, const Frequency& direction);

// The Gauss–Legendre rule on the pass band: one octant of V* is the cube [0, π]³ (all of it for
// CC) and, for BCC, three pyramids {ω_a ∈ [π, 2π], the other two in [0, 2π − ω_a]}, each mapped
// from the unit cube (the pyramids collapsed onto their apex, Jacobian π³(1 − t)²). Every
// piece is cut into pieces³ boxes with order³ points each.
struct PassbandRule {
  int pieces = 2;
  int order = 16;
};

// S and E estimated from one octant {sign_i·ω_i ≥ 0} of V* (its integrals divided by |V*|/8);
// signs are ±1. Every filter is invariant under the signed permutations of the axes, so every
// octant gives the same values (a test).
struct PassbandIntegrals {
  double smoothing = 0.0;  // S
  double energy = 0.0;     // E
};
PassbandIntegrals integrate_passband(const Filter& filter, const std::array<int, 3>& signs,
                                     const PassbandRule& rule = {});

// g(0) for a compactly supported g from its spectrum ĝ by the Poisson summation formula:
// Σ_{x ∈ PZ³} g(x) = P⁻³ Σ_{ξ ∈ (2π/P)Z³} ĝ(ξ), and the left side is g(0) when g vanishes on
// PZ³ ∖ {0}. ĝ must be invariant under the signed permutations of the axes (the sum runs over
// the wedge 0 ≤ ξ_1 ≤ ξ_2 ≤ ξ_3 with multiplicities). The shells max_i |ξ_i| = kδ are summed
// for k up to max_shells (at least 64), in dyadic blocks (k in (K/2, K]), and stop, from 64
// shells on, once the tail extrapolated from the last two blocks as a geometric series of
// blocks (the ratio settled to 10 %) is below tolerance · |sum|.
struct PoissonSum {
  double value = 0.0;  // P⁻³ × (the partial sum + the extrapolated tail)
  double tail = 0.0;   // the extrapolated tail (also P⁻³-scaled): a bound on the error
  int shells = 0;      // the largest k summed
};
PoissonSum poisson_sum(const std::function<double(const Frequency&)>& spectrum, double period,
                       int max_shells = 512, double tolerance = 1e-13);

// T = (1/|V*|) ∫_{ℝ³} H² = d·∫φ² = d·(φ*φ)(0). Closed forms where there are any:
//   cc<n>       β_{2n+1}(0)³ (1D B-splines; the 1D factor ∫β_n² = β_{2n+1}(0));
//   box-linear, box-cubic (k = 1, 2): ∫ β_{2k−1}(t)⁴ dt (substituting u_j = ω·d_j/2 for three
//               of the four directions, whose sum is 0, turns the integral into a 1D
//               convolution), 2/5 for box-linear;
//   bcc0        1 (Σ_{ξ∈L*} χ̂(ω + ξ)² = Ω² for the indicator of a Voronoi cell).
// bcc1 … bcc5: poisson_sum of φ̂² with period n + 1 (φ*φ = Ω·bcc_{2n+1}, supported in
// [−(n+1), n+1]³ and zero on its boundary); how many shells each needs, and how long:
// docs/frequency-response.md, "How they are computed".
struct TotalEnergy {
  double value = 0.0;
  double error = 0.0;  // 0 for the closed forms, else the Poisson sum's tail
  bool closed_form = false;
};
TotalEnergy total_energy(const Filter& filter);

struct FrequencyResponse {
  std::string filter;
  Lattice lattice = Lattice::bcc;
  double smoothing = 0.0;     // S
  double postaliasing = 0.0;  // P = T − E
  double energy = 0.0;        // E, the pass band's share of T
  double total = 0.0;         // T
  // An estimate of the absolute error of S and P: the difference between the rule and one of
  // order − 4, plus the total's error.
  double error = 0.0;
};

// S and P from the positive octant with `rule`; the estimate compares it with order − 4.
FrequencyResponse frequency_response(const Filter& filter, const PassbandRule& rule = {});

// JSON: {"filter", "lattice", "smoothing", "postaliasing", "energy", "total", "error"}.
std::string to_json(const FrequencyResponse& response);

}  // namespace bccspline
