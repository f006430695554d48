#pragma once
#include <catch2/catch.hpp>

#include <array>
#include <exception>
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

}  // namespace bccspline::testing
