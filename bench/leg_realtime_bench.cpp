// The engine's real-time margin with the leg view on (issue 25): the real window (offscreen,
// 1920×1080, the charts redrawing every frame), the default 20 s run, once with the Leg tab in
// front (the view repainting at the charts' rate) and once with the Patient tab: at max speed the
// simulated seconds per wall second (the margin over real time), at 1× the speed achieved over
// the run's last second and whether the engine ever fell behind. Figures, not pass/fail.
//   build/default/bench/leg_realtime_bench
#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QThread>
#include <cstdio>
#include <cstdlib>

#include "engine/io/io.h"
#include "ui/window/main_window.h"

using namespace kjosim;

namespace {

bool ended(ui::MainWindow& w) {
  const auto s = w.bridge().state();
  return s == ui::EngineBridge::State::Finished || s == ui::EngineBridge::State::Stopped ||
         s == ui::EngineBridge::State::Faulted;
}

/// Runs the window's run to its end; returns the wall seconds it took. `behind`: whether the
/// engine said it fell behind at any frame.
double runOnce(ui::MainWindow& w, const QString& tab, double speed, bool* behind,
               double* last_speed) {
  w.setDuration_s(speed > 0.0 ? 6.0 : 20.0);
  w.setSpeedFactor(speed);
  w.showTab("patient");
  QElapsedTimer clock;
  clock.start();
  w.startRun();
  w.showTab(tab);  // after Start, which may show the Leg tab itself
  *behind = false;
  while (!ended(w)) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    if (w.bridge().fallingBehind()) *behind = true;
    if (w.bridge().achievedSpeed() > 0.0) *last_speed = w.bridge().achievedSpeed();
    QThread::msleep(1);
  }
  return static_cast<double>(clock.nsecsElapsed()) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  QTemporaryDir dir;
  ui::MainWindow::Options o;
  o.dirs = defaultProfileDirs();
  o.dirs.user = (dir.path() + "/profiles").toStdString();
  o.recordings_dir = dir.path() + "/recordings";
  o.remember_settings = false;
  o.confirm_close = false;
  ui::MainWindow w(o);
  w.resize(1920, 1080);
  w.show();
  std::printf("| tab in front | speed | simulated s | wall s | sim s per wall s | fell behind |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const char* tab : {"leg", "patient"}) {
    for (double speed : {0.0, 1.0}) {
      bool behind = false;
      double achieved = 0.0;
      const double wall_s = runOnce(w, tab, speed, &behind, &achieved);
      const double sim_s = w.bridge().simTime_s();
      std::printf("| %s | %s | %.1f | %.2f | %.1f%s | %s |\n", tab, speed > 0.0 ? "1x" : "max",
                  sim_s, wall_s, sim_s / wall_s,
                  speed > 0.0
                      ? qPrintable(QString(" (achieved %1 at the end)").arg(achieved, 0, 'f', 3))
                      : "",
                  behind ? "yes" : "no");
    }
  }
  return 0;
}
