// A recording left by a crashed session, as the user meets it: the banner names the patient and
// the exercise (from the side file written when the run started), Save as… puts it where the
// user chooses, Show in folder opens the cache folder, Restore setup loads the crashed setup.
#include <QApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUrl>
#include <catch2/catch.hpp>

#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "ui/run/recording_recovery.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {

/// A crashed run: the partial CSV (7 rows and a truncated one) and its side file.
QString fabricateCrash(const QString& dir, const Scenario& sc) {
  QDir().mkpath(dir);
  const QString recording = dir + "/run-20260101-100000-000.csv";
  std::string text = csvHeader(4);
  Sample s{};
  for (int i = 0; i < 7; ++i) {
    s.t_s = i * 1e-3;
    appendCsvRow(text, s, 4);
  }
  text += "0.123,0.4";
  QFile f(recording + ".partial");
  REQUIRE(f.open(QIODevice::WriteOnly));
  f.write(text.data(), static_cast<qint64>(text.size()));
  f.close();
  QFile side(recordingSessionPath(recording));
  REQUIRE(side.open(QIODevice::WriteOnly));
  side.write(QByteArray::fromStdString(sessionToJson(sc)));
  return recording;
}

class UrlCatcher : public QObject {
  Q_OBJECT
 public:
  QList<QUrl> urls;
 public slots:
  void open(const QUrl& url) { urls << url; }
};

Scenario crashedScenario() {
  Scenario sc = defaultScenario();
  Problems problems;
  sc.profile = *resolveProfile("spastic-adult", profileDirs(), problems);
  sc.trajectory =
      *loadTrajectory(profileDirs().bundled + "/trajectories/seated-extension.json", problems);
  sc.controller.type = ControllerType::Itsmc;
  sc.run.duration_s = 12.0;
  sc.run.theta0_deg = 90.0;
  return sc;
}

}  // namespace

TEST_CASE("a recovered recording names its patient and exercise; Save as, Show, Restore",
          "[recovery_files]") {
  QTemporaryDir dir;
  const MainWindow::Options options = windowOptions(dir);
  const Scenario sc = crashedScenario();
  const QString recording = fabricateCrash(options.recordings_dir, sc);
  MainWindow w(options);
  w.show();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  INFO(w.recoveryBannerText().toStdString());
  CHECK(
      w.recoveryBannerText().contains(QString::fromUtf8("patient “Spastic adult (post-stroke)”")));
  CHECK(w.recoveryBannerText().contains(QString::fromUtf8("exercise “Seated knee extension”")));

  auto* show = w.findChild<QPushButton*>("recoveryShow");
  auto* restore = w.findChild<QPushButton*>("recoveryRestore");
  auto* save_as = w.findChild<QPushButton*>("recoverySaveAs");
  REQUIRE(show);
  REQUIRE(restore);
  REQUIRE(save_as);

  UrlCatcher catcher;
  QDesktopServices::setUrlHandler("file", &catcher, "open");
  QTest::mouseClick(show, Qt::LeftButton);
  QDesktopServices::unsetUrlHandler("file");
  REQUIRE(catcher.urls.size() == 1);
  CHECK(catcher.urls.front().toLocalFile() == QDir(options.recordings_dir).absolutePath());

  REQUIRE(restore->isVisible());
  QTest::mouseClick(restore, Qt::LeftButton);
  CHECK(w.scenario().profile.name == sc.profile.name);
  CHECK(w.scenario().trajectory.name == sc.trajectory.name);
  CHECK(w.scenario().controller.type == ControllerType::Itsmc);
  CHECK(w.scenario().run.duration_s == 12.0);
  CHECK(sessionToJson(w.scenario()) == sessionToJson(sc));

  // Save as…: the user types a name in the dialog; the CSV and its setup go there.
  const QString target = dir.path() + "/anna-week3.csv";
  auto* poll = new QTimer(&w);
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, target] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (!dialog || !dialog->isVisible()) return;
    poll->stop();
    // The proposed name says whose recording it is.
    if (auto* name = dialog->findChild<QLineEdit*>("fileNameEdit")) {
      CHECK(name->text().startsWith("Spastic adult (post-stroke) - Seated knee extension - "));
      name->selectAll();
      QTest::keyClicks(name, target);
      QTest::keyClick(name, Qt::Key_Return);
    }
    if (dialog->isVisible()) {
      dialog->selectFile(target);
      QMetaObject::invokeMethod(dialog, "accept");
    }
  });
  poll->start();
  QTest::mouseClick(save_as, Qt::LeftButton);
  REQUIRE(QFile::exists(target));
  CHECK(QFile::exists(target + ".session.json"));
  CHECK_FALSE(QFile::exists(recording + ".partial"));
  CHECK_FALSE(QFile::exists(recordingSessionPath(recording)));
  QFile saved(target);
  REQUIRE(saved.open(QIODevice::ReadOnly));
  CHECK(saved.readAll().count('\n') == 1 + 7);  // header + complete rows; the torn row dropped
  CHECK(w.recoveryBannerText().isEmpty());
}

TEST_CASE("a run writes its setup beside its recording and removes both", "[recovery_files]") {
  QTemporaryDir dir;
  const MainWindow::Options options = windowOptions(dir);
  {
    MainWindow w(options);
    w.setContinuous(true);
    w.startAction()->trigger();
    REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > 0.05; }, 5000));
    const QStringList side =
        QDir(options.recordings_dir).entryList({"*.session.json"}, QDir::Files);
    REQUIRE(side.size() == 1);
    Problems problems;
    const auto sc = loadSession((options.recordings_dir + "/" + side.front()).toStdString(),
                                profileDirs(), problems);
    REQUIRE(sc);
    CHECK(sessionToJson(*sc) == sessionToJson(w.bridge().scenario()));
    w.stopAction()->trigger();
  }
  CHECK(QDir(options.recordings_dir).entryList({"*.session.json"}, QDir::Files).isEmpty());
}

#include "recovery_files_test.moc"
