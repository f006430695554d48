// Resampling by ideal low-passes in the frequency domain, checked against plane waves whose
// samples are known exactly and against a plain double-precision DFT written out here.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include "device/context_impl.hpp"
#include "reconstruct/resample_detail.hpp"
#include "bccspline/advanced/fft_length.hpp"
#include "support.hpp"

using namespace bccspline;
using cd = std::complex<double>;

namespace {

// A plane wave a·cos(2π s·n/N + φ) in source-sample units n = (x − origin)/H over the grid N:
// periodic on the grid, and of frequency ω_i = 2π s_i/(N_i H).
struct Wave {
  std::array<int, 3> s;
  double amplitude, phase;
};

double waves_at(const std::vector<Wave>& waves, const std::array<int, 3>& grid, const std::array<double, 3>& n) {
  double sum = 0;
  for (const Wave& w : waves) {
    double t = w.phase;
    for (int a = 0; a < 3; ++a) t += 2 * M_PI * w.s[a] * n[a] / grid[a];
    sum += w.amplitude * std::cos(t);
  }
  return sum;
}

const std::array<double, 3> kOrigin{-1.0, 0.25, 2.0};
const double kSpacing = 0.5;

Volume sample_waves(const std::array<int, 3>& dims, const std::array<int, 3>& period, const std::vector<Wave>& waves) {
  return Volume::sample(Lattice::cc, dims, kSpacing, kOrigin, [&](double x, double y, double z) {
    return waves_at(waves, period, {(x - kOrigin[0]) / kSpacing, (y - kOrigin[1]) / kSpacing, (z - kOrigin[2]) / kSpacing});
  });
}

Volume random_cc(const std::array<int, 3>& dims, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  return Volume::sample(Lattice::cc, dims, kSpacing, kOrigin, [&](double, double, double) { return u(rng); });
}

// Largest |a − b| over the samples, and the largest |b|.
double max_difference(const Volume& a, const std::function<double(int, int, int, int)>& expected, double* scale) {
  double worst = 0, biggest = 0;
  for (int s = 0; s < a.sublattices(); ++s)
    for (int k = 0; k < a.dims[2]; ++k)
      for (int j = 0; j < a.dims[1]; ++j)
        for (int i = 0; i < a.dims[0]; ++i) {
          double e = expected(s, i, j, k);
          worst = std::max(worst, std::abs(a.samples[a.index(s, i, j, k)] - e));
          biggest = std::max(biggest, std::abs(e));
        }
  if (scale) *scale = biggest;
  return worst;
}

// --- A plain reference: mirror padding, direct DFT along each axis, in double precision. ----

bool radices_2_to_13(int n) {
  for (int p : {2, 3, 5, 7, 11, 13})
    while (n % p == 0) n /= p;
  return n == 1;
}

struct Grid {
  std::array<int, 3> P;
  std::vector<cd> v;
  cd& at(int i, int j, int k) { return v[(static_cast<std::size_t>(k) * P[1] + j) * P[0] + i]; }
};

Grid padded_grid(const Volume& cc) {
  Grid g;
  for (int a = 0; a < 3; ++a) {
    g.P[a] = cc.dims[a];
    while (!radices_2_to_13(g.P[a])) ++g.P[a];
  }
  g.v.resize(static_cast<std::size_t>(g.P[0]) * g.P[1] * g.P[2]);
  auto mirror = [](int n, int L) { return n < L ? n : 2 * (L - 1) - n; };
  for (int k = 0; k < g.P[2]; ++k)
    for (int j = 0; j < g.P[1]; ++j)
      for (int i = 0; i < g.P[0]; ++i)
        g.at(i, j, k) = cc.samples[cc.index(0, mirror(i, cc.dims[0]), mirror(j, cc.dims[1]), mirror(k, cc.dims[2]))];
  return g;
}

// In place, along every axis: Σ_n f(n) e^{sign·2πi m n/P}, no scaling.
void direct_dft(Grid& g, int sign) {
  for (int a = 0; a < 3; ++a) {
    const int L = g.P[a];
    std::vector<cd> line(L), out(L);
    std::array<int, 3> other{g.P[0], g.P[1], g.P[2]};
    other[a] = 1;
    for (int c = 0; c < other[2]; ++c)
      for (int b = 0; b < other[1]; ++b)
        for (int e = 0; e < other[0]; ++e) {
          auto node = [&](int n) -> cd& {
            std::array<int, 3> x{e, b, c};
            x[a] = n;
            return g.at(x[0], x[1], x[2]);
          };
          for (int n = 0; n < L; ++n) line[n] = node(n);
          for (int m = 0; m < L; ++m) {
            cd sum = 0;
            for (int n = 0; n < L; ++n) sum += line[n] * std::polar(1.0, sign * 2 * M_PI * double(m) * n / L);
            out[m] = sum;
          }
          for (int n = 0; n < L; ++n) node(n) = out[n];
        }
  }
}

int signed_bin(int m, int P) { return 2 * m <= P ? m : m - P; }

bool in_fcc_cell(const std::array<int, 3>& m, const std::array<int, 3>& P, int factor) {
  double nu[3];
  for (int a = 0; a < 3; ++a) nu[a] = std::abs(double(signed_bin(m[a], P[a]))) / P[a];
  return factor * (nu[0] + nu[1]) <= 1 + 1e-12 && factor * (nu[0] + nu[2]) <= 1 + 1e-12 &&
         factor * (nu[1] + nu[2]) <= 1 + 1e-12;
}

}  // namespace

