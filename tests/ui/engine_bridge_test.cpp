// EngineBridge: a run on the engine thread produces exactly the headless engine's rows and
// metrics; pacing follows wall-clock x speed; pause stops time (and is acknowledged quickly even
// at max speed); single steps; gain changes applied or refused with a reason; stop and
// destruction join the thread. Waits are bounded so a hang fails instead of blocking.
#include <catch2/catch.hpp>

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QThread>
#include <cmath>
#include <vector>

#include "engine/io/recorder.h"
#include "ui/run/engine_bridge.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using kjosim::ui::test::defaultScenario;
using kjosim::ui::test::spin;
using kjosim::ui::test::waitUntil;

namespace {
/// Drains the ring as the UI would; returns the rows.
std::vector<Sample> drainUntil(EngineBridge& bridge, const std::function<bool()>& done,
                               int timeout_ms) {
  std::vector<Sample> rows;
  waitUntil(
      [&] {
        bridge.samples().popInto(rows);
        return done();
      },
      timeout_ms);
  bridge.samples().popInto(rows);
  return rows;
}
}  // namespace

TEST_CASE("a run on the engine thread equals the headless run", "[engine_bridge]") {
  QTemporaryDir dir;
  Scenario sc = defaultScenario();
  sc.run.duration_s = 3.0;
  EngineBridge bridge;
  bridge.setSpeed(0.0);  // max
  const QString csv = dir.path() + "/run.csv";
  REQUIRE(bridge.start(sc, csv).isEmpty());
  const auto rows = drainUntil(
      bridge, [&] { return bridge.state() == EngineBridge::State::Finished; }, 30000);
  REQUIRE(bridge.state() == EngineBridge::State::Finished);

  // Same rows, same bits as the engine stepped directly.
  Simulation sim(sc);
  std::vector<Sample> expected;
  while (sim.advance()) expected.push_back(sim.sample());
  REQUIRE(rows.size() == expected.size());
  REQUIRE(rows.size() == static_cast<std::size_t>(sim.plannedSteps()));
  bool identical = true;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    identical =
        identical && rows[i].t_s == expected[i].t_s && rows[i].theta_rad == expected[i].theta_rad &&
        rows[i].current_A == expected[i].current_A &&
        rows[i].surface_rad_s == expected[i].surface_rad_s && rows[i].psi == expected[i].psi;
  }
  REQUIRE(identical);
  const RunMetrics got = bridge.metrics(), want = runToEnd(sc);
  REQUIRE(got.steps == want.steps);
  REQUIRE(got.rms_error_rad == want.rms_error_rad);  // deterministic engine: bit-identical
  REQUIRE(got.peak_current_A == want.peak_current_A);
  REQUIRE(got.chattering_index_A_per_s == want.chattering_index_A_per_s);
  REQUIRE(got.reaching_time_s == want.reaching_time_s);

  // The full-rate recording is committed under its name, one row per step after the header.
  REQUIRE(bridge.recordingFile() == csv);
  QFile f(csv);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = f.readAll().split('\n');
  REQUIRE(lines.front().toStdString() + "\n" == csvHeader(4));
  REQUIRE(lines.size() == static_cast<int>(rows.size()) + 2);  // header + rows + final ""
  REQUIRE_FALSE(QFile::exists(csv + ".partial"));
}

