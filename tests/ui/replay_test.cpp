// Replay sources and clock: a recording read back gives the run's own values at every replayed
// time; a hostile or foreign file is refused in words, never hangs; the clock plays, stops at the
// end and restarts.
#include <sys/stat.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "engine/io/recorder.h"
#include "ui/leg/replay.h"

using kjosim::CsvRecorder;
using kjosim::Sample;
using kjosim::Scenario;
using kjosim::Signal;
using kjosim::Simulation;
using kjosim::ui::channelIndex;
using kjosim::ui::readRunRecording;
using kjosim::ui::ReplayClock;
using kjosim::ui::runIntoHistory;

namespace {

constexpr double kRadToDeg = 57.295779513082320876798;

Scenario shortRun() {
  Scenario sc;
  sc.run.duration_s = 2.0;
  return sc;
}

/// Records `sc` to path as the GUI does and returns its rows.
std::vector<Sample> record(const Scenario& sc, const QString& path, bool stop_at_1s = false) {
  Simulation sim(sc);
  CsvRecorder rec(path.toStdString(), sim.regressorSize());
  REQUIRE(rec.ok());
  std::vector<Sample> rows;
  while (sim.advance()) {
    rows.push_back(sim.sample());
    rec.write(sim.sample());
    if (stop_at_1s && sim.time_s() >= 1.0) break;
  }
  if (stop_at_1s) {
    REQUIRE(sim.emergencyStop());
    rows.push_back(sim.sample());
    rec.write(sim.sample());
  }
  REQUIRE(rec.commit());
  return rows;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  REQUIRE(f.open(QIODevice::WriteOnly));
  f.write(text);
}

}  // namespace

TEST_CASE("a recording read back gives the run's angle at every replayed time", "[replay]") {
  QTemporaryDir dir;
  const QString path = dir.filePath("run.csv");
  const std::vector<Sample> rows = record(shortRun(), path);
  std::optional<double> stop_s;
  std::string error;
  const auto history = readRunRecording(path.toStdString(), &stop_s, &error);
  REQUIRE(history);
  CHECK(error.empty());
  CHECK_FALSE(stop_s);
  REQUIRE(history->rowCount() == static_cast<long long>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); i += 97) {
    const auto v = history->valueAt(rows[i].t_s);
    REQUIRE(v);
    CHECK(v->exact);
    CHECK(v->t_s == rows[i].t_s);
    const float theta_deg = v->values[static_cast<std::size_t>(channelIndex(Signal::Angle))];
    CHECK(theta_deg == static_cast<float>(rows[i].theta_rad * kRadToDeg));
    const float i_A = v->values[static_cast<std::size_t>(channelIndex(Signal::Current))];
    CHECK(i_A == static_cast<float>(rows[i].current_A));
  }
}

TEST_CASE("a recording's emergency stop is found for the replay", "[replay]") {
  QTemporaryDir dir;
  const QString path = dir.filePath("stopped.csv");
  const std::vector<Sample> rows = record(shortRun(), path, true);
  std::optional<double> stop_s;
  std::string error;
  REQUIRE(readRunRecording(path.toStdString(), &stop_s, &error));
  REQUIRE(stop_s);
  CHECK(*stop_s == rows.back().t_s);
}

TEST_CASE("a replay run of a scenario is the run itself", "[replay]") {
  Simulation sim(shortRun());
  std::vector<Sample> rows;
  while (sim.advance()) rows.push_back(sim.sample());
  const auto history = runIntoHistory(shortRun());
  REQUIRE(history);
  REQUIRE(history->rowCount() == static_cast<long long>(rows.size()));
  const auto v = history->valueAt(rows[1234].t_s);
  REQUIRE(v);
  CHECK(v->values[static_cast<std::size_t>(channelIndex(Signal::Angle))] ==
        static_cast<float>(rows[1234].theta_rad * kRadToDeg));
  CHECK_FALSE(runIntoHistory(shortRun(), [] { return true; }));
}

TEST_CASE("a foreign or broken recording is refused in words", "[replay]") {
  QTemporaryDir dir;
  std::optional<double> stop_s;
  std::string error;
  const QString good = dir.filePath("good.csv");
  record(shortRun(), good);
  QFile f(good);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QByteArray text = f.readAll();
  const QByteArray header = text.left(text.indexOf('\n') + 1);

  SECTION("not a recording") {
    writeText(dir.filePath("x.csv"), "t_s,theta_deg\n0,10\n");
    CHECK_FALSE(readRunRecording(dir.filePath("x.csv").toStdString(), &stop_s, &error));
    CHECK(contains(error, "x.csv is not a run recording of KJO Sim"));
  }
  SECTION("a short row") {
    writeText(dir.filePath("short.csv"), header + "0,1,2\n");
    CHECK_FALSE(readRunRecording(dir.filePath("short.csv").toStdString(), &stop_s, &error));
    CHECK(contains(error, "short.csv, line 2: 3 values where the header has"));
  }
  SECTION("a word where a number belongs") {
    QByteArray row = text.mid(header.size(), text.indexOf('\n', header.size()) - header.size());
    row.replace(0, row.indexOf(','), "soon");
    writeText(dir.filePath("word.csv"), header + row + "\n");
    CHECK_FALSE(readRunRecording(dir.filePath("word.csv").toStdString(), &stop_s, &error));
    CHECK(contains(error, "line 2: \"soon\" is not a finite number"));
  }
  SECTION("time going back") {
    const QByteArray rows = text.mid(header.size());
    const QByteArray first = rows.left(rows.indexOf('\n') + 1);
    const QByteArray second =
        rows.mid(first.size(), rows.indexOf('\n', first.size()) + 1 - first.size());
    writeText(dir.filePath("back.csv"), header + second + first);
    CHECK_FALSE(readRunRecording(dir.filePath("back.csv").toStdString(), &stop_s, &error));
    CHECK(contains(error, "line 3: the time 0 s goes back"));
  }
  SECTION("a header and nothing else") {
    writeText(dir.filePath("empty.csv"), header);
    CHECK_FALSE(readRunRecording(dir.filePath("empty.csv").toStdString(), &stop_s, &error));
    CHECK(contains(error, "has a header but no rows"));
  }
  SECTION("a FIFO is refused at once, never waited on") {
    const QString fifo = dir.filePath("pipe.csv");
    REQUIRE(::mkfifo(fifo.toLocal8Bit().constData(), 0600) == 0);
    CHECK_FALSE(readRunRecording(fifo.toStdString(), &stop_s, &error));
    CHECK(contains(error, "pipe.csv"));
    CHECK(contains(error, "FIFO"));
  }
  SECTION("a folder") {
    CHECK_FALSE(readRunRecording(dir.path().toStdString(), &stop_s, &error));
    CHECK(contains(error, "folder"));
  }
}

TEST_CASE("the replay clock plays at its speed, stops at the end and restarts", "[replay]") {
  ReplayClock c;
  c.setSpan(0.0, 10.0);
  CHECK_FALSE(c.playing());
  c.advance(1.0);
  CHECK(c.time_s() == 0.0);  // paused: no motion
  c.setSpeed(2.0);
  c.play();
  c.advance(1.5);
  CHECK(c.time_s() == 3.0);
  c.seek(-5.0);
  CHECK(c.time_s() == 0.0);
  c.seek(9.0);
  c.advance(1.0);
  CHECK(c.time_s() == 10.0);
  CHECK_FALSE(c.playing());  // stopped at the end
  c.play();
  CHECK(c.time_s() == 0.0);  // from the start again
  c.setSpeed(-1.0);
  CHECK(c.speed() == 2.0);  // refused
}
