#pragma once
#include <map>
#include <string>
#include <vector>

#include "bccspline/context.hpp"
#include "options.hpp"
#include "report.hpp"

// The row families of bench/README.md, each measured on one device and added to the report.
namespace bccspline::bench {

struct Run {
  Context& context;
  const Options& options;
  Report& report;
  std::string device;    // the name the rows carry
  std::string selector;  // what selects this device (--device), for child processes

  // Whether rows named `prefix…` are asked for (--only).
  bool wants(const std::string& prefix) const;
  // The filters a row family measures: `all`, or in a smoke run `smoke`, a few that still give
  // every family and the rows check_smoke.cmake names. Each filter is programs to build (per
  // filter, method and kind of row), which is most of a smoke run's time on a cold kernel cache
  // or a busy machine.
  std::vector<const char*> filters(std::vector<const char*> all, std::vector<const char*> smoke) const {
    return options.smoke ? smoke : all;
  }
};

// tabulate/<filter>/<N> (+ /compile), fft/clfft/<N>, fft/fftw/<N>, fft/fftw-even/<N>
void tabulate_rows(Run& run);
// lookup/raw/<N>/<coherent|random>, lookup/raw-scalar/<N>/<coherent|random>
void lookup_rows(Run& run);
// closed-cpp/<trilinear|tricubic>/<random|ray>: the closed-form CC loops a cubic-grid user runs
// (bench/closed_form.hpp); returns their rates ("<order>/<pattern>"), the baselines of
// reconstruct_rows and exact_rows.
std::map<std::string, double> closed_form_rows(Run& run);
// reconstruct/…, reconstruct-ref/…, reconstruct-cpp/…, vs-tuned-cpp/…, reconstruct-boxloop/…,
// vs-boxloop/…, ceiling/…, vs-cc1/…, vs-closed-cpp/…, sisl/…, cost-ratio/…, memory/…
void reconstruct_rows(Run& run, const std::map<std::string, double>& closed);
// exact/<filter>/<random|ray> (the exact method against the closed-form CC loop of its order)
// and exact-vs-table/<filter>/<random|ray> (against the table path, in alternating passes), for
// cc1, cc3, box-linear, bcc1, box-cubic and bcc2 (and cc2, for KernelMethod::automatic's table)
// (exact_data_rows and exact_pointfold_rows last)
void exact_rows(Run& run, const std::map<std::string, double>& closed);
// exact-data/bcc2/<random|ray>: bcc2 from its data form against its generated header (build
// seconds and rates, alternating passes)
void exact_data_rows(Run& run);
// exact-pointfold/bcc3/<random|ray>: bcc3 by its point-fold form as data (its exact method)
// against the per-neighbour sum over its data form (alternating passes); none in a smoke run
void exact_pointfold_rows(Run& run);
// render/<filter>/iso (ML 64³×2) and render/<filter>/dvr (the brain): seconds per frame
void render_rows(Run& run);
// startup/cold, startup/warm, startup/first: fresh processes getting their tables
void startup_rows(Run& run);

// The child process of startup_rows: `bccspline-bench --startup-probe SELECTOR RESOLUTION`
// creates a context and gets the tables of bcc1, bcc3, box-linear and box-cubic.
int startup_probe(const std::string& selector, int resolution);

}  // namespace bccspline::bench