TEST_CASE("3D FFT plans of non-power-of-two sizes agree with a direct DFT, both ways, unscaled", "[resample][fft]") {
  Context::Impl& cl = detail::impl_of(testing::context());
  const std::array<int, 3> dims{12, 10, 14};
  Grid g{dims, std::vector<cd>(12 * 10 * 14)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (cd& z : g.v) z = {u(rng), u(rng)};
  std::vector<float> data(g.v.size() * 2);
  for (std::size_t n = 0; n < g.v.size(); ++n) {
    data[2 * n] = static_cast<float>(g.v[n].real());
    data[2 * n + 1] = static_cast<float>(g.v[n].imag());
  }
  cl::Buffer buffer = cl.buffer(CL_MEM_READ_WRITE, data.size() * sizeof(float), "test grid", data.data());
  detail::FftPlan& plan = cl.fft_plan(dims);
  CHECK(&plan == &cl.fft_plan(dims));  // baked once
  auto compare = [&](const Grid& expected) {
    std::vector<float> got(data.size());
    REQUIRE(cl.queue.enqueueReadBuffer(buffer, CL_TRUE, 0, got.size() * sizeof(float), got.data()) == CL_SUCCESS);
    double worst = 0, biggest = 0;
    for (std::size_t n = 0; n < expected.v.size(); ++n) {
      worst = std::max(worst, std::abs(cd(got[2 * n], got[2 * n + 1]) - expected.v[n]));
      biggest = std::max(biggest, std::abs(expected.v[n]));
    }
    CHECK(worst < 2e-6 * biggest);
  };
  Grid forward = g;
  direct_dft(forward, -1);
  plan.forward(cl.queue, buffer);
  compare(forward);
  Grid back = forward;
  direct_dft(back, +1);  // = N·g
  plan.backward(cl.queue, buffer);
  compare(back);
  CHECK(std::abs(back.v[5] - 1680.0 * g.v[5]) < 1e-9 * 1680);

  CHECK(detail::fft_length_supported(182));
  CHECK(detail::fft_length_supported(220));
  CHECK(!detail::fft_length_supported(181));
  CHECK(!detail::fft_length_supported(217));
  CHECK(detail::fft_length_at_least(181) == 182);
  CHECK(detail::fft_length_at_least(217) == 220);
  CHECK(detail::fft_length_at_least(19) == 20);
  CHECK(fft_length_at_least(181) == 182);  // the public form, which bccspline.dask pads with
  CHECK(fft_length_at_least(0) == 1);
  CHECK(detail::padded_dims({181, 217, 181}) == std::array<int, 3>{182, 220, 182});
  CHECK_THROWS_MATCHES(cl.fft_plan({17, 8, 8}), InvalidArgument, testing::Says(Catch::Contains("cannot transform length 17")));
}

TEST_CASE("batches of Hermitian-to-real line transforms agree with a direct sum, unscaled", "[fft]") {
  Context::Impl& cl = detail::impl_of(testing::context());
  for (int length : {12, 16}) {
    INFO(length);
    const int lines = 7, half = length / 2;
    std::mt19937 rng(length);
    std::uniform_real_distribution<double> u(-1, 1);
    // Half-spectra F(0 … L/2) of real lines: F(0) and F(L/2) real, the rest any complex number.
    std::vector<cd> spectra(static_cast<std::size_t>(lines) * (half + 1));
    for (int l = 0; l < lines; ++l)
      for (int k = 0; k <= half; ++k)
        spectra[l * (half + 1) + k] = {u(rng), (k == 0 || k == half) ? 0.0 : u(rng)};
    std::vector<float> packed;
    for (const cd& z : spectra) {
      packed.push_back(static_cast<float>(z.real()));
      packed.push_back(static_cast<float>(z.imag()));
    }
    cl::Buffer in = cl.buffer(CL_MEM_READ_WRITE, packed.size() * sizeof(float), "test half-spectra", packed.data());
    cl::Buffer out = cl.buffer(CL_MEM_READ_WRITE, static_cast<std::size_t>(lines) * length * sizeof(float), "test lines");
    detail::FftPlan& plan = cl.fft_line_plan(length, lines);
    CHECK(&plan == &cl.fft_line_plan(length, lines));  // baked once
    plan.backward(cl.queue, in, out);
    std::vector<float> got(static_cast<std::size_t>(lines) * length);
    REQUIRE(cl.queue.enqueueReadBuffer(out, CL_TRUE, 0, got.size() * sizeof(float), got.data()) == CL_SUCCESS);
    double worst = 0.0;
    for (int l = 0; l < lines; ++l)
      for (int n = 0; n < length; ++n) {
        // f(n) = Σ_{k=0}^{L−1} F(k) e^{2πikn/L} with F(L − k) = F(k)*.
        cd sum = 0.0;
        for (int k = 0; k < length; ++k) {
          cd F = k <= half ? spectra[l * (half + 1) + k] : std::conj(spectra[l * (half + 1) + length - k]);
          sum += F * std::polar(1.0, 2.0 * M_PI * k * n / length);
        }
        worst = std::max(worst, std::abs(got[l * length + n] - sum.real()));
      }
    CHECK(worst < 1e-5 * length);
  }
  CHECK_THROWS_MATCHES(cl.fft_line_plan(17, 3), InvalidArgument, testing::Says(Catch::Contains("of even length")));
}

TEST_CASE("the FCC pass-band kernel matches a plain evaluation of the rhombic dodecahedron", "[resample]") {
  for (auto [P, factor] : {std::pair<std::array<int, 3>, int>{{24, 20, 18}, 2}, {{16, 16, 16}, 4}, {{15, 21, 10}, 2}}) {
    std::vector<float> weights = detail::fcc_passband(testing::context(), P, factor);
    std::size_t mismatches = 0, inside = 0, boundary = 0;
    for (int k = 0; k < P[2]; ++k)
      for (int j = 0; j < P[1]; ++j)
        for (int i = 0; i < P[0]; ++i) {
          bool expected = in_fcc_cell({i, j, k}, P, factor);
          float w = weights[(static_cast<std::size_t>(k) * P[1] + j) * P[0] + i];
          if (w != (expected ? 1.0f : 0.0f)) ++mismatches;
          inside += expected;
          // Bins exactly on a face: factor·(|ν_i| + |ν_j|) = 1 for some pair.
          double nu[3] = {std::abs(double(signed_bin(i, P[0]))) / P[0], std::abs(double(signed_bin(j, P[1]))) / P[1],
                          std::abs(double(signed_bin(k, P[2]))) / P[2]};
          if (expected && (std::abs(factor * (nu[0] + nu[1]) - 1) < 1e-12 ||
                           std::abs(factor * (nu[0] + nu[2]) - 1) < 1e-12 ||
                           std::abs(factor * (nu[1] + nu[2]) - 1) < 1e-12))
            ++boundary;
        }
    INFO("grid " << P[0] << "×" << P[1] << "×" << P[2] << ", factor " << factor);
    CHECK(mismatches == 0);
    CHECK(inside > 0);
    if (factor == 4) CHECK(boundary > 0);  // 16/4: the faces go through bins, and are kept
  }
}

TEST_CASE("downsample_to_bcc: plane waves inside the FCC cell pass unchanged, those outside vanish", "[resample]") {
  const std::array<int, 3> N{24, 20, 18};
  const std::vector<Wave> inside{{{2, 3, 1}, 1.0, 0.3}, {{-5, 1, 2}, 0.5, -1.1}, {{0, 0, 4}, 0.25, 2.0}, {{0, 0, 0}, 0.7, 0}};
  // On the boundary, 2(6/24 + 5/20) = 1: kept with weight 1 (a choice; see resample.hpp).
  // So is the vertex (12, 0, 0), ω = (π/H, 0, 0), the source's own Nyquist frequency.
  const std::vector<Wave> boundary{{{6, 5, 0}, 0.8, 0.4}, {{12, 0, 0}, 0.4, 0}};
  const std::vector<Wave> outside{{{8, 6, 1}, 1.0, 0.2}, {{0, 6, 5}, 0.6, 1.0}, {{10, 2, 0}, 0.4, 0}};
  std::vector<Wave> all = inside;
  all.insert(all.end(), boundary.begin(), boundary.end());
  all.insert(all.end(), outside.begin(), outside.end());
  std::vector<Wave> kept = inside;
  kept.insert(kept.end(), boundary.begin(), boundary.end());

  Volume bcc = downsample_to_bcc(testing::context(), sample_waves(N, N, all));
  CHECK(bcc.lattice == Lattice::bcc);
  CHECK(bcc.dims == std::array<int, 3>{12, 10, 9});
  CHECK(bcc.spacing == 2 * kSpacing);
  CHECK(bcc.origin == kOrigin);
  auto at_bcc = [&](const std::vector<Wave>& waves) {
    return [&, waves](int s, int i, int j, int k) {
      auto p = bcc.position(s, i, j, k);
      return waves_at(waves, N, {(p[0] - kOrigin[0]) / kSpacing, (p[1] - kOrigin[1]) / kSpacing, (p[2] - kOrigin[2]) / kSpacing});
    };
  };
  double scale = 0;
  double error = max_difference(bcc, at_bcc(kept), &scale);
  CHECK(error < 1e-5 * scale);
  // The waves left out really were there at the BCC points.
  CHECK(max_difference(bcc, at_bcc(all), nullptr) > 0.3);

  Volume gone = downsample_to_bcc(testing::context(), sample_waves(N, N, outside));
  CHECK(max_difference(gone, [](int, int, int, int) { return 0.0; }, nullptr) < 1e-5);

  // Factor 4: h = 4H, band 4(|ν_i| + |ν_j|) ≤ 1; (2, 2, 0) on 24×20 is 4(1/12 + 1/10) < 1.
  const std::vector<Wave> slow{{{2, 2, 0}, 1.0, 0.5}, {{0, 1, 1}, 0.5, 0}};
  const std::vector<Wave> fast{{{4, 3, 0}, 1.0, 0}};  // 4(4/24 + 3/20) > 1
  std::vector<Wave> both = slow;
  both.insert(both.end(), fast.begin(), fast.end());
  Volume coarse = downsample_to_bcc(testing::context(), sample_waves(N, N, both), 4);
  CHECK(coarse.dims == std::array<int, 3>{6, 5, 4});
  CHECK(coarse.spacing == 4 * kSpacing);
  auto at_coarse = [&](int s, int i, int j, int k) {
    auto p = coarse.position(s, i, j, k);
    return waves_at(slow, N, {(p[0] - kOrigin[0]) / kSpacing, (p[1] - kOrigin[1]) / kSpacing, (p[2] - kOrigin[2]) / kSpacing});
  };
  error = max_difference(coarse, at_coarse, &scale);
  CHECK(error < 1e-5 * scale);
}

TEST_CASE("downsample_to_bcc agrees with a plain DFT pipeline, the padding path included", "[resample]") {
  // 19 has no radix clFFT knows: it is mirrored to 20. 10 and 8 are transformed as they are.
  for (const std::array<int, 3>& dims : {std::array<int, 3>{10, 19, 8}, std::array<int, 3>{12, 10, 14}}) {
    Volume cc = random_cc(dims, 11);
    Volume bcc = downsample_to_bcc(testing::context(), cc);
    REQUIRE(bcc.dims == std::array<int, 3>{dims[0] / 2, dims[1] / 2, dims[2] / 2});
    Grid g = padded_grid(cc);
    direct_dft(g, -1);
    for (int k = 0; k < g.P[2]; ++k)
      for (int j = 0; j < g.P[1]; ++j)
        for (int i = 0; i < g.P[0]; ++i)
          if (!in_fcc_cell({i, j, k}, g.P, 2)) g.at(i, j, k) = 0;
    direct_dft(g, +1);
    const double n = double(g.P[0]) * g.P[1] * g.P[2];
    double scale = 0;
    double error = max_difference(bcc, [&](int s, int i, int j, int k) {
      return g.at(2 * i + s, 2 * j + s, 2 * k + s).real() / n;
    }, &scale);
    INFO("dims " << dims[0] << "×" << dims[1] << "×" << dims[2]);
    CHECK(error < 1e-5 * scale);
  }
}

TEST_CASE("padding mirrors about the last sample: a wave symmetric about it comes through exactly", "[resample]") {
  // Along y, 19 samples padded to 20 by y[19] = y[17]: cos(2π·3(j − 18)/20) is symmetric about
  // j = 18, so the padded data are exactly one period of it (zero, edge or periodic padding
  // would not be).
  const std::array<int, 3> dims{20, 19, 16};
  auto f = [&](double i, double j, double k) {
    return std::cos(2 * M_PI * 3 * (j - 18) / 20) + 0.5 * std::cos(2 * M_PI * (2 * i / 20 + k / 16) + 0.7);
  };
  Volume cc = Volume::sample(Lattice::cc, dims, kSpacing, kOrigin, [&](double x, double y, double z) {
    return f((x - kOrigin[0]) / kSpacing, (y - kOrigin[1]) / kSpacing, (z - kOrigin[2]) / kSpacing);
  });
  Volume bcc = downsample_to_bcc(testing::context(), cc);
  CHECK(bcc.dims == std::array<int, 3>{10, 9, 8});
  double scale = 0;
  double error = max_difference(bcc, [&](int s, int i, int j, int k) {
    return f(2 * i + s, 2 * j + s, 2 * k + s);
  }, &scale);
  CHECK(error < 1e-5 * scale);
}

TEST_CASE("resample_cc: band-limited signals at their exact samples, at any ratio", "[resample]") {
  const std::array<int, 3> N{24, 20, 18};
  SECTION("ratio 1.63: the target points fall between source samples") {
    // r = mean(24/15, 20/12, 18/11) = 1.6343; band |s_a| ≤ N_a/(2r): 7.34, 6.12, 5.51.
    const std::vector<Wave> inside{{{2, 3, 1}, 1.0, 0.3}, {{-5, 1, 2}, 0.5, -1.1}, {{7, -6, 5}, 0.3, 0.9}, {{0, 0, 0}, 0.2, 0}};
    const std::vector<Wave> outside{{{8, 0, 0}, 1.0, 0.2}, {{0, 7, 1}, 0.5, 0}, {{1, 1, 6}, 0.5, 0.4}};
    std::vector<Wave> all = inside;
    all.insert(all.end(), outside.begin(), outside.end());
    Volume out = resample_cc(testing::context(), sample_waves(N, N, all), {15, 12, 11});
    const double r = (24.0 / 15 + 20.0 / 12 + 18.0 / 11) / 3;
    CHECK(out.lattice == Lattice::cc);
    CHECK(out.dims == std::array<int, 3>{15, 12, 11});
    CHECK(out.spacing == Approx(kSpacing * r).epsilon(1e-12));
    CHECK(out.origin == kOrigin);
    double scale = 0;
    double error = max_difference(out, [&](int, int i, int j, int k) { return waves_at(inside, N, {i * r, j * r, k * r}); }, &scale);
    CHECK(error < 1e-5 * scale);
    CHECK(max_difference(out, [&](int, int i, int j, int k) { return waves_at(all, N, {i * r, j * r, k * r}); }, nullptr) > 0.3);
  }
  SECTION("ratio 2: every other sample; the new Nyquist frequency is kept (closed band)") {
    const std::vector<Wave> inside{{{6, 5, 0}, 1.0, 0.0}, {{-3, 2, 4}, 0.5, 0.6}};  // 6 = 24/4: on the edge
    const std::vector<Wave> outside{{{7, 0, 0}, 1.0, 0.1}};
    std::vector<Wave> all = inside;
    all.insert(all.end(), outside.begin(), outside.end());
    Volume out = resample_cc(testing::context(), sample_waves(N, N, all), {12, 10, 9});
    CHECK(out.spacing == 2 * kSpacing);
    double scale = 0;
    double error = max_difference(out, [&](int, int i, int j, int k) { return waves_at(inside, N, {2.0 * i, 2.0 * j, 2.0 * k}); }, &scale);
    CHECK(error < 1e-5 * scale);
  }
  SECTION("the same size is the identity (the Nyquist bin split evenly)") {
    Volume cc = random_cc(N, 3);
    Volume out = resample_cc(testing::context(), cc, N);
    CHECK(out.spacing == kSpacing);
    CHECK(max_difference(out, [&](int, int i, int j, int k) { return cc.samples[cc.index(0, i, j, k)]; }, nullptr) < 1e-5);
  }
}

TEST_CASE("resample_cc agrees with a plain DFT evaluated at the target points, padding included", "[resample]") {
  const std::array<int, 3> dims{10, 19, 8}, target{6, 11, 5};
  Volume cc = random_cc(dims, 5);
  Volume out = resample_cc(testing::context(), cc, target);
  const double r = (10.0 / 6 + 19.0 / 11 + 8.0 / 5) / 3;
  Grid g = padded_grid(cc);
  direct_dft(g, -1);
  const double n = double(g.P[0]) * g.P[1] * g.P[2];
  double scale = 0;
  double error = max_difference(out, [&](int, int i, int j, int k) {
    cd sum = 0;
    for (int c = 0; c < g.P[2]; ++c)
      for (int b = 0; b < g.P[1]; ++b)
        for (int a = 0; a < g.P[0]; ++a) {
          std::array<int, 3> s{signed_bin(a, g.P[0]), signed_bin(b, g.P[1]), signed_bin(c, g.P[2])};
          bool in = true;
          for (int d = 0; d < 3; ++d) in = in && std::abs(s[d]) <= g.P[d] / (2 * r);
          if (!in) continue;
          double t = 2 * M_PI * (s[0] * i * r / g.P[0] + s[1] * j * r / g.P[1] + s[2] * k * r / g.P[2]);
          sum += g.at(a, b, c) * std::polar(1.0, t);
        }
    return sum.real() / n;
  }, &scale);
  CHECK(error < 1e-5 * scale);
}

TEST_CASE("resampling refuses bad input with a message naming the problem", "[resample][errors]") {
  Context& c = testing::context();
  Volume cc = random_cc({12, 10, 8}, 1);
  Volume bcc = Volume::sample(Lattice::bcc, {6, 6, 6}, 1.0, {0, 0, 0}, [](double, double, double) { return 1.0; });
  CHECK_THROWS_MATCHES(downsample_to_bcc(c, bcc), InvalidArgument, testing::Says(Catch::Contains("needs a CC volume") && Catch::Contains("BCC")));
  CHECK_THROWS_MATCHES(resample_cc(c, bcc, {3, 3, 3}), InvalidArgument, testing::Says(Catch::Contains("needs a CC volume")));
  CHECK_THROWS_MATCHES(downsample_to_bcc(c, cc, 3), InvalidArgument, testing::Says(Catch::Contains("must be even") && Catch::Contains("got 3")));
  CHECK_THROWS_MATCHES(downsample_to_bcc(c, cc, 0), InvalidArgument, testing::Says(Catch::Contains("must be even")));
  CHECK_THROWS_MATCHES(downsample_to_bcc(c, cc, -2), InvalidArgument, testing::Says(Catch::Contains("must be even")));
  CHECK_THROWS_MATCHES(downsample_to_bcc(c, cc, 6), InvalidArgument, testing::Says(Catch::Contains("factor 6 leaves 1 sample(s) along y")));
  CHECK_THROWS_MATCHES(resample_cc(c, cc, {6, 5, 3}), InvalidArgument, testing::Says(Catch::Contains("does not share one spacing")));
  CHECK_THROWS_MATCHES(resample_cc(c, cc, {6, 0, 4}), InvalidArgument, testing::Says(Catch::Contains("must be positive")));
  Volume flat = random_cc({12, 1, 8}, 2);
  CHECK_THROWS_MATCHES(resample_cc(c, flat, {6, 1, 4}), InvalidArgument, testing::Says(Catch::Contains("at least 2 samples along each axis")));
  Volume broken = cc;
  broken.samples.pop_back();
  CHECK_THROWS_MATCHES(downsample_to_bcc(c, broken), InvalidArgument, testing::Says(Catch::Contains("samples but its dimensions need")));
}
