// The worker pool of runParallel() (parallel_runs.h).
#include "engine/run/parallel_runs.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace kjosim {

unsigned parallelWorkers(unsigned requested, std::size_t count) {
  unsigned n = requested != 0 ? requested : std::thread::hardware_concurrency();
  n = std::min(n, kMaxParallelWorkers);
  n = std::min<std::size_t>(n, std::max<std::size_t>(1, count));
  return std::max(1u, n);
}

ParallelRunsOutcome runParallel(std::size_t count, const ParallelRunsOptions& options,
                                const std::function<bool(std::size_t, unsigned)>& run) {
  const unsigned workers = std::max(1u, std::min<unsigned>(options.workers, kMaxParallelWorkers));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopped{false};  // cancel seen or a run stopped: what the caller is told
  std::atomic<bool> failed{false};   // a run threw: nobody takes another index
  std::mutex mutex;                  // guards done, the progress call and the first failure
  std::size_t done = 0;
  std::size_t failed_index = count;
  std::exception_ptr failure;
  auto work = [&](unsigned worker) {
    for (;;) {
      if (failed.load()) return;
      if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
        stopped = true;
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        if (!run(i, worker)) {
          stopped = true;
          return;
        }
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if (options.progress) options.progress(done, count);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < failed_index) {
          failed_index = i;
          failure = std::current_exception();
        }
        failed = true;
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(workers - 1);
  try {
    for (unsigned w = 1; w < workers; ++w) threads.emplace_back(work, w);
  } catch (const std::system_error&) {
    // No more threads to be had: the ones started (and this one) take every index all the same.
  }
  work(0);
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return {done, stopped.load()};
}

}  // namespace kjosim
