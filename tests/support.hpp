#pragma once
#include <catch2/catch.hpp>

#include <array>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <random>
#include <vector>

#include "bccspline/study.hpp"

namespace bccspline::testing {

// One context per test process: programs are built once and shared by the test cases.
inline Context& context() {
  static Context c;
  return c;
}

// Points BCCSPLINE_CACHE_DIR at a fresh folder for the life of the object, then restores the
// variable and removes the folder (ctest runs the suite with the cache off).
class TemporaryCacheFolder {
 public:
  TemporaryCacheFolder() {
    if (const char* old = std::getenv("BCCSPLINE_CACHE_DIR")) saved_ = old;
    std::random_device entropy;
    dir_ = std::filesystem::temp_directory_path() / ("bccspline-cache-test-" + std::to_string(entropy()));
    std::filesystem::create_directories(dir_);
    setenv("BCCSPLINE_CACHE_DIR", dir_.c_str(), 1);
  }
  ~TemporaryCacheFolder() {
    if (saved_.empty())
      unsetenv("BCCSPLINE_CACHE_DIR");
    else
      setenv("BCCSPLINE_CACHE_DIR", saved_.c_str(), 1);
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  const std::filesystem::path& dir() const { return dir_; }
  std::size_t files() const {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()));
  }

 private:
  std::string saved_;
  std::filesystem::path dir_;
};

// Matches an exception whose message satisfies a string matcher, for
//   CHECK_THROWS_MATCHES(expr, bccspline::FileError, testing::Says(Catch::Contains("...")))
// which checks the error's type and its message in one evaluation of expr.
class MessageMatcher : public Catch::MatcherBase<std::exception> {
 public:
  explicit MessageMatcher(const Catch::MatcherBase<std::string>& message) : message_(message) {}
  bool match(const std::exception& e) const override { return message_.match(e.what()); }
  std::string describe() const override { return "has a message that " + message_.toString(); }

 private:
  const Catch::MatcherBase<std::string>& message_;
};
inline MessageMatcher Says(const Catch::MatcherBase<std::string>& message) { return MessageMatcher(message); }

inline std::vector<Point> random_points(std::size_t n, float lo, float hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<Point> p(n);
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

inline std::array<double, 3> to_double(const Point& p) { return {p[0], p[1], p[2]}; }

// Samples uniform in [0, 1) on a small volume of `lattice` (12×10×11, h = 0.25), the same for
// the same seed.
inline Volume random_volume(Lattice lattice, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Volume::sample(lattice, {12, 10, 11}, 0.25, {-1.2, -1.0, -0.8}, [&](double, double, double) { return u(rng); });
}

// Every sample's position (as float) and value: where an interpolating f̃ must meet the data.
inline void every_sample(const Volume& v, std::vector<Point>& points, std::vector<double>& expected) {
  for (int s = 0; s < v.sublattices(); ++s)
    for (int k = 0; k < v.dims[2]; ++k)
      for (int j = 0; j < v.dims[1]; ++j)
        for (int i = 0; i < v.dims[0]; ++i) {
          auto p = v.position(s, i, j, k);
          points.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
          expected.push_back(v.samples[v.index(s, i, j, k)]);
        }
}

// The sample index that index i of sub-lattice s reads beyond the faces of an axis of n samples:
// the mirror extension (docs/mathematics.md, "Beyond the faces"), written independently of the
// library's as repeated reflections of the half position q = 2i + s about 0 and the top plane.
inline int mirrored(int i, int s, int n, Lattice lattice) {
  const int top = lattice == Lattice::bcc ? 2 * n - 1 : 2 * n - 2;
  if (top == 0) return 0;
  int q = 2 * i + s;
  while (q < 0 || q > top) q = q < 0 ? -q : 2 * top - q;
  return (q - s) / 2;
}

}  // namespace bccspline::testing
