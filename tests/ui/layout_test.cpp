// Layout at the smallest supported size and layout stability (issue 8 items 2, 4, 8, 9, 15),
// driven as a user would: a 1024x700 window, mouse drags on the preview, clicks, typing.
//  - at 1024x700 the window fits, every tool-bar item is reachable (shown or in the overflow),
//    no metric value, legend entry or compare cell is cut;
//  - a waypoint drag during which the problem banner appears lands where the pointer is;
//  - banners and notices appearing/going do not move the table or the buttons;
//  - problems in words, keys kept for the CLI; θ(0) follows the exercise; the error chart's
//    scale after start-up; comparison colours fixed per controller.
#include <catch2/catch.hpp>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

#include "layout_support.h"
#include "ui/run/charts_panel.h"
#include "ui/run/compare.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/run_history.h"
#include "ui/run/run_tool_bar.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/start_angle_default.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/tune/tune_box_editor.h"
#include "ui/widgets/chart_events.h"
#include "ui/widgets/chart_legend.h"
#include "ui/widgets/live_chart.h"
#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::button;
using test::compareTable;
using test::inWindow;
using test::kSmallH;
using test::kSmallW;
using test::runToEnd;
using test::showSmall;
using test::spin;
using test::waitUntil;

namespace {

/// The Compare tab's two claim runs as labelled in the language the tests run in ("ITSMC,
/// pseudo-sign" in English).
QString integerRunLabel() {
  ControllerParams p;
  p.type = ControllerType::Itsmc;
  return controllerLabel(p);
}
QString signRunLabel() {
  ControllerParams p;
  p.switching = SwitchingFunction::Sign;
  return controllerLabel(p);
}

}  // namespace

TEST_CASE("at 1024x700 the window fits and every tool-bar item is reachable", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  INFO("window " << w.width() << "x" << w.height() << ", minimum " << w.minimumSizeHint().width()
                 << "x" << w.minimumSizeHint().height());
  REQUIRE(w.width() <= kSmallW);
  REQUIRE(w.height() <= kSmallH);
  auto* bar = w.findChild<QToolBar*>("runToolBar");
  REQUIRE(bar);
  const QRect bar_rect = inWindow(bar);
  REQUIRE(bar_rect.right() < kSmallW);
  const QToolButton* overflow = bar->findChild<QToolButton*>("qt_toolbar_ext_button");
  const bool overflow_shown = overflow && overflow->isVisible();
  for (QAction* a : bar->actions()) {
    if (a->isSeparator() || !a->isVisible()) continue;
    QWidget* item = bar->widgetForAction(a);
    REQUIRE(item);
    const bool shown = item->isVisible() && bar_rect.contains(inWindow(item));
    INFO("tool-bar item '" << a->text().toStdString() << "' " << item->metaObject()->className());
    CHECK((shown || overflow_shown));
  }
  // The run time and the state badge are what a user watches: never in the overflow.
  for (const char* name : {"simTime", "stateChip"}) {
    auto* label = bar->findChild<QLabel*>(name);
    REQUIRE(label);
    INFO(name);
    CHECK(label->isVisible());
    CHECK(inWindow(label).right() < kSmallW);
    CHECK(label->fontMetrics().horizontalAdvance(label->text()) <= label->contentsRect().width());
  }
  // Every state's words fit the chip, in this language too (its width is fixed: a state never
  // shifts the bar), "Running" with each speed.
  auto* run_bar = qobject_cast<RunToolBar*>(bar);
  REQUIRE(run_bar);
  auto* chip = bar->findChild<QLabel*>("stateChip");
  for (int speed = 0; speed < run_bar->speedBox()->count(); ++speed) {
    run_bar->speedBox()->setCurrentIndex(speed);
    for (const auto state : {EngineBridge::State::Idle, EngineBridge::State::Running,
                             EngineBridge::State::Paused, EngineBridge::State::Finished,
                             EngineBridge::State::Faulted, EngineBridge::State::Stopped}) {
      run_bar->showState(state);
      INFO(chip->text().toStdString());
      CHECK(chip->fontMetrics().horizontalAdvance(chip->text()) <= chip->contentsRect().width());
    }
  }
  run_bar->showState(EngineBridge::State::Idle);
  // A box shown without its words (the most compact form) still has its name for a reader.
  auto* continuous = bar->findChild<QCheckBox*>("continuousRun");
  REQUIRE(continuous);
  CHECK_FALSE(continuous->accessibleName().isEmpty());
  if (continuous->text().isEmpty())
    CHECK(continuous->toolTip().contains(continuous->accessibleName()));
}

