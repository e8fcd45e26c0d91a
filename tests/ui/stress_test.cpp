// Stress: start / pause / resume / stop cycles from the UI thread, through the EngineBridge
// alone (no Qt event loop: it also runs under ThreadSanitizer) and through the window's actions.
// Every cycle must end with the thread joined and the state Stopped; the whole test is bounded
// in wall time, and threads and file descriptors return to their count before the cycles (no
// leak; ASan's leak checker covers the heap).
#include <catch2/catch.hpp>

#include <QAction>
#include <QDir>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QThreadPool>
#include <array>
#include <chrono>
#include <thread>

#include "ui/run/engine_bridge.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

/// Polls pred() (no event loop) until it holds or timeout_ms passes.
bool pollUntil(const std::function<bool()>& pred, int timeout_ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return pred();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

int entriesIn(const char* dir) {
  return static_cast<int>(QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).size());
}

}  // namespace

TEST_CASE("1000 start/pause/resume/stop cycles through the bridge", "[stress_bridge]") {
  // Each start builds a Simulation (~35 ms of CPU in Release): the TSan build runs fewer cycles.
  const int cycles = qEnvironmentVariableIsSet("KJOSIM_STRESS_CYCLES")
                         ? qEnvironmentVariableIntValue("KJOSIM_STRESS_CYCLES")
                         : 1000;
  REQUIRE(cycles >= 100);
  QTemporaryDir dir;
  Scenario sc = test::defaultScenario();
  // Continuous: the run never ends on its own, however long the test thread is descheduled
  // between two commands (a 30 s run at max speed is only ~20 ms of work: it used to finish
  // before stop() on a loaded machine, and the stop was then not an emergency stop).
  sc.run.continuous = true;
  // Every check has its own counter and the first cycle it failed in, so a failure says which.
  struct Check {
    const char* what;
    int failures = 0;
    int first_cycle = -1;
  };
  enum { kStart, kSteps, kPaused, kRunning, kJoined, kStopped, kEmergency, kRecording, kCount };
  std::array<Check, kCount> checks = {{{"start() returned an error"},
                                       {"no step within 5 s of start"},
                                       {"pause not acknowledged within 5 s"},
                                       {"resume not acknowledged within 5 s"},
                                       {"thread still joinable after stop()"},
                                       {"state not Stopped after stop()"},
                                       {"stop() not recorded as an emergency stop"},
                                       {"recording not committed on stop"}}};
  int failures = 0;
  auto check = [&](bool ok, int id, int cycle) {
    if (ok) return;
    ++failures;
    if (checks[id].failures++ == 0) checks[id].first_cycle = cycle;
  };
  // Baselines after the first cycle: ThreadSanitizer starts its own helper thread with the
  // first thread the process creates.
  int threads_before = 0, fds_before = 0;
  QElapsedTimer wall;
  wall.start();
  int cycles_done = 0;
  {
    EngineBridge bridge;
    std::vector<Sample> rows;
    for (int cycle = 0; cycle < cycles && failures == 0; ++cycle) {
      bridge.setSpeed(cycle % 2 == 0 ? 0.0 : 10.0);  // max and paced runs
      const QString rec = cycle % 10 == 0 ? dir.path() + QString("/c%1.csv").arg(cycle) : QString();
      const bool start_paused = cycle % 7 == 3;
      check(bridge.start(sc, rec, start_paused).isEmpty(), kStart, cycle);
      switch (cycle % 4) {
        case 0:  // full cycle, every transition acknowledged by the engine thread
          check(pollUntil([&] { return bridge.stepsDone() > 0 || start_paused; }, 5000), kSteps,
                cycle);
          bridge.pause();
          check(pollUntil([&] { return bridge.state() == EngineBridge::State::Paused; }, 5000),
                kPaused, cycle);
          bridge.step(3);
          bridge.resume();
          check(pollUntil([&] { return bridge.state() == EngineBridge::State::Running; }, 5000),
                kRunning, cycle);
          break;
        case 1:  // commands faster than the thread can acknowledge them
          bridge.pause();
          bridge.resume();
          bridge.pause();
          break;
        case 2:  // stop at once
          break;
        default:  // a gain change in flight
          bridge.requestControllerParams(sc.controller);
          bridge.resume();
          break;
      }
      bridge.samples().popInto(rows);  // as the UI would (the ring must never stay full)
      rows.clear();
      bridge.stop();
      check(!bridge.threadJoinable(), kJoined, cycle);
      check(bridge.state() == EngineBridge::State::Stopped, kStopped, cycle);
      check(bridge.emergencyStopped(), kEmergency, cycle);
      check(rec.isEmpty() || QFile::exists(rec), kRecording, cycle);  // committed on stop
      REQUIRE(wall.elapsed() < 150000);  // a deadlock fails here, not at the ctest timeout
      if (cycle == 0) {
        threads_before = entriesIn("/proc/self/task");
        fds_before = entriesIn("/proc/self/fd");
      }
      cycles_done = cycle + 1;
    }
    for (const Check& c : checks) {
      INFO(c.what << ": " << c.failures << " failure(s), first in cycle " << c.first_cycle << " of "
                  << cycles_done);
      CHECK(c.failures == 0);
    }
    REQUIRE(cycles_done == cycles);
    REQUIRE(bridge.state() == EngineBridge::State::Stopped);
  }
  WARN(cycles << " bridge cycles in " << wall.elapsed() << " ms");
  REQUIRE(entriesIn("/proc/self/task") == threads_before);
  REQUIRE(entriesIn("/proc/self/fd") == fds_before);
}

