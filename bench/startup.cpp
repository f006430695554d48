#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "bccspline/error.hpp"
#include "bccspline/table.hpp"
#include "suites.hpp"
#include "timing.hpp"

namespace bccspline::bench {
namespace {

namespace fs = std::filesystem;

const char* const startup_filters[] = {"bcc1", "bcc3", "box-linear", "box-cubic"};

fs::path fresh_directory(const std::string& stem) {
  std::random_device entropy;
  fs::path dir = fs::temp_directory_path() / (stem + std::to_string(entropy()) + std::to_string(entropy()));
  fs::create_directories(dir);
  return dir;
}

// Wall seconds of this program run as a startup probe with the given environment additions.
double timed_probe(const std::string& selector, int resolution, const std::vector<std::string>& environment) {
  // /proc/self/exe rather than its target, which stops existing if the program is rebuilt
  // while it runs.
  const std::string self = "/proc/self/exe";
  std::string res = std::to_string(resolution);
  auto start = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid < 0) throw Error("fork failed for the startup probe");
  if (pid == 0) {
    for (const std::string& e : environment) putenv(const_cast<char*>(e.c_str()));
    execl(self.c_str(), self.c_str(), "--startup-probe", selector.c_str(), res.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  double s = seconds_since(start);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error("the startup probe failed");
  return s;
}

}  // namespace

int startup_probe(const std::string& selector, int resolution) {
  Context context(selector);
  for (const char* name : startup_filters) tabulate(context, Filter::parse(name), {resolution, TableMethod::automatic});
  return 0;
}

void startup_rows(Run& run) {
  if (!run.wants("startup/")) return;
  const int r = run.options.table_size;
  std::fprintf(stderr, "bccspline-bench: startup/cold, startup/warm\n");
  std::vector<double> cold, warm;
  for (int i = 0; i < run.options.repeats; ++i) {
    fs::path cache = fresh_directory("bccspline-bench-cache-");
    std::vector<std::string> env{"BCCSPLINE_CACHE_DIR=" + cache.string()};
    cold.push_back(timed_probe(run.selector, r, env));
    warm.push_back(timed_probe(run.selector, r, env));
    fs::remove_all(cache);
  }
  const std::string what = "a fresh process: context + tables of bcc1, bcc3, box-linear, box-cubic at R = " +
                           std::to_string(r);
  run.report.add({"startup/cold", run.device, median(cold), "s", std::nullopt, std::nullopt, {},
                  what + ", empty table cache"});
  run.report.add({"startup/warm", run.device, median(warm), "s", std::string("startup/cold"),
                  median(cold) / median(warm), {}, what + ", tables from the cache"});

  // The first start on a machine: no table cache and, for PoCL, no compiled-kernel cache (CI).
  // Left out of the smoke run, where it would be most of the time.
  if (run.options.smoke) return;
  std::fprintf(stderr, "bccspline-bench: startup/first\n");
  fs::path cache = fresh_directory("bccspline-bench-cache-"), pocl = fresh_directory("bccspline-bench-pocl-");
  double first = timed_probe(run.selector, r, {"BCCSPLINE_CACHE_DIR=" + cache.string(), "POCL_CACHE_DIR=" + pocl.string()});
  fs::remove_all(cache);
  fs::remove_all(pocl);
  run.report.add({"startup/first", run.device, first, "s", std::nullopt, std::nullopt, {},
                  what + ", empty table cache and empty PoCL kernel cache (one run)"});
}

}  // namespace bccspline::bench
