#pragma once
#include <vector>

#include "bccspline/reconstruct.hpp"
#include "bccspline/study/reference.hpp"
#include "bccspline/table.hpp"
#include "bccspline/volume.hpp"

namespace bccspline::bench {

// The hand-tuned C++ baseline of reconstruction: f̃(x) = Σ_p f(p) φ((x − p)/h) with the same
// float table and the same candidates as the device (ranked by distance per axis, the rank
// triples of ranked_candidates in lib/src/filter_program.hpp, the band test on table cells),
// taken one at a time with a branch each and the table read for those that pass, in single
// precision, on all cores with OpenMP, compiled -O3 -march=native. The filter is a template
// parameter, so the compiler sees the candidate loops and the tests as constants. (A version
// laid out for `omp simd` over the candidates, like the device's lanes, ran slower here.)
// Only the filters with a table lookup (not bcc0, cc0); throws Error otherwise.
void cpu_reconstruct(const KernelTable& table, const Volume& volume, const std::vector<Point>& points,
                     std::vector<float>& values);

// The device's float table in double, for the reference path.
reference::Table to_reference_table(const KernelTable& table);

// The library's own plain C++ reference path (reference::reconstruct: double precision, the
// generic loop the tests check the device against) over the points, on all cores with OpenMP.
// Much slower than cpu_reconstruct.
void reference_reconstruct(const reference::Table& table, const Volume& volume, const std::vector<Point>& points,
                           std::vector<double>& values);

// Threads the OpenMP baselines use.
int cpu_threads();

}  // namespace bccspline::bench