TEST_CASE("at 1024x700 no metric value, legend entry or compare cell is cut", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  runToEnd(w, 4.0);
  // A comparison with the longest label the presets make.
  w.showTab("compare");
  QPushButton* chattering = button(w.comparePanel(), "compareSignPreset");
  REQUIRE(chattering);
  QTest::mouseClick(chattering, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return compareTable(w)->columnCount() == 2; }, 30000));
  QPushButton* itsmc = button(w.comparePanel(), "compareItsmcPreset");
  REQUIRE(waitUntil([&] { return itsmc->isEnabled(); }, 30000));
  QTest::mouseClick(itsmc, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return compareTable(w)->columnCount() == 3; }, 30000));
  spin(100);

  // Metrics, in both views (the compare tab showed the engineering one): every value fits its
  // label, and every name and value is inside the visible panel width (no sideways scrolling).
  auto* scroll = qobject_cast<QScrollArea*>(w.metricsPanel()->parentWidget()
                                                ? w.metricsPanel()->parentWidget()->parentWidget()
                                                : nullptr);
  REQUIRE(scroll);
  for (const ChartView view : {ChartView::Engineering, ChartView::Clinical}) {
    w.viewMode()->setView(view);
    spin(100);
    REQUIRE(w.metricsPanel()->chartView() == view);
    const int viewport_w = scroll->viewport()->width();
    int shown = 0;
    for (QLabel* l : w.metricsPanel()->findChildren<QLabel*>()) {
      if (!l->isVisible()) continue;
      ++shown;
      INFO("view " << int(view) << ", metrics label '" << l->text().toStdString() << "' "
                   << l->width() << " px, viewport " << viewport_w << " px");
      if (l->objectName() == "metricValue")
        CHECK(l->fontMetrics().horizontalAdvance(l->text()) <= l->contentsRect().width());
      CHECK(l->mapTo(scroll->viewport(), QPoint(l->width(), 0)).x() <= viewport_w);
    }
    CHECK(shown >= 8);
    INFO("view " << int(view));
    CHECK(w.metricsPanel()->width() <= viewport_w);
  }

  // Legends: every entry (swatch + name) is narrower than its legend, which wraps between them,
  // in both views (the compare tab showed the engineering one).
  for (const ChartView view : {ChartView::Engineering, ChartView::Clinical}) {
    w.viewMode()->setView(view);
    spin(100);
    for (int c = 0; c < defaultChartCount(); ++c) {
      if (!w.charts()->chartShown(static_cast<ChartId>(c))) continue;
      ChartLegend* legend = w.charts()->legend(static_cast<ChartId>(c));
      INFO("view " << int(view) << ", chart " << c << ": "
                   << legend->entries().join(" | ").toStdString());
      REQUIRE_FALSE(legend->entries().isEmpty());
      CHECK(legend->widestEntry_px() <= legend->contentsRect().width());
      CHECK(legend->height() >= legend->heightForWidth(legend->width()));
    }
  }
  CHECK(w.charts()->legend(ChartId::Angle)->entries().contains(signRunLabel()));

  // Compare table: no cell is elided (columns as wide as their text; the table scrolls).
  QTableWidget* table = compareTable(w);
  for (int r = 0; r < table->rowCount(); ++r) {
    for (int c = 0; c < table->columnCount(); ++c) {
      const QTableWidgetItem* item = table->item(r, c);
      REQUIRE(item);
      INFO("cell " << r << "," << c << " '" << item->text().toStdString() << "'");
      CHECK(table->fontMetrics().horizontalAdvance(item->text()) + 6 <= table->columnWidth(c));
    }
  }
}