TEST_CASE("pacing follows wall-clock x speed; pause stops time", "[engine_bridge]") {
  Scenario sc = defaultScenario();
  sc.run.continuous = true;
  EngineBridge bridge;
  bridge.setSpeed(2.0);
  REQUIRE(bridge.start(sc, QString()).isEmpty());
  // Pacing as a ratio: simulated seconds per wall second over a 1 s window, measured from
  // inside the run (not from start(), whose set-up time is the machine's). 2x within 10 %, the
  // same bound as before; a window in which this thread or the engine thread was descheduled
  // for long (a loaded 2-core machine) is measured again, at most 3 windows in all. A wrong
  // pacing law (1x, max speed, drift) fails every window.
  drainUntil(
      bridge, [&] { return bridge.simTime_s() > 0.1; }, 5000);
  std::vector<double> ratios;
  for (int window = 0; window < 3; ++window) {
    QElapsedTimer wall;
    wall.start();
    const double sim0 = bridge.simTime_s();
    drainUntil(
        bridge, [&] { return wall.elapsed() >= 1000; }, 5000);
    const double ratio = (bridge.simTime_s() - sim0) / (wall.nsecsElapsed() / 1e9);
    ratios.push_back(ratio);
    if (std::fabs(ratio - 2.0) <= 0.2) break;
  }
  INFO("simulated s per wall s in each window: " << Catch::Detail::stringify(ratios));
  REQUIRE(std::fabs(ratios.back() - 2.0) <= 0.2);

  bridge.pause();
  REQUIRE(waitUntil([&] { return bridge.state() == EngineBridge::State::Paused; }, 2000));
  const double t_paused = bridge.simTime_s();
  const long long steps_paused = bridge.stepsDone();
  drainUntil(
      bridge, [] { return false; }, 300);
  REQUIRE(bridge.simTime_s() == t_paused);
  REQUIRE(bridge.stepsDone() == steps_paused);

  bridge.step(5);  // single steps while paused
  REQUIRE(waitUntil([&] { return bridge.stepsDone() == steps_paused + 5; }, 2000));
  REQUIRE(bridge.state() == EngineBridge::State::Paused);

  bridge.resume();
  drainUntil(
      bridge, [] { return false; }, 300);
  REQUIRE(bridge.simTime_s() > t_paused + 0.3);
  bridge.stop();
  REQUIRE(bridge.state() == EngineBridge::State::Stopped);
  REQUIRE_FALSE(bridge.threadJoinable());
}

TEST_CASE("pause at max speed is acknowledged within 100 ms", "[engine_bridge]") {
  Scenario sc = defaultScenario();
  sc.run.continuous = true;
  EngineBridge bridge;
  bridge.setSpeed(0.0);
  qint64 paused_at_ns = -1;
  QElapsedTimer clock;
  clock.start();
  // Queued to this (UI) thread: the time the event loop learns of the pause.
  QObject::connect(&bridge, &EngineBridge::stateChanged, &bridge, [&](EngineBridge::State s) {
    if (s == EngineBridge::State::Paused && paused_at_ns < 0) paused_at_ns = clock.nsecsElapsed();
  });
  REQUIRE(bridge.start(sc, QString()).isEmpty());
  // Up to 3 pause requests, each after 0.5 s at max speed: the bound holds for the best of
  // them. A pause the engine thread only honours between long batches fails all three; one
  // request that lands while the machine deschedules this process is measured again.
  std::vector<double> latencies_ms;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const qint64 started_ms = clock.elapsed();
    drainUntil(
        bridge, [&] { return clock.elapsed() > started_ms + 500; }, 5000);
    REQUIRE(bridge.state() == EngineBridge::State::Running);
    paused_at_ns = -1;
    const double sim_before = bridge.simTime_s();
    const qint64 requested_ns = clock.nsecsElapsed();
    bridge.pause();
    REQUIRE(waitUntil([&] { return paused_at_ns >= 0; }, 2000));
    latencies_ms.push_back((paused_at_ns - requested_ns) / 1e6);
    REQUIRE(sim_before > 0.5 * (attempt + 1));  // it really ran fast (~1000x real time)
    if (latencies_ms.back() < 100.0) break;
    bridge.resume();
    REQUIRE(waitUntil([&] { return bridge.state() == EngineBridge::State::Running; }, 2000));
  }
  INFO("pause latencies at max speed, ms: " << Catch::Detail::stringify(latencies_ms));
  REQUIRE(latencies_ms.back() < 100.0);
  bridge.stop();
}

