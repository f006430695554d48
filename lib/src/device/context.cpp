#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <sys/resource.h>

#include "bccspline/error.hpp"
#include "device/buffer.hpp"
#include "device/context_impl.hpp"
#include "device/quiet_stderr.hpp"

namespace bccspline {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return lower(haystack).find(lower(needle)) != std::string::npos;
}

// The ICD files the OpenCL loader reads (OCL_ICD_VENDORS, a folder or one file, else
// /etc/OpenCL/vendors): the drivers installed, whether or not they load.
std::vector<std::string> installed_icds() {
  namespace fs = std::filesystem;
  const char* vendors = std::getenv("OCL_ICD_VENDORS");
  const fs::path where = vendors && *vendors ? fs::path(vendors) : fs::path("/etc/OpenCL/vendors");
  std::vector<std::string> found;
  std::error_code ec;
  if (fs::is_regular_file(where, ec)) return {where.filename().string()};
  for (fs::directory_iterator it(where, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".icd") found.push_back(it->path().filename().string());
  std::sort(found.begin(), found.end());
  return found;
}

// No platform: none installed, or an installed driver that failed to start, which under an
// address-space limit (ulimit -v) is most often too little memory for its compiler.
std::string no_platform_message() {
  const std::vector<std::string> icds = installed_icds();
  if (icds.empty()) return "no OpenCL platform found (is an ICD such as pocl-opencl-icd installed?)";
  std::string names;
  for (const std::string& n : icds) names += (names.empty() ? "" : ", ") + n;
  std::string message = "no OpenCL platform could be started, though " + names + " is installed";
  struct rlimit limit {};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    message += ": under this process's address-space limit of " + std::to_string(limit.rlim_cur >> 20) +
               " MiB (ulimit -v) the driver has too little memory to start";
  else
    message += ": the driver failed to start (out of memory, or a broken installation)";
  return message;
}

std::vector<cl::Platform> platforms() {
  std::vector<cl::Platform> found;
  cl_int status = cl::Platform::get(&found);
  if (status == CL_PLATFORM_NOT_FOUND_KHR || (status == CL_SUCCESS && found.empty()))
    throw DeviceError(no_platform_message(), CL_PLATFORM_NOT_FOUND_KHR);
  detail::check(status, "listing OpenCL platforms");
  return found;
}

std::vector<cl::Device> devices_of(const cl::Platform& platform) {
  std::vector<cl::Device> found;
  cl_int status = platform.getDevices(CL_DEVICE_TYPE_ALL, &found);
  if (status == CL_DEVICE_NOT_FOUND) return {};
  detail::check(status, "listing the devices of an OpenCL platform");
  return found;
}

DeviceInfo describe(const cl::Platform& platform, const cl::Device& device, std::size_t p,
                    std::size_t d) {
  DeviceInfo info;
  info.platform_index = p;
  info.device_index = d;
  info.platform = platform.getInfo<CL_PLATFORM_NAME>();
  info.device = device.getInfo<CL_DEVICE_NAME>();
  info.opencl_version = device.getInfo<CL_DEVICE_VERSION>();
  info.driver_version = device.getInfo<CL_DRIVER_VERSION>();
  info.cpu = (device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0;
  info.compute_units = device.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
  info.global_memory = device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
  info.max_allocation = device.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
  info.double_precision = device.getInfo<CL_DEVICE_DOUBLE_FP_CONFIG>() != 0;
  // OpenCL strings may carry a trailing NUL.
  for (std::string* s : {&info.platform, &info.device, &info.opencl_version, &info.driver_version})
    while (!s->empty() && (s->back() == '\0' || s->back() == ' ')) s->pop_back();
  return info;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string device_list() {
  std::ostringstream out;
  for (const DeviceInfo& d : list_devices())
    out << "\n  " << d.platform << " : " << d.device_index << " " << d.device;
  return out.str();
}

}  // namespace

std::vector<DeviceInfo> list_devices() {
  std::vector<DeviceInfo> all;
  std::vector<cl::Platform> ps = platforms();
  for (std::size_t p = 0; p < ps.size(); ++p) {
    std::vector<cl::Device> ds = devices_of(ps[p]);
    for (std::size_t d = 0; d < ds.size(); ++d) all.push_back(describe(ps[p], ds[d], p, d));
  }
  if (all.empty()) throw DeviceError("OpenCL platforms found, but none has a device", CL_DEVICE_NOT_FOUND);
  return all;
}

Context::Context(const std::string& selector_in) : impl_(std::make_unique<Impl>()) {
  std::string selector = selector_in;
  if (selector.empty()) {
    if (const char* env = std::getenv("BCCSPLINE_DEVICE")) selector = env;
  }
  std::vector<cl::Platform> ps = platforms();
  bool found = false;
  if (selector.empty()) {
    // PoCL's CPU device first: the portable default this library is validated on.
    for (std::size_t p = 0; p < ps.size() && !found; ++p) {
      if (!contains(ps[p].getInfo<CL_PLATFORM_NAME>(), "portable computing language")) continue;
      std::vector<cl::Device> ds = devices_of(ps[p]);
      for (std::size_t d = 0; d < ds.size() && !found; ++d) {
        if (ds[d].getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) {
          impl_->platform = ps[p];
          impl_->device = ds[d];
          impl_->info = describe(ps[p], ds[d], p, d);
          found = true;
        }
      }
    }
    for (std::size_t p = 0; p < ps.size() && !found; ++p) {
      std::vector<cl::Device> ds = devices_of(ps[p]);
      if (ds.empty()) continue;
      impl_->platform = ps[p];
      impl_->device = ds[0];
      impl_->info = describe(ps[p], ds[0], p, 0);
      found = true;
    }
    if (!found) throw DeviceError("OpenCL platforms found, but none has a device", CL_DEVICE_NOT_FOUND);
  } else {
    std::string platform_part = selector, device_part;
    std::size_t colon = selector.find(':');
    if (colon != std::string::npos) {
      platform_part = selector.substr(0, colon);
      device_part = selector.substr(colon + 1);
    }
    for (std::size_t p = 0; p < ps.size() && !found; ++p) {
      if (!contains(ps[p].getInfo<CL_PLATFORM_NAME>(), platform_part)) continue;
      std::vector<cl::Device> ds = devices_of(ps[p]);
      for (std::size_t d = 0; d < ds.size() && !found; ++d) {
        bool match = device_part.empty() ||
                     (all_digits(device_part) ? std::stoul(device_part) == d
                                              : contains(ds[d].getInfo<CL_DEVICE_NAME>(), device_part));
        if (!match) continue;
        impl_->platform = ps[p];
        impl_->device = ds[d];
        impl_->info = describe(ps[p], ds[d], p, d);
        found = true;
      }
    }
    if (!found)
      throw DeviceError("no OpenCL device matches '" + selector +
                            "' (expected <platform substring>[:<device index or name substring>]); devices present:" +
                            device_list(),
                        CL_DEVICE_NOT_FOUND);
  }

  cl_int status = CL_SUCCESS;
  impl_->context = cl::Context(impl_->device, nullptr, nullptr, nullptr, &status);
  detail::check(status, "creating an OpenCL context on " + impl_->info.device);
  impl_->queue = cl::CommandQueue(impl_->context, impl_->device, 0, &status);
  detail::check(status, "creating a command queue on " + impl_->info.device);
}

Context::~Context() = default;
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;

const DeviceInfo& Context::device() const { return impl_->info; }
double Context::build_seconds() const { return impl_->build_seconds; }

void Context::set_build_listener(std::function<void(const BuildEvent&)> listener) {
  impl_->build_listener = std::move(listener);
}

void Context::Impl::announce_build(const std::string& what, bool finished, double seconds) noexcept {
  if (!build_listener) return;
  try {
    build_listener(BuildEvent{what, finished, seconds});
  } catch (...) {
    // A listener's failure (a closed log, say) must not fail the build it was told of.
  }
}

void* Context::native_context() const { return impl_->context(); }
void* Context::native_device() const { return impl_->device(); }
void* Context::native_queue() const { return impl_->queue(); }

void* Context::native_program(const std::string& name, const std::vector<std::string>& sources,
                              const std::string& options) {
  if (name.empty()) throw InvalidArgument("a program of your own needs a name (the key it is kept under)");
  if (sources.empty()) throw InvalidArgument("the program " + name + " has no sources");
  // Kept apart from the library's own programs, which are keyed by their file names.
  return impl_->build("native:" + name, name, sources, options)();
}

Context::Impl::~Impl() = default;

const cl::Program& Context::Impl::program(const KernelSource& source, const std::string& options,
                                          const std::vector<const KernelSource*>& headers) {
  std::string name = source.name;
  for (auto it = headers.rbegin(); it != headers.rend(); ++it) name = std::string((*it)->name) + "+" + name;
  std::vector<std::string> sources{kernels::common_clh.text};
  for (const KernelSource* header : headers) sources.emplace_back(header->text);
  sources.emplace_back(source.text);
  return build(name, name, sources, options);
}

const cl::Program& Context::Impl::build(const std::string& key, const std::string& name,
                                        const std::vector<std::string>& sources, const std::string& options) {
  std::string cache_key = key + "|" + options;
  auto it = programs_.find(cache_key);
  if (it != programs_.end()) return it->second;

  const std::string what = "OpenCL program " + name;
  announce_build(what, false, 0.0);
  auto start = std::chrono::steady_clock::now();
  cl::Program::Sources texts(sources.begin(), sources.end());
  cl_int status = CL_SUCCESS;
  cl::Program program(context, texts, &status);
  detail::check(status, "creating the OpenCL program " + name);
  std::string all_options = "-cl-std=CL1.2 " + options;
  {
    // The compiler's notes on a program that builds ("4 warnings generated.") are not the
    // user's concern; a failed build's are in the log of the error below.
    detail::QuietStderr quiet;
    status = program.build(std::vector<cl::Device>{device}, all_options.c_str());
  }
  if (status != CL_SUCCESS) {
    std::string log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device);
    throw DeviceError("building OpenCL program " + name + " (" + options + ") for " + info.device +
                          " failed: " + detail::status_name(status) + "\nbuild log:\n" + log,
                      status, log);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  build_seconds += seconds;
  announce_build(what, true, seconds);
  return programs_.emplace(cache_key, std::move(program)).first->second;
}

cl::Kernel Context::Impl::kernel(const KernelSource& source, const std::string& options,
                                 const char* kernel_name, const std::vector<const KernelSource*>& headers) {
  cl_int status = CL_SUCCESS;
  cl::Kernel k(program(source, options, headers), kernel_name, &status);
  detail::check(status, std::string("creating kernel ") + kernel_name);
  return k;
}

cl::Buffer Context::Impl::buffer(cl_mem_flags flags, std::size_t bytes, const std::string& what,
                                 const void* host) {
  return detail::device_buffer(context, info, flags, bytes, what, host);
}

}  // namespace bccspline
