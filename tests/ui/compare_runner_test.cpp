// CompareRunner's worker thread never calls into Qt: every signal is emitted on the UI thread
// (the thread that owns the runner), so ThreadSanitizer has no Qt-internal synchronisation to
// miss. Each signal is counted through a DirectConnection, which runs the slot on the emitting
// thread: an emit from the worker is counted as off-thread.
#include <QMetaMethod>
#include <QThread>
#include <atomic>
#include <catch2/catch.hpp>

#include "ui/run/compare.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

TEST_CASE("CompareRunner emits every signal on the UI thread", "[compare_runner]") {
  CompareRunner runner;
  // finished() is its only signal: a new one must be counted here too.
  int own_signals = 0;
  const QMetaObject* meta = runner.metaObject();
  for (int i = meta->methodOffset(); i < meta->methodCount(); ++i) {
    if (meta->method(i).methodType() == QMetaMethod::Signal) ++own_signals;
  }
  REQUIRE(own_signals == 1);

  QThread* const ui = QThread::currentThread();
  std::atomic<int> on_ui{0}, off_ui{0};
  QObject::connect(
      &runner, &CompareRunner::finished, &runner,
      [&] { (QThread::currentThread() == ui ? on_ui : off_ui)++; }, Qt::DirectConnection);

  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 0.3;
  for (int job = 1; job <= 3; ++job) {
    CAPTURE(job);
    sc.controller.type = job == 2 ? ControllerType::Itsmc : ControllerType::Ffoasmc;
    REQUIRE(runner.run(sc, "job"));
    CHECK(runner.busy());
    CHECK_FALSE(runner.run(sc, "second"));  // one job at a time
    REQUIRE(test::waitUntil([&] { return on_ui + off_ui >= job; }, 20000));
    CHECK(off_ui == 0);
    CHECK(on_ui == job);
    CHECK_FALSE(runner.busy());  // not busy by the time finished() is seen
    const auto result = runner.take();
    REQUIRE(result.has_value());
    CHECK(result->label == "job");
    CHECK(result->error.isEmpty());
    REQUIRE(result->history);
    CHECK(result->metrics.steps == 301);
    CHECK_FALSE(runner.take().has_value());  // once
  }

  // A scenario that cannot run: the reason comes back, from the UI thread too.
  sc.controller.rho = -1.0;
  REQUIRE(runner.run(sc, "bad"));
  REQUIRE(test::waitUntil([&] { return on_ui + off_ui >= 4; }, 20000));
  CHECK(off_ui == 0);
  const auto bad = runner.take();
  REQUIRE(bad.has_value());
  CHECK(bad->error.contains("rho"));
}