TEST_CASE("200 start/pause/resume/stop cycles through the window's actions", "[stress_window]") {
  QTemporaryDir dir;
  const MainWindow::Options options = test::windowOptions(dir);
  QElapsedTimer wall;
  wall.start();
  int fds_before = 0;
  // Qt's painting helpers (global thread pool, one eventfd per thread) come and go with the
  // load of the paint; they are not ours. Let them exit as soon as they are idle, so the file
  // descriptor count below measures our resources only.
  const int pool_expiry_ms = QThreadPool::globalInstance()->expiryTimeout();
  QThreadPool::globalInstance()->setExpiryTimeout(0);
  {
    MainWindow w(options);
    w.resize(1280, 800);
    w.show();
    w.setContinuous(true);
    fds_before = entriesIn("/proc/self/fd");
    int failures = 0;
    for (int cycle = 0; cycle < 200 && failures == 0; ++cycle) {
      w.setSpeedFactor(cycle % 2 == 0 ? 0.0 : 1.0);
      w.startAction()->trigger();
      if (!w.bridge().runActive()) ++failures;
      if (cycle % 2 == 0) {
        w.pauseAction()->trigger();
        if (!test::waitUntil([&] { return w.bridge().state() == EngineBridge::State::Paused; },
                             5000))
          ++failures;
        w.pauseAction()->trigger();  // resume
        if (!test::waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; },
                             5000))
          ++failures;
      }
      w.stopAction()->trigger();
      if (w.bridge().threadJoinable() || w.bridge().state() != EngineBridge::State::Stopped ||
          !w.runNoticeText().startsWith("Emergency stop at t = ")) {
        ++failures;
      }
      if (cycle % 50 == 49) w.resetAction()->trigger();
      REQUIRE(wall.elapsed() < 150000);
    }
    REQUIRE(failures == 0);
    // Only the last run's recording (and no lock) is left; the others were removed.
    const QStringList left = QDir(options.recordings_dir).entryList(QDir::Files);
    INFO(left.join(", ").toStdString());
    REQUIRE(left.size() <= 1);
    QThreadPool::globalInstance()->waitForDone();
    test::waitUntil([&] { return entriesIn("/proc/self/fd") <= fds_before + 1; }, 2000);
    REQUIRE(entriesIn("/proc/self/fd") <= fds_before + 1);
  }
  QThreadPool::globalInstance()->setExpiryTimeout(pool_expiry_ms);
  REQUIRE(QDir(options.recordings_dir).entryList(QDir::Files).isEmpty());  // closed: removed
  WARN("200 window cycles in " << wall.elapsed() << " ms");
}
