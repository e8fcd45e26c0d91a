// Run controls as a user meets them (issue 8 items 3, 6, 7, 10, 15): live gain edits applied only
// when confirmed, marked on the charts and recorded so the saved session replays the run bit for
// bit; one Start and one Pause/Resume, every readout at the same time; the emergency stop marked
// and visible; no single printable key starting or stepping a run from a field; a tool bar that
// does not shift. Driven with real key presses and mouse clicks on the real widgets.
#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGraphicsItem>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QTabWidget>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QValueAxis>
#include <catch2/catch.hpp>

#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "ui/run/charts_panel.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/run_tool_bar.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;
using test::waitUntil;

namespace {

QToolBar* runBar(MainWindow& w) {
  auto* bar = w.findChild<QToolBar*>("runToolBar");
  REQUIRE(bar);
  return bar;
}

QWidget* buttonFor(MainWindow& w, QAction* action) {
  QWidget* b = runBar(w)->widgetForAction(action);
  REQUIRE(b);
  return b;
}

void click(QWidget* widget) {
  QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, widget->rect().center());
}

QLineEdit* gainField(MainWindow& w, const QString& key) {
  auto* e = qobject_cast<QLineEdit*>(w.controllerPanel()->controllerForm()->editor(key));
  REQUIRE(e);
  return e;
}

// Selects the field's text with the mouse and keyboard, as a user replacing a value would.
void typeInto(QLineEdit* e, const QString& text) {
  click(e);
  e->setFocus(Qt::MouseFocusReason);
  QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(e, text);
}

std::unique_ptr<MainWindow> shownWindow(const QTemporaryDir& dir) {
  auto w = std::make_unique<MainWindow>(test::windowOptions(dir));
  w->resize(1600, 1000);
  w->show();
  w->activateWindow();
  REQUIRE(QTest::qWaitForWindowExposed(w.get()));
  return w;
}

}  // namespace

