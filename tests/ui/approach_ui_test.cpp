// Start-up as a device does it, in the window (docs/model.md §9.2, docs/gui.md "Start-up"): the
// run form's Start follows the exercise (approach for every exercise but the paper's) as an
// undoable edit that never overrides the user's choice; a run with the approach shades and labels
// it on every chart with θd drawn through it; the metrics panel says where the verdict judges from.
#include <catch2/catch.hpp>

#include <QComboBox>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

#include "ui/run/charts_panel.h"
#include "ui/run/metrics_panel.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/setup/trajectory_preview.h"
#include "ui/widgets/chart_legend.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::runEnded;
using test::spin;
using test::waitUntil;

namespace {

QAction* exampleAction(MainWindow& w, const char* contains) {
  for (QToolButton* b : w.trajectoryPanel()->findChildren<QToolButton*>()) {
    if (b->text() != "Examples") continue;
    for (QAction* a : b->menu()->actions())
      if (a->text().contains(contains)) return a;
  }
  return nullptr;
}

/// Picks a start in the run form's combo box with the keyboard, as a user would.
void chooseStart(FieldForm* run, const QString& token) {
  auto* combo = qobject_cast<QComboBox*>(run->editor("start"));
  REQUIRE(combo);
  combo->setFocus();
  const int target = combo->findData(token) >= 0 ? combo->findData(token) : combo->findText(token);
  REQUIRE(target >= 0);
  while (combo->currentIndex() < target) QTest::keyClick(combo, Qt::Key_Down);
  while (combo->currentIndex() > target) QTest::keyClick(combo, Qt::Key_Up);
  spin(30);
  REQUIRE(run->text("start") == token);
}

void clickStart(MainWindow& w) {
  auto* bar = w.findChild<QToolBar*>("runToolBar");
  REQUIRE(bar);
  QWidget* button = bar->widgetForAction(w.startAction());
  REQUIRE(button);
  QTest::mouseClick(button, Qt::LeftButton);
}

}  // namespace

TEST_CASE("Start follows the exercise: approach but for the paper's, undoable, never over the user",
          "[approach_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  FieldForm* run = w.controllerPanel()->runForm();
  REQUIRE(run->hasRow("start"));
  REQUIRE(run->hasRow("approach_s"));
  CHECK(run->text("start") == "paper");  // the paper's scenario starts the paper's way
  CHECK(w.scenario().run.start == StartMode::Paper);
  QAction* seated = exampleAction(w, "eated");
  QAction* cpm = exampleAction(w, "assive");
  QAction* paper = exampleAction(w, "aper");
  REQUIRE(seated);
  REQUIRE(cpm);
  REQUIRE(paper);
  w.showTab("exercise");
  seated->trigger();
  spin(50);
  CHECK(run->text("start") == "approach");
  CHECK(w.scenario().run.start == StartMode::Approach);
  // Undo (Ctrl+Z, as a user) takes the automatic start back with the pick.
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  spin(50);
  CHECK(run->text("start") == "paper");
  CHECK(w.scenario().run.start == StartMode::Paper);
  // Redo brings it back.
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  spin(50);
  CHECK(run->text("start") == "approach");
  // The paper's sinusoid again: paper.
  paper->trigger();
  spin(50);
  CHECK(run->text("start") == "paper");
  // The user picks approach for the paper's exercise: another exercise and back keep it.
  chooseStart(run, "approach");
  cpm->trigger();
  spin(50);
  paper->trigger();
  spin(50);
  CHECK(run->text("start") == "approach");
  CHECK(w.scenario().run.start == StartMode::Approach);
  // And a paper start the user chose for a seated exercise stays too.
  chooseStart(run, "paper");
  seated->trigger();
  spin(50);
  CHECK(run->text("start") == "paper");
}

TEST_CASE("A session's own start is kept when it loads", "[approach_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  const QString file = shown.dir.path() + "/cpm-paper.json";
  Scenario sc = test::defaultScenario();
  Problems problems;
  sc.trajectory = *loadTrajectory(profileDirs().bundled + "/trajectories/slow-cpm.json", problems);
  sc.run.start = StartMode::Paper;
  sc.run.theta0_deg = 30.0;
  QFile out(file);
  REQUIRE(out.open(QIODevice::WriteOnly));
  out.write(QByteArray::fromStdString(sessionToJson(sc)));
  out.close();
  QString error;
  REQUIRE(w.loadSessionFile(file, &error));
  spin(50);
  CHECK(w.scenario().trajectory.name == sc.trajectory.name);
  CHECK(w.scenario().run.start == StartMode::Paper);
  CHECK(w.controllerPanel()->runForm()->text("start") == "paper");
}

