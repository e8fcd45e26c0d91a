// The window's two views (view_mode.h): the clinical one on a first start, the engineering one
// a click away, the choice kept; the effort chart in % of the drive's limit; the metrics in plain
// words.
#include <catch2/catch.hpp>

#include <QAction>
#include <QMenuBar>
#include <QPushButton>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>
#include <cmath>

#include "ui/run/charts_panel.h"
#include "ui/run/compare.h"
#include "ui/run/metrics_panel.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/widgets/live_chart.h"
#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;
using test::waitUntil;

namespace {

constexpr ChartId kClinicalCharts[] = {ChartId::Angle, ChartId::Error, ChartId::Effort};
constexpr ChartId kEngineeringCharts[] = {ChartId::Angle,     ChartId::Error,
                                          ChartId::Surface,   ChartId::Current,
                                          ChartId::Estimates, ChartId::HumanTorque};

bool tabShown(MainWindow& w, QWidget* page) {
  QTabWidget* tabs = test::setupTabs(w);
  return tabs->isTabVisible(tabs->indexOf(page));
}

QPushButton* cornerToggle(MainWindow& w) {
  return qobject_cast<QPushButton*>(w.menuBar()->cornerWidget(Qt::TopRightCorner));
}

void runToEnd(MainWindow& w, double duration_s) {
  w.setDuration_s(duration_s);
  w.setSpeedFactor(0.0);
  w.startRun();
  REQUIRE(waitUntil([&] { return test::runEnded(w); }, 30000));
  w.processFrame();
}

}  // namespace

TEST_CASE("a first start shows the clinical view; the corner button and Ctrl+2 switch",
          "[view_mode]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  ChartsPanel* charts = w.charts();
  REQUIRE(w.viewMode()->view() == ChartView::Clinical);
  for (ChartId id : kClinicalCharts) {
    INFO("chart " << int(id));
    CHECK(charts->chartShown(id));
    CHECK(charts->chartFrame(id)->isVisible());
  }
  for (ChartId id :
       {ChartId::Surface, ChartId::Current, ChartId::Estimates, ChartId::HumanTorque}) {
    INFO("chart " << int(id));
    CHECK_FALSE(charts->chartShown(id));
    CHECK_FALSE(charts->chartFrame(id)->isVisible());
  }
  CHECK_FALSE(tabShown(w, w.comparePanel()));
  CHECK(tabShown(w, w.controllerPanel()));  // Tune for this patient lives there
  for (QWidget* box : w.findChildren<QWidget*>("derivedBox")) CHECK_FALSE(box->isVisible());
  // The metrics: the clinical rows shown, the engineering ones hidden.
  auto* clinical_head = w.metricsPanel()->findChild<QWidget*>("clinicalHeading");
  auto* judged_head = w.metricsPanel()->findChild<QWidget*>("judgedHeading");
  REQUIRE(clinical_head);
  REQUIRE(judged_head);
  CHECK(clinical_head->isVisible());
  CHECK_FALSE(judged_head->isVisible());
  // The error chart's time axis is compact (upper row), the effort chart's says t [s].
  CHECK_FALSE(charts->chart(ChartId::Error)->xAxis()->isTitleVisible());
  CHECK(charts->chart(ChartId::Effort)->xAxis()->isTitleVisible());

  // One click on the corner button: the engineering view.
  QPushButton* toggle = cornerToggle(w);
  REQUIRE(toggle);
  CHECK(toggle->text() == "Engineering view");
  CHECK_FALSE(toggle->accessibleName().isEmpty());
  QTest::mouseClick(toggle, Qt::LeftButton);
  spin(50);
  CHECK(w.viewMode()->view() == ChartView::Engineering);
  CHECK(w.viewMode()->engineeringAction()->isChecked());
  for (ChartId id : kEngineeringCharts) {
    INFO("chart " << int(id));
    CHECK(charts->chartShown(id));
  }
  CHECK_FALSE(charts->chartShown(ChartId::Effort));
  CHECK(tabShown(w, w.comparePanel()));
  CHECK(judged_head->isVisible());
  CHECK_FALSE(clinical_head->isVisible());
  CHECK(charts->chart(ChartId::HumanTorque)->xAxis()->isTitleVisible());
  CHECK_FALSE(charts->chart(ChartId::Angle)->xAxis()->isTitleVisible());
  CHECK(toggle->text() == "Clinical view");

  // Ctrl+1 / Ctrl+2 from the keyboard.
  QTest::keyClick(&w, Qt::Key_1, Qt::ControlModifier);
  spin(50);
  CHECK(w.viewMode()->view() == ChartView::Clinical);
  QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);
  spin(50);
  CHECK(w.viewMode()->view() == ChartView::Engineering);
}

