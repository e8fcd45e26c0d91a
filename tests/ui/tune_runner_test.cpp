// TuneRunner (the Tune page's background tuning), without widgets: every signal is emitted on
// the UI thread, the finished result is the one tuneController() gives on its own (same inputs,
// same seed: the same gains), the before/after histories are the nominal runs of those gains,
// Cancel ends it within a fraction of a second with the best set so far, and destroying a busy
// runner cancels and joins.
#include <catch2/catch.hpp>

#include <QElapsedTimer>
#include <QThread>
#include <memory>

#include "engine/io/io.h"
#include "engine/tune/tune.h"
#include "ui/tune/tune_runner.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::waitUntil;

namespace {

Scenario shortScenario(double duration_s) {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = duration_s;
  return sc;
}

TuneOptions smallOptions(long long budget) {
  TuneOptions o;
  o.box = defaultTuneBox(ControllerType::Ffoasmc);
  o.budget = budget;
  o.long_session_s = 0.0;
  o.jobs = 2;
  return o;
}

std::string gainsJson(const ControllerParams& p) {
  Scenario sc = test::defaultScenario();
  sc.controller = p;
  return sessionToJson(sc);
}

}  // namespace

TEST_CASE("the tune runner reports on the UI thread and gives tuneController's result",
          "[tune_runner]") {
  TuneRunner runner;
  const Scenario base = shortScenario(4.0);
  const TuneOptions options = smallOptions(8);
  QThread* ui = QThread::currentThread();
  bool off_thread = false;
  long long progress_calls = 0, last_candidates = 0;
  std::shared_ptr<const FinishedTuning> got;
  QObject::connect(
      &runner, &TuneRunner::progressed, &runner,
      [&](const TuneProgress& p) {
        off_thread |= QThread::currentThread() != ui;
        ++progress_calls;
        CHECK(p.candidates >= last_candidates);
        CHECK(p.budget == 8);
        last_candidates = p.candidates;
      },
      Qt::DirectConnection);
  QObject::connect(
      &runner, &TuneRunner::finished, &runner,
      [&](std::shared_ptr<const FinishedTuning> f) {
        off_thread |= QThread::currentThread() != ui;
        got = std::move(f);
      },
      Qt::DirectConnection);
  REQUIRE(runner.start(base, options));
  CHECK(runner.busy());
  CHECK_FALSE(runner.start(base, options));  // one at a time
  REQUIRE(waitUntil([&] { return static_cast<bool>(got); }, 60000));
  CHECK_FALSE(off_thread);
  CHECK_FALSE(runner.busy());
  CHECK(progress_calls >= 1);
  const TuneResult& r = got->result;
  CHECK_FALSE(r.cancelled);
  CHECK_FALSE(r.invalid);
  CHECK(got->base_json == sessionToJson(base));
  // The same result as tuneController called directly (the runner adds nothing of its own).
  const TuneResult direct = tuneController(base, options);
  CHECK(gainsJson(r.after) == gainsJson(direct.after));
  CHECK(r.candidates == direct.candidates);
  CHECK(r.runs == direct.runs);
  CHECK(r.constraints.size() == direct.constraints.size());
  // The overlay histories are the nominal runs of the gains before and after.
  REQUIRE(got->before);
  REQUIRE(got->after);
  Scenario tuned = base;
  tuned.controller = r.after;
  for (const auto& [history, scenario] :
       {std::pair{got->before, base}, std::pair{got->after, tuned}}) {
    Simulation sim(scenario);
    long long rows = 0;
    while (sim.advance()) ++rows;
    CHECK(history->rowCount() == rows);
    CHECK(history->endTime_s() == Approx(sim.sample().t_s));
  }
}

TEST_CASE("Cancel ends the tuning within a fraction of a second; a busy runner's destructor joins",
          "[tune_runner]") {
  const Scenario base = shortScenario(20.0);
  TuneOptions options = smallOptions(5000);
  options.target_rms_deg = 1e-4;  // never met: the whole budget, minutes of work
  std::shared_ptr<const FinishedTuning> got;
  QElapsedTimer destroy_clock;
  {
    TuneRunner runner;
    QObject::connect(&runner, &TuneRunner::finished,
                     [&](std::shared_ptr<const FinishedTuning> f) { got = std::move(f); });
    REQUIRE(runner.start(base, options));
    REQUIRE(waitUntil([&] { return runner.progress().candidates >= 2; }, 60000));
    QElapsedTimer clock;
    clock.start();
    runner.cancel();
    REQUIRE(waitUntil([&] { return static_cast<bool>(got); }, 5000));
    WARN("tune runner: finished " << clock.elapsed() << " ms after cancel, "
                                  << got->result.candidates << " candidates");
    CHECK(clock.elapsed() < 500);
    CHECK(got->result.cancelled);
    CHECK(got->result.candidates >= 2);
    CHECK(got->after);  // the best set so far, drawn
    // Another tuning follows on the same runner; destroying it mid-run cancels and joins.
    got.reset();
    REQUIRE(runner.start(base, options));
    REQUIRE(waitUntil([&] { return runner.progress().candidates >= 1; }, 60000));
    destroy_clock.start();
  }  // ~TuneRunner
  const qint64 destroy_ms = destroy_clock.elapsed();
  WARN("tune runner: destroyed mid-run in " << destroy_ms << " ms");
  CHECK(destroy_ms < 200);
  CHECK_FALSE(got);  // no signal from a destroyed runner
}
