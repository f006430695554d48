#include "suites.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "bccspline/table.hpp"
#include "closed_form.hpp"
#include "cpu_reconstruct.hpp"
#include "device_runs.hpp"
#include "fftw_baseline.hpp"
#include "filter/filter_registry.hpp"
#include "timing.hpp"
#include "workloads.hpp"

namespace bccspline::bench {
namespace {

void progress(const std::string& what) { std::fprintf(stderr, "bccspline-bench: %s\n", what.c_str()); }

std::string cpu_baseline_name() {
  return "tuned C++ float loop, same candidates one at a time (OpenMP, " + std::to_string(cpu_threads()) +
         " threads, -O3 -march=native)";
}

// The reconstruction access patterns and the raw-lookup pattern each is held against.
const char* ceiling_pattern(const std::string& pattern) { return pattern == "ray" ? "coherent" : "random"; }

// Published throughputs of sisl (per core), the figures the box splines are held against.
struct PublishedFigure {
  const char* filter;
  const char* what;
  double per_core;  // samples/s
};
// The upper end of each published range, so that the ratios are lower bounds.
const PublishedFigure sisl_figures[] = {
    {"box-linear", "sisl linear box spline, 10 M samples/s per core (published)", 10e6},
    {"box-cubic", "sisl quintic box spline, 8-11 k samples/s per core (published, upper end)", 11e3},
    {"cc1", "sisl CC trilinear 81^3, 110 M samples/s per core (published)", 110e6},
};

// From the filter registry: every continuous filter with an exact form (the figures
// KernelMethod::automatic starts from are measured for each), and those with a data form
// besides their generated header.
std::vector<const char*> exact_form_filters() {
  std::vector<const char*> names;
  for (const detail::FilterEntry& e : detail::filter_registry())
    if (e.exact == detail::ExactForm::header || e.exact == detail::ExactForm::data) names.push_back(e.name);
  return names;
}

std::vector<const char*> pointfold_data_filters() {
  std::vector<const char*> names;
  for (const detail::FilterEntry& e : detail::filter_registry())
    if (e.pointfold_data) names.push_back(e.name);
  return names;
}

std::vector<const char*> two_form_filters() {
  std::vector<const char*> names;
  for (const detail::FilterEntry& e : detail::filter_registry())
    if (e.exact == detail::ExactForm::header && e.data) names.push_back(e.name);
  return names;
}

}  // namespace

bool Run::wants(const std::string& prefix) const {
  if (options.only.empty()) return true;
  // A comma-separated list of prefixes: a row is wanted when any of them is a prefix of it, or
  // (for the families that produce it) it is a prefix of one of them. A prefix ending in '$' is
  // one row's whole name (render-brain/cc1/dvr$, without …/dvr-central).
  std::size_t start = 0;
  while (start <= options.only.size()) {
    std::size_t comma = options.only.find(',', start);
    std::string only = options.only.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const bool whole = !only.empty() && only.back() == '$';
    if (whole) only.pop_back();
    if (!only.empty() && ((whole ? prefix == only : prefix.rfind(only, 0) == 0) || only.rfind(prefix, 0) == 0))
      return true;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return false;
}

void tabulate_rows(Run& run) {
  const Options& o = run.options;
  for (int n : o.tabulate_sizes) {
    if (!run.wants("tabulate/") && !run.wants("fft/")) continue;
    const int fftw_threads = 2;
    progress("FFTW and clFFT " + std::to_string(n) + "³");
    double fftw = fftw_backward_seconds(n, fftw_threads, o.repeats);
    std::string fftw_name = "FFTW " + std::to_string(fftw_threads) + " threads, float, backward c2c " +
                            std::to_string(n) + "^3 (host)";
    run.report.add({"fft/fftw/" + std::to_string(n), run.device, fftw, "s", std::nullopt, std::nullopt, {}, fftw_name});
    double fftw_even = fftw_even_backward_seconds(n, fftw_threads, o.repeats);
    const std::string octant = std::to_string(n / 2 + 1) + "^3";
    run.report.add({"fft/fftw-even/" + std::to_string(n), run.device, fftw_even, "s", std::nullopt, std::nullopt, {},
                    "FFTW " + std::to_string(fftw_threads) + " threads, float, DCT-I (REDFT00) of the " + octant +
                        " octant: what the octant transform computes"});
    double before = run.context.build_seconds();
    double clfft = clfft_backward_seconds(run.context, n, o.repeats);
    run.report.add({"fft/clfft/" + std::to_string(n), run.device, clfft, "s", fftw_name, fftw / clfft,
                    {{"plan_seconds", run.context.build_seconds() - before}},
                    "the transform alone, plan baked before"});

    for (const char* name : run.filters({"bcc1", "bcc3", "box-linear", "box-cubic"}, {"bcc3", "box-linear"})) {
      std::string row = std::string("tabulate/") + name + "/" + std::to_string(n);
      if (!run.wants(row)) continue;
      progress(row);
      Filter f = Filter::parse(name);
      TableOptions options{n, TableMethod::fft, false};
      // The first call builds the programs and bakes the plan: reported apart.
      double build_before = run.context.build_seconds();
      tabulate(run.context, f, options);
      double compile = run.context.build_seconds() - build_before;
      double s = median_seconds(o.repeats, [&] { tabulate(run.context, f, options); }, false);
      run.report.add({row, run.device, s, "s", fftw_name, fftw / s,
                      {{"compile_seconds", compile}, {"fftw_even_ratio", fftw_even / s}},
                      "spectrum + octant clFFT + table, kernel compile apart"});
      run.report.add({row + "/compile", run.device, compile, "s", std::nullopt, std::nullopt, {},
                      "program builds and plan baking of the first call (0: built already)"});
    }
  }
}

void lookup_rows(Run& run) {
  const Options& o = run.options;
  // All wedge tables of one resolution have the same size; bcc3's box is [−2, 2]³.
  KernelTable table = tabulate(run.context, Filter::parse("bcc3"), {o.table_size, TableMethod::fft});
  for (bool lanes : {true, false})
    for (const char* pattern : {"coherent", "random"}) {
      std::string row = std::string(lanes ? "lookup/raw/" : "lookup/raw-scalar/") + std::to_string(o.table_size) +
                        "/" + pattern;
      if (!run.wants(row)) continue;
      progress(row);
      double rate = RawLookups(run.context, table, pattern, lanes, o.raw_lookups).rate(o.repeats);
      run.report.add({row, run.device, rate, "lookups/s", std::nullopt, std::nullopt,
                      {{"table_bytes", static_cast<double>(table.bytes())}},
                      lanes ? "trilinear, wedge table, eight lookups in vector lanes (as reconstruction)"
                            : "trilinear, wedge table, one lookup at a time"});
    }
}

namespace {

// The closed-form CC loop of the same order as `filter`: trilinear for the order-1 filters
// (cc1, bcc1, box-linear), tricubic for the others.
const char* closed_form_order(const std::string& filter) {
  return filter == "cc1" || filter == "bcc1" || filter == "box-linear" ? "trilinear" : "tricubic";
}

}  // namespace

std::map<std::string, double> closed_form_rows(Run& run) {
  const Options& o = run.options;
  std::map<std::string, double> rate;  // "<trilinear|tricubic>/<pattern>" → samples/s
  if (!run.wants("closed-cpp/") && !run.wants("vs-closed-cpp/") && !run.wants("exact/")) return rate;
  const Volume volume = marschner_lobb_volume(Lattice::cc, o.volume_size);
  const std::string lattice_text = std::to_string(volume.dims[0]) + "^3";
  for (const char* pattern : {"random", "ray"}) {
    const std::vector<Point> points = reconstruction_points(pattern, o.points, o.volume_size);
    for (const char* order : {"trilinear", "tricubic"}) {
      const std::string row = std::string("closed-cpp/") + order + "/" + pattern;
      progress(row);
      // The same f̃ as the library's cc1 / cc3: the largest difference says the loop is right.
      const Filter filter = Filter::parse(std::string(order) == "trilinear" ? "cc1" : "cc3");
      KernelTable table = tabulate(run.context, filter, {o.table_size, TableMethod::automatic});
      const std::vector<float> library = Reconstructor(run.context, table, volume).values(points);
      std::vector<float> values;
      auto loop = [&] {
        if (std::string(order) == "trilinear") closed_trilinear(volume, points, values);
        else closed_tricubic(volume, points, values);
      };
      loop();
      const double s = median_seconds(o.repeats, loop);
      double worst = 0.0;
      for (std::size_t i = 0; i < values.size(); ++i)
        worst = std::max(worst, static_cast<double>(std::abs(values[i] - library[i])));
      const double r = static_cast<double>(points.size()) / s;
      rate[std::string(order) + "/" + pattern] = r;
      char note[200];
      std::snprintf(note, sizeof note,
                    "plain C++ closed-form %s B-spline over CC ML %s, OpenMP %d threads, -O3 -march=native, %s; "
                    "|loop - library %s| <= %.1e",
                    order, lattice_text.c_str(), cpu_threads(), pattern, filter.name().c_str(), worst);
      run.report.add({row, run.device, r, "samples/s", std::nullopt, std::nullopt,
                      {{"max_abs_difference", worst}, {"points", static_cast<double>(points.size())}}, note});
    }
  }
  return rate;
}

void reconstruct_rows(Run& run, const std::map<std::string, double>& closed) {
  const Options& o = run.options;
  // cc1 for vs-cc1, a box spline and cc1 for sisl, bcc3 and box-cubic for cost-ratio.
  const std::vector<const char*> filters =
      run.filters({"bcc1", "bcc3", "box-linear", "box-cubic", "cc1", "cc3"}, {"bcc3", "box-cubic", "cc1"});
  const char* patterns[] = {"random", "ray"};
  std::map<std::string, double> rate;  // "<filter>/<pattern>" → samples/s
  const std::string cpu_name = cpu_baseline_name();
  const std::string reference_name = "C++ reference path reference::reconstruct (double, OpenMP, " +
                                     std::to_string(cpu_threads()) + " threads, library -O3)";

  for (const char* name : filters) {
    std::string stem = std::string("reconstruct/") + name;
    if (!run.wants(stem) && !run.wants("memory/") && !run.wants("cost-ratio/") && !run.wants("sisl/") &&
        !run.wants("vs-cc1/") && !run.wants("ceiling/") && !run.wants("vs-closed-cpp/"))
      continue;
    Filter f = Filter::parse(name);
    KernelTable table = tabulate(run.context, f, {o.table_size, TableMethod::automatic});
    Volume volume = marschner_lobb_volume(f.lattice(), o.volume_size);
    const std::string lattice_text = f.lattice() == Lattice::bcc
                                         ? std::to_string(o.volume_size) + "^3x2"
                                         : std::to_string(volume.dims[0]) + "^3";
    run.report.add({std::string("memory/") + name + "/table", run.device, static_cast<double>(table.bytes()),
                    "bytes", std::nullopt, std::nullopt, {}, "R = " + std::to_string(o.table_size) + " wedge"});
    run.report.add({std::string("memory/") + name + "/volume", run.device,
                    static_cast<double>(volume.samples.size() * sizeof(float)), "bytes", std::nullopt, std::nullopt,
                    {}, "ML " + lattice_text});
    const reference::Table reference_table = to_reference_table(table);

    for (const char* pattern : patterns) {
      std::string row = stem + "/" + pattern;
      progress(row);
      std::vector<Point> points = reconstruction_points(pattern, o.points, o.volume_size);
      DeviceReconstruction device(run.context, table, volume, points);
      // The ceiling side by side with the row: raw lookups in this filter's table, in passes
      // alternating with the reconstruction's, so that the load of the machine (which drifts
      // by 10-30 % over minutes) moves both alike and the fraction stays put.
      RawLookups ceiling(run.context, table, ceiling_pattern(pattern), true, o.raw_lookups);
      device.seconds_once();
      ceiling.seconds_once();
      std::vector<double> device_t, ceiling_t;
      for (int i = 0; i < o.repeats; ++i) {
        device_t.push_back(device.seconds_once());
        ceiling_t.push_back(ceiling.seconds_once());
      }
      const double s = median(device_t), ceiling_rate = ceiling.lookups_per_pass() / median(ceiling_t);
      std::vector<float> values = device.values();
      // bench/box_loop.cl: the whole candidate box, a branch and a scalar lookup per candidate.
      double box_s = DeviceReconstruction(run.context, table, volume, points, true).seconds(o.repeats);
      std::vector<float> cpu_values;
      double cpu_s = median_seconds(o.repeats, [&] { cpu_reconstruct(table, volume, points, cpu_values); });
      double worst = 0.0;
      for (std::size_t i = 0; i < values.size(); ++i)
        worst = std::max(worst, static_cast<double>(std::abs(values[i] - cpu_values[i])));

      // The library's double-precision reference path, on the first 1/16 of the points (it is slow).
      std::vector<Point> reference_points(points.begin(), points.begin() + points.size() / 16);
      std::vector<double> reference_values;
      double ref_s = median_seconds(1, [&] { reference_reconstruct(reference_table, volume, reference_points, reference_values); });
      const double ref_r = static_cast<double>(reference_points.size()) / ref_s;
      double reference_worst = 0.0;
      for (std::size_t i = 0; i < reference_values.size(); ++i)
        reference_worst = std::max(reference_worst, std::abs(values[i] - reference_values[i]));

      const double n = static_cast<double>(points.size());
      const double r = n / s, cpu_r = n / cpu_s;
      // The support's points plus the table's band (neighbours.hpp), counted on these points.
      double lookups = 0.0;
      for (int c : Reconstructor(run.context, table, volume).neighbour_counts(points)) lookups += c;
      lookups /= n;
      rate[std::string(name) + "/" + pattern] = r;
      std::map<std::string, double> extra{{"baseline_value", ref_r},
                                          {"tuned_cpp_value", cpu_r},
                                          {"tuned_cpp_ratio", r / cpu_r},
                                          {"reference_max_abs_difference", reference_worst},
                                          {"lookups_per_sample", lookups},
                                          {"max_abs_difference", worst},
                                          {"points", n}};
      extra["boxloop_value"] = n / box_s;
      extra["ceiling_lookups_per_second"] = ceiling_rate;
      extra["ceiling_fraction"] = r * lookups / ceiling_rate;
      char note[160];
      std::snprintf(note, sizeof note, "ML %s, %s, %.2f lookups/sample, |device - C++| <= %.1e", lattice_text.c_str(),
                    pattern, lookups, worst);
      run.report.add({row, run.device, r, "samples/s", reference_name, r / ref_r, extra, note});
      run.report.add({"reconstruct-ref/" + std::string(name) + "/" + pattern, run.device, ref_r, "samples/s",
                      std::nullopt, std::nullopt, {}, reference_name});
      run.report.add({"reconstruct-cpp/" + std::string(name) + "/" + pattern, run.device, cpu_r, "samples/s",
                      std::nullopt, std::nullopt, {}, cpu_name});
      run.report.add({"vs-tuned-cpp/" + std::string(name) + "/" + pattern, run.device, r, "samples/s", cpu_name,
                      r / cpu_r, {}, "the device against the same candidates hand-tuned in C++"});
      run.report.add({"reconstruct-boxloop/" + std::string(name) + "/" + pattern, run.device, n / box_s,
                      "samples/s", std::nullopt, std::nullopt, {},
                      "device, whole candidate box, a branch and a scalar lookup per candidate"});
      run.report.add({"vs-boxloop/" + std::string(name) + "/" + pattern, run.device, r, "samples/s",
                      "reconstruct-boxloop/" + std::string(name) + "/" + pattern, box_s / s, {},
                      "the library's lane loop against the candidate-box loop"});
      run.report.add({std::string("ceiling/") + name + "/" + pattern, run.device, extra["ceiling_fraction"],
                      "fraction", std::nullopt, std::nullopt,
                      {{"lookups_per_second", r * lookups}, {"ceiling_lookups_per_second", ceiling_rate}},
                      std::string("samples/s x lookups/sample over raw ") + ceiling_pattern(pattern) +
                          " lookups in this table, measured in alternating passes"});
    }
  }

  // Derived rows: the comparisons between filters and with the published sisl figures.
  const double cores = std::max(1u, run.context.device().compute_units);
  for (const char* pattern : patterns) {
    auto has = [&](const std::string& k) { return rate.count(k + "/" + pattern) > 0; };
    // Every filter's table path against the closed-form CC loop of its order, what a CC user pays.
    for (const char* name : filters) {
      const std::string order = closed_form_order(name);
      if (has(name) && closed.count(order + "/" + pattern))
        run.report.add({std::string("vs-closed-cpp/") + name + "/" + pattern, run.device, rate.at(std::string(name) + "/" + pattern),
                        "samples/s", "closed-cpp/" + order + "/" + pattern,
                        rate.at(std::string(name) + "/" + pattern) / closed.at(order + "/" + pattern), {},
                        "the table path against the closed-form CC loop of the same order"});
    }
    auto get = [&](const std::string& k) { return rate.at(k + "/" + pattern); };
    if (has("cc1"))
      for (const char* name : filters)
        if (std::string(name) != "cc1" && has(name))
          run.report.add({std::string("vs-cc1/") + name + "/" + pattern, run.device, get(name), "samples/s",
                          std::string("reconstruct/cc1/") + pattern, get(name) / get("cc1"), {},
                          "CC trilinear (81^3) is what a user would pick instead"});
    for (const PublishedFigure& p : sisl_figures)
      if (has(p.filter))
        run.report.add({std::string("sisl/") + p.filter + "/" + pattern, run.device, get(p.filter) / cores,
                        "samples/s", std::string(p.what), get(p.filter) / cores / p.per_core,
                        {{"baseline_value", p.per_core}, {"cores", cores}}, "per core of this device"});
    for (auto [bcc, box] : {std::pair{"bcc1", "box-linear"}, std::pair{"bcc3", "box-cubic"}})
      if (has(bcc) && has(box))
        run.report.add({std::string("cost-ratio/") + bcc + "-" + box + "/" + pattern, run.device, get(box) / get(bcc),
                        "x", std::nullopt, std::nullopt, {},
                        std::string("time per sample of ") + bcc + " over " + box + " (paper: about 2)"});
  }
}

void exact_rows(Run& run, const std::map<std::string, double>& closed) {
  const Options& o = run.options;
  for (const char* name : run.filters(exact_form_filters(), {"cc3", "box-cubic", "bcc2"})) {
    const std::string stem = std::string("exact/") + name, versus = std::string("exact-vs-table/") + name;
    if (!run.wants(stem) && !run.wants(versus)) continue;
    const Filter f = Filter::parse(name);
    const KernelTable table = tabulate(run.context, f, {o.table_size, TableMethod::automatic});
    const Volume volume = marschner_lobb_volume(f.lattice(), o.volume_size);
    const std::string lattice_text = f.lattice() == Lattice::bcc ? std::to_string(o.volume_size) + "^3x2"
                                                                 : std::to_string(volume.dims[0]) + "^3";
    for (const char* pattern : {"random", "ray"}) {
      const std::string row = stem + "/" + pattern;
      progress(row);
      const std::vector<Point> points = reconstruction_points(pattern, o.points, o.volume_size);
      // Both methods over the same resident points, in alternating passes, so that the load of
      // the machine moves both alike (as the ceiling rows do).
      DeviceReconstruction exact(run.context, f, volume, points);
      DeviceReconstruction by_table(run.context, table, volume, points);
      exact.seconds_once();
      by_table.seconds_once();
      std::vector<double> exact_t, table_t;
      for (int i = 0; i < o.repeats; ++i) {
        exact_t.push_back(exact.seconds_once());
        table_t.push_back(by_table.seconds_once());
      }
      const double n = static_cast<double>(points.size());
      const double r = n / median(exact_t), table_r = n / median(table_t);
      const std::vector<float> a = exact.values(), b = by_table.values();
      double worst = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
      const std::string order = closed_form_order(name);
      const std::string baseline = "closed-cpp/" + order + "/" + pattern;
      std::map<std::string, double> extra{{"table_value", table_r},
                                          {"exact_over_table", r / table_r},
                                          {"points_per_sample", static_cast<double>(f.neighbours())},
                                          {"max_abs_difference_vs_table", worst},
                                          {"points", n}};
      char note[200];
      std::snprintf(note, sizeof note,
                    "exact method, ML %s, %s, %d lattice points/sample, no table; |exact - table| <= %.1e",
                    lattice_text.c_str(), pattern, f.neighbours(), worst);
      if (closed.count(order + "/" + pattern)) {
        const double c = closed.at(order + "/" + pattern);
        extra["baseline_value"] = c;
        run.report.add({row, run.device, r, "samples/s", baseline, r / c, extra, note});
      } else {
        run.report.add({row, run.device, r, "samples/s", std::nullopt, std::nullopt, extra, note});
      }
      run.report.add({versus + "/" + pattern, run.device, r, "samples/s",
                      std::string("the table path (reconstruct_values, R = ") + std::to_string(o.table_size) +
                          ", same points, alternating passes)",
                      r / table_r, {{"baseline_value", table_r}},
                      "the exact method against the table path: ratio exact / table"});
    }
  }
  exact_data_rows(run);
  exact_pointfold_rows(run);
}

void exact_data_rows(Run& run) {
  // A filter with both exact forms (bcc2): its generated header (the default) and its data form
  // (cl/exact/exact_data.clh over the pieces as data). The program's
  // build (the first program of each form in this process, and its first pass, in which PoCL
  // compiles the work-group function; less a pass's time) and the rates in alternating passes.
  // The PoCL kernel cache shortens a build it has seen: POCL_KERNEL_CACHE=0 for cold builds.
  const Options& o = run.options;
  for (const char* name : two_form_filters()) {
    const std::string stem = std::string("exact-data/") + name;
    if (!run.wants(stem)) continue;
    const Filter f = Filter::parse(name);
    const Volume volume = marschner_lobb_volume(f.lattice(), o.volume_size);
    double build_generated = -1.0, build_data = -1.0;
    for (const char* pattern : {"random", "ray"}) {
      const std::string row = stem + "/" + pattern;
      progress(row);
      const std::vector<Point> points = reconstruction_points(pattern, o.points, o.volume_size);
      auto start = std::chrono::steady_clock::now();
      DeviceReconstruction generated(run.context, f, volume, points);
      generated.seconds_once();
      const double first_generated = seconds_since(start);
      start = std::chrono::steady_clock::now();
      DeviceReconstruction from_data(run.context, f, volume, points, true);
      from_data.seconds_once();
      const double first_data = seconds_since(start);
      std::vector<double> gen_t, data_t;
      for (int i = 0; i < o.repeats; ++i) {
        data_t.push_back(from_data.seconds_once());
        gen_t.push_back(generated.seconds_once());
      }
      if (build_generated < 0) build_generated = std::max(0.0, first_generated - median(gen_t));
      if (build_data < 0) build_data = std::max(0.0, first_data - median(data_t));
      const double n = static_cast<double>(points.size());
      const double r = n / median(data_t), gen_r = n / median(gen_t);
      const std::vector<float> a = from_data.values(), b = generated.values();
      double worst = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
      char note[220];
      std::snprintf(note, sizeof note,
                    "%s from its data form against its generated header, %s; program builds %.2f s (data) and "
                    "%.2f s (generated); |data - generated| <= %.1e",
                    name, pattern, build_data, build_generated, worst);
      run.report.add({row, run.device, r, "samples/s", std::string("exact/") + name + "/" + pattern + " (generated)",
                      r / gen_r,
                      {{"baseline_value", gen_r},
                       {"build_seconds_data", build_data},
                       {"build_seconds_generated", build_generated},
                       {"max_abs_difference", worst}},
                      note});
    }
  }
}

void exact_pointfold_rows(Run& run) {
  // A filter whose point-fold form is data (bcc3): its exact method (the point-fold form) against
  // the per-neighbour sum over its pieces' data form (what the exact method ran before, and the
  // tests' oracle), over the same resident points in alternating passes.
  // Not in a smoke run: bcc3's two programs are the largest exact builds.
  const Options& o = run.options;
  for (const char* name : run.filters(pointfold_data_filters(), {})) {
    const std::string stem = std::string("exact-pointfold/") + name;
    if (!run.wants(stem)) continue;
    const Filter f = Filter::parse(name);
    const Volume volume = marschner_lobb_volume(f.lattice(), o.volume_size);
    for (const char* pattern : {"random", "ray"}) {
      const std::string row = stem + "/" + pattern;
      progress(row);
      const std::vector<Point> points = reconstruction_points(pattern, o.points, o.volume_size);
      DeviceReconstruction fold(run.context, f, volume, points);
      DeviceReconstruction by_neighbour(run.context, f, volume, points, false, true);
      fold.seconds_once();
      by_neighbour.seconds_once();
      std::vector<double> fold_t, neighbour_t;
      for (int i = 0; i < o.repeats; ++i) {
        fold_t.push_back(fold.seconds_once());
        neighbour_t.push_back(by_neighbour.seconds_once());
      }
      const double n = static_cast<double>(points.size());
      const double r = n / median(fold_t), neighbour_r = n / median(neighbour_t);
      const std::vector<float> a = fold.values(), b = by_neighbour.values();
      double worst = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
      char note[200];
      std::snprintf(note, sizeof note,
                    "%s by its point-fold form as data against the per-neighbour sum over its data form, %s; "
                    "|point-fold - per-neighbour| <= %.1e",
                    name, pattern, worst);
      run.report.add({row, run.device, r, "samples/s", std::string("exact/") + name + "/" + pattern + " (per neighbour)",
                      r / neighbour_r, {{"baseline_value", neighbour_r}, {"max_abs_difference", worst}, {"points", n}},
                      note});
    }
  }
}

}  // namespace bccspline::bench
