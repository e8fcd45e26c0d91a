// The run verdict in the window, driven as a user would: Start and STOP clicked on the tool bar,
// limits typed into the patient form, a comparison added with its button. Checks the banner live
// and final, the compare table's verdict row and better-value marks, the exported charts, and the
// Ts bound ("n/a" with the reason, never 0 s) in the controller panel and the metrics.
#include <catch2/catch.hpp>

#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

#include "ui/run/charts_panel.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/widgets/chart_legend.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::runEnded;
using test::spin;
using test::waitUntil;

namespace {

/// Clicks the tool bar button of an action with the mouse.
void clickToolButton(MainWindow& w, QAction* action) {
  auto* bar = w.findChild<QToolBar*>("runToolBar");
  REQUIRE(bar);
  QWidget* button = bar->widgetForAction(action);
  if (!button) {  // the STOP button is a tool button of its own, with the action as default
    for (QToolButton* b : bar->findChildren<QToolButton*>())
      if (b->defaultAction() == action) button = b;
  }
  REQUIRE(button);
  REQUIRE(button->isEnabled());
  QTest::mouseClick(button, Qt::LeftButton);
}

/// Types `text` into a form field as a user would (select all, type, Tab away).
void typeInto(FieldForm* form, const QString& path, const QString& text) {
  auto* edit = qobject_cast<QLineEdit*>(form->editor(path));
  REQUIRE(edit);
  edit->setFocus();
  edit->selectAll();
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Tab);
  REQUIRE(form->text(path) == text);
  REQUIRE(form->message(path).isEmpty());
}

QPushButton* buttonWithText(QWidget* parent, const QString& start) {
  for (QPushButton* b : parent->findChildren<QPushButton*>())
    if (b->text().startsWith(start)) return b;
  return nullptr;
}

}  // namespace

TEST_CASE("the banner gives the verdict live and final; the limits are edited in the form",
          "[verdict_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  VerdictBanner* banner = w.verdictBanner();
  REQUIRE(banner);
  REQUIRE_FALSE(banner->hasVerdict());
  CHECK(banner->detailText().startsWith("No run yet"));
  const int banner_height = banner->height();

  SECTION("within the default limits: OK") {
    w.setDuration_s(4.0);
    w.setSpeedFactor(0.0);
    clickToolButton(w, w.startAction());
    REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
    spin(100);
    REQUIRE(w.bridge().state() == EngineBridge::State::Finished);
    CHECK(banner->hasVerdict());
    CHECK(banner->level() == VerdictLevel::Ok);
    CHECK(banner->chipText() == QString::fromUtf8("\u2714 OK"));
    CHECK(banner->headlineText().startsWith(
        QString::fromUtf8("Run verdict: OK — within every limit")));
    CHECK(banner->detailText().startsWith("After start-up (from 2.000 s)"));
    // The engine's verdict of the same scenario, word for word.
    const Verdict headless = runToEnd(w.scenario()).verdict;
    CHECK(banner->toolTip() == verdictPlainText(headless));
  }

  SECTION("a stricter error limit typed into the patient form: not OK so far, then final") {
    FieldForm* form = w.profilePanel()->form();
    REQUIRE(form->hasRow("limits.max_error_deg"));
    typeInto(form, "limits.max_error_deg", "1");
    REQUIRE(w.scenario().profile.clinical.max_error_deg == 1.0);
    w.setDuration_s(6.0);
    w.setSpeedFactor(1.0);
    clickToolButton(w, w.startAction());
    // Live, once start-up is over: the breach shows while the run goes on.
    REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > 2.6; }, 20000));
    REQUIRE(waitUntil([&] { return banner->level() == VerdictLevel::NotOk; }, 2000));
    CHECK(w.bridge().runActive());
    CHECK(banner->chipText() == QString::fromUtf8("\u2716 NOT OK"));
    CHECK(banner->headlineText().startsWith("Verdict so far (running): Not OK"));
    // The time leads each line (it stays visible when a narrow window elides the rest).
    CHECK(
        banner->detailText().startsWith(QString::fromUtf8("\u2716 2.000 s \u00B7 Tracking error")));
    CHECK(banner->detailText().replace('\n', ' ').contains(QString::fromUtf8(
        "Tracking error above the 1° limit after start-up (2 s), first at 2.000 s")));
    CHECK(banner->height() == banner_height);  // a verdict never moves the charts
    REQUIRE(waitUntil([&] { return runEnded(w); }, 20000));
    spin(100);
    CHECK(banner->headlineText().startsWith("Run verdict: Not OK"));
    CHECK(banner->height() == banner_height);
  }

  SECTION("the emergency stop is in the verdict, with its time") {
    w.setDuration_s(20.0);
    w.setSpeedFactor(1.0);
    clickToolButton(w, w.startAction());
    REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > 0.5; }, 20000));
    clickToolButton(w, w.stopAction());
    REQUIRE(waitUntil([&] { return runEnded(w); }, 5000));
    spin(100);
    const double t_stop = w.bridge().simTime_s();
    CHECK(banner->level() == VerdictLevel::NotOk);
    CHECK(banner->headlineText().startsWith("Run verdict: Not OK"));
    CHECK(banner->detailText().replace('\n', ' ').contains(
        QString("Emergency stop at %1 s").arg(t_stop, 0, 'f', 3)));
  }
}

