// Safety and robustness in the window (issue 5): the emergency stop cuts the current to 0 A and
// says so; a slow engine is reported while it lags; a recording left by a crashed session is
// offered for recovery (kept as CSV without its truncated last line, or deleted), but never the
// recording of a live window.
#include <catch2/catch.hpp>

#include <QAction>
#include <QDir>
#include <QFile>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>

#include "engine/io/recorder.h"
#include "ui/run/recording_recovery.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::waitUntil;

namespace {

/// A recording as a crash leaves it: header, `rows` complete rows, then half a row.
QString writeCrashedRecording(const QString& dir, const QString& name, int rows) {
  QDir().mkpath(dir);
  std::string text = csvHeader(4);
  Sample s{};
  for (int i = 0; i < rows; ++i) {
    s.t_s = i * 1e-3;
    s.current_A = 0.5;
    appendCsvRow(text, s, 4);
  }
  text += "0.123,0.4,0.3";  // the row being written when the process died
  const QString path = dir + "/" + name + ".partial";
  QFile f(path);
  f.open(QIODevice::WriteOnly);
  f.write(text.data(), static_cast<qint64>(text.size()));
  return path;
}

QList<QByteArray> fileLines(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll().split('\n');
}

}  // namespace

TEST_CASE("a partial recording is inspected, kept without its truncated line, or discarded",
          "[recovery]") {
  QTemporaryDir dir;
  const QString rec = dir.path() + "/recordings";
  const QString a = writeCrashedRecording(rec, "run-a.csv", 5);
  PartialRecording r = inspectPartialRecording(a);
  REQUIRE(r.has_header);
  REQUIRE(r.rows == 5);
  REQUIRE(r.complete_bytes < QFileInfo(a).size());

  QString error;
  const QString kept = keepInterruptedRecording(r, &error);
  INFO(error.toStdString());
  REQUIRE(kept == rec + "/run-a-recovered.csv");
  REQUIRE_FALSE(QFile::exists(a));
  const QList<QByteArray> lines = fileLines(kept);
  REQUIRE(lines.size() == 1 + 5 + 1);  // header, rows, "" after the last newline
  REQUIRE(lines.back().isEmpty());     // the half row is gone
  REQUIRE(lines[5].startsWith("0.004,"));

  // A second recovery of the same name does not overwrite the first.
  const QString a2 = writeCrashedRecording(rec, "run-a.csv", 2);
  REQUIRE(keepInterruptedRecording(inspectPartialRecording(a2), &error) ==
          rec + "/run-a-recovered-2.csv");

  // Not a recording: refused with the reason, and it can still be discarded.
  const QString junk = rec + "/junk.csv.partial";
  QFile j(junk);
  REQUIRE(j.open(QIODevice::WriteOnly));
  j.write("hello\nworld\n");
  j.close();
  r = inspectPartialRecording(junk);
  REQUIRE_FALSE(r.has_header);
  REQUIRE(keepInterruptedRecording(r, &error).isEmpty());
  REQUIRE(error.contains("no CSV header"));
  REQUIRE(discardInterruptedRecording(r, &error));
  REQUIRE_FALSE(QFile::exists(junk));
  REQUIRE(findInterruptedRecordings(rec).isEmpty());
}

TEST_CASE("the emergency stop cuts the motor current to 0 A and says so", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  w.setContinuous(true);
  w.startAction()->trigger();
  REQUIRE(waitUntil([&] { return w.history().endTime_s() > 1.0; }, 10000));
  REQUIRE(w.runNoticeText().isEmpty());
  w.stopAction()->trigger();  // what Esc / F12 / the red button do
  REQUIRE(w.bridge().state() == EngineBridge::State::Stopped);
  REQUIRE_FALSE(w.bridge().threadJoinable());
  const double t_stop = w.bridge().simTime_s();
  const QString expected =
      QString("Emergency stop at t = %1 s: motor current set to 0 A").arg(t_stop, 0, 'f', 3);
  REQUIRE(w.runNoticeText() == expected);
  REQUIRE(w.statusBar()->currentMessage() == expected);
  // The history the current chart draws ends at the stop time with 0 A, after a real current.
  REQUIRE(w.history().endTime_s() == t_stop);
  const auto last = w.history().valueAt(t_stop + 1.0);
  REQUIRE(last);
  REQUIRE(last->t_s == t_stop);
  REQUIRE(last->values[channelIndex(Signal::Current)] == 0.0f);
  const auto before = w.history().valueAt(t_stop - 0.001);
  REQUIRE(before);
  REQUIRE(before->values[channelIndex(Signal::Current)] != 0.0f);
  REQUIRE(w.charts()->mainPointCount(ChartId::Current) > 0);
  // The exported recording ends with the same row.
  QString error;
  REQUIRE(w.exportCsv(dir.path() + "/stopped.csv", &error));
  QList<QByteArray> lines = fileLines(dir.path() + "/stopped.csv");
  REQUIRE(lines.size() >= 3);
  REQUIRE(lines[lines.size() - 2].split(',').value(7) == "0");

  w.startAction()->trigger();  // a new run clears the notice
  REQUIRE(w.runNoticeText().isEmpty());
  w.stopAction()->trigger();
}

