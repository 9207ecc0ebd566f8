#pragma once

#include <algorithm>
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

}  // namespace tachopll
