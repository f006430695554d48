// The method choice per device (kernel_method.hpp, render.hpp): where its figures come from
// (reference, recorded, measured), the per-device record in the cache folder, and the choices
// made from recorded figures that differ from the reference ones.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "bccspline/advanced/method_figures.hpp"
#include "device/device_measurements.hpp"
#include "method/method_choice.hpp"
#include "method/method_measurement.hpp"
#include "support.hpp"

using namespace bccspline;
using bccspline::testing::context;
using bccspline::testing::Says;
using Source = MethodSpeedRatios::Source;

namespace {

// Sets BCCSPLINE_METHOD_CHOICE for the life of the object (unset with nullptr), then restores it.
class MethodChoice {
 public:
  explicit MethodChoice(const char* value) {
    if (const char* old = std::getenv("BCCSPLINE_METHOD_CHOICE")) saved_ = old;
    had_ = std::getenv("BCCSPLINE_METHOD_CHOICE") != nullptr;
    if (value) setenv("BCCSPLINE_METHOD_CHOICE", value, 1);
    else unsetenv("BCCSPLINE_METHOD_CHOICE");
  }
  ~MethodChoice() {
    if (had_) setenv("BCCSPLINE_METHOD_CHOICE", saved_.c_str(), 1);
    else unsetenv("BCCSPLINE_METHOD_CHOICE");
  }

 private:
  std::string saved_;
  bool had_ = false;
};

// A fresh cache folder and nothing in this process's memory, before and after.
struct FreshRecord {
  testing::TemporaryCacheFolder cache;
  MethodChoice choice{nullptr};
  FreshRecord() { detail::forget_measurements_in_memory(); }
  ~FreshRecord() { detail::forget_measurements_in_memory(); }
};

DeviceInfo device_like(const std::string& platform, const std::string& name, bool cpu) {
  DeviceInfo d;
  d.platform = platform;
  d.device = name;
  d.opencl_version = "OpenCL 3.0";
  d.driver_version = "1.0";
  d.cpu = cpu;
  return d;
}

}  // namespace

TEST_CASE("the reference figures belong to PoCL's CPU device; other devices measure", "[method-choice]") {
  MethodChoice unset(nullptr);
  const DeviceInfo pocl_cpu = device_like("Portable Computing Language", "cpu-haswell", true);
  const DeviceInfo pocl_gpu = device_like("Portable Computing Language", "NVIDIA H100", false);
  const DeviceInfo cuda = device_like("NVIDIA CUDA", "NVIDIA H100", false);
  const DeviceInfo other_cpu = device_like("Intel(R) OpenCL", "Intel(R) Xeon(R)", true);
  CHECK(detail::is_reference_device(pocl_cpu));
  CHECK(detail::is_reference_device(context().device()) == (context().device().cpu &&
                                                            context().device().platform == "Portable Computing Language"));
  for (const DeviceInfo* d : {&pocl_gpu, &cuda, &other_cpu}) {
    INFO(d->platform << " " << d->device);
    CHECK_FALSE(detail::is_reference_device(*d));
    CHECK(detail::figure_source(*d) == detail::FigureSource::recorded_else_measure);
  }
  CHECK(detail::figure_source(pocl_cpu) == detail::FigureSource::recorded_else_reference);
  {
    MethodChoice reference("reference");
    CHECK(detail::figure_source(cuda) == detail::FigureSource::reference_only);
    CHECK(detail::figure_source(pocl_cpu) == detail::FigureSource::reference_only);
  }
  {
    MethodChoice measure("measure");
    CHECK(detail::figure_source(pocl_cpu) == detail::FigureSource::recorded_else_measure);
  }
  MethodChoice bad("fastest");
  CHECK_THROWS_MATCHES(detail::figure_source(pocl_cpu), InvalidArgument,
                       Says(Catch::Contains("BCCSPLINE_METHOD_CHOICE='fastest'") && Catch::Contains("reference")));
}

