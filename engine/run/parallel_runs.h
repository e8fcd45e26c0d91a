// One worker pool for batches of independent runs (a study's members, a tuner stage's plants):
// `workers` threads, the caller's among them, take the indices 0..count-1 in turn. Each index is
// run exactly once, by one worker, so a run that writes only its own slot of a result vector
// leaves the same vector whatever the thread count: results are in index order, never in the
// order the workers finish.
//
// Threads: runParallel() blocks its caller, which is worker 0; workers 1.. are started and joined
// inside the call. `cancel` may be set from any thread (or a signal handler); `progress` is
// called from a worker, one call at a time (under a lock), never two at once.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace kjosim {

/// More threads than this are not started.
inline constexpr unsigned kMaxParallelWorkers = 256;

/// The threads to run `count` items on when `requested` are asked for (0: the hardware's
/// threads): at least 1, at most `count` and kMaxParallelWorkers.
unsigned parallelWorkers(unsigned requested, std::size_t count);

struct ParallelRunsOptions {
  unsigned workers = 1;  // threads, the caller's included; 0 is taken as 1
  /// Checked by each worker before it takes an index: once set, no further index is started
  /// (the runs under way finish or stop themselves).
  const std::atomic<bool>* cancel = nullptr;
  /// After each run that finished (returned true): (runs finished, count). Must be quick (it
  /// holds up its worker) and must not call runParallel.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct ParallelRunsOutcome {
  std::size_t done = 0;  // runs that finished (returned true)
  bool stopped = false;  // a worker saw `cancel` set, or a run returned false
};

/// Calls run(index, worker) for the indices 0..count-1, each once, on options.workers threads;
/// `worker` (0..workers-1) names the thread, for state a worker keeps (a partial sum merged by
/// the caller afterwards). run returns false to say it stopped (cancelled): that worker then
/// takes no further index. An exception thrown by a run stops every worker from taking further
/// indices and is rethrown here once all have joined (of several, the one of the lowest index).
ParallelRunsOutcome runParallel(std::size_t count, const ParallelRunsOptions& options,
                                const std::function<bool(std::size_t index, unsigned worker)>& run);

}  // namespace kjosim
