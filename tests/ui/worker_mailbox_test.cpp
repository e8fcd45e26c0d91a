// The GUI's one worker pattern (ui/widgets/worker_mailbox.h), without a runner around it: the
// handlers run on the UI thread, progress reaches them coalesced to the newest, the outcome
// once (after busy() has turned false, so the handler may start the next job), cancel never
// blocks, and destroying the owner mid-job joins without calling a handler. Runs under
// ThreadSanitizer (label tsan).
#include <catch2/catch.hpp>

#include <QElapsedTimer>
#include <QThread>
#include <atomic>
#include <memory>
#include <vector>

#include "ui/widgets/worker_mailbox.h"
#include "ui_test_support.h"

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

using namespace kjosim::ui;
using test::spin;
using test::waitUntil;

namespace {

using Job = BackgroundJob<int, int>;

/// Spins until `flag` is set or the job is cancelled (a job that waits for its test).
void waitFor(const std::atomic<bool>& flag, const Job::Context& job) {
  while (!flag && !job.cancelled()) std::this_thread::yield();
}

}  // namespace

TEST_CASE("the mailbox keeps the newest progress, every notice in order and the outcome once",
          "[worker_mailbox]") {
  WorkerMailbox<int, std::string, int> box;
  for (int i = 1; i <= 5; ++i) box.postProgress(i);
  box.postNotice(7);
  box.postNotice(8);
  box.postOutcome("done");
  auto mail = box.take();
  REQUIRE(mail.progress);
  CHECK(*mail.progress == 5);
  CHECK(mail.notices == std::vector<int>{7, 8});
  REQUIRE(mail.outcome);
  CHECK(*mail.outcome == "done");
  mail = box.take();
  CHECK_FALSE(mail.progress);
  CHECK(mail.notices.empty());
  CHECK_FALSE(mail.outcome);
}

TEST_CASE("a job's progress is coalesced to the newest and its outcome delivered once",
          "[worker_mailbox]") {
  QThread* const ui = QThread::currentThread();
  std::vector<int> shown;
  int outcomes = 0, outcome = 0;
  bool off_thread = false, busy_in_handler = true;
  Job* self = nullptr;
  Job job({[&](const int& p) {
             off_thread |= QThread::currentThread() != ui;
             shown.push_back(p);
           },
           [&](int out) {
             off_thread |= QThread::currentThread() != ui;
             busy_in_handler = self->busy();
             ++outcomes;
             outcome = out;
           }},
          std::chrono::milliseconds(0));  // no throttle: what the handler sees is what was taken
  self = &job;
  std::atomic<bool> posted{false}, release{false};
  REQUIRE(job.start([&](Job::Context& ctx) {
    for (int i = 1; i <= 1000; ++i) ctx.postProgress(i);
    posted = true;
    waitFor(release, ctx);
    return 42;
  }));
  CHECK(job.busy());
  CHECK_FALSE(job.start([](Job::Context&) { return 0; }));  // one job at a time
  // No event is processed before all 1000 are in the box: the first look finds only the last.
  while (!posted) std::this_thread::yield();
  REQUIRE(waitUntil([&] { return !shown.empty(); }, 5000));
  spin(50);
  CHECK(shown == std::vector<int>{1000});
  CHECK(outcomes == 0);
  CHECK(job.busy());
  release = true;
  REQUIRE(waitUntil([&] { return outcomes > 0; }, 5000));
  spin(50);
  CHECK(outcomes == 1);
  CHECK(outcome == 42);
  CHECK_FALSE(busy_in_handler);
  CHECK_FALSE(job.busy());
  CHECK_FALSE(off_thread);
  CHECK(shown == std::vector<int>{1000});  // no progress after the outcome
}