TEST_CASE("device measurements are recorded per device and read back by a later process", "[method-choice]") {
  FreshRecord fresh;
  const DeviceInfo a = device_like("NVIDIA CUDA", "NVIDIA H100", false);
  const DeviceInfo b = device_like("NVIDIA CUDA", "NVIDIA H200", false);
  CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc3/random"));
  detail::record_measurement(a, "exact-over-table/cc3/random", 4.25);
  detail::record_measurement(b, "exact-over-table/cc3/random", 0.5);
  detail::record_measurement(a, "exact-over-table/cc3/random", 4.5);  // replaces
  CHECK(fresh.cache.files() == 2);
  const std::string file_a = detail::measurement_file(a);
  CHECK(file_a.rfind(fresh.cache.dir().string(), 0) == 0);
  CHECK(file_a != detail::measurement_file(b));

  detail::forget_measurements_in_memory();  // as a new process would start
  CHECK(detail::recalled_measurement(a, "exact-over-table/cc3/random") == 4.5);
  CHECK(detail::recalled_measurement(b, "exact-over-table/cc3/random") == 0.5);
  CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc2/random"));

  SECTION("a file of another library version, another device or damaged lines is ignored") {
    std::ifstream in(file_a);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    auto rewrite = [&](const std::string& contents) {
      std::ofstream(file_a) << contents;
      detail::forget_measurements_in_memory();
    };
    const std::string version_line = "library " + version();
    REQUIRE(text.find(version_line) != std::string::npos);
    std::string other_version = text;
    other_version.replace(other_version.find(version_line), version_line.size(), "library 0.0.0-other");
    rewrite(other_version);
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc3/random"));
    std::string other_device = text;
    other_device.replace(other_device.find("NVIDIA H100"), 11, "NVIDIA A100");
    rewrite(other_device);
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc3/random"));
    rewrite(text + "exact-over-table/cc2/random not-a-number\nexact-over-table/cc1/random 1 2\n"
                   "exact-over-table/cc0/random inf\n");
    CHECK(detail::recalled_measurement(a, "exact-over-table/cc3/random") == 4.5);
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc2/random"));
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc1/random"));
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc0/random"));
    // Implausible ratios of speeds are damaged lines too: choosing by them would pin a method.
    rewrite(text + "exact-over-table/cc2/random 1e308\nexact-over-table/cc1/random -2\n"
                   "exact-over-table/cc0/random 0\nexact-over-table/bcc1/random 1e-300\n");
    CHECK(detail::recalled_measurement(a, "exact-over-table/cc3/random") == 4.5);
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc2/random"));
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc1/random"));
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc0/random"));
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/bcc1/random"));
  }
  SECTION("a folder under the file's name reads as no file, and the failed write is reported") {
    CHECK(detail::measurement_write_failure(a).empty());
    std::filesystem::remove(file_a);
    std::filesystem::create_directories(std::filesystem::path(file_a) / "x");
    detail::forget_measurements_in_memory();
    CHECK_FALSE(detail::recalled_measurement(a, "exact-over-table/cc3/random"));
    detail::record_measurement(a, "exact-over-table/cc3/random", 2.0);
    CHECK(detail::recalled_measurement(a, "exact-over-table/cc3/random") == 2.0);  // in memory
    CHECK_THAT(detail::measurement_write_failure(a), Catch::Contains(file_a));
    CHECK(detail::measurement_write_failure(b).empty());
    std::filesystem::remove_all(file_a);
    detail::record_measurement(a, "exact-over-table/cc3/random", 2.0);
    CHECK(detail::measurement_write_failure(a).empty());  // the last write counts
  }
  SECTION("bad keys and values are refused") {
    CHECK_THROWS_AS(detail::record_measurement(a, "two words", 1.0), InvalidArgument);
    CHECK_THROWS_AS(detail::record_measurement(a, "", 1.0), InvalidArgument);
    CHECK_THROWS_AS(detail::record_measurement(a, "x", std::nan("")), InvalidArgument);
    CHECK_THROWS_AS(detail::record_measurement(a, "x", -1.0), InvalidArgument);
    CHECK_THROWS_AS(detail::record_measurement(a, "x", 1e308), InvalidArgument);
  }
}

