#include "src/common/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mrms {

int parallel_workers(int n, int threads) { return std::max(1, std::min(std::max(threads, 1), n)); }

int hardware_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

void parallel_for(int n, int threads, const std::function<void(int i, int worker)>& job, const ParallelHooks& hooks) {
  if (n <= 0) return;
  const int workers = parallel_workers(n, threads);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex mutex;  // guards first_error, done and the progress calls
  int done = 0;
  auto record = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!first_error) first_error = e;
    failed = true;
  };
  auto worker = [&](int w) {
    try {
      if (hooks.worker_begin) hooks.worker_begin(w);
      while (!failed) {
        const int i = next.fetch_add(1);
        if (i >= n) break;
        job(i, w);
        if (hooks.progress) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!failed) hooks.progress(++done, n);
        }
      }
    } catch (...) {
      record(std::current_exception());
    }
    try {
      if (hooks.worker_end) hooks.worker_end(w);
    } catch (...) {
      record(std::current_exception());
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(workers - 1));
  try {
    for (int w = 1; w < workers; ++w) pool.emplace_back(worker, w);
  } catch (...) {
    // a thread that cannot be started: the ones running stop after their job
    record(std::current_exception());
  }
  worker(0);
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace mrms
