// src/common/parallel_for.h: every job once, results independent of the thread count, the
// first error rethrown on the caller, hooks on the workers' own threads.
#include "src/common/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "src/common/errors.h"

namespace mrms {
namespace {

TEST(ParallelForTest, EveryIndexRunsOnceWhateverTheThreadCount) {
  for (int threads : {1, 2, 3, 8, 100}) {
    std::vector<int> runs(57, 0);
    std::atomic<int> max_worker{-1};
    parallel_for(57, threads, [&](int i, int w) {
      ++runs[static_cast<size_t>(i)];  // each slot written by one job only
      int m = max_worker.load();
      while (w > m && !max_worker.compare_exchange_weak(m, w)) {
      }
    });
    for (int r : runs) EXPECT_EQ(r, 1) << threads << " threads";
    EXPECT_LT(max_worker.load(), parallel_workers(57, threads));
  }
}

TEST(ParallelForTest, WorkerCountIsBoundedByJobsAndAtLeastOne) {
  EXPECT_EQ(parallel_workers(10, 4), 4);
  EXPECT_EQ(parallel_workers(3, 8), 3);
  EXPECT_EQ(parallel_workers(0, 8), 1);
  EXPECT_EQ(parallel_workers(5, 0), 1);
  EXPECT_EQ(parallel_workers(5, -3), 1);
  EXPECT_GE(hardware_threads(), 1);
}

TEST(ParallelForTest, NoJobsCallsNothing) {
  bool called = false;
  ParallelHooks h;
  h.worker_begin = h.worker_end = [&](int) { called = true; };
  h.progress = [&](int, int) { called = true; };
  parallel_for(0, 4, [&](int, int) { called = true; }, h);
  parallel_for(-2, 4, [&](int, int) { called = true; }, h);
  EXPECT_FALSE(called);
}

TEST(ParallelForTest, TheFirstErrorReachesTheCallerAndStopsNewJobs) {
  // job 3 throws; jobs are handed out in increasing order, so with 2 workers at most one
  // job after it (the other worker's current one) can still be started
  std::atomic<int> started{0};
  std::vector<std::atomic<bool>> ran(1000);
  try {
    parallel_for(1000, 2, [&](int i, int) {
      ++started;
      ran[static_cast<size_t>(i)] = true;
      if (i == 3) throw InputError("job 3 refused");
    });
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "job 3 refused");
  }
  EXPECT_LE(started.load(), 6);
  EXPECT_FALSE(ran[999]);
}

TEST(ParallelForTest, AnErrorOnAnotherThreadIsRethrownOnTheCallerWithItsType) {
  // the calling thread (worker 0) holds its job until another worker has thrown
  std::atomic<bool> thrown{false};
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(parallel_for(4, 4,
                            [&](int, int w) {
                              if (w != 0) {
                                thrown = true;
                                throw std::out_of_range("worker error");
                              }
                              while (!thrown && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
                                std::this_thread::sleep_for(std::chrono::milliseconds(1));
                            }),
               std::out_of_range);
}

TEST(ParallelForTest, HooksRunOnTheWorkersOwnThreadsOncePerWorker) {
  std::mutex m;
  std::vector<std::thread::id> begin_thread(3), end_thread(3), job_thread(3);
  std::vector<int> begins(3, 0), ends(3, 0);
  std::vector<int> progress;
  ParallelHooks h;
  h.worker_begin = [&](int w) {
    std::lock_guard<std::mutex> lock(m);
    ++begins[static_cast<size_t>(w)];
    begin_thread[static_cast<size_t>(w)] = std::this_thread::get_id();
  };
  h.worker_end = [&](int w) {
    std::lock_guard<std::mutex> lock(m);
    ++ends[static_cast<size_t>(w)];
    end_thread[static_cast<size_t>(w)] = std::this_thread::get_id();
  };
  h.progress = [&](int done, int total) {
    EXPECT_EQ(total, 30);
    progress.push_back(done);  // serialised: no lock needed
  };
  parallel_for(
      30, 3,
      [&](int, int w) {
        std::lock_guard<std::mutex> lock(m);
        job_thread[static_cast<size_t>(w)] = std::this_thread::get_id();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      },
      h);
  for (int w = 0; w < 3; ++w) {
    EXPECT_EQ(begins[static_cast<size_t>(w)], 1);
    EXPECT_EQ(ends[static_cast<size_t>(w)], 1);
    EXPECT_EQ(begin_thread[static_cast<size_t>(w)], end_thread[static_cast<size_t>(w)]);
    if (job_thread[static_cast<size_t>(w)] != std::thread::id())
      EXPECT_EQ(job_thread[static_cast<size_t>(w)], begin_thread[static_cast<size_t>(w)]);
  }
  EXPECT_EQ(begin_thread[0], std::this_thread::get_id());
  ASSERT_EQ(progress.size(), 30u);
  for (size_t i = 0; i < progress.size(); ++i) EXPECT_EQ(progress[i], static_cast<int>(i + 1));
}

TEST(ParallelForTest, WorkerEndRunsAlsoWhenTheWorkerStopsOnAnError) {
  std::atomic<int> ends{0};
  ParallelHooks h;
  h.worker_end = [&](int) { ++ends; };
  EXPECT_THROW(parallel_for(8, 2, [&](int, int) { throw std::runtime_error("x"); }, h), std::runtime_error);
  EXPECT_EQ(ends.load(), 2);
}

}  // namespace
}  // namespace mrms
