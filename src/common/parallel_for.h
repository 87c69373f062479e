#pragma once
// One way to spread independent jobs over threads, for every study and batch of the suite
// (strike checks, peak models, direction maps, cube sweeps, Python batches): each job
// writes its own result slot, so results never depend on the thread count.
//
// Errors: the first exception thrown by a job (or a hook) wins; no job starts after it, the
// jobs already running finish, every worker is joined, and the exception is rethrown on
// the calling thread - so a bad input found by a worker reaches the tool's exit-code
// policy (src/common/errors.h) instead of std::terminate.

#include <functional>

namespace mrms {

struct ParallelHooks {
  // after every finished job, serialised (never two calls at once): jobs done so far, n
  std::function<void(int done, int total)> progress;
  // on each worker's own thread, before its first job and after its last (also when it
  // stops on an error): per-thread state such as CPU clocks or thread-local warnings
  std::function<void(int worker)> worker_begin, worker_end;
};

// The number of workers parallel_for(n, threads, ...) uses: min(max(threads, 1), n), at
// least 1.
int parallel_workers(int n, int threads);

// Runs job(i, worker) for every i in [0, n) on parallel_workers(n, threads) threads; the
// calling thread is worker 0, the others are started for the call. Indices are handed out
// in increasing order as workers become free (cost-balanced, whatever the jobs take).
// worker is in [0, parallel_workers(n, threads)): an index into per-worker state.
void parallel_for(int n, int threads, const std::function<void(int i, int worker)>& job,
                  const ParallelHooks& hooks = {});

// std::thread::hardware_concurrency(), at least 1: the default of the --threads options.
int hardware_threads();

}  // namespace mrms
