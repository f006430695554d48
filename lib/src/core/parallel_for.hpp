#pragma once
#include <algorithm>
#include <thread>
#include <vector>

namespace bccspline::detail {

// Calls fn(i) for i = 0 … n − 1 on all cores (at most 8 threads), interleaved (worker w takes
// w, w + W, …) so that items of growing cost are shared evenly. fn must not throw.
template <class Fn>
void parallel_for(int n, Fn fn) {
  const int workers = static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
  if (workers == 1 || n <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::vector<std::thread> pool;
  for (int w = 0; w < std::min(workers, n); ++w)
    pool.emplace_back([&, w] {
      for (int i = w; i < n; i += workers) fn(i);
    });
  for (auto& t : pool) t.join();
}

}  // namespace bccspline::detail
