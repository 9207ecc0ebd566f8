// ParallelFor and ParallelForInOrder (design/parallel_for.hpp): every index runs exactly once
// whatever the thread count, the in-order variant hands indices out in the order given, and the
// exception a sequential loop would have thrown (the lowest position's) reaches the caller, also
// from a worker thread, instead of terminating the process.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "design/parallel_for.hpp"

namespace tachopll {

TEST_CASE("ParallelForInOrder runs every index once on 1 to 5 threads") {
  const std::vector<int> order{4, 0, 7, 2, 6, 1, 5, 3};
  for (int threads : {1, 2, 3, 5}) {
    INFO(threads << " thread(s)");
    std::vector<std::atomic<int>> hits(order.size());
    std::vector<int> result(order.size(), -1);
    ParallelForInOrder(order, threads, [&](int i) {
      ++hits[static_cast<size_t>(i)];
      result[static_cast<size_t>(i)] = i * i;
    });
    for (size_t i = 0; i < order.size(); ++i) {
      CHECK(hits[i] == 1);
      CHECK(result[i] == static_cast<int>(i * i));
    }
  }
}

TEST_CASE("ParallelForInOrder on one thread runs the indices in the order given") {
  const std::vector<int> order{3, 1, 2, 0};
  std::vector<int> seen;
  ParallelForInOrder(order, 1, [&](int i) { seen.push_back(i); });
  CHECK(seen == order);
  seen.clear();
  ParallelForInOrder({}, 2, [&](int i) { seen.push_back(i); });  // nothing to do, nothing run
  CHECK(seen.empty());
}

TEST_CASE("ParallelForInOrder rethrows the lowest position's exception, as a sequential loop would") {
  // Positions 2 and 4 (indices 5 and 1) throw: a sequential loop stops at position 2.
  const std::vector<int> order{0, 3, 5, 2, 1, 4};
  for (int threads : {1, 2, 4}) {
    INFO(threads << " thread(s)");
    for (int repeat = 0; repeat < 20; ++repeat) {
      std::vector<std::atomic<int>> hits(order.size());
      CHECK_THROWS_WITH(ParallelForInOrder(order, threads,
                                           [&](int i) {
                                             ++hits[static_cast<size_t>(i)];
                                             if (i == 5) throw std::runtime_error("index 5");
                                             if (i == 1) throw std::runtime_error("index 1");
                                           }),
                        "index 5");
      // The positions before the failing one all ran, and no index ran twice.
      CHECK(hits[0] == 1);
      CHECK(hits[3] == 1);
      CHECK(hits[5] == 1);
      for (const auto& h : hits) CHECK(h <= 1);
    }
  }
}

TEST_CASE("ParallelFor rethrows the lowest index's exception, after every other thread finished") {
  for (int threads : {1, 2, 3}) {
    INFO(threads << " thread(s)");
    for (int repeat = 0; repeat < 20; ++repeat) {
      std::vector<std::atomic<int>> hits(9);
      CHECK_THROWS_WITH(ParallelFor(9, threads,
                                    [&](int i) {
                                      ++hits[static_cast<size_t>(i)];
                                      if (i == 7) throw std::runtime_error("index 7");
                                      if (i == 4) throw std::runtime_error("index 4");
                                    }),
                        "index 4");
      // Every index below the lowest failure ran (a sequential loop's), none twice.
      for (int i = 0; i <= 4; ++i) CHECK(hits[static_cast<size_t>(i)] == 1);
      for (const auto& h : hits) CHECK(h <= 1);
    }
  }
}

TEST_CASE("ParallelFor runs every index once on 1 to 5 threads") {
  for (int threads : {1, 2, 3, 5}) {
    INFO(threads << " thread(s)");
    std::vector<std::atomic<int>> hits(7);
    ParallelFor(7, threads, [&](int i) { ++hits[static_cast<size_t>(i)]; });
    for (const auto& h : hits) CHECK(h == 1);
  }
}

}  // namespace tachopll
