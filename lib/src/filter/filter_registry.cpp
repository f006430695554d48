#include "filter/filter_registry.hpp"

#include "bccspline/error.hpp"
#include "kernel_sources.hpp"
#include "exact/exact_data.hpp"
#include "exact/exact_pointfold_data.hpp"

namespace bccspline::detail {

// The data forms (lib/src/exact/generated/exact_data_<ident>.cpp).
extern const ExactData exact_data_bcc2;
extern const ExactData exact_data_bcc3;
// The point-fold forms as data (lib/src/exact/generated/exact_pointfold_data_<ident>.cpp).
extern const PointfoldData exact_pointfold_data_bcc3;

namespace {

using Family = Filter::Family;

// The reference figures, exact over table: the benchmark's exact-vs-table/<filter>/<pattern>
// rows, ML 64³×2 or 81³, 4 M resident points, in alternating passes, on PoCL's CPU device
// (pthread, 2 cores of an AMD EPYC), 2026-12-25, the run of docs/benchmarks.md, "The exact
// kernel method" (docs/bench-exact.json), after bcc2's work-items came to sort their points by
// case: box-linear, bcc1, box-cubic and bcc2 by their point-fold forms and cc1 … cc3 by their
// separable sums, eight points per work-item (bcc2 128). bcc3 from a later run the same day, by
// its point-fold form as data (256 points per work-item sorted by case; `bccspline-bench --only
// closed-cpp/,exact/bcc3,exact-vs-table/bcc3,exact-pointfold/bcc3`, docs/bench-pointfold-bcc3.json).
// The indicators run the same loop either way (the exact method only skips the table), so 1 by
// construction.
//
// DVR, table over exact: the bench's render-table/ and render-exact/<filter>/dvr rows (the
// brain, 512², the same device, 2026-12-16, docs/benchmarks.md), cc2 from two pairs of 256² CLI
// frames of the same brain; box-cubic from the same rows on 2026-12-25 (`bccspline-bench --only
// render-table/box-cubic/dvr,render-exact/box-cubic/dvr`, 2 cores of an AMD EPYC), after its
// point-fold form; bcc2 from `bccspline calibrate` on the same machine and day (docs/exact.md,
// "Choosing the method on each device"); bcc3 from the same rows on 2026-12-25 after its
// point-fold form as data (`bccspline-bench --only 'render-table/bcc3/dvr$,render-exact/bcc3/dvr$'`).
//
// Isosurfaces, table over exact: the bench's render-table/ and render-exact/<filter>/iso rows (ML,
// 512², docs/bench-render.json, 2026-12-25); bcc3 by its point-fold form as data
// (`bccspline-bench --only 'render-table/bcc3/iso$,render-exact/bcc3/iso$'`,
// docs/bench-pointfold-bcc3.json), below 1 where its values' figures are above: one point at a
// time, each sample reads its case's whole matrix of weights. bcc2 and cc2 have none.
// In a function, so that it exists before any static initialiser elsewhere asks for it.
const std::vector<FilterEntry>& registry() {
  // clang-format off
  static const std::vector<FilterEntry> entries = {
  // name          family                  n  interp spatial exact form            ident         header                          point-fold                                point-fold data             data              exact/table       DVR    iso
    {"bcc0",       Family::bcc_spline,     0, true,  true,  ExactForm::indicator, "",           nullptr,                        nullptr,                                  nullptr,                    nullptr,          {1.0, 1.0},        0,     0},
    {"bcc1",       Family::bcc_spline,     1, true,  true,  ExactForm::header,    "bcc1",       &kernels::exact_bcc1_clh,       &kernels::exact_pointfold_bcc1_clh,       nullptr,                    nullptr,          {7.56, 8.67},      0,     2.07},
    {"bcc2",       Family::bcc_spline,     2, false, false, ExactForm::header,    "bcc2",       &kernels::exact_bcc2_clh,       &kernels::exact_pointfold_bcc2_clh,       nullptr,                    &exact_data_bcc2, {2.36, 2.49},      0.818, 0},
    {"bcc3",       Family::bcc_spline,     3, false, false, ExactForm::data,      "",           nullptr,                        nullptr,                                  &exact_pointfold_data_bcc3, &exact_data_bcc3, {1.07, 1.22},      1.23,  0.791},
    {"bcc4",       Family::bcc_spline,     4, false, false, ExactForm::none,      "",           nullptr,                        nullptr,                                  nullptr,                    nullptr,          {0, 0},            0,     0},
    {"bcc5",       Family::bcc_spline,     5, false, false, ExactForm::none,      "",           nullptr,                        nullptr,                                  nullptr,                    nullptr,          {0, 0},            0,     0},
    {"box-linear", Family::box_spline,     1, true,  true,  ExactForm::header,    "box_linear", &kernels::exact_box_linear_clh, &kernels::exact_pointfold_box_linear_clh, nullptr,                    nullptr,          {8.45, 10.0},      0,     1.99},
    {"box-cubic",  Family::box_spline,     2, false, false, ExactForm::header,    "box_cubic",  &kernels::exact_box_cubic_clh,  &kernels::exact_pointfold_box_cubic_clh,  nullptr,                    nullptr,          {8.66, 10.6},      1.64,  1.65},
    {"cc0",        Family::tensor_bspline, 0, true,  true,  ExactForm::indicator, "cc0",        &kernels::exact_cc_clh,         nullptr,                                  nullptr,                    nullptr,          {1.0, 1.0},        0,     0},
    {"cc1",        Family::tensor_bspline, 1, true,  true,  ExactForm::header,    "cc1",        &kernels::exact_cc_clh,         nullptr,                                  nullptr,                    nullptr,          {7.05, 9.61},      0,     1.93},
    {"cc2",        Family::tensor_bspline, 2, false, true,  ExactForm::header,    "cc2",        &kernels::exact_cc_clh,         nullptr,                                  nullptr,                    nullptr,          {18.1, 22.5},      2.1,   0},
    {"cc3",        Family::tensor_bspline, 3, false, true,  ExactForm::header,    "cc3",        &kernels::exact_cc_clh,         nullptr,                                  nullptr,                    nullptr,          {11.0, 14.9},      2.32,  5.17},
  };
  // clang-format on
  return entries;
}

}  // namespace

const std::vector<FilterEntry>& filter_registry() { return registry(); }

const FilterEntry& registry_entry(const Filter& filter) {
  for (const FilterEntry& e : registry())
    if (e.family == filter.family() && e.order == filter.order()) return e;
  throw Error("filter " + filter.name() + " is missing from the filter registry");
}

const FilterEntry* find_registry_entry(const std::string& name) {
  for (const FilterEntry& e : registry())
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace bccspline::detail