TEST_CASE("with the cache off, measurements last for the process only", "[method-choice]") {
  FreshRecord fresh;
  setenv("BCCSPLINE_CACHE_DIR", "off", 1);
  const DeviceInfo a = device_like("NVIDIA CUDA", "NVIDIA H100", false);
  CHECK(detail::measurement_file(a).empty());
  detail::record_measurement(a, "dvr-table-over-exact/cc3", 2.0);
  CHECK(detail::recalled_measurement(a, "dvr-table-over-exact/cc3") == 2.0);
  detail::forget_measurements_in_memory();
  CHECK_FALSE(detail::recalled_measurement(a, "dvr-table-over-exact/cc3"));
  CHECK(fresh.cache.files() == 0);
}

TEST_CASE("automatic chooses by the figures recorded for the device, else the reference ones", "[method-choice]") {
  FreshRecord fresh;
  Context& c = context();
  const bool reference_device = detail::is_reference_device(c.device());
  const Filter cc3 = Filter::parse("cc3"), bcc3 = Filter::parse("bcc3");
  if (reference_device) {
    // Nothing recorded: the reference figures, never a measurement.
    const MethodSpeedRatios t = method_speed_ratios(c, cc3);
    CHECK(t.source == Source::reference);
    CHECK(t.random == MethodSpeedRatios::reference(cc3).random);
    CHECK(resolve_kernel_method(c, cc3, KernelMethod::automatic) == resolve_kernel_method(cc3, KernelMethod::automatic));
    CHECK(fresh.cache.files() == 0);
  }
  // Figures recorded for this device that reverse the reference choice (as a device where the
  // table is the faster for cc3, and for bcc3 the other method than its reference figures pick
  // is, would have them).
  REQUIRE(resolve_kernel_method(cc3, KernelMethod::automatic) == KernelMethod::exact);
  const KernelMethod bcc3_reference = resolve_kernel_method(bcc3, KernelMethod::automatic);
  const KernelMethod bcc3_reversed =
      bcc3_reference == KernelMethod::exact ? KernelMethod::table : KernelMethod::exact;
  detail::record_measurement(c.device(), "exact-over-table/cc3/random", 0.8);
  detail::record_measurement(c.device(), "exact-over-table/cc3/ray", 1.5);
  detail::record_measurement(c.device(), "exact-over-table/bcc3/random", bcc3_reversed == KernelMethod::exact ? 1.1 : 0.9);
  detail::record_measurement(c.device(), "exact-over-table/bcc3/ray", 1.2);
  detail::forget_measurements_in_memory();
  const MethodSpeedRatios t = method_speed_ratios(c, cc3);
  CHECK(t.source == Source::recorded);
  CHECK(t.random == 0.8);
  CHECK(t.ray == 1.5);
  CHECK_FALSE(t.exact_is_faster());  // both patterns must be at least as fast
  CHECK(resolve_kernel_method(c, cc3, KernelMethod::automatic) == KernelMethod::table);
  CHECK(resolve_kernel_method(c, bcc3, KernelMethod::automatic) == bcc3_reversed);
  // The Reconstructor and the Renderer take the device's choice.
  const Volume v = Volume::sample(Lattice::bcc, {8, 8, 8}, 0.25, {-1, -1, -1}, [](double x, double, double) { return x; });
  CHECK(Reconstructor(c, bcc3, v).method() == bcc3_reversed);
  CHECK(Renderer(c, bcc3, v).method() == bcc3_reversed);
  // An explicit method is never overridden; a filter without an exact form stays on its table.
  CHECK(resolve_kernel_method(c, bcc3, KernelMethod::table) == KernelMethod::table);
  CHECK(resolve_kernel_method(c, Filter::parse("bcc4"), KernelMethod::automatic) == KernelMethod::table);
  CHECK_THROWS_AS(resolve_kernel_method(c, Filter::parse("bcc4"), KernelMethod::exact), InvalidArgument);
  CHECK_THROWS_AS(method_speed_ratios(c, Filter::parse("bcc5")), InvalidArgument);
  {
    MethodChoice reference("reference");  // the built-in figures, whatever is recorded
    CHECK(method_speed_ratios(c, cc3).source == Source::reference);
    CHECK(resolve_kernel_method(c, bcc3, KernelMethod::automatic) == bcc3_reference);
  }
  // bcc0 and cc0 run the same indicator loop by either method: 1, never measured or recorded.
  const MethodSpeedRatios indicator = method_speed_ratios(c, Filter::parse("bcc0"));
  CHECK(indicator.source == Source::reference);
  CHECK(indicator.random == 1.0);
}