TEST_CASE("a waypoint drag during which the problem banner appears lands at the pointer",
          "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  w.showTab("exercise");
  TrajectoryPanel* panel = w.trajectoryPanel();
  panel->form()->setText("type", "waypoints");  // (0 s, 30°), (2 s, 90°), (4 s, 30°)
  spin(50);
  REQUIRE(w.problemBannerText().isEmpty());
  TrajectoryPreview* preview = panel->preview();
  QWidget* vp = preview->viewport();
  // The user aims at (2 s, 20°) before pressing; on the way the point passes (0.3 s, 90°),
  // a 60° move in 0.3 s that breaks the 180 °/s limit: the banner appears mid-drag.
  const QPoint from = preview->handlePosition(1).toPoint();
  const QPoint via = preview->valueToWidget(QPointF(0.3, 90.0)).toPoint();
  const QPoint to = preview->valueToWidget(QPointF(2.0, 20.0)).toPoint();
  const QRect preview_before = inWindow(preview);
  QTest::mousePress(vp, Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseMove(vp, via);
  spin(50);  // a user's hand is slower than the layout
  REQUIRE_FALSE(w.problemBannerText().isEmpty());
  REQUIRE(inWindow(preview) == preview_before);
  QTest::mouseMove(vp, (via + to) / 2);
  spin(50);
  QTest::mouseMove(vp, to);
  spin(50);
  QTest::mouseRelease(vp, Qt::LeftButton, Qt::NoModifier, to);
  spin(50);
  const auto wp = w.scenario().trajectory.waypoints;
  REQUIRE(wp.size() == 3);
  CHECK(wp[1][0] == Approx(2.0).margin(0.05));
  CHECK(wp[1][1] == Approx(20.0).margin(1.0));
  CHECK(w.problemBannerText().isEmpty());
  CHECK(inWindow(preview) == preview_before);
}

TEST_CASE("banners and notices appearing or going do not move the table or the buttons",
          "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  w.showTab("exercise");
  TrajectoryPanel* panel = w.trajectoryPanel();
  panel->form()->setText("type", "waypoints");
  spin(50);
  QTableWidget* table = panel->waypointTable();
  const QRect table_before = inWindow(table);
  const QRect preview_before = inWindow(panel->preview());
  // A cell edit that breaks the exercise (times must increase): banner and messages appear.
  const QPoint cell = table->visualItemRect(table->item(2, 0)).center();
  QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell);
  QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell);
  auto* editor = table->viewport()->findChild<QLineEdit*>();
  REQUIRE(editor);
  editor->selectAll();
  QTest::keyClicks(editor, "1.5");
  QTest::keyClick(editor, Qt::Key_Return);
  spin(50);
  REQUIRE(w.problemBannerText().contains("row 3"));
  CHECK(inWindow(table) == table_before);
  CHECK(inWindow(panel->preview()) == preview_before);
  // Fixed again: the banner goes, nothing moves; a double-click on row 2 edits row 2.
  table->item(2, 0)->setText("4");
  spin(50);
  REQUIRE(w.problemBannerText().isEmpty());
  CHECK(inWindow(table) == table_before);
  CHECK(inWindow(panel->preview()) == preview_before);

  // Compare: the busy note coming and going does not move the buttons or the table.
  w.showTab("compare");
  spin(30);
  QPushButton* add = button(w.comparePanel(), "compareAdd");
  REQUIRE(add);
  const QRect add_before = inWindow(add);
  const QRect ctable_before = inWindow(compareTable(w));
  w.comparePanel()->setBusy(true, QString::fromUtf8("Computing the comparison run…"));
  spin(30);
  CHECK(inWindow(add) == add_before);
  CHECK(inWindow(compareTable(w)) == ctable_before);
  w.comparePanel()->setBusy(false, QString());
  spin(30);
  CHECK(inWindow(add) == add_before);
  CHECK(inWindow(compareTable(w)) == ctable_before);

  // The run notice (emergency stop) coming and going does not move the setup tabs either.
  const QRect tabs_before = inWindow(w.comparePanel());
  w.setContinuous(true);
  w.startRun();
  REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > 0.05; }, 10000));
  w.emergencyStop();
  spin(30);
  REQUIRE_FALSE(w.runNoticeText().isEmpty());
  CHECK(inWindow(w.comparePanel()) == tabs_before);
  w.resetRun();
  spin(30);
  REQUIRE(w.runNoticeText().isEmpty());
  CHECK(inWindow(w.comparePanel()) == tabs_before);
}

