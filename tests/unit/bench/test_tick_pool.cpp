// TickPool (tools/runner/tick_pool.hpp): every job once per run, on the
// threads asked for, the first exception handed back after all finished.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "tools/runner/tick_pool.hpp"

using dvlc::tools::TickPool;

TEST(TickPool, EveryJobExactlyOnceOverManyRuns) {
  TickPool pool(3);
  EXPECT_EQ(pool.threads(), 3);
  std::vector<std::atomic<int>> hits(7);
  for (int run = 0; run < 2000; ++run) pool.run(hits.size(), [&](size_t k) { ++hits[k]; });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 2000);
}

TEST(TickPool, JobsRunOnSeveralThreadsAtOnce) {
  TickPool pool(2);
  std::mutex mu;
  std::set<std::thread::id> ids;
  std::atomic<int> inside{0}, most{0};
  pool.run(4, [&](size_t) {
    const int now = ++inside;
    int m = most.load();
    while (now > m && !most.compare_exchange_weak(m, now)) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    --inside;
    std::lock_guard<std::mutex> lock(mu);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(ids.size(), 2u);
  EXPECT_EQ(most.load(), 2);
}

TEST(TickPool, OneThreadRunsInOrderOnTheCaller) {
  TickPool pool(1);
  std::vector<size_t> order;
  const auto me = std::this_thread::get_id();
  pool.run(5, [&](size_t k) {
    EXPECT_EQ(std::this_thread::get_id(), me);
    order.push_back(k);
  });
  EXPECT_EQ(order, (std::vector<size_t>{0, 1, 2, 3, 4}));
}

TEST(TickPool, ExceptionComesBackAfterEveryJobFinished) {
  TickPool pool(2);
  std::atomic<int> finished{0};
  EXPECT_THROW(pool.run(6,
                        [&](size_t k) {
                          if (k == 1) throw std::runtime_error("job 1");
                          std::this_thread::sleep_for(std::chrono::milliseconds(5));
                          ++finished;
                        }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 5);
  // The pool is still usable.
  std::atomic<int> again{0};
  pool.run(3, [&](size_t) { ++again; });
  EXPECT_EQ(again.load(), 3);
}