TEST_CASE("DVR chooses by the device's DVR figure, and the analytic gradient by its values", "[method-choice]") {
  FreshRecord fresh;
  Context& c = context();
  const Filter cc2 = Filter::parse("cc2"), bcc2 = Filter::parse("bcc2"), bcc1 = Filter::parse("bcc1"),
               bcc3 = Filter::parse("bcc3");
  REQUIRE(resolve_render_method(cc2, KernelMethod::automatic, RenderMode::dvr) == KernelMethod::exact);
  // A DVR figure decides DVR, above 1 for the exact method: bcc3's (its point-fold form's one-pass
  // frame against the table's from its gradient volume).
  REQUIRE(DvrSpeedRatio::reference(bcc3).table_over_exact);
  CHECK(resolve_render_method(bcc3, KernelMethod::automatic, RenderMode::dvr) ==
        (*DvrSpeedRatio::reference(bcc3).table_over_exact > 1.0 ? KernelMethod::exact : KernelMethod::table));
  // A DVR figure against the values' choice: bcc2's values are faster by the exact method, its
  // DVR frame by the table.
  REQUIRE(DvrSpeedRatio::reference(bcc2).table_over_exact);
  CHECK(*DvrSpeedRatio::reference(bcc2).table_over_exact < 1.0);
  CHECK(resolve_kernel_method(bcc2, KernelMethod::automatic) == KernelMethod::exact);
  CHECK(resolve_render_method(bcc2, KernelMethod::automatic, RenderMode::dvr) == KernelMethod::table);
  CHECK_THROWS_AS(DvrSpeedRatio::reference(bcc1), InvalidArgument);  // C⁰: not shaded analytically
  detail::record_measurement(c.device(), "dvr-table-over-exact/cc2", 0.9);
  detail::record_measurement(c.device(), "dvr-table-over-exact/bcc2", 1.4);
  detail::record_measurement(c.device(), "exact-over-table/bcc2/random", 0.2);
  detail::record_measurement(c.device(), "exact-over-table/bcc2/ray", 0.2);
  CHECK(dvr_speed_ratio(c, cc2).source == Source::recorded);
  CHECK(resolve_render_method(c, cc2, KernelMethod::automatic, RenderMode::dvr) == KernelMethod::table);
  CHECK(resolve_render_method(c, bcc2, KernelMethod::automatic, RenderMode::dvr) == KernelMethod::exact);
  // Isosurfaces by values; an analytic gradient by the exact method where its values run at ≥ ¼
  // of the table's (bcc2's recorded 0.2 is below).
  CHECK(resolve_render_method(c, bcc2, KernelMethod::automatic, RenderMode::isosurface) == KernelMethod::table);
  CHECK(resolve_render_method(c, bcc2, KernelMethod::automatic, RenderMode::dvr, ShadingGradient::analytic) ==
        KernelMethod::table);
  CHECK(resolve_render_method(bcc2, KernelMethod::automatic, RenderMode::dvr, ShadingGradient::analytic) ==
        KernelMethod::exact);  // the reference, about 1
  CHECK(resolve_render_method(c, cc2, KernelMethod::exact, RenderMode::dvr) == KernelMethod::exact);
  // bcc3's isosurface frames measured faster by its table on this device kind, though its values
  // (recorded here) are faster by the exact method: the frames decide on the reference device;
  // where the figures are measured on the device instead, the values do.
  detail::record_measurement(c.device(), "exact-over-table/bcc3/random", 2.0);
  detail::record_measurement(c.device(), "exact-over-table/bcc3/ray", 2.0);
  CHECK(resolve_kernel_method(c, bcc3, KernelMethod::automatic) == KernelMethod::exact);
  CHECK(resolve_render_method(c, bcc3, KernelMethod::automatic, RenderMode::isosurface) == KernelMethod::table);
  {
    MethodChoice measure("measure");
    CHECK(resolve_render_method(c, bcc3, KernelMethod::automatic, RenderMode::isosurface) == KernelMethod::exact);
  }
}

