#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tachopll {

/// Runs fn(i) for i in [0, n) on `threads` threads (i, i + threads, … on each). The caller stores
/// each result at index i, so the outcome does not depend on the scheduling.
template <typename Fn>
void ParallelFor(int n, int threads, Fn&& fn) {
  const int t = std::max(1, std::min(threads, n));
  std::vector<std::thread> pool;
  for (int k = 1; k < t; ++k) {
    pool.emplace_back([&fn, k, t, n] {
      for (int i = k; i < n; i += t) fn(i);
    });
  }
  for (int i = 0; i < n; i += t) fn(i);
  for (std::thread& th : pool) th.join();
}

/// Runs fn(order[0]), fn(order[1]), … on `threads` threads, each thread taking the next index as
/// it finishes one (for jobs of unequal size, given largest first: a thread that drew a short one
/// goes on to the next). As with ParallelFor the caller stores each result at its index, so the
/// outcome does not depend on which thread ran what.
template <typename Fn>
void ParallelForInOrder(const std::vector<int>& order, int threads, Fn&& fn) {
  const int n = static_cast<int>(order.size());
  const int t = std::max(1, std::min(threads, n));
  if (t == 1) {
    for (int i : order) fn(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr failed;
  std::mutex failed_mutex;
  // An exception stops that thread's share (the others finish theirs) and is rethrown here after
  // the join, as a sequential loop would throw it, instead of terminating the process.
  const auto work = [&] {
    try {
      for (int k = next.fetch_add(1); k < n; k = next.fetch_add(1)) fn(order[static_cast<size_t>(k)]);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failed_mutex);
      if (!failed) failed = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
  if (failed) std::rethrow_exception(failed);
}

}  // namespace tachopll