// [english]: it reads the English words, so the German and pseudo runs of [layout] leave it out.
TEST_CASE("problems read in words in the window and keep their key for the CLI",
          "[layout][english]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  FieldForm* form = w.profilePanel()->form();
  auto* mass = qobject_cast<QLineEdit*>(form->editor("patient.body_mass_kg"));
  REQUIRE(mass);
  mass->selectAll();
  QTest::keyClicks(mass, "5");
  spin(30);
  const QString banner = w.problemBannerText();
  INFO(banner.toStdString());
  CHECK(banner.contains("Body mass must be between 10 and 250 kg (got 5 kg)"));
  CHECK(banner.contains("profile.patient.body_mass_kg"));  // the key, for the engineer
  // The engine (and so the CLI) keeps the key form.
  bool engine_has_key = false;
  for (const auto& p : checkScenario(w.scenario()))
    engine_has_key |=
        p.str() == "profile.patient.body_mass_kg: must be >= 10 and <= 250 kg (got 5)";
  CHECK(engine_has_key);
  // The derived plant says it is not valid.
  auto* derived = w.profilePanel()->findChild<QLabel*>("derivedBox");
  REQUIRE(derived);
  CHECK(derived->text().contains("not valid"));
  mass->selectAll();
  QTest::keyClicks(mass, "70");
  spin(30);
  CHECK_FALSE(derived->text().contains("not valid"));
}

TEST_CASE("theta(0) follows the exercise's first angle unless the user set it", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  FieldForm* run = w.controllerPanel()->runForm();
  REQUIRE(run->text("theta0_deg") == "0");  // the paper's sinusoid: the paper's θ(0)
  // Pick the seated extension from the Examples menu, as a user would.
  w.showTab("exercise");
  QToolButton* examples = nullptr;
  for (QToolButton* b : w.trajectoryPanel()->findChildren<QToolButton*>()) {
    if (b->objectName() == "exerciseExamples") examples = b;
  }
  REQUIRE(examples);
  QAction* seated = nullptr;
  QAction* paper = nullptr;
  for (QAction* a : examples->menu()->actions()) {
    if (a->text().contains("eated")) seated = a;
    if (a->text().contains("aper")) paper = a;
  }
  REQUIRE(seated);
  REQUIRE(paper);
  seated->trigger();
  spin(30);
  const auto want = StartAngleDefault::defaultTheta0_deg(w.scenario().trajectory);
  REQUIRE(want);
  REQUIRE(*want > 30.0);
  CHECK(w.scenario().run.theta0_deg == Approx(*want));
  CHECK(w.scenario().trajectory.name != TrajectorySpec{}.name);
  // Back to the paper: 0 again.
  paper->trigger();
  spin(30);
  CHECK(w.scenario().run.theta0_deg == 0.0);
  // A value the user typed stays.
  auto* theta0 = qobject_cast<QLineEdit*>(run->editor("theta0_deg"));
  REQUIRE(theta0);
  theta0->selectAll();
  QTest::keyClicks(theta0, "12");
  seated->trigger();
  spin(30);
  CHECK(w.scenario().run.theta0_deg == 12.0);
}