TEST_CASE("a gain typed during a run is applied once, when confirmed, marked and replayable",
          "[run_controls]") {
  QTemporaryDir dir;
  auto wp = shownWindow(dir);
  MainWindow& w = *wp;
  w.setContinuous(true);
  w.showTab("controller");
  // The run starts at k = 2; the user then types the 1.5 of the issue.
  w.controllerPanel()->controllerForm()->setText("k", "2");
  click(buttonFor(w, w.startAction()));
  REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > 0.3; }, 10000));

  // Typed keystroke by keystroke: "1", "1.", "1.5" -- nothing reaches the engine yet.
  QLineEdit* k = gainField(w, "k");
  typeInto(k, "1.5");
  REQUIRE(k->text() == "1.5");
  spin(300);
  REQUIRE(w.bridge().appliedChanges().empty());
  REQUIRE(w.controllerPanel()->pendingChanges().size() == 1);
  REQUIRE(w.controllerPanel()->applyButton()->isEnabled());
  // Enter applies it: exactly one change, k = 1.5, at one time.
  const double before_enter_s = w.bridge().simTime_s();
  QTest::keyClick(k, Qt::Key_Return);
  REQUIRE(waitUntil([&] { return w.bridge().appliedChanges().size() == 1; }, 3000));
  const ControllerChange k_change = w.bridge().appliedChanges().front();
  REQUIRE(k_change.name == "k");
  REQUIRE(k_change.value == 1.5);
  REQUIRE(k_change.t_s >= before_enter_s);
  REQUIRE_FALSE(w.controllerPanel()->applyButton()->isEnabled());
  // Leaving an untouched field changes nothing.
  QTest::keyClick(k, Qt::Key_Tab);
  spin(100);
  REQUIRE(w.bridge().appliedChanges().size() == 1);

  // Focus-out applies too (a click into another field).
  QLineEdit* rho = gainField(w, "rho");
  typeInto(rho, "4");
  spin(100);
  REQUIRE(w.bridge().appliedChanges().size() == 1);
  click(gainField(w, "gamma"));
  REQUIRE(waitUntil([&] { return w.bridge().appliedChanges().size() == 2; }, 3000));
  REQUIRE(w.bridge().appliedChanges()[1].name == "rho");
  REQUIRE(w.bridge().appliedChanges()[1].value == 4.0);

  // And the Apply button.
  QLineEdit* eta = gainField(w, "eta");
  typeInto(eta, "0.25");
  spin(100);
  REQUIRE(w.bridge().appliedChanges().size() == 2);
  click(w.controllerPanel()->applyButton());
  REQUIRE(waitUntil([&] { return w.bridge().appliedChanges().size() == 3; }, 3000));
  REQUIRE(w.bridge().appliedChanges()[2].name == "eta");
  REQUIRE(w.bridge().appliedChanges()[2].value == 0.25);

  // Every change is a thin line on every chart, its value on hover.
  REQUIRE(waitUntil([&] { return w.charts()->eventMarkers(ChartId::Current).events().size() == 3; },
                    2000));
  for (int c = 0; c < defaultChartCount(); ++c) {
    const ChartEventMarkers& m = w.charts()->eventMarkers(static_cast<ChartId>(c));
    REQUIRE(m.events().size() == 3);
    REQUIRE(m.items().size() == 3);
    REQUIRE(m.items()[0]->toolTip() ==
            QString("k = 1.5 from t = %1 s (applied during the run)").arg(k_change.t_s, 0, 'f', 3));
  }

  // Emergency stop (Esc): a labelled STOP line on every chart, and the view ends after it.
  QTest::keyClick(&w, Qt::Key_Escape);
  REQUIRE(w.bridge().state() == EngineBridge::State::Stopped);
  const double t_stop = w.bridge().simTime_s();
  w.processFrame();
  for (int c = 0; c < defaultChartCount(); ++c) {
    LiveChart* chart = w.charts()->chart(static_cast<ChartId>(c));
    const ChartEventMarkers& m = w.charts()->eventMarkers(static_cast<ChartId>(c));
    REQUIRE(m.events().size() == 4);
    REQUIRE(m.events().back().kind == ChartEvent::Kind::Stop);
    REQUIRE(m.events().back().label == "STOP");
    REQUIRE(m.events().back().t_s == t_stop);
    QGraphicsItem* stop_line = m.items().back();
    // Where it is drawn is checked on the charts the view shows (hidden ones keep no geometry).
    if (!w.charts()->chartShown(static_cast<ChartId>(c))) continue;
    REQUIRE(stop_line->isVisible());
    auto* x = qobject_cast<QValueAxis*>(chart->chart()->axes(Qt::Horizontal).front());
    REQUIRE(x->max() > t_stop + 0.03 * t_stop);  // the drop is not on the last pixel column
    const QRectF plot = chart->chart()->plotArea();
    REQUIRE(stop_line->pos().x() < plot.right() - 10.0);
    REQUIRE(stop_line->pos().x() > plot.left());
  }

  // The run saved as a session replays bit for bit: the recording and an engine replay (what
  // kjosim-cli run --session does) give the same bytes, emergency-stop row included.
  const QString session = dir.path() + "/run.json";
  QString error;
  REQUIRE(w.saveRunAsSession(session, &error));
  Problems problems;
  const auto sc = loadSession(session.toStdString(), profileDirs(), problems);
  REQUIRE(problems.empty());
  REQUIRE(sc);
  REQUIRE(sc->controller_changes == w.bridge().appliedChanges());
  REQUIRE(sc->controller.k == 2.0);  // the run's start, not the edited form
  const QString exported = dir.path() + "/stopped.csv";
  REQUIRE(w.exportCsv(exported, &error));
  QFile f(exported);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const std::string recorded = f.readAll().toStdString();
  Simulation replay(*sc);
  std::string csv = csvHeader(replay.regressorSize());
  const long long rows = w.bridge().stepsDone();
  while (replay.stepsDone() < rows - 1 && replay.advance())
    appendCsvRow(csv, replay.sample(), replay.regressorSize());
  REQUIRE(replay.emergencyStop());
  appendCsvRow(csv, replay.sample(), replay.regressorSize());
  REQUIRE(csv.size() == recorded.size());
  REQUIRE(csv == recorded);
}