TEST_CASE("measuring the methods on this device times both and records the figures", "[method-choice]") {
  FreshRecord fresh;
  MethodChoice measure("measure");  // measure where nothing is recorded, on PoCL's CPU device too
  Context& c = context();
  const Filter cc2 = Filter::parse("cc2");
  // cc2's separable closed form against 64 table lookups a point: about 10× on PoCL's CPU
  // device, so the choice cannot depend on the load of the machine.
  const MethodSpeedRatios t = method_speed_ratios(c, cc2);
  CHECK(t.source == Source::measured);
  CHECK(std::isfinite(t.random));
  CHECK(std::isfinite(t.ray));
  if (detail::is_reference_device(c.device())) {
    CHECK(t.random > 2.0);
    CHECK(t.ray > 2.0);
  }
  CHECK(method_speed_ratios(c, cc2).source == Source::recorded);  // not measured twice
  CHECK(std::filesystem::exists(detail::measurement_file(c.device())));  // beside cc2's table
  detail::forget_measurements_in_memory();
  const MethodSpeedRatios again = method_speed_ratios(c, cc2);
  CHECK(again.source == Source::recorded);
  CHECK(again.random == t.random);
  CHECK(recorded_figures_file(c) == detail::measurement_file(c.device()));

  const DvrSpeedRatio dvr = measure_dvr_methods(c, cc2);
  CHECK(dvr.source == Source::measured);
  REQUIRE(dvr.table_over_exact);
  CHECK(*dvr.table_over_exact > 0.0);
  CHECK(detail::recalled_measurement(c.device(), "dvr-table-over-exact/cc2") == *dvr.table_over_exact);
  CHECK_THROWS_AS(measure_kernel_methods(c, Filter::parse("bcc4")), InvalidArgument);
}

TEST_CASE("the measurement's points stay inside the volume and follow rays", "[method-choice]") {
  const Volume v = detail::measurement_volume(Filter::parse("bcc3"));
  CHECK(v.dims == std::array<int, 3>{64, 64, 64});
  CHECK(detail::measurement_volume(Filter::parse("cc3")).dims == std::array<int, 3>{81, 81, 81});
  for (const char* pattern : {"random", "ray"}) {
    const std::vector<Point> p = detail::measurement_points(pattern, 5000);
    REQUIRE(p.size() == 5000);
    for (const Point& q : p)
      for (float x : q) REQUIRE(std::abs(x) <= 0.9f);
  }
  // Successive points of a ray are h/2 = 1/64 apart.
  const std::vector<Point> ray = detail::measurement_points("ray", 10);
  const double d = std::hypot(ray[1][0] - ray[0][0], ray[1][1] - ray[0][1], ray[1][2] - ray[0][2]);
  CHECK(d == Approx(1.0 / 64).epsilon(1e-5));
}