TEST_CASE("the compare table has a verdict row and marks the better value per row",
          "[verdict_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  w.setDuration_s(4.0);
  w.setSpeedFactor(0.0);
  clickToolButton(w, w.startAction());
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  spin(100);
  REQUIRE(w.showTab("compare"));
  QPushButton* sign = buttonWithText(w.comparePanel(), "Without chattering avoidance");
  REQUIRE(sign);
  QTest::mouseClick(sign, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return w.overlayCount() == 1; }, 30000));
  spin(50);

  QTableWidget* t = w.comparePanel()->table();
  REQUIRE(t->columnCount() == 2);
  REQUIRE(t->verticalHeaderItem(0)->text() == "Verdict");
  // The main run (pseudo-sign) is OK; the plain sign chatters (paper Fig. 7): not OK.
  CHECK(t->item(0, 0)->text() == QString::fromUtf8("✓ OK"));
  CHECK(t->item(0, 0)->font().bold());
  CHECK(t->item(0, 1)->text() == "Not OK");
  CHECK_FALSE(t->item(0, 1)->font().bold());
  CHECK(t->item(0, 1)->toolTip().contains("Current chattering"));
  int chattering_row = -1, max_error_row = -1, ts_row = -1;
  for (int r = 0; r < t->rowCount(); ++r) {
    const QString label = t->verticalHeaderItem(r)->text();
    if (label == "Chattering index") chattering_row = r;
    if (label.startsWith("Max |error|")) max_error_row = r;
    if (label == "Reaching time the theory promises") ts_row = r;  // the Ts bound
  }
  REQUIRE(chattering_row > 0);
  CHECK(t->item(chattering_row, 0)->text().startsWith(QString::fromUtf8("✓ ")));
  CHECK(t->item(chattering_row, 0)->font().bold());
  CHECK_FALSE(t->item(chattering_row, 1)->text().startsWith(QString::fromUtf8("✓")));
  // Equal values (both start 45 deg off) and the Ts bound (a promise) are not marked.
  REQUIRE(max_error_row > 0);
  CHECK(t->item(max_error_row, 0)->text() == t->item(max_error_row, 1)->text());
  CHECK_FALSE(t->item(max_error_row, 0)->font().bold());
  REQUIRE(ts_row > 0);
  CHECK_FALSE(t->item(ts_row, 0)->text().startsWith(QString::fromUtf8("✓")));

  // The exported charts carry the verdict in a band above them, in the verdict's colour.
  const QString png = shown.dir.path() + "/charts.png";
  REQUIRE(w.exportAllChartsPng(png));
  const QImage image(png);
  const QSize grid = w.charts()->chartGrid()->size();
  CHECK(image.height() > grid.height() + 30);
  CHECK(image.pixelColor(image.width() - 5, 5) == QColor("#E6F5EF"));  // the OK band
}

