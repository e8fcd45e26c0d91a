// StudyRunner (the Rehearse tab's background study), without widgets: every signal is emitted on
// the UI thread, the finished study is the study runStudy gives on its own, Cancel ends it within
// a few milliseconds, a second study can follow, and destroying a busy runner cancels and joins.
#include <catch2/catch.hpp>

#include <QElapsedTimer>
#include <QThread>
#include <memory>

#include "engine/study/study_io.h"
#include "engine/study/study_presets.h"
#include "ui/rehearse/study_runner.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::waitUntil;

namespace {

Study studyOf(long long members, double duration_s) {
  StudyRequest r;
  r.base = test::defaultScenario();
  r.base.run.duration_s = duration_s;
  r.variations = findStudyPreset("table-uncertainty")->variations;
  r.members = members;
  r.seed = 3;
  const PreparedStudy s = prepareStudy(r);
  REQUIRE(s.study.has_value());
  return *s.study;
}

}  // namespace

TEST_CASE("the study runner reports on the UI thread and gives runStudy's results",
          "[rehearse_runner]") {
  StudyRunner runner;
  const Study study = studyOf(12, 0.5);
  QThread* ui = QThread::currentThread();
  bool off_thread = false;
  long long progress_calls = 0, last_done = 0;
  std::shared_ptr<const FinishedStudy> got;
  QObject::connect(
      &runner, &StudyRunner::progressed, &runner,
      [&](long long done, long long total) {
        off_thread |= QThread::currentThread() != ui;
        ++progress_calls;
        CHECK(done >= last_done);
        CHECK(total == 12);
        last_done = done;
      },
      Qt::DirectConnection);
  QObject::connect(
      &runner, &StudyRunner::finished, &runner,
      [&](std::shared_ptr<const FinishedStudy> f) {
        off_thread |= QThread::currentThread() != ui;
        got = std::move(f);
      },
      Qt::DirectConnection);
  REQUIRE(runner.start(study, 2));
  CHECK(runner.busy());
  CHECK_FALSE(runner.start(study, 2));  // one at a time
  REQUIRE(waitUntil([&] { return static_cast<bool>(got); }, 60000));
  CHECK_FALSE(off_thread);
  CHECK_FALSE(runner.busy());
  CHECK(progress_calls >= 1);
  CHECK_FALSE(got->result.cancelled);
  CHECK(got->result.runs_done == 12);
  CHECK(got->jobs == 2);
  // The same rows as runStudy called directly (the runner adds nothing of its own).
  const StudyRunResult direct = runStudy(study, StudyRunOptions{});
  const StudySamples samples = sampleStudy(study);
  CHECK(got->samples.values == samples.values);
  CHECK(membersCsv(study, got->samples, got->result.results) ==
        membersCsv(study, samples, direct.results));
}

TEST_CASE("Cancel ends the study within milliseconds; a busy runner's destructor joins",
          "[rehearse_runner]") {
  const Study study = studyOf(400, 20.0);  // minutes of work on 2 cores
  std::shared_ptr<const FinishedStudy> got;
  QElapsedTimer destroy_clock;
  {
    StudyRunner runner;
    QObject::connect(&runner, &StudyRunner::finished,
                     [&](std::shared_ptr<const FinishedStudy> f) { got = std::move(f); });
    REQUIRE(runner.start(study));
    REQUIRE(waitUntil([&] { return runner.done() >= 2; }, 60000));
    QElapsedTimer clock;
    clock.start();
    runner.cancel();
    REQUIRE(waitUntil([&] { return static_cast<bool>(got); }, 5000));
    WARN("study runner: finished " << clock.elapsed() << " ms after cancel, "
                                   << got->result.runs_done << " runs done");
    CHECK(clock.elapsed() < 100);
    CHECK(got->result.cancelled);
    CHECK(got->result.runs_done < 400);
    // Another study follows on the same runner; destroying it mid-run cancels and joins.
    got.reset();
    REQUIRE(runner.start(study));
    REQUIRE(waitUntil([&] { return runner.done() >= 1; }, 60000));
    destroy_clock.start();
  }  // ~StudyRunner
  const qint64 destroy_ms = destroy_clock.elapsed();
  WARN("study runner: destroyed mid-run in " << destroy_ms << " ms");
  CHECK(destroy_ms < 100);
  CHECK_FALSE(got);  // no signal from a destroyed runner
}
