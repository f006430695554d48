#pragma once
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace bccspline::detail {

// Calls fn(i) for i = 0 … n − 1 on all cores (at most 8 threads), interleaved (worker w takes
// w, w + W, …) so that items of growing cost are shared evenly. The first exception any fn
// throws (std::bad_alloc, under a memory limit) is thrown again in the caller once every worker
// has ended, the other workers skipping what remains; a worker thread that cannot be started
// (too little memory for its stack) leaves its items to the caller.
template <class Fn>
void parallel_for(int n, Fn fn) {
  const int workers = static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
  if (workers == 1 || n <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::exception_ptr failure;
  std::mutex failure_lock;
  std::atomic<bool> failed{false};
  auto work = [&](int w) {
    try {
      for (int i = w; i < n && !failed.load(std::memory_order_relaxed); i += workers) fn(i);
    } catch (...) {
      std::lock_guard<std::mutex> hold(failure_lock);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  };
  const int wanted = std::min(workers, n);
  std::vector<std::thread> pool;
  pool.reserve(wanted);
  int started = 0;
  try {
    for (; started < wanted; ++started) pool.emplace_back(work, started);
  } catch (const std::system_error&) {
  }
  for (int w = started; w < wanted; ++w) work(w);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace bccspline::detail
