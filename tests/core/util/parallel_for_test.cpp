// The worker pool: every index exactly once, whatever the thread count; a stop hands out no more.
#include "core/util/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace automode {
namespace {

TEST(ParallelFor, EveryIndexOnceOnAnyNumberOfThreads) {
  for (int jobs : {0, 1, 2, 8, 100}) {
    for (size_t n : {size_t{0}, size_t{1}, size_t{7}, size_t{1000}}) {
      std::vector<std::atomic<int>> calls(n);
      parallel_for(n, jobs, [&](size_t k) {
        ++calls[k];
        return true;
      });
      for (size_t k = 0; k < n; ++k) EXPECT_EQ(calls[k], 1) << "jobs " << jobs << ", n " << n << ", k " << k;
    }
  }
}

TEST(ParallelFor, UsesAtMostJobsThreadsTheCallerAmongThem) {
  std::mutex m;
  std::set<std::thread::id> seen;
  parallel_for(200, 3, [&](size_t) {
    std::lock_guard<std::mutex> lock(m);
    seen.insert(std::this_thread::get_id());
    return true;
  });
  EXPECT_LE(seen.size(), 3u);
  std::set<std::thread::id> one;
  parallel_for(50, 1, [&](size_t) {
    one.insert(std::this_thread::get_id());
    return true;
  });
  EXPECT_EQ(one, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(ParallelFor, AStopHandsOutNoMoreIndices) {
  std::atomic<int> calls{0};
  parallel_for(1000, 1, [&](size_t k) {
    ++calls;
    return k < 9;  // the tenth call stops it
  });
  EXPECT_EQ(calls, 10);
  std::atomic<int> threaded{0};
  parallel_for(100000, 4, [&](size_t) {
    ++threaded;
    return false;
  });
  EXPECT_LE(threaded, 4);  // each thread's first call at most
}

}  // namespace
}  // namespace automode
