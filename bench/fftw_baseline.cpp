#include "fftw_baseline.hpp"

#include <fftw3.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "bccspline/error.hpp"
#include "timing.hpp"

namespace bccspline::bench {

namespace {

void use_threads(int threads) {
  static bool threads_ready = fftwf_init_threads() != 0;
  if (!threads_ready) throw Error("FFTW's threads could not be initialised");
  fftwf_plan_with_nthreads(threads);
}

// A smooth, even input like a spectrum (the figures do not depend on the values, but denormals
// or NaNs would).
float spectrum_like(std::size_t i) { return static_cast<float>(std::exp(-1e-6 * static_cast<double>(i % 4096))); }

// Median seconds of `repeats` executions of `plan`, each after fill(), one warm-up run first.
template <class Fill>
double time_plan(fftwf_plan plan, int repeats, Fill fill) {
  std::vector<double> t;
  for (int r = 0; r < repeats + 1; ++r) {
    fill();
    auto start = std::chrono::steady_clock::now();
    fftwf_execute(plan);
    if (r > 0) t.push_back(seconds_since(start));
  }
  return median(t);
}

}  // namespace

double fftw_backward_seconds(int n, int threads, int repeats) {
  use_threads(threads);
  const std::size_t count = static_cast<std::size_t>(n) * n * n;
  fftwf_complex* data = fftwf_alloc_complex(count);
  if (!data) throw Error("FFTW could not allocate the " + std::to_string(n) + "³ grid");
  fftwf_plan plan = fftwf_plan_dft_3d(n, n, n, data, data, FFTW_BACKWARD, FFTW_MEASURE);
  double s = time_plan(plan, repeats, [&] {
    for (std::size_t i = 0; i < count; ++i) {
      data[i][0] = spectrum_like(i);
      data[i][1] = 0.0f;
    }
  });
  fftwf_destroy_plan(plan);
  fftwf_free(data);
  return s;
}

double fftw_even_backward_seconds(int n, int threads, int repeats) {
  use_threads(threads);
  const int m = n / 2 + 1;
  const std::size_t count = static_cast<std::size_t>(m) * m * m;
  float* data = fftwf_alloc_real(count);
  if (!data) throw Error("FFTW could not allocate the " + std::to_string(m) + "³ octant");
  fftwf_plan plan = fftwf_plan_r2r_3d(m, m, m, data, data, FFTW_REDFT00, FFTW_REDFT00, FFTW_REDFT00, FFTW_MEASURE);
  double s = time_plan(plan, repeats, [&] {
    for (std::size_t i = 0; i < count; ++i) data[i] = spectrum_like(i);
  });
  fftwf_destroy_plan(plan);
  fftwf_free(data);
  return s;
}

}  // namespace bccspline::bench
