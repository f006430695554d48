#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "arguments.hpp"
#include "bccspline/advanced/output_files.hpp"
#include "bccspline/study.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "shared_options.hpp"

namespace bccspline::cli {
namespace {

constexpr const char* kBrain = kColin27Path;

std::string format(const char* spec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

// The RGB view of a rendered colour image (misses are already the background).
Image rgb_of(const Image& rgba) {
  Image rgb(rgba.width, rgba.height, 3);
  for (std::size_t i = 0, n = static_cast<std::size_t>(rgba.width) * rgba.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb.pixels[3 * i + c] = rgba.pixels[4 * i + c];
  return rgb;
}

class Figures {
 public:
  // Every file and folder goes into `out`, under a temporary name until the caller commits it.
  Figures(Context& context, const std::filesystem::path& dir, int size, const TableOptions& table,
          const ErrorOptions& error, KernelMethod method, Progress& progress, OutputFiles& out)
      : context_(context), dir_(dir), size_(size), table_options_(table), error_options_(error), method_(method),
        progress_(progress), out_(out) {}

  // A comparison sheet of Marschner–Lobb: one row of shaded isosurfaces per filter, then one
  // row of angular-error images per filter, one column per resolution (the paper's layout).
  void ml_sheet(const std::string& name, const std::string& title, const std::vector<std::string>& filters,
                const std::vector<int>& resolutions) {
    out_.make_folders((dir_ / name).string());
    std::vector<Panel> shaded, errors;
    for (const std::string& f : filters)
      for (int n : resolutions) {
        Filter filter = Filter::parse(f);
        std::string res = std::to_string(n) + (filter.lattice() == Lattice::bcc ? "^3x2" : "^3");
        progress_.step(name + ": " + f + " at " + res);
        const Signal ml = Signal::parse("ml");
        const bool exact = method_for(filter) == KernelMethod::exact;
        Volume v = exact ? sample_coefficients(context_, ml, filter, n, error_options_.prefilter)
                         : sample_coefficients(context_, ml, table(f), n, error_options_.prefilter);
        Renderer renderer = exact ? Renderer(context_, filter, v, KernelMethod::exact) : Renderer(context_, table(f), v);
        RenderOptions o;
        o.width = o.height = size_;
        o.bounds = Box{};
        o.surface_outputs = true;
        RenderResult r = renderer.render(default_camera(), o);
        Image angles = angular_error_image(context_, r, ml);
        std::string label = f + "  " + res + "  mean " + format("%.2f", error_statistics(angles).mean_deg) + " deg";
        std::string stem = f + "_" + std::to_string(n);
        Image colour = rgb_of(r.color), error = angular_error_view(angles);
        out_.add_image((dir_ / name / (stem + "_iso.png")).string(), colour);
        out_.add_image((dir_ / name / (stem + "_error.png")).string(), error);
        out_.add_image((dir_ / name / (stem + "_error.exr")).string(), angles);
        shaded.push_back({colour, label});
        errors.push_back({error, label});
      }
    std::vector<Panel> all = shaded;
    all.insert(all.end(), errors.begin(), errors.end());
    SheetOptions s;
    s.columns = static_cast<int>(resolutions.size());
    s.title = title;
    out_.add_image((dir_ / (name + ".png")).string(), contact_sheet(all, s));
    written_.push_back(name + ".png");
  }

  // The error table of the paper's comparison.
  void table_files() {
    // One series at a time, each by its filter's method.
    std::vector<ErrorFigures> rows;
    for (const ErrorSeries& series : paper_error_series()) {
      ErrorOptions options = error_options_;
      options.method = method_for(Filter::parse(series.filter));
      auto part = measure_error_series(context_, Signal::parse("ml"), {series}, table_options_, options,
                                       [&](int, int, const std::string& what) { progress_.step("error table: " + what); });
      rows.insert(rows.end(), part.begin(), part.end());
    }
    out_.add_text((dir_ / "table.md").string(), to_markdown(rows));
    out_.add_text((dir_ / "table.json").string(), to_json(rows) + "\n");
    written_.push_back("table.md");
    written_.push_back("table.json");
  }

  // Figure 6: the Colin27 brain put on a BCC lattice by the ideal low-pass filter (spacing
  // 2 mm, 90×108×90×2) and its isosurface at the skin under four filters.
  bool brain(double iso) {
    if (!std::filesystem::exists(kBrain)) {
      std::fprintf(stderr, "bccspline figures: Figure 6 skipped: %s is missing (package mricron-data)\n", kBrain);
      return false;
    }
    progress_.step("figure6: downsampling the Colin27 brain onto BCC");
    const Volume cc = read_volume(kBrain);
    Volume bcc = downsample_to_bcc(context_, cc, 2);
    out_.make_folders((dir_ / "figure6").string());
    Vec3 centre;
    double radius = 0.0;
    for (int a = 0; a < 3; ++a) {
      double extent = bcc.spacing * (bcc.dims[a] - 1);
      centre[a] = bcc.origin[a] + extent / 2.0;
      radius += extent * extent / 4.0;
    }
    radius = std::sqrt(radius);
    // From the front left, a little above: the NIfTI axes are x right, y anterior, z superior.
    Camera camera = Camera::orbit(120.0, 20.0, 3.2 * radius, centre);
    camera.fov_deg = 36.0;
    std::string res = std::to_string(bcc.dims[0]) + "x" + std::to_string(bcc.dims[1]) + "x" +
                      std::to_string(bcc.dims[2]) + "x2";
    std::vector<Panel> panels;
    for (const char* f : {"bcc1", "box-linear", "bcc3", "box-cubic"}) {
      progress_.step(std::string("figure6: ") + f);
      const Filter filter = Filter::parse(f);
      const bool exact = method_for(filter) == KernelMethod::exact;
      Volume coefficients = error_options_.prefilter == Prefilter::none ? bcc
                            : exact ? prefilter(context_, bcc, filter, error_options_.prefilter)
                                    : prefilter(context_, bcc, table(f), error_options_.prefilter);
      Renderer renderer = exact ? Renderer(context_, filter, coefficients, KernelMethod::exact)
                                : Renderer(context_, table(f), coefficients);
      RenderOptions o;
      o.width = o.height = size_;
      o.iso_value = iso;
      RenderResult r = renderer.render(camera, o);
      Image colour = rgb_of(r.color);
      out_.add_image((dir_ / "figure6" / (std::string(f) + "_iso.png")).string(), colour);
      panels.push_back({colour, std::string(f) + "  " + res + "  iso " + format("%g", iso)});
    }
    SheetOptions s;
    s.columns = 2;
    s.title = "Figure 6: Colin27 T1 MRI on BCC (ideal FCC low-pass, 2 mm), isosurface";
    out_.add_image((dir_ / "figure6.png").string(), contact_sheet(panels, s));
    written_.push_back("figure6.png");
    brain_dvr(cc, bcc, camera);
    return true;
  }

  // The brain in DVR as a user renders it (the default method for DVR, resolve_render_method):
  // cc1 and cc3 on the CC original (1 mm), the four BCC filters on its downsampling (2 mm), the
  // same view and transfer function (study/brain.hpp), step ½ h, jittered rays (seed 1).
  void brain_dvr(const Volume& cc, const Volume& bcc, const Camera& camera) {
    out_.make_folders((dir_ / "figure_brain_dvr").string());
    std::vector<Panel> panels;
    for (const char* f : {"cc1", "cc3", "bcc1", "box-linear", "bcc3", "box-cubic"}) {
      progress_.step(std::string("brain DVR: ") + f);
      const Filter filter = Filter::parse(f);
      const Volume& v = filter.lattice() == Lattice::cc ? cc : bcc;
      const KernelMethod method = resolve_render_method(context_, filter, KernelMethod::automatic, RenderMode::dvr);
      Renderer renderer = method == KernelMethod::exact ? Renderer(context_, filter, v, KernelMethod::exact)
                                                        : Renderer(context_, table(f), v);
      RenderOptions o;
      o.width = o.height = size_;
      o.mode = RenderMode::dvr;
      o.transfer = colin27_transfer_function(v.spacing);
      o.jitter_seed = 1;
      RenderResult r = renderer.render(camera, o);
      Image colour = rgb_of(r.color);
      out_.add_image((dir_ / "figure_brain_dvr" / (std::string(f) + "_dvr.png")).string(), colour);
      const std::string lattice = filter.lattice() == Lattice::cc ? "CC 1 mm" : "BCC 2 mm";
      panels.push_back({colour, std::string(f) + "  " + lattice + "  " + to_string(method) + " method"});
    }
    SheetOptions s;
    s.columns = 2;
    s.title = "Colin27 in DVR: CC original (cc1, cc3) and BCC (bcc1, box-linear, bcc3, box-cubic)";
    out_.add_image((dir_ / "figure_brain_dvr.png").string(), contact_sheet(panels, s));
    written_.push_back("figure_brain_dvr.png");
  }

  const std::vector<std::string>& written() const { return written_; }

 private:
  // --method: table; exact wherever the filter has an exact form (all of the paper's); automatic
  // as resolve_kernel_method picks it.
  KernelMethod method_for(const Filter& filter) const {
    if (method_ == KernelMethod::exact) return filter.has_exact_method() ? KernelMethod::exact : KernelMethod::table;
    return resolve_kernel_method(context_, filter, method_);
  }

  const KernelTable& table(const std::string& name) {
    auto it = tables_.find(name);
    if (it == tables_.end()) it = tables_.emplace(name, tabulate(context_, Filter::parse(name), table_options_)).first;
    return it->second;
  }

  Context& context_;
  std::filesystem::path dir_;
  int size_;
  TableOptions table_options_;
  ErrorOptions error_options_;
  KernelMethod method_;
  Progress& progress_;
  OutputFiles& out_;
  std::map<std::string, KernelTable> tables_;
  std::vector<std::string> written_;
};

int run_figures(const std::vector<std::string>& args) {
  Arguments a(args, figures_command().options);
  if (!a.positional().empty()) throw Error("figures takes no positional arguments, got '" + a.positional()[0] + "'");
  if (!a.has("output")) throw Error("figures needs -o DIR");
  int size = a.get_int("size", 512);
  if (size < 16 || size > 4096) throw Error("--size " + std::to_string(size) + " is out of range (16 … 4096)");
  TableOptions table{a.get_int("table-size", 256), table_method(a)};
  validate(table);
  ErrorOptions error;
  int points = a.get_int("points", static_cast<int>(error.points));
  if (points < 1000 || points > 100000000)
    throw Error("--points " + std::to_string(points) + " is out of range (1000 … 100000000)");
  error.points = static_cast<std::size_t>(points);
  // One prefilter for the whole set: the renders and the error table use the same coefficients.
  error.prefilter = parse_prefilter(a.get("prefilter", "none"));
  double brain_iso = 70.0;
  if (a.has("brain-iso")) {
    char* end = nullptr;
    std::string text = a.get("brain-iso", "");
    brain_iso = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(brain_iso))
      throw Error("--brain-iso expects a finite number, got '" + text + "'");
  }
  std::filesystem::path dir = a.get("output", "");
  // All the files or none: until the end they are temporary files, and the folders this run
  // makes are removed again on failure (by an exception or a signal).
  OutputFiles out;
  out.make_folders(dir.string());

  auto start = std::chrono::steady_clock::now();
  Context context(a.get("device", ""));
  bool brain = !a.has("no-brain");
  // 6 + 6 + 6 renders, 18 error measurements, and the brain's downsampling, 4 isosurfaces and 6 DVR frames.
  Progress progress(36 + (brain ? 11 : 0), a.has("quiet"));
  Figures figures(context, dir, size, table, error, kernel_method(a, KernelMethod::table), progress, out);
  std::vector<int> bcc{32, 64, 96}, cc;
  for (int n : bcc) cc.push_back(equal_sample_count_resolution(n));
  figures.ml_sheet("figure4", "Figure 4: Marschner-Lobb, bcc1 and box-linear (shaded isosurface, angular error 0-30 deg)",
                   {"bcc1", "box-linear"}, bcc);
  figures.ml_sheet("figure5", "Figure 5: Marschner-Lobb, bcc3 and box-cubic (shaded isosurface, angular error 0-30 deg)",
                   {"bcc3", "box-cubic"}, bcc);
  figures.ml_sheet("figure_cc", "CC at equal sample count: cc1 and cc3 (shaded isosurface, angular error 0-30 deg)",
                   {"cc1", "cc3"}, cc);
  figures.table_files();
  if (brain) figures.brain(brain_iso);
  out.commit();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string list;
  for (const std::string& f : figures.written()) list += (list.empty() ? "" : ", ") + f;
  std::printf("figures in %s: %s (%.1f s)\n", dir.string().c_str(), list.c_str(), seconds);
  return 0;
}

}  // namespace

const Command& figures_command() {
  static const Command command{
      "figures", run_figures,
      "figures -o DIR [--size N] [--points P] [--prefilter P] [--brain-iso V] [--no-brain]\n"
      "        [--method table|exact|automatic]",
      "the paper's Figures 4-6, the CC sheet, table.md/json",
      {{"options", "",
        {{"output", "DIR", "the folder written (made if missing)", 'o'},
         {"size", "N", "each panel's side in pixels (16 ... 4096; default 512)"},
         {"points", "P", "the error table's random points (1000 ... 100000000; default 200000)"},
         prefilter_option(),
         {"brain-iso", "V", "Figure 6's isovalue (default 70, the skin)"},
         {"no-brain", "", "no Figure 6 (the brain)"}}},
       common_options(all_common_options())},
      "--method exact: the exact method for every filter that has one (all of the paper's)"};
  return command;
}

}  // namespace bccspline::cli