TEST_CASE("gain changes are applied between steps or refused with the reason", "[engine_bridge]") {
  Scenario sc = defaultScenario();
  sc.run.continuous = true;
  EngineBridge bridge;
  QStringList reasons;
  QObject::connect(&bridge, &EngineBridge::controllerParamsApplied, &bridge,
                   [&](const QString& reason, double) { reasons << reason; });
  REQUIRE(bridge.start(sc, QString()).isEmpty());
  ControllerParams faster = sc.controller;
  faster.rho = 5.0;
  bridge.requestControllerParams(faster);
  REQUIRE(drainUntil(
              bridge, [&] { return reasons.size() == 1; }, 3000)
              .size() > 0);
  REQUIRE(reasons.size() == 1);
  REQUIRE(reasons[0].isEmpty());
  REQUIRE(bridge.scenario().controller.rho == 5.0);

  ControllerParams other_order = faster;
  other_order.beta = 0.5;
  bridge.requestControllerParams(other_order);
  drainUntil(
      bridge, [&] { return reasons.size() == 2; }, 3000);
  REQUIRE(reasons.size() == 2);
  REQUIRE(reasons[1].contains("beta"));
  REQUIRE(bridge.scenario().controller.beta == sc.controller.beta);
  bridge.stop();
}

TEST_CASE("stop and destruction join the engine thread promptly", "[engine_bridge]") {
  Scenario sc = defaultScenario();
  sc.run.continuous = true;
  QElapsedTimer clock;
  {
    EngineBridge bridge;
    bridge.setSpeed(0.0);
    REQUIRE(bridge.start(sc, QString()).isEmpty());
    drainUntil(
        bridge, [] { return false; }, 200);
    clock.start();
    bridge.stop();
    REQUIRE(clock.elapsed() < 1000);
    REQUIRE_FALSE(bridge.threadJoinable());
    REQUIRE(bridge.state() == EngineBridge::State::Stopped);

    REQUIRE(bridge.start(sc, QString()).isEmpty());  // a second run on the same bridge
    spin(100);
    clock.restart();
  }  // destroyed while running (ring full, thread waiting): must stop and join
  REQUIRE(clock.elapsed() < 1000);

  EngineBridge bridge;
  Scenario bad = sc;
  bad.profile.patient.body_mass_kg = -1.0;
  const QString err = bridge.start(bad, QString());
  REQUIRE(err.contains("body_mass_kg"));
  REQUIRE(bridge.state() == EngineBridge::State::Idle);
  REQUIRE_FALSE(bridge.threadJoinable());
}

