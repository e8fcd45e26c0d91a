// The worker pool (engine/run/parallel_runs.h): every index once, results in index order at
// any thread count, cancel stops early, a run that stops or throws ends the batch, and progress
// calls never overlap. Meant for ThreadSanitizer too (the sanitizer suite runs it).
#include "engine/run/parallel_runs.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace kjosim {
namespace {

/// A result that depends on the index only, computed slowly enough for workers to interleave.
double slowValue(std::size_t i) {
  if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
  double x = static_cast<double>(i);
  for (int k = 0; k < 100; ++k) x = x * 0.5 + static_cast<double>(k);
  return x;
}

}  // namespace

TEST_CASE("parallel runs: every index once, results in index order whatever the workers",
          "[parallel]") {
  constexpr std::size_t kCount = 200;
  std::vector<double> one(kCount);
  runParallel(kCount, {1, nullptr, {}}, [&](std::size_t i, unsigned) {
    one[i] = slowValue(i);
    return true;
  });
  for (unsigned workers : {2u, 3u, 8u}) {
    std::vector<double> out(kCount, -1.0);
    std::vector<std::atomic<int>> calls(kCount);
    std::vector<std::atomic<int>> by_worker(workers);
    const ParallelRunsOutcome o =
        runParallel(kCount, {workers, nullptr, {}}, [&](std::size_t i, unsigned w) {
          ++calls[i];
          ++by_worker[w];
          out[i] = slowValue(i);
          return true;
        });
    CHECK(o.done == kCount);
    CHECK_FALSE(o.stopped);
    CHECK(out == one);  // bit for bit: each slot written once, by index
    for (const auto& c : calls) CHECK(c.load() == 1);
    int total = 0;
    for (const auto& n : by_worker) total += n.load();
    CHECK(total == static_cast<int>(kCount));
  }
}

TEST_CASE("parallel runs: the worker count is at least 1, at most the items and the cap",
          "[parallel]") {
  CHECK(parallelWorkers(0, 1000) >= 1);
  CHECK(parallelWorkers(4, 0) == 1);
  CHECK(parallelWorkers(4, 2) == 2);
  CHECK(parallelWorkers(3, 100) == 3);
  CHECK(parallelWorkers(100000, 100000) == kMaxParallelWorkers);
}

TEST_CASE("parallel runs: cancel stops the batch early; set before, nothing runs", "[parallel]") {
  constexpr std::size_t kCount = 10000;
  for (unsigned workers : {1u, 4u}) {
    std::atomic<bool> cancel{false};
    std::atomic<std::size_t> started{0};
    const ParallelRunsOutcome o =
        runParallel(kCount, {workers, &cancel, {}}, [&](std::size_t, unsigned) {
          if (++started == 10) cancel = true;
          return true;
        });
    CHECK(o.stopped);
    // Each worker may be inside one run when the flag is set: at most one more run each.
    CHECK(started.load() <= 10 + workers);
    CHECK(o.done == started.load());
  }
  std::atomic<bool> cancel{true};
  std::atomic<int> started{0};
  const ParallelRunsOutcome o = runParallel(100, {4, &cancel, {}}, [&](std::size_t, unsigned) {
    ++started;
    return true;
  });
  CHECK(o.stopped);
  CHECK(o.done == 0);
  CHECK(started.load() == 0);
}

TEST_CASE("parallel runs: a run that stops (returns false) ends its worker and says stopped",
          "[parallel]") {
  std::vector<int> ran(50, 0);
  const ParallelRunsOutcome o = runParallel(50, {1, nullptr, {}}, [&](std::size_t i, unsigned) {
    ran[i] = 1;
    return i != 4;
  });
  CHECK(o.stopped);
  CHECK(o.done == 4);  // 0..3 finished; 4 stopped; 5.. never started
  CHECK(ran[4] == 1);
  CHECK(ran[5] == 0);
}

TEST_CASE("parallel runs: an exception in a run is rethrown after every worker joined",
          "[parallel]") {
  std::atomic<int> started{0};
  auto throwing = [&](std::size_t i, unsigned) -> bool {
    ++started;
    if (i == 5) throw std::runtime_error("run 5 failed");
    return true;
  };
  CHECK_THROWS_WITH(runParallel(1000, {1, nullptr, {}}, throwing), "run 5 failed");
  CHECK(started.load() == 6);  // one worker: nothing after the failing index starts
  started = 0;
  CHECK_THROWS_WITH(runParallel(100000, {4, nullptr, {}}, throwing), "run 5 failed");
  CHECK(started.load() < 100000);  // the others stop taking indices
}

TEST_CASE("parallel runs: progress is called once per finished run, never two at once",
          "[parallel]") {
  constexpr std::size_t kCount = 300;
  std::atomic<bool> inside{false};
  bool overlapped = false, wrong_total = false;  // Catch2's CHECK is not for worker threads
  std::vector<std::size_t> seen;
  ParallelRunsOptions options;
  options.workers = 4;
  options.progress = [&](std::size_t done, std::size_t total) {
    if (inside.exchange(true)) overlapped = true;
    seen.push_back(done);
    if (total != kCount) wrong_total = true;
    std::this_thread::sleep_for(std::chrono::microseconds(20));
    inside = false;
  };
  const ParallelRunsOutcome o = runParallel(kCount, options, [&](std::size_t i, unsigned) {
    slowValue(i);
    return true;
  });
  CHECK(o.done == kCount);
  CHECK_FALSE(overlapped);
  CHECK_FALSE(wrong_total);
  REQUIRE(seen.size() == kCount);
  for (std::size_t k = 0; k < kCount; ++k) CHECK(seen[k] == k + 1);
}

}  // namespace kjosim
