#include <catch2/catch.hpp>
#include <cstdlib>

#include "device/context_impl.hpp"
#include "support.hpp"

using namespace bccspline;

TEST_CASE("devices are listed and PoCL's CPU device is the default", "[context]") {
  std::vector<DeviceInfo> devices = list_devices();
  REQUIRE(!devices.empty());
  for (const DeviceInfo& d : devices) {
    CHECK(!d.platform.empty());
    CHECK(!d.device.empty());
    CHECK(d.compute_units > 0);
    CHECK(d.global_memory > 0);
  }
  Context c;
  CHECK_THAT(c.device().platform, Catch::Contains("Portable Computing Language"));
}

TEST_CASE("device selectors", "[context][errors]") {
  CHECK_NOTHROW(Context("portable"));
  CHECK_NOTHROW(Context("PORTABLE:0"));
  CHECK_THROWS_MATCHES(Context("no-such-platform"), DeviceError, testing::Says(Catch::Contains("no OpenCL device matches 'no-such-platform'")));
  CHECK_THROWS_MATCHES(Context("portable:7"), DeviceError, testing::Says(Catch::Contains("devices present")));
  CHECK_THROWS_MATCHES(Context("portable:no-such-device"), DeviceError, testing::Says(Catch::Contains("no OpenCL device matches")));
  setenv("BCCSPLINE_DEVICE", "no-such-platform", 1);
  CHECK_THROWS_MATCHES(Context(), DeviceError, testing::Says(Catch::Contains("no-such-platform")));
  unsetenv("BCCSPLINE_DEVICE");
  CHECK_NOTHROW(Context());
}

TEST_CASE("kernel build failures carry the build log; programs are built once", "[context][errors]") {
  Context& c = testing::context();
  CHECK_THROWS_MATCHES(detail::impl_of(c).program({"broken.cl", "__kernel void k(__global float* x) { x[0] = undefined_name; }"}, ""), DeviceError, testing::Says(Catch::Contains("build log") && Catch::Contains("undefined_name")));
  try {
    detail::impl_of(c).program({"broken2.cl", "__kernel void k(__global float* x) { x[0] = other_undefined; }"}, "");
    FAIL("a kernel that does not compile was built");
  } catch (const DeviceError& e) {
    CHECK(e.status() == CL_BUILD_PROGRAM_FAILURE);
    CHECK_THAT(e.build_log(), Catch::Contains("other_undefined"));
  }
  const char* ok = "__kernel void k(__global float* x) { x[0] = sinc(1.0f); }";
  const cl::Program& first = detail::impl_of(c).program({"ok.cl", ok}, "");
  double built = c.build_seconds();
  const cl::Program& second = detail::impl_of(c).program({"ok.cl", ok}, "");
  CHECK(&first == &second);
  CHECK(c.build_seconds() == built);
}

TEST_CASE("allocations the device cannot hold are refused with a message", "[context][errors]") {
  Context& c = testing::context();
  std::size_t too_big = static_cast<std::size_t>(c.device().max_allocation) + (1u << 20);
  CHECK_THROWS_MATCHES(detail::impl_of(c).buffer(CL_MEM_READ_WRITE, too_big, "a test buffer"), DeviceError, testing::Says(Catch::Contains("refuses to allocate") && Catch::Contains("a test buffer")));
}

TEST_CASE("version", "[context]") { CHECK(version() == "0.1.0"); }