TEST_CASE("the Ts bound is never 0 s for a start at rest: a value from s(h), or n/a with why",
          "[verdict_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  QString error;
  REQUIRE(w.loadTrajectoryFile(
      QString::fromStdString(profileDirs().bundled) + "/trajectories/seated-extension.json",
      &error));
  FieldForm* run_form = w.controllerPanel()->runForm();
  // The seated exercise starts with the device's approach by default; this case is about θ(0).
  REQUIRE(run_form->setText("start", "paper"));
  // From full extension, 90 deg below the exercise's start at rest: s(0) = 0, yet far off.
  typeInto(run_form, "theta0_deg", "0");
  const QString from_rest = w.controllerPanel()->tsBoundText();
  CHECK(from_rest.contains("after the first control step"));
  CHECK_FALSE(from_rest.contains("<b>0.000 s</b>"));
  // On the exercise's first angle at rest: the run starts on the surface.
  typeInto(run_form, "theta0_deg", "90");
  const QString on_surface = w.controllerPanel()->tsBoundText();
  CHECK(
      on_surface.contains(QString::fromUtf8("<b>n/a</b> — the run starts on the sliding surface")));
  w.setDuration_s(3.0);
  w.setSpeedFactor(0.0);
  clickToolButton(w, w.startAction());
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  spin(100);
  CHECK(w.metricsPanel()->value("ts_bound") == "n/a");
}

TEST_CASE("a verdict and curves of another setup say so; undo back to the run's setup clears it",
          "[verdict_ui]") {
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&w));
  VerdictBanner* banner = w.verdictBanner();
  ChartsPanel* charts = w.charts();
  // Before any run: θd of the setup shown is on the knee chart.
  CHECK(charts->nextReferencePointCount(ChartId::Angle) > 0);
  w.setDuration_s(3.0);
  w.setSpeedFactor(0.0);
  clickToolButton(w, w.startAction());
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  spin(100);
  REQUIRE(banner->hasVerdict());
  const QString headline = banner->headlineText();
  CHECK_FALSE(banner->isStale());
  CHECK_FALSE(headline.startsWith(VerdictBanner::staleWords()));
  CHECK(charts->nextReferencePointCount(ChartId::Angle) == 0);
  const QString title = charts->legend(ChartId::Angle)->title();
  CHECK_FALSE(w.metricsPanel()->statusText().contains("previous setup"));

  // A gain typed: the verdict shown is of the gains before.
  w.showTab("controller");
  typeInto(w.controllerPanel()->controllerForm(), "k", "3");
  CHECK(banner->isStale());
  CHECK(banner->headlineText().startsWith(VerdictBanner::staleWords()));
  CHECK(banner->chipText() == verdictChipText(banner->level()));  // the old word, greyed
  CHECK(charts->legend(ChartId::Angle)->title().contains("previous setup"));
  // ...as the user reads it: every chart's title line says so, the note free to wrap under the
  // chart's name (unbreakable, it widened a 1024 px window: ui.view_mode).
  for (int c = 0; c < static_cast<int>(defaultCharts().size()); ++c)
    CHECK(charts->legend(static_cast<ChartId>(c))->text().contains("(previous setup"));
  CHECK(charts->nextReferencePointCount(ChartId::Angle) > 0);
  // The live metrics are the run's too: their status line says so (it did not).
  CHECK(w.metricsPanel()->statusText().contains("previous setup"));

  // Ctrl+Z: the setup is the run's again (compared, not counted).
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  spin(20);
  CHECK_FALSE(banner->isStale());
  CHECK(banner->headlineText() == headline);
  CHECK(charts->legend(ChartId::Angle)->title() == title);
  CHECK_FALSE(charts->legend(ChartId::Angle)->text().contains("previous&nbsp;setup"));
  CHECK(charts->nextReferencePointCount(ChartId::Angle) == 0);
  CHECK_FALSE(w.metricsPanel()->statusText().contains("previous setup"));

  // Another exercise: stale again, and its θd (with the approach first) before Start.
  QString error;
  REQUIRE(w.loadTrajectoryFile(
      QString::fromStdString(profileDirs().bundled) + "/trajectories/seated-extension.json",
      &error));
  spin(20);
  CHECK(banner->isStale());
  CHECK(charts->nextReferencePointCount(ChartId::Angle) > 0);
}