TEST_CASE("an emergency stop ends the run with a zero-current row at the next control instant",
          "[engine_bridge]") {
  QTemporaryDir dir;
  Scenario sc = defaultScenario();
  sc.run.continuous = true;
  EngineBridge bridge;
  bridge.setSpeed(1.0);
  const QString csv = dir.path() + "/run.csv";
  REQUIRE(bridge.start(sc, csv).isEmpty());
  std::vector<Sample> rows = drainUntil(
      bridge, [&] { return bridge.simTime_s() > 0.5; }, 5000);
  REQUIRE_FALSE(bridge.emergencyStopped());
  bridge.stop();
  REQUIRE_FALSE(bridge.threadJoinable());
  REQUIRE(bridge.state() == EngineBridge::State::Stopped);
  REQUIRE(bridge.emergencyStopped());
  bridge.samples().popInto(rows);
  REQUIRE(rows.size() >= 3);
  const Sample& last = rows.back();
  const Sample& before = rows[rows.size() - 2];
  // The current was really flowing, and the engine's stop row (Simulation::emergencyStop) cuts
  // it one control period after the last computed row: time strictly increasing.
  REQUIRE(std::abs(before.current_A) > 0.0);
  REQUIRE(last.current_A == 0.0);
  REQUIRE(last.current_cmd_A == 0.0);
  REQUIRE(last.emergency_stop);
  REQUIRE_FALSE(before.emergency_stop);
  REQUIRE(last.t_s == Approx(before.t_s + sc.run.dt_s).margin(1e-12));
  REQUIRE(last.t_s > before.t_s);
  REQUIRE(last.t_s == bridge.simTime_s());
  REQUIRE(bridge.metrics().steps == static_cast<long long>(rows.size()));  // metrics see it too

  // The committed recording ends with the same zero-current row.
  QFile f(csv);
  REQUIRE(f.open(QIODevice::ReadOnly));
  QList<QByteArray> lines = f.readAll().split('\n');
  lines.removeLast();  // after the final newline
  REQUIRE(lines.size() == static_cast<int>(rows.size()) + 1);
  const QList<QByteArray> fields = lines.back().split(',');
  REQUIRE(fields.value(7) == "0");  // current_A (docs/model.md §5 column 8)
  REQUIRE(fields.value(8) == "0");  // current_cmd_A
  // emergency_stop, before the two measured columns of docs/model.md §9 and tau_ext_Nm (§10).
  REQUIRE(fields.value(fields.size() - 4) == "1");
  const QList<QByteArray> before_fields = lines[lines.size() - 2].split(',');
  REQUIRE(before_fields.value(before_fields.size() - 4) == "0");

  // A run that ends by itself is not an emergency stop, and a second stop() changes nothing.
  sc.run.continuous = false;
  sc.run.duration_s = 0.2;
  bridge.setSpeed(0.0);
  REQUIRE(bridge.start(sc, QString()).isEmpty());
  rows = drainUntil(
      bridge, [&] { return bridge.state() == EngineBridge::State::Finished; }, 10000);
  bridge.stop();
  bridge.samples().popInto(rows);
  REQUIRE(bridge.state() == EngineBridge::State::Finished);
  REQUIRE_FALSE(bridge.emergencyStopped());
  REQUIRE(rows.size() == 201);
}

TEST_CASE("an engine that cannot keep up with real time says so, and clears when it catches up",
          "[engine_bridge]") {
  Scenario sc = defaultScenario();
  sc.run.continuous = true;
  EngineBridge bridge;
  bridge.setSpeed(10.0);
  // 16 steps (16 ms simulated) per wake-up of at least 5 ms: at most ~3.2x, whatever the
  // machine; at 10x the engine lags, resyncs, and must report it.
  bridge.setStepBudget(std::chrono::microseconds(0));
  REQUIRE(bridge.start(sc, QString()).isEmpty());
  REQUIRE(drainUntil(
              bridge, [&] { return bridge.fallingBehind(); }, 5000)
              .size() > 0);
  REQUIRE(bridge.fallingBehind());
  INFO("achieved speed " << bridge.achievedSpeed());
  REQUIRE(bridge.achievedSpeed() > 0.0);
  REQUIRE(bridge.achievedSpeed() < EngineBridge::kBehindRatio * 10.0);

  bridge.setStepBudget(EngineBridge::kStepBudget);  // the normal budget keeps up easily
  drainUntil(
      bridge, [&] { return !bridge.fallingBehind(); }, 5000);
  REQUIRE_FALSE(bridge.fallingBehind());
  REQUIRE(bridge.achievedSpeed() >= EngineBridge::kBehindRatio * 10.0);  // (catching up: > 10x)

  bridge.setStepBudget(std::chrono::microseconds(0));
  drainUntil(
      bridge, [&] { return bridge.fallingBehind(); }, 5000);
  REQUIRE(bridge.fallingBehind());
  bridge.pause();  // paused: nothing to keep up with
  REQUIRE(waitUntil([&] { return bridge.state() == EngineBridge::State::Paused; }, 2000));
  REQUIRE_FALSE(bridge.fallingBehind());
  bridge.stop();
  REQUIRE_FALSE(bridge.fallingBehind());
}

