// ParallelFor and ParallelForInOrder (design/parallel_for.hpp): every index runs exactly once
// whatever the thread count, the in-order variant hands indices out in the order given, and an
// exception thrown on a worker thread reaches the caller instead of terminating the process.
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

TEST_CASE("ParallelForInOrder rethrows a worker's exception after the join") {
  const std::vector<int> order{0, 1, 2, 3, 4, 5};
  for (int threads : {1, 2, 4}) {
    INFO(threads << " thread(s)");
    std::atomic<int> ran{0};
    CHECK_THROWS_WITH(ParallelForInOrder(order, threads,
                                         [&](int i) {
                                           ++ran;
                                           if (i == 3) throw std::runtime_error("run 3 failed");
                                         }),
                      "run 3 failed");
    // Index 3 ran; a thread that threw stops handing out more, so not every index need have run.
    CHECK(ran >= 1);
    CHECK(ran <= 6);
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