TEST_CASE("The approach is shaded and labelled on every chart, θd drawn through it",
          "[approach_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  FieldForm* run = w.controllerPanel()->runForm();
  chooseStart(run, "approach");
  w.setDuration_s(6.0);
  w.setSpeedFactor(0.0);
  clickStart(w);
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  spin(200);
  ChartsPanel* charts = w.charts();
  REQUIRE(charts->approachEnd_s());
  CHECK(*charts->approachEnd_s() == 3.0);
  for (int i = 0; i < charts->chartCount(); ++i) {
    INFO("chart " << charts->specAt(i).title.toStdString());
    REQUIRE(charts->chartAt(i)->band());
    CHECK(charts->chartAt(i)->band()->first == 0.0);
    CHECK(charts->chartAt(i)->band()->second == 3.0);
    CHECK(charts->chartAt(i)->bandLabel() == "approach");
  }
  // θd through the approach: from the 90° rest angle to the sinusoid's 45° at 3 s, as the
  // engine's run reference says.
  const auto ref = makeRunTrajectory(w.scenario(), 90.0 * M_PI / 180.0);
  const QList<QPointF> pts = w.history().decimate(Signal::AngleRef, 0.0, 3.0, 60);
  REQUIRE(pts.size() > 20);
  for (const QPointF& p : pts) {
    if (p.x() < 0.0 || p.x() > 6.0) continue;
    CHECK(p.y() == Approx(ref->sample(p.x()).angle_rad * 180.0 / M_PI).margin(1e-9));
  }
  CHECK(pts.front().y() == Approx(90.0));
  // Painted: inside the band the plot is tinted yellow, after it white.
  LiveChart* angle = charts->chart(ChartId::Angle);
  charts->showChart(ChartId::Angle);
  spin(50);
  const QImage img = angle->grab().toImage();
  const QPointF in_band = angle->chart()->mapToPosition(QPointF(1.5, 110.0));
  const QPointF after = angle->chart()->mapToPosition(QPointF(4.5, 110.0));
  const QColor tint = img.pixelColor(in_band.toPoint());
  const QColor plain = img.pixelColor(after.toPoint());
  INFO("band pixel " << tint.name().toStdString() << ", after " << plain.name().toStdString());
  CHECK(tint.blue() < plain.blue() - 15);  // yellow: less blue than the white plot
  CHECK(tint.red() > 200);
  // The metrics panel says where the verdict judges from.
  CHECK(w.metricsPanel()->judgedFromLabel() == "Judged from (end of the approach)");
  CHECK(w.metricsPanel()->judgedFromText() == "3.000 s");
  // Back to a paper start: no band on the next run, the profile's start-up in the panel.
  chooseStart(run, "paper");
  clickStart(w);
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  spin(200);
  CHECK_FALSE(charts->approachEnd_s());
  CHECK_FALSE(angle->band());
  CHECK(w.metricsPanel()->judgedFromLabel() == "Judged from (after start-up)");
  CHECK(w.metricsPanel()->judgedFromText() == "2.000 s");
}

TEST_CASE("The exercise preview is on the run's clock: the approach first, shaded",
          "[approach_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  REQUIRE(w.showTab("exercise"));
  QAction* pick = exampleAction(w, "Seated knee extension");
  REQUIRE(pick);
  pick->trigger();
  spin(30);
  w.setDuration_s(12.0);
  spin(30);
  REQUIRE(w.scenario().run.start == StartMode::Approach);
  const double approach_s = w.scenario().run.approach_s;
  TrajectoryPreview* preview = w.trajectoryPanel()->preview();
  CHECK(preview->exerciseStart_s() == approach_s);
  // The title leads the preview's legend above the plot (ChartLegend takes it from the chart).
  auto* preview_legend = w.trajectoryPanel()->findChild<ChartLegend*>();
  REQUIRE(preview_legend);
  CHECK(preview_legend->title().contains("approach"));
  // Waypoint 2 (2.5 s, 20° in the exercise) is drawn where the run reaches it: 3 s later.
  QChart* chart = preview->chart();
  const QPointF drawn = chart->mapToValue(
      chart->mapFromScene(preview->mapToScene(preview->handlePosition(1).toPoint())));
  CHECK(drawn.x() == Approx(2.5 + approach_s).margin(0.1));
  CHECK(drawn.y() == Approx(20.0).margin(1.0));
  // A paper start: the exercise from t = 0 again.
  chooseStart(w.controllerPanel()->runForm(), "paper");
  CHECK(preview->exerciseStart_s() == 0.0);
  const QPointF paper = chart->mapToValue(
      chart->mapFromScene(preview->mapToScene(preview->handlePosition(1).toPoint())));
  CHECK(paper.x() == Approx(2.5).margin(0.1));
}

TEST_CASE("A waypoint dragged straight up keeps its time", "[approach_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  REQUIRE(w.showTab("exercise"));
  QAction* pick = exampleAction(w, "Seated knee extension");
  REQUIRE(pick);
  pick->trigger();
  spin(30);
  TrajectoryPreview* preview = w.trajectoryPanel()->preview();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  QWidget* viewport = preview->viewport();
  // Grabbed a little right of its centre, as a hand does, and moved straight up.
  const QPoint grab = preview->handlePosition(3).toPoint() + QPoint(4, 0);  // viewport coords
  const double t0_s = w.scenario().trajectory.waypoints.at(3).at(0);
  QTest::mousePress(viewport, Qt::LeftButton, {}, grab);
  for (int dy = 5; dy <= 40; dy += 5) {
    QMouseEvent move(QEvent::MouseMove, QPointF(grab + QPoint(0, -dy)),
                     viewport->mapToGlobal(QPointF(grab + QPoint(0, -dy))), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(viewport, &move);
  }
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, grab + QPoint(0, -40));
  spin(30);
  CHECK(w.scenario().trajectory.waypoints.at(3).at(0) == t0_s);
  CHECK(w.scenario().trajectory.waypoints.at(3).at(1) > 90.0);  // it did move up
}
