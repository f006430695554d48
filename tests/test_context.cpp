#include <catch2/catch.hpp>
#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "core/parallel_for.hpp"
#include "device/context_impl.hpp"
#include "device/kernel_arguments.hpp"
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

TEST_CASE("native handles: a kernel of one's own on the context's queue", "[context]") {
  Context& c = testing::context();
  auto context = static_cast<cl_context>(c.native_context());
  auto device = static_cast<cl_device_id>(c.native_device());
  auto queue = static_cast<cl_command_queue>(c.native_queue());
  REQUIRE(context != nullptr);
  cl_device_id queue_device = nullptr;
  cl_context queue_context = nullptr;
  REQUIRE(clGetCommandQueueInfo(queue, CL_QUEUE_DEVICE, sizeof queue_device, &queue_device, nullptr) == CL_SUCCESS);
  REQUIRE(clGetCommandQueueInfo(queue, CL_QUEUE_CONTEXT, sizeof queue_context, &queue_context, nullptr) == CL_SUCCESS);
  CHECK(queue_device == device);
  CHECK(queue_context == context);

  // Built once per name and options; the build time counts in build_seconds().
  const std::vector<std::string> sources{"#define SCALE 3.0f\n",
                                         "__kernel void affine(__global float* x) { size_t i = get_global_id(0); "
                                         "x[i] = SCALE * x[i] + OFFSET; }"};
  double before = c.build_seconds();
  auto program = static_cast<cl_program>(c.native_program("affine", sources, "-DOFFSET=1.0f"));
  double built = c.build_seconds();
  CHECK(built > before);
  CHECK(c.native_program("affine", sources, "-DOFFSET=1.0f") == program);
  CHECK(c.build_seconds() == built);
  CHECK(c.native_program("affine", sources, "-DOFFSET=2.0f") != program);

  cl_int status = CL_SUCCESS;
  cl_kernel k = clCreateKernel(program, "affine", &status);
  REQUIRE(status == CL_SUCCESS);
  std::vector<float> x{1.0f, 2.0f, 3.0f, 4.0f};
  cl_mem b = clCreateBuffer(context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, x.size() * sizeof(float), x.data(), &status);
  REQUIRE(status == CL_SUCCESS);
  REQUIRE(clSetKernelArg(k, 0, sizeof b, &b) == CL_SUCCESS);
  std::size_t global = x.size();
  REQUIRE(clEnqueueNDRangeKernel(queue, k, 1, nullptr, &global, nullptr, 0, nullptr, nullptr) == CL_SUCCESS);
  REQUIRE(clEnqueueReadBuffer(queue, b, CL_TRUE, 0, x.size() * sizeof(float), x.data(), 0, nullptr, nullptr) == CL_SUCCESS);
  CHECK(x == std::vector<float>{4.0f, 7.0f, 10.0f, 13.0f});
  clReleaseMemObject(b);
  clReleaseKernel(k);

  try {
    c.native_program("broken-native", {"__kernel void k(__global float* x) { x[0] = not_declared; }"});
    FAIL("a kernel that does not compile was built");
  } catch (const DeviceError& e) {
    CHECK(e.status() == CL_BUILD_PROGRAM_FAILURE);
    CHECK_THAT(e.what(), Catch::Contains("building OpenCL program broken-native"));
    CHECK_THAT(e.build_log(), Catch::Contains("not_declared"));
  }
  CHECK_THROWS_MATCHES(c.native_program("", sources), InvalidArgument, testing::Says(Catch::Contains("needs a name")));
  CHECK_THROWS_MATCHES(c.native_program("empty", {}), InvalidArgument, testing::Says(Catch::Contains("has no sources")));
}

TEST_CASE("allocations the device cannot hold are refused with a message", "[context][errors]") {
  Context& c = testing::context();
  std::size_t too_big = static_cast<std::size_t>(c.device().max_allocation) + (1u << 20);
  CHECK_THROWS_MATCHES(detail::impl_of(c).buffer(CL_MEM_READ_WRITE, too_big, "a test buffer"), DeviceError, testing::Says(Catch::Contains("refuses to allocate") && Catch::Contains("a test buffer")));
}

TEST_CASE("version", "[context]") { CHECK(version() == "0.1.0"); }

