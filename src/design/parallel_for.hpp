#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace tachopll {

namespace parallel_detail {

/// The exception of the lowest position that threw, kept across threads: every lower position
/// has been handed out (ParallelForInOrder) or runs on a thread that goes on (ParallelFor), so it
/// is the one a sequential loop would have thrown.
class FirstFailure {
 public:
  void Record(int position) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (position < position_) {
      position_ = position;
      error_ = std::current_exception();
    }
  }
  void RethrowIfAny() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  int position_{std::numeric_limits<int>::max()};
  std::exception_ptr error_;
};

}  // namespace parallel_detail

/// Runs fn(i) for i in [0, n) on `threads` threads (i, i + threads, … on each). The caller stores
/// each result at index i, so the outcome does not depend on the scheduling. An exception stops
/// the thread it was thrown on; the others finish theirs, and the lowest index's exception is
/// rethrown after the join (a sequential loop's), not std::terminate.
template <typename Fn>
void ParallelFor(int n, int threads, Fn&& fn) {
  const int t = std::max(1, std::min(threads, n));
  parallel_detail::FirstFailure failure;
  const auto share = [&fn, &failure, t, n](int k) {
    for (int i = k; i < n; i += t) {
      try {
        fn(i);
      } catch (...) {
        failure.Record(i);
        return;
      }
    }
  };
  {
    // jthreads join when the vector goes, also when starting one of them throws.
    std::vector<std::jthread> pool;
    for (int k = 1; k < t; ++k) pool.emplace_back(share, k);
    share(0);
  }
  failure.RethrowIfAny();
}

/// Runs fn(order[0]), fn(order[1]), … on `threads` threads, each thread taking the next index as
/// it finishes one (for jobs of unequal size, given largest first: a thread that drew a short one
/// goes on to the next). As with ParallelFor the caller stores each result at its index, so the
/// outcome does not depend on which thread ran what. After an exception no further position is
/// handed out; those handed out finish, and the exception of the lowest position is rethrown
/// after the join.
template <typename Fn>
void ParallelForInOrder(const std::vector<int>& order, int threads, Fn&& fn) {
  const int n = static_cast<int>(order.size());
  const int t = std::max(1, std::min(threads, n));
  if (t == 1) {
    for (int i : order) fn(i);
    return;
  }
  std::atomic<int> next{0};
  parallel_detail::FirstFailure failure;
  const auto work = [&] {
    for (int k = next.fetch_add(1); k < n; k = next.fetch_add(1)) {
      try {
        fn(order[static_cast<size_t>(k)]);
      } catch (...) {
        failure.Record(k);
        next = n;
        return;
      }
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int k = 1; k < t; ++k) pool.emplace_back(work);
    work();
  }
  failure.RethrowIfAny();
}

}  // namespace tachopll