TEST_CASE("a session's controller_changes replay in the window as in the engine, marked",
          "[run_controls]") {
  QTemporaryDir dir;
  auto wp = shownWindow(dir);
  MainWindow& w = *wp;
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 3.0;
  sc.controller_changes = {{0.75, "k", 2.5, {}}, {1.5, "switching", 0.0, "sign"}};
  const QString file = dir.path() + "/changes.json";
  QString error;
  REQUIRE(writeFileMakingDirs(file, QByteArray::fromStdString(sessionToJson(sc)), &error));
  REQUIRE(w.loadSessionFile(file, &error));
  REQUIRE(w.scenario().controller_changes == sc.controller_changes);
  w.setSpeedFactor(0.0);
  click(buttonFor(w, w.startAction()));
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Finished; }, 20000));
  w.processFrame();
  REQUIRE(w.bridge().appliedChanges() == sc.controller_changes);
  const RunMetrics gui = w.bridge().metrics();
  const RunMetrics engine = runToEnd(sc);
  REQUIRE(gui.rms_error_rad == engine.rms_error_rad);
  REQUIRE(gui.chattering_index_A_per_s == engine.chattering_index_A_per_s);
  REQUIRE(gui.steps == engine.steps);
  const ChartEventMarkers& m = w.charts()->eventMarkers(ChartId::Surface);
  REQUIRE(m.events().size() == 2);
  REQUIRE(m.items()[1]->toolTip() == "switching = sign from t = 1.500 s (applied during the run)");
  // Save session keeps the schedule with the setup.
  REQUIRE(w.saveSessionFile(dir.path() + "/again.json", &error));
  Problems problems;
  const auto again =
      loadSession((dir.path() + "/again.json").toStdString(), profileDirs(), problems);
  REQUIRE(again);
  REQUIRE(again->controller_changes == sc.controller_changes);
}

TEST_CASE("the gain rows stay put when a run starts and while a gain is edited", "[run_controls]") {
  // Found driving the app with xdotool at 1024x700: the live note and Apply appeared above the
  // gains when the run started, so a click aimed at k landed on rho.
  QTemporaryDir dir;
  auto wp = shownWindow(dir);
  MainWindow& w = *wp;
  w.resize(1024, 700);
  w.setContinuous(true);
  w.showTab("controller");
  spin(100);
  QLineEdit* rho = gainField(w, "rho");
  QLineEdit* k = gainField(w, "k");
  const QPoint rho_at = rho->mapTo(&w, QPoint(0, 0)), k_at = k->mapTo(&w, QPoint(0, 0));
  click(buttonFor(w, w.startAction()));
  REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > 0.2; }, 10000));
  spin(100);
  CHECK(rho->mapTo(&w, QPoint(0, 0)) == rho_at);
  CHECK(k->mapTo(&w, QPoint(0, 0)) == k_at);
  typeInto(k, "1.2");  // the "Edited, not applied yet" note appears
  spin(100);
  REQUIRE(w.controllerPanel()->pendingChanges().size() == 1);
  CHECK(rho->mapTo(&w, QPoint(0, 0)) == rho_at);
  CHECK(k->mapTo(&w, QPoint(0, 0)) == k_at);
  QTest::keyClick(k, Qt::Key_Return);
  spin(100);
  CHECK(k->mapTo(&w, QPoint(0, 0)) == k_at);
  QTest::keyClick(k, Qt::Key_Escape);  // STOP from the field
  REQUIRE(waitUntil([&] { return !w.bridge().runActive(); }, 5000));
  spin(100);
  CHECK(k->mapTo(&w, QPoint(0, 0)) == k_at);
}