TEST_CASE("the build listener hears each program and plan build once, start and end", "[context]") {
  Context c;
  std::vector<Context::BuildEvent> events;
  c.set_build_listener([&](const Context::BuildEvent& e) { events.push_back(e); });
  const Filter f = Filter::parse("bcc1");
  // An FFT table: clFFT's plan and the spectrum's programs.
  const KernelTable table = tabulate(c, f, {32, TableMethod::fft, false});
  REQUIRE(events.size() >= 4);
  REQUIRE(events.size() % 2 == 0);
  bool plan = false, program = false;
  for (std::size_t i = 0; i < events.size(); i += 2) {
    INFO(events[i].what);
    CHECK_FALSE(events[i].finished);
    CHECK(events[i + 1].finished);
    CHECK(events[i + 1].what == events[i].what);
    CHECK(events[i + 1].seconds >= 0.0);
    plan = plan || events[i].what.rfind("clFFT plan ", 0) == 0;
    program = program || events[i].what.rfind("OpenCL program ", 0) == 0;
  }
  CHECK(plan);
  CHECK(program);
  // Kept by the context: the same work again builds nothing.
  events.clear();
  tabulate(c, f, {32, TableMethod::fft, false});
  CHECK(events.empty());
  // A listener that throws does not fail the build it hears of.
  Context other;
  other.set_build_listener([](const Context::BuildEvent&) { throw std::runtime_error("listener failed"); });
  const KernelTable again = tabulate(other, f, {32, TableMethod::fft, false});
  CHECK(again.values == table.values);
}

TEST_CASE("kernel arguments by name: checked against the kernel's own declaration", "[context][errors]") {
  Context c;
  Context::Impl& cl = detail::impl_of(c);
  const cl::Program& program = cl.build(
      "test:named_arguments", "named_arguments",
      {"__kernel void f(__global float *out, float step, int4 dims, uint seed) {"
       " out[0] = step + (float)dims.y + (float)seed; }"},
      detail::kKernelArgInfoOption);
  cl::Kernel k(program, "f");
  {
    detail::KernelArguments args(k);
    cl::Buffer out = cl.buffer(CL_MEM_READ_WRITE, sizeof(float), "the test's output");
    args.set("out", out).set("step", 0.5f).set("dims", cl_int4{{1, 2, 3, 0}}).set("seed", cl_uint{4});
    CHECK_NOTHROW(args.check_complete());
    detail::run(cl, k, cl::NDRange(1), cl::NullRange);
    float result = 0.0f;
    cl.queue.enqueueReadBuffer(out, CL_TRUE, 0, sizeof(float), &result);
    CHECK(result == 6.5f);  // the values reached the parameters they were named for
  }
  detail::KernelArguments args(k);
  CHECK_THROWS_MATCHES(args.set("steps", 1.0f), Error, testing::Says(Catch::Contains("f has no argument 'steps'")));
  CHECK_THROWS_MATCHES(args.set("step", cl_int{1}), Error,
                       testing::Says(Catch::Contains("'step' is declared float, the host passes int")));
  CHECK_THROWS_MATCHES(args.set("out", 1.0f), Error, testing::Says(Catch::Contains("declared float*")));
  args.set("step", 1.0f);
  CHECK_THROWS_MATCHES(args.set("step", 2.0f), Error, testing::Says(Catch::Contains("'step' is set twice")));
  CHECK_THROWS_MATCHES(args.check_complete(), Error,
                       testing::Says(Catch::Contains("arguments not set: out, dims, seed")));
}

TEST_CASE("parallel_for runs every item once, and a failing item's exception reaches the caller", "[core]") {
  std::vector<std::atomic<int>> runs(1000);
  detail::parallel_for(1000, [&](int i) { ++runs[i]; });
  bool once = true;
  for (const auto& r : runs) once = once && r == 1;
  CHECK(once);
  // Thrown in a worker thread (a std::bad_alloc under a memory limit, say): rethrown here once
  // every worker has ended, not std::terminate.
  std::atomic<int> done{0};
  CHECK_THROWS_WITH(detail::parallel_for(1000,
                                         [&](int i) {
                                           if (i == 37) throw std::runtime_error("item 37");
                                           ++done;
                                         }),
                    "item 37");
  CHECK(done < 1000);
}