TEST_CASE("the recording reaches the disk at least once a second while running",
          "[engine_bridge]") {
  QTemporaryDir dir;
  Scenario sc = defaultScenario();
  sc.run.continuous = true;
  EngineBridge bridge;
  // 0.5x: ~120 kB/s of CSV (measured ~240 kB/s at 1x), so the 256 KiB block alone would hold
  // rows back ~2 s: only the timed flush keeps them within a second.
  bridge.setSpeed(0.5);
  const QString csv = dir.path() + "/run.csv";
  REQUIRE(bridge.start(sc, csv).isEmpty());
  REQUIRE(bridge.recordingFile() == csv + ".partial");
  // Every 100 ms of wall time, note the simulated time; each poll then checks that every row up
  // to the time noted 1 s (10 polls) earlier is in the file: those rows are all more than a
  // second old, whatever the pacing achieved (a catch-up burst after a stall makes rows with
  // old simulated times that are new on the wall clock; this check is not fooled by that).
  // 40 polls; at most 3 may fail, the length of one ~300 ms stall of the engine thread on a
  // loaded machine. Holding rows back (a flush every 2.5 s, or only full 256 KiB blocks, ~1.7 s
  // of rows at 1x) fails a third or more of them.
  QElapsedTimer wall;
  wall.start();
  std::vector<double> noted;
  int failed = 0, polls = 0;
  for (int k = 0; k < 50; ++k) {
    drainUntil(
        bridge, [&] { return wall.elapsed() >= 100 * (k + 1); }, 10000);
    noted.push_back(bridge.simTime_s());
    if (k < 10) continue;
    QFile f(csv + ".partial");
    REQUIRE(f.open(QIODevice::ReadOnly));
    const long long rows_on_disk = f.readAll().count('\n') - 1;  // minus the header
    const long long rows_due = static_cast<long long>(noted[k - 10] / sc.run.dt_s);
    ++polls;
    if (rows_on_disk < rows_due) {
      ++failed;
      UNSCOPED_INFO("poll " << k << ": rows up to t = " << noted[k - 10] << " s due (" << rows_due
                            << "), on disk " << rows_on_disk);
    }
  }
  REQUIRE(polls == 40);
  REQUIRE(failed <= 3);
  bridge.stop();
}

TEST_CASE("every signal of the bridge is emitted on the UI thread, in order", "[engine_bridge]") {
  // The engine thread must never call into Qt: Qt's queued events synchronise through futexes
  // that ThreadSanitizer cannot see. Direct connections run the slot on the emitting thread, so
  // a slot that finds itself on another thread proves an emit from the engine thread.
  Scenario sc = defaultScenario();
  sc.run.duration_s = 0.5;
  EngineBridge bridge;
  bridge.setSpeed(0.0);
  const Qt::HANDLE ui_thread = QThread::currentThreadId();
  std::vector<EngineBridge::State> states;
  int foreign_emits = 0, params_results = 0;
  QObject::connect(
      &bridge, &EngineBridge::stateChanged, &bridge,
      [&](EngineBridge::State s) {
        if (QThread::currentThreadId() != ui_thread) ++foreign_emits;
        states.push_back(s);
      },
      Qt::DirectConnection);
  QObject::connect(
      &bridge, &EngineBridge::controllerParamsApplied, &bridge,
      [&](const QString&, double) {
        if (QThread::currentThreadId() != ui_thread) ++foreign_emits;
        ++params_results;
      },
      Qt::DirectConnection);

  REQUIRE(bridge.start(sc, QString(), /*start_paused=*/true).isEmpty());
  bridge.requestControllerParams(sc.controller);
  bridge.step(3);
  REQUIRE(waitUntil([&] { return params_results == 1 && bridge.stepsDone() >= 3; }, 3000));
  bridge.resume();
  REQUIRE(waitUntil(
      [&] { return !states.empty() && states.back() == EngineBridge::State::Finished; }, 10000));
  CHECK(foreign_emits == 0);
  // Started paused, resumed, finished: the notices arrive in the order the engine made them.
  REQUIRE(states.size() >= 3);
  CHECK(states.front() == EngineBridge::State::Paused);
  CHECK(states[states.size() - 2] == EngineBridge::State::Running);
  CHECK(states.back() == EngineBridge::State::Finished);
}