TEST_CASE("the window warns while the engine runs slower than real time", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  w.setContinuous(true);
  w.setSpeedFactor(10.0);
  w.bridge().setStepBudget(std::chrono::microseconds(0));  // see the bridge test: ~3x at most
  w.startAction()->trigger();
  REQUIRE(waitUntil([&] { return !w.runNoticeText().isEmpty(); }, 8000));
  INFO(w.runNoticeText().toStdString());
  REQUIRE(w.runNoticeText().startsWith(
      QString::fromUtf8("The simulation is running slower than 10× (")));
  REQUIRE(w.runNoticeText().endsWith(QString::fromUtf8("×)")));
  w.bridge().setStepBudget(EngineBridge::kStepBudget);
  // The notice must go once the engine keeps up again. On a loaded 2-core machine the engine may
  // still trail 10x for a while (a speed window with a descheduled thread reads below 97 %), and
  // then the notice is right to stay: each wait that ends with it still shown must find the
  // engine really behind, and three such windows are allowed before the test fails.
  bool cleared = false;
  for (int attempt = 0; attempt < 3 && !cleared; ++attempt) {
    cleared = waitUntil([&] { return w.runNoticeText().isEmpty(); }, 8000);
    if (!cleared) {
      INFO("attempt " << attempt << ": achieved " << w.bridge().achievedSpeed() << "x of 10x");
      REQUIRE(w.bridge().achievedSpeed() < EngineBridge::kCaughtUpRatio * 10.0);
    }
  }
  CHECK(cleared);
  w.stopAction()->trigger();
}

TEST_CASE("a recording from an interrupted session is offered: keep or discard", "[main_window]") {
  QTemporaryDir dir;
  const MainWindow::Options options = test::windowOptions(dir);
  const QString a = writeCrashedRecording(options.recordings_dir, "run-20260101-100000-000.csv", 7);
  const QString b = writeCrashedRecording(options.recordings_dir, "run-20260101-110000-000.csv", 3);
  {
    QFile older(a);  // a is the older one: offered first
    REQUIRE(older.open(QIODevice::ReadWrite));
    REQUIRE(older.setFileTime(QDateTime::currentDateTime().addSecs(-120),
                              QFileDevice::FileModificationTime));
  }
  {
    MainWindow w(options);
    w.show();
    auto* keep = w.findChild<QPushButton*>("recoveryKeep");
    auto* discard = w.findChild<QPushButton*>("recoveryDiscard");
    REQUIRE(keep);
    REQUIRE(discard);
    INFO(w.recoveryBannerText().toStdString());
    REQUIRE(
        w.recoveryBannerText().startsWith("A recording from an interrupted session was found ("));
    REQUIRE(w.recoveryBannerText().contains(", 7 rows)"));
    REQUIRE(w.startAction()->isEnabled());  // non-modal: the window works meanwhile

    keep->click();
    const QString kept = options.recordings_dir + "/run-20260101-100000-000-recovered.csv";
    REQUIRE(QFile::exists(kept));
    REQUIRE_FALSE(QFile::exists(a));
    const QList<QByteArray> lines = fileLines(kept);
    REQUIRE(lines.size() == 1 + 7 + 1);
    REQUIRE(lines.back().isEmpty());  // the truncated last line was dropped
    REQUIRE(w.statusBar()->currentMessage().contains(kept));

    REQUIRE(w.recoveryBannerText().contains(", 3 rows)"));  // the next one
    discard->click();
    REQUIRE_FALSE(QFile::exists(b));
    REQUIRE(w.recoveryBannerText().isEmpty());
    REQUIRE(w.findChild<QWidget*>("recoveryBanner")->isHidden());
  }
  {
    MainWindow w(options);  // nothing left to offer
    REQUIRE(w.recoveryBannerText().isEmpty());
  }
}

TEST_CASE("the recording of a live window is not offered for recovery", "[main_window]") {
  QTemporaryDir dir;
  const MainWindow::Options options = test::windowOptions(dir);
  MainWindow running(options);
  running.setContinuous(true);
  running.stepAction()->trigger();  // a run paused at t = 0: its .partial file exists, locked
  REQUIRE(running.bridge().state() == EngineBridge::State::Paused);
  REQUIRE(QFile::exists(running.bridge().recordingFile()));
  REQUIRE(running.bridge().recordingFile().endsWith(".partial"));
  {
    MainWindow second(options);
    REQUIRE(second.recoveryBannerText().isEmpty());
  }
  REQUIRE(QFile::exists(running.bridge().recordingFile()));
  running.stopAction()->trigger();
}