TEST_CASE("the error chart's scale leaves out the start-up transient", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  runToEnd(w, 12.0);  // paper sinusoid from θ(0) = 0: e(0) = 45°, then a few degrees
  LiveChart* error = w.charts()->chart(ChartId::Error);
  auto* box = w.charts()->findChild<QCheckBox*>();
  REQUIRE(box);
  REQUIRE(box->isChecked());
  INFO("after start-up: " << error->yMin() << " .. " << error->yMax());
  CHECK(error->yMax() < 20.0);
  QTest::mouseClick(box, Qt::LeftButton, Qt::NoModifier, QPoint(8, box->height() / 2));
  spin(50);
  REQUIRE_FALSE(box->isChecked());
  INFO("whole run: " << error->yMin() << " .. " << error->yMax());
  CHECK(error->yMax() >= 45.0);
}

TEST_CASE("comparison colours depend on the controller, not on the click order", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  runToEnd(w, 2.0);
  w.showTab("compare");
  spin(30);
  auto colours_after = [&](const QStringList& order) {
    QHash<QString, QColor> out;
    w.clearComparisons();
    for (const QString& text : order) {
      QPushButton* b = button(w.comparePanel(), text);
      REQUIRE(b);
      REQUIRE(waitUntil([&] { return b->isEnabled(); }, 30000));
      const int before = compareTable(w)->columnCount();
      QTest::mouseClick(b, Qt::LeftButton);
      REQUIRE(waitUntil([&] { return compareTable(w)->columnCount() == before + 1; }, 30000));
    }
    ChartLegend* legend = w.charts()->legend(ChartId::Angle);
    for (int i = 0; i < legend->entries().size(); ++i)
      out.insert(legend->entries()[i], legend->entryColors()[i]);
    return out;
  };
  const QString itsmc = "compareItsmcPreset";
  const QString sign = "compareSignPreset";
  const auto a = colours_after({itsmc, sign});
  const auto b = colours_after({sign, itsmc});
  const QString integer_run = integerRunLabel(), sign_run = signRunLabel();
  REQUIRE(a.contains(integer_run));
  REQUIRE(a.contains(sign_run));
  CHECK(a.value(integer_run) == b.value(integer_run));
  CHECK(a.value(sign_run) == b.value(sign_run));
  CHECK(a.value(integer_run) != a.value(sign_run));
  for (const QColor& c : a) CHECK(c != palette::kGreen);  // the "reached" marker's colour
}

// [english]: the tooltips' words it looks for are English.
TEST_CASE("drop-downs show every choice in full; hard words explain themselves on hover",
          "[layout][english]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showSmall(w);
  auto* list = w.profilePanel()->findChild<QComboBox*>();
  REQUIRE(list);
  int gmfcs = -1;
  for (int i = 0; i < list->count(); ++i) {
    if (list->itemText(i).contains("GMFCS")) gmfcs = i;
  }
  REQUIRE(gmfcs >= 0);
  // The popup is wide enough for the longest name, and the closed box names it on hover.
  QTest::mouseClick(list, Qt::LeftButton);
  spin(30);
  const QFontMetrics fm(list->view()->font());
  CHECK(list->view()->width() >= fm.horizontalAdvance(list->itemText(gmfcs)));
  QTest::keyClick(list->view(), Qt::Key_Escape);
  list->setCurrentIndex(gmfcs);
  spin(30);
  CHECK(list->toolTip().startsWith(list->itemText(gmfcs)));
  // Plain-words tooltips: the Ts bound, the estimates ψ̂, the current-limit episodes.
  CHECK(
      w.charts()->legend(ChartId::Estimates)->toolTip().contains("estimates of what it does not"));
  bool ts = false, episodes = false;
  for (const MetricRow& r : metricRows(RunMetrics{})) {
    ts |= r.key == "ts_bound" && r.help.contains("longest time");
    episodes |= r.key == "saturation_events" && r.help.contains("separate times");
  }
  CHECK(ts);
  CHECK(episodes);
}
