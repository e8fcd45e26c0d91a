// The run controller without a window (it is widget-free): a run to its end with its recording,
// lock and side file, the export, a comparison, the emergency stop with its notice, reset, and
// the offer of a recording an interrupted session left behind.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <catch2/catch.hpp>

#include "ui/run/recording_recovery.h"
#include "ui/run/run_controller.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::waitUntil;

namespace {

bool ended(const RunController& run) {
  const auto s = run.state();
  return s == EngineBridge::State::Finished || s == EngineBridge::State::Stopped ||
         s == EngineBridge::State::Faulted;
}

QByteArray slurp(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

Scenario shortRun(double duration_s) {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = duration_s;
  return sc;
}

}  // namespace

TEST_CASE("a run to its end: rows, recording, export, comparison, reset", "[run_controller]") {
  QTemporaryDir dir;
  RunController run(dir.path() + "/recordings");
  QSignalSpy states(&run, &RunController::stateChanged);
  REQUIRE(run.start(shortRun(2.0), 0.0, false).isEmpty());  // max speed
  CHECK(run.hasRun());
  const QString recording = run.recordingPath();
  REQUIRE_FALSE(recording.isEmpty());
  CHECK(QFileInfo::exists(recordingLockPath(recording)));     // live: not offered elsewhere
  CHECK(QFileInfo::exists(recordingSessionPath(recording)));  // the setup beside it
  REQUIRE(waitUntil(
      [&] {
        run.drain();
        return ended(run);
      },
      30000));
  while (run.drain()) {
  }
  CHECK(run.state() == EngineBridge::State::Finished);
  // The bridge's notice reaches the UI thread through its mailbox: then the controller says so.
  REQUIRE(waitUntil(
      [&] {
        return !states.isEmpty() &&
               states.last().at(0).value<EngineBridge::State>() == EngineBridge::State::Finished;
      },
      5000));
  CHECK(run.history().endTime_s() == Approx(2.0).margin(1e-9));
  CHECK(run.mainLabel() == controllerLabel(ControllerParams{}));

  // Export: the full-rate recording, byte for byte.
  const QString csv = dir.path() + "/run.csv";
  QString error;
  REQUIRE(run.exportCsv(csv, &error));
  const QByteArray exported = slurp(csv);
  CHECK(exported.count('\n') == 2001 + 1);  // header + one row per control step, t = 0..2 s
  CHECK(exported == slurp(run.bridge().recordingFile()));

  // A comparison of the same run with ITSMC, computed on its own thread.
  QSignalSpy added(&run, &RunController::comparisonFinished);
  REQUIRE(run.requestComparison(ControllerType::Itsmc, SwitchingFunction::Sign));
  CHECK(run.comparing());
  CHECK_FALSE(run.requestComparison(ControllerType::Ismc, SwitchingFunction::Sign));  // busy
  REQUIRE(waitUntil([&] { return added.count() == 1; }, 30000));
  CHECK_FALSE(run.comparing());
  REQUIRE(run.comparisons().size() == 1);
  CHECK(run.comparisons().front().label == added.first().at(0).toString());
  CHECK(run.comparisons().front().history->endTime_s() == Approx(2.0).margin(1e-9));
  const auto columns = run.compareColumns();
  REQUIRE(columns.size() == 2);
  CHECK(columns[0].first == run.mainLabel() + " (main)");

  // Reset: no run, the recording and its side files gone, no comparisons.
  run.reset();
  CHECK_FALSE(run.hasRun());
  CHECK(run.history().empty());
  CHECK(run.comparisons().isEmpty());
  CHECK(run.recordingPath().isEmpty());
  CHECK_FALSE(QFileInfo::exists(recording));
  CHECK_FALSE(QFileInfo::exists(recordingLockPath(recording)));
  CHECK_FALSE(QFileInfo::exists(recordingSessionPath(recording)));
  CHECK_FALSE(run.exportCsv(csv, &error));
  CHECK(error == "There is no run to export yet.");
}

TEST_CASE("emergency stop: joined at once, said in the notice, one state change",
          "[run_controller]") {
  QTemporaryDir dir;
  RunController run(dir.path());
  QSignalSpy states(&run, &RunController::stateChanged);
  QSignalSpy notices(&run, &RunController::runNoticeChanged);
  REQUIRE(run.start(shortRun(20.0), 1.0, false).isEmpty());
  REQUIRE(waitUntil(
      [&] {
        run.drain();
        return run.history().endTime_s() > 0.2;
      },
      10000));
  CHECK_FALSE(run.emergencyStop() == false);
  CHECK(run.state() == EngineBridge::State::Stopped);
  CHECK(run.runNotice().startsWith("Emergency stop at t = "));
  REQUIRE(notices.count() >= 1);
  CHECK(notices.last().at(0).toString() == run.runNotice());
  const int stopped_signals = static_cast<int>(states.count());
  test::spin(200);  // the bridge's own queued notices of the stop arrive: no second signal
  CHECK(states.count() == stopped_signals);
  CHECK(states.last().at(0).value<EngineBridge::State>() == EngineBridge::State::Stopped);
  CHECK_FALSE(run.emergencyStop());  // nothing active any more
  run.drain();
  CHECK(run.history().endTime_s() < 20.0);
  // The next start clears the notice.
  REQUIRE(run.start(shortRun(0.5), 0.0, false).isEmpty());
  CHECK(run.runNotice().isEmpty());
}

TEST_CASE("a recording left by an interrupted session is offered and kept", "[run_controller]") {
  QTemporaryDir dir;
  const QString recordings = dir.path() + "/recordings";
  QString header;
  {
    RunController first(recordings);
    REQUIRE(first.interrupted().isEmpty());
    REQUIRE(first.start(shortRun(0.5), 0.0, false).isEmpty());
    REQUIRE(waitUntil([&] { return ended(first); }, 30000));
    header = QString::fromUtf8(slurp(first.bridge().recordingFile()).split('\n').front());
  }  // its own recording is removed with it
  REQUIRE(QDir(recordings).entryList(QDir::Files).isEmpty());
  // What a crash leaves: a partial recording and no live lock.
  const QString partial = recordings + "/run-20260101-101010-123.csv.partial";
  {
    QFile f(partial);
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write((header + "\n0,0,0,0,0,0,0,0,0,0\n").toUtf8());
  }
  RunController second(recordings);
  REQUIRE(second.interrupted().size() == 1);
  CHECK(second.interrupted().front().has_header);
  QSignalSpy changed(&second, &RunController::interruptedChanged);
  QString kept, error;
  REQUIRE(second.keepInterrupted(&kept, &error));
  CHECK(QFileInfo::exists(kept));
  CHECK(second.interrupted().isEmpty());
  CHECK(changed.count() == 1);
  CHECK_FALSE(second.discardInterrupted(&error));
  CHECK(error == "No interrupted recording is pending.");
}