TEST_CASE("progress is throttled, and the last figures still appear", "[worker_mailbox]") {
  std::vector<int> shown;
  bool done = false;
  Job job({[&](const int& p) { shown.push_back(p); }, [&](int) { done = true; }},
          std::chrono::milliseconds(200));
  std::atomic<int> step{0};
  std::atomic<bool> release{false};
  REQUIRE(job.start([&](Job::Context& ctx) {
    ctx.postProgress(1);
    while (step < 1 && !ctx.cancelled()) std::this_thread::yield();
    ctx.postProgress(2);  // within the interval: held back, then shown without a new report
    step = 2;
    waitFor(release, ctx);
    return 0;
  }));
  REQUIRE(waitUntil([&] { return !shown.empty(); }, 5000));
  CHECK(shown == std::vector<int>{1});
  step = 1;
  while (step < 2) std::this_thread::yield();
  spin(50);
  CHECK(shown == std::vector<int>{1});  // held back by the 200 ms interval
  REQUIRE(waitUntil([&] { return shown.size() == 2; }, 5000));
  CHECK(shown == std::vector<int>{1, 2});
  release = true;
  REQUIRE(waitUntil([&] { return done; }, 5000));
}

TEST_CASE("the outcome handler may start the next job; cancel returns at once",
          "[worker_mailbox]") {
  int outcomes = 0, last = 0;
  Job* self = nullptr;
  std::function<int(Job::Context&)> until_cancelled = [](Job::Context& ctx) {
    while (!ctx.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return ctx.abandoned() ? -1 : 7;
  };
  Job job({{},
           [&](int out) {
             ++outcomes;
             last = out;
             if (outcomes == 1) CHECK(self->start(until_cancelled));
           }},
          Job::kProgressInterval);
  self = &job;
  REQUIRE(job.start([](Job::Context&) { return 1; }));
  REQUIRE(waitUntil([&] { return outcomes == 1; }, 5000));
  CHECK(last == 1);
  CHECK(job.busy());  // the second job, started from the handler
  spin(30);
  QElapsedTimer clock;
  clock.start();
  job.cancel();
  CHECK(clock.elapsed() < 20);  // only a flag
  REQUIRE(waitUntil([&] { return outcomes == 2; }, 5000));
  CHECK(last == 7);  // cancelled, not abandoned: the job ends with what it has
  CHECK(job.elapsed_s() > 0.0);
}

TEST_CASE("destroying the owner mid-job joins and calls no handler", "[worker_mailbox]") {
  auto calls = std::make_shared<std::atomic<int>>(0);
  std::atomic<bool> saw_abandon{false};
  std::atomic<bool> running{false};
  {
    auto job = std::make_unique<Job>(
        Job::Handlers{[calls](const int&) { ++*calls; }, [calls](int) { ++*calls; }});
    auto payload = std::make_unique<std::vector<int>>(1000, 1);  // outlived by nothing
    std::vector<int>* data = payload.get();
    REQUIRE(job->start([&, data](Job::Context& ctx) {
      running = true;
      long long sum = 0;
      while (!ctx.abandoned()) {
        for (int v : *data) sum += v;
        std::this_thread::yield();
      }
      saw_abandon = true;
      return static_cast<int>(sum & 1);
    }));
    while (!running) std::this_thread::yield();
    QElapsedTimer clock;
    clock.start();
    job.reset();  // joins: the job no longer reads `payload` when it goes
    CHECK(clock.elapsed() < 100);
    CHECK(saw_abandon);
  }
  spin(50);
  CHECK(*calls == 0);

  // An outcome already posted but not yet delivered is dropped too.
  std::atomic<bool> returned{false};
  {
    Job job({[calls](const int&) { ++*calls; }, [calls](int) { ++*calls; }});
    REQUIRE(job.start([&](Job::Context& ctx) {
      ctx.postProgress(1);
      returned = true;
      return 3;
    }));
    while (!returned) std::this_thread::yield();
  }
  spin(50);
  CHECK(*calls == 0);
}

#ifdef __linux__
TEST_CASE("a job runs below the UI thread's priority", "[worker_mailbox]") {
  int nice_value = 0;
  bool done = false;
  Job job({{}, [&](int n) {
             nice_value = n;
             done = true;
           }});
  REQUIRE(job.start([](Job::Context&) {
    return getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
  }));
  REQUIRE(waitUntil([&] { return done; }, 5000));
  CHECK(nice_value == 5);  // lowerWorkerPriority(); the UI thread keeps its own
}
#endif