TEST_CASE("one Start, one Pause/Resume: every readout shows the same time, the bar stays put",
          "[run_controls]") {
  QTemporaryDir dir;
  auto wp = shownWindow(dir);
  MainWindow& w = *wp;
  w.setContinuous(true);
  QWidget* start = buttonFor(w, w.startAction());
  QWidget* pause = buttonFor(w, w.pauseAction());
  QWidget* stop = w.findChild<QToolButton*>("emergencyStop");
  REQUIRE(stop);
  auto* time_label = w.findChild<QLabel*>("simTime");
  REQUIRE(time_label);
  const int pause_width = pause->width();
  const int stop_x = stop->x();

  click(start);
  REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > 0.5; }, 10000));
  REQUIRE(w.bridge().state() == EngineBridge::State::Running);
  REQUIRE_FALSE(w.startAction()->isEnabled());
  // Several pauses: whether rows are still on their way to the charts when the pause lands
  // depends on the moment, so one pause alone could agree by luck.
  for (int cycle = 0; cycle < 4; ++cycle) {
    INFO("pause " << cycle);
    const double t_before = w.bridge().simTime_s();
    REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > t_before + 0.2; }, 5000));
    click(pause);
    REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Paused; }, 3000));
    REQUIRE(waitUntil([&] { return w.statusBar()->currentMessage().startsWith("Paused"); }, 2000));
    spin(200);  // frames keep coming while paused: nothing may drift apart

    // One Resume in the whole tool bar: Start stays "Start" and disabled.
    int resume_buttons = 0;
    for (auto* b : runBar(w)->findChildren<QAbstractButton*>()) {
      if (b->isVisible() && b->text() == "Resume") ++resume_buttons;
    }
    REQUIRE(resume_buttons == 1);
    REQUIRE(w.startAction()->text() == "Start");
    REQUIRE_FALSE(w.startAction()->isEnabled());
    REQUIRE(w.pauseAction()->text() == "Resume");

    // Tool bar, status bar and metrics: one time.
    const QString t = QString::number(w.history().endTime_s(), 'f', 3);
    INFO(time_label->text().toStdString() << " | " << w.statusBar()->currentMessage().toStdString()
                                          << " | " << w.metricsPanel()->timeText().toStdString());
    REQUIRE(time_label->text() == "t = " + t + " s");
    REQUIRE(w.statusBar()->currentMessage().startsWith("Paused at t = " + t + " s"));
    REQUIRE(w.metricsPanel()->timeText() == t + " s");
    REQUIRE(w.bridge().simTime_s() == w.history().endTime_s());
    // Pause -> Resume did not move anything in the tool bar.
    REQUIRE(pause->width() == pause_width);
    REQUIRE(stop->x() == stop_x);

    click(pause);  // Resume
    REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; }, 3000));
    REQUIRE(waitUntil([&] { return !w.statusBar()->currentMessage().startsWith("Paused"); }, 2000));
    REQUIRE(w.pauseAction()->text() == "Pause");
    REQUIRE(pause->width() == pause_width);
    REQUIRE(stop->x() == stop_x);
  }
  click(stop);
  REQUIRE(w.bridge().state() == EngineBridge::State::Stopped);
}

TEST_CASE("no single printable key starts or steps a run from a field; Step is Ctrl+Right",
          "[run_controls]") {
  QTemporaryDir dir;
  auto wp = shownWindow(dir);
  MainWindow& w = *wp;
  w.showTab("controller");
  auto idle = [&] { return !w.bridge().runActive(); };

  // A gain field: typing "1.3 " edits it and starts nothing.
  QLineEdit* k = gainField(w, "k");
  typeInto(k, "1.3 ");
  spin(100);
  REQUIRE(idle());
  REQUIRE(k->text() == "1.3 ");
  QTest::keyClick(k, Qt::Key_Backspace);
  // The duration spin box, and combo boxes (speed, controller type), buttons.
  auto* duration = w.findChild<QDoubleSpinBox*>();
  REQUIRE(duration);
  duration->setFocus();
  for (QWidget* target : std::initializer_list<QWidget*>{
           duration, runBar(w)->findChild<QComboBox*>(),
           w.controllerPanel()->controllerForm()->editor("type"),
           w.controllerPanel()->controllerForm()->findChild<QToolButton*>("resetButton")}) {
    REQUIRE(target);
    target->setFocus(Qt::TabFocusReason);
    REQUIRE(QApplication::focusWidget() == target);
    QTest::keyClick(target, Qt::Key_Period);
    QTest::keyClick(target, Qt::Key_Space);
    QTest::keyClick(target, Qt::Key_W);
    spin(50);
    if (auto* combo = qobject_cast<QComboBox*>(target)) combo->hidePopup();  // Space opened it
    INFO(target->metaObject()->className());
    REQUIRE(idle());
  }
  REQUIRE(w.startAction()->isEnabled());
  // A button focused by a mouse click leaves Space to the shortcut: clicked "Whole run", then
  // Space starts the run (and pauses it).
  QPushButton* whole = nullptr;
  for (auto* b : w.charts()->findChildren<QPushButton*>()) {
    if (b->text() == "Whole run") whole = b;
  }
  REQUIRE(whole);
  click(whole);
  whole->setFocus(Qt::MouseFocusReason);
  QTest::keyClick(whole, Qt::Key_Space);
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; }, 3000));
  QTest::keyClick(whole, Qt::Key_Space);
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Paused; }, 3000));
  w.emergencyStop();
  w.resetRun();
  REQUIRE(idle());

  // On the charts (no field in focus): "." does nothing, Ctrl+Right steps, Space starts/pauses.
  LiveChart* chart = w.charts()->chart(ChartId::Angle);
  chart->setFocusPolicy(Qt::StrongFocus);
  chart->setFocus();
  REQUIRE(QApplication::focusWidget() == chart);
  QTest::keyClick(chart, Qt::Key_Period);
  spin(100);
  REQUIRE(idle());
  QTest::keyClick(chart, Qt::Key_Right, Qt::ControlModifier);
  REQUIRE(waitUntil([&] { return w.bridge().stepsDone() == 1; }, 3000));
  REQUIRE(w.bridge().state() == EngineBridge::State::Paused);
  QTest::keyClick(chart, Qt::Key_Right, Qt::ControlModifier);
  REQUIRE(waitUntil([&] { return w.bridge().stepsDone() == 2; }, 3000));
  QTest::keyClick(chart, Qt::Key_Space);  // resume
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; }, 3000));
  // Esc stops from anywhere, also from a field.
  k->setFocus();
  QTest::keyClick(k, Qt::Key_Escape);
  REQUIRE(w.bridge().state() == EngineBridge::State::Stopped);
}