TEST_CASE("the view is remembered; a hidden tab asked for shows the engineering view",
          "[view_mode]") {
  QTemporaryDir dir;
  qputenv("KJOSIM_USER_DIR", dir.path().toUtf8());
  MainWindow::Options options = test::windowOptions(dir);
  options.remember_settings = true;
  {
    MainWindow w(options);
    CHECK(w.viewMode()->view() == ChartView::Clinical);  // nothing saved yet: clinical
    w.viewMode()->setView(ChartView::Engineering);
  }
  {
    MainWindow w(options);
    CHECK(w.viewMode()->view() == ChartView::Engineering);
    w.viewMode()->setView(ChartView::Clinical);
  }
  {
    MainWindow w(options);
    CHECK(w.viewMode()->view() == ChartView::Clinical);
    // The Compare tab is the engineering view's: asking for it switches.
    REQUIRE(w.showTab("compare"));
    CHECK(w.viewMode()->view() == ChartView::Engineering);
    CHECK(tabShown(w, w.comparePanel()));
  }
  qunsetenv("KJOSIM_USER_DIR");
}

TEST_CASE("the effort chart draws |i| in % of the drive's limit; the clinical metrics agree",
          "[view_mode]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  runToEnd(w, 3.0);
  const double i_max_A = w.scenario().profile.drive.i_max_A;
  REQUIRE(i_max_A > 0.0);
  // The highest point drawn is the run's peak |i| in percent (decimation keeps each column's
  // extremes; floats: 1e-3 %).
  LiveChart* effort = w.charts()->chart(ChartId::Effort);
  REQUIRE(w.charts()->mainPointCount(ChartId::Effort) > 10);
  const RunMetrics m = w.bridge().metrics();
  double drawn_max = 0.0;
  for (const QPointF& p : effort->tracePoints(0)) drawn_max = std::max(drawn_max, p.y());
  CHECK(drawn_max == Approx(100.0 * m.peak_current_A / i_max_A).margin(1e-3));
  for (const QPointF& p : effort->tracePoints(0)) CHECK(p.y() >= 0.0);
  // The panel takes the final metrics on a frame after the end.
  REQUIRE(waitUntil([&] { return w.metricsPanel()->clinicalValue("peak_effort").endsWith("%"); },
                    5000));
  CHECK(w.metricsPanel()->clinicalValue("peak_effort") ==
        QString::number(100.0 * m.peak_current_A / i_max_A, 'f', 0) + " %");
  CHECK(w.metricsPanel()->clinicalValue("rms_error") == w.metricsPanel()->value("rms_error"));
}

TEST_CASE("every metric has a plain-words name and says what it means for the patient",
          "[view_mode]") {
  RunMetrics m;
  m.peak_current_A = 2.0;
  for (const MetricRow& row : metricRows(m)) {
    INFO(row.key.toStdString());
    CHECK_FALSE(row.plain.isEmpty());
    CHECK(row.meaning.size() > 40);
  }
  const QList<MetricRow> clinical = clinicalMetricRows(m, 8.0);
  QStringList keys;
  for (const MetricRow& row : clinical) {
    INFO(row.key.toStdString());
    keys << row.key;
    CHECK(row.label == row.plain);
    CHECK(row.help.startsWith(row.meaning));  // the patient's meaning first
  }
  CHECK(keys == QStringList{"rms_error", "max_error", "peak_effort", "saturation_time",
                            "chattering", "stop_time"});
  CHECK(clinical[2].value == "25 %");
  // The buzz is named as the patient feels it.
  CHECK(clinical[4].help.contains("buzz or vibration"));
}

TEST_CASE("a changed setup after a run (the charts' stale note) never widens a 1024 px window",
          "[view_mode]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  runToEnd(w, 2.0);
  // Any edit makes the run "of the previous setup": every chart's title says so.
  REQUIRE(w.profilePanel()->form()->setText("patient.body_mass_kg", "75"));
  REQUIRE(waitUntil(
      [&] { return w.charts()->legend(ChartId::Error)->title().contains("previous setup"); },
      2000));
  for (const ChartView view : {ChartView::Clinical, ChartView::Engineering}) {
    w.viewMode()->setView(view);
    spin(100);
    INFO("view " << ViewModeSwitch::token(view).toStdString());
    // The legend lets the note wrap under the chart's name: unbroken it asked for 1065 px
    // (clinical) and 1238 px (engineering).
    CHECK(w.minimumSizeHint().width() <= 1024);
    CHECK(w.width() <= 1024);
  }
}