TEST_CASE("a disabled STOP button looks disabled, not pink", "[run_controls]") {
  QTemporaryDir dir;  // the style sheet is installed by the test main, as by the app
  auto wp = shownWindow(dir);
  MainWindow& w = *wp;
  auto* stop = w.findChild<QToolButton*>("emergencyStop");
  REQUIRE(stop);
  REQUIRE_FALSE(stop->isEnabled());
  const QImage off = stop->grab().toImage();
  const QColor bg = off.pixelColor(off.width() / 2, 3);
  INFO(bg.name().toStdString());
  // Grey: no channel stands out (the old pink was #E6B0AA: red 0x36 above green).
  REQUIRE(std::abs(bg.red() - bg.green()) < 16);
  REQUIRE(std::abs(bg.red() - bg.blue()) < 16);
  w.setContinuous(true);
  w.startRun();
  REQUIRE(stop->isEnabled());
  const QImage on = stop->grab().toImage();
  const QColor red = on.pixelColor(on.width() / 2, 3);
  INFO(red.name().toStdString());
  REQUIRE(red.red() > red.green() + 80);  // the active STOP is red
  w.emergencyStop();
}

TEST_CASE("the run tool bar speaks German: its words, the state, the time, the verdict chip",
          "[run_controls]") {
  const test::LanguageScope german("de");
  QTemporaryDir dir;
  auto w = shownWindow(dir);
  auto* bar = qobject_cast<RunToolBar*>(runBar(*w));
  REQUIRE(bar);
  CHECK(bar->resetAction()->text() == QString::fromUtf8("Zurücksetzen"));
  CHECK(bar->stopAction()->text() == "STOPP");
  CHECK(bar->continuousBox()->accessibleName() == "Dauerlauf");
  CHECK(bar->speedBox()->itemText(1) == QString::fromUtf8("0,5×"));
  auto* chip = bar->findChild<QLabel*>("stateChip");
  auto* time = bar->findChild<QLabel*>("simTime");
  REQUIRE(chip);
  REQUIRE(time);
  CHECK(chip->text() == "Bereit");
  CHECK(time->text() == "t = 0,000 s");
  w->setDuration_s(0.5);
  bar->speedBox()->setCurrentIndex(bar->speedBox()->count() - 1);  // max.
  click(buttonFor(*w, bar->startAction()));
  REQUIRE(waitUntil([&] { return w->bridge().state() == EngineBridge::State::Finished; }, 20000));
  spin(200);
  CHECK(chip->text() == "Beendet");
  // The style sheet colours by the state's English token, whatever the language.
  CHECK(chip->property("state").toString() == "Finished");
  CHECK(time->text() == "t = 0,500 / 0,5 s");
  CHECK(bar->pauseAction()->text() == "Pause");
  // The verdict chip in the language's capitals.
  CHECK(verdictChipText(VerdictLevel::Caution) == QString::fromUtf8("\u26A0 VORSICHT"));
  CHECK(verdictChipText(VerdictLevel::NotOk) == QString::fromUtf8("\u2716 NICHT OK"));
}
