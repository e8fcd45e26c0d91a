// The README's other workflows by keyboard alone, at 1024x700: the exercise designer's waypoints
// edited from their table, a comparison run, a tuning applied and undone, a protocol opened from
// the File menu and run, the leg pushed from the Leg tab, a profile identified from a recording.
// Every input is a key press (Alt+number for a tab, Tab to a control, arrows in boxes and tables,
// F2 to edit a cell, Space on buttons, Enter, Ctrl+Z); what the test reads back is the window's
// state, never a click.
#include <catch2/catch.hpp>

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <cmath>

#include "identify_support.h"
#include "ui/leg/leg_panel.h"
#include "ui/protocol/protocol_panel.h"
#include "ui/run/compare.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/tune/tune_panel.h"
#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using ui::test::setupTabs;
using ui::test::spin;
using ui::test::tabTo;
using ui::test::waitUntil;

namespace {

/// Alt+number for the tab that holds `page`, then the focus on the tab bar (where a user who
/// pressed Alt+number starts to Tab from).
void showTabByKey(MainWindow& w, const QWidget* page) {
  QTabWidget* tabs = setupTabs(w);
  int index = -1;
  for (int i = 0; i < tabs->count(); ++i) {
    if (tabs->widget(i) == page || tabs->widget(i)->isAncestorOf(page)) index = i;
  }
  REQUIRE(index >= 0);
  REQUIRE(tabs->isTabVisible(index));
  QTest::keyClick(&w, static_cast<Qt::Key>(Qt::Key_1 + index), Qt::AltModifier);
  spin(30);
  REQUIRE(tabs->currentIndex() == index);
  tabs->tabBar()->setFocus();
  spin(10);
}

/// Presses `key` in the focused box until `done` holds (at most `presses` times).
bool pressUntil(QWidget* box, Qt::Key key, const std::function<bool()>& done, int presses = 8) {
  for (int i = 0; i < presses && !done(); ++i) {
    QTest::keyClick(box, key);
    spin(10);
  }
  return done();
}

/// Space on a button reached by Tab (the button must be enabled).
void pressByTab(const QAbstractButton* button) {
  REQUIRE(button->isEnabled());
  QWidget* focus = tabTo(button);
  REQUIRE(focus == button);
  QTest::keyClick(focus, Qt::Key_Space);
}

}  // namespace

TEST_CASE("the exercise designer by keys: waypoints typed into their table, a point added",
          "[keyboard]") {
  ui::test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  TrajectoryPanel* designer = w.trajectoryPanel();
  showTabByKey(w, designer);
  // The type box: Down until it says waypoints (the designer then shows the table).
  QWidget* type = tabTo(designer->form()->editor("type"));
  REQUIRE(type);
  REQUIRE(pressUntil(type, Qt::Key_Down,
                     [&] { return w.scenario().trajectory.type == TrajectoryType::Waypoints; }));
  QTableWidget* table = designer->waypointTable();
  REQUIRE(waitUntil([&] { return table->isVisible(); }, 2000));
  const auto before = w.scenario().trajectory.waypoints;
  REQUIRE(before.size() >= 2);
  // Tab into the table, arrows to the second point's angle, F2, type 60, Enter.
  QWidget* focus = tabTo(table);
  REQUIRE(focus == table);
  QTest::keyClick(table, Qt::Key_Down);  // from no cell: the first one
  REQUIRE(pressUntil(table, Qt::Key_Down, [&] { return table->currentRow() == 1; }));
  REQUIRE(pressUntil(table, Qt::Key_Right, [&] { return table->currentColumn() == 1; }));
  QTest::keyClick(table, Qt::Key_F2);
  REQUIRE(waitUntil([&] { return QApplication::focusWidget() != table; }, 2000));
  QWidget* editor = QApplication::focusWidget();
  REQUIRE(table->isAncestorOf(editor));
  QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(editor, "60");
  QTest::keyClick(editor, Qt::Key_Return);
  REQUIRE(waitUntil([&] { return w.scenario().trajectory.waypoints.at(1).at(1) == 60.0; }, 2000));
  CHECK(w.scenario().trajectory.waypoints.at(1).at(0) == before.at(1).at(0));  // its time kept
  // Tab leaves the table (its cells are arrows' business: a table that kept Tab would trap the
  // keyboard). Add point: Tab to it, Space; the new point is 2 s after the last, at its angle.
  pressByTab(designer->findChild<QAbstractButton*>("addWaypoint"));
  REQUIRE(waitUntil([&] { return w.scenario().trajectory.waypoints.size() == before.size() + 1; },
                    2000));
  CHECK(w.scenario().trajectory.waypoints.back().at(0) == before.back().at(0) + 2.0);
  // Ctrl+Z (from the tab bar, not a field's own undo) takes the point back.
  setupTabs(w)->tabBar()->setFocus();
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  REQUIRE(
      waitUntil([&] { return w.scenario().trajectory.waypoints.size() == before.size(); }, 2000));
}

TEST_CASE("a comparison by keys: the engineering view, ITSMC chosen, Add comparison run",
          "[keyboard]") {
  ui::test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  w.setDuration_s(2.0);
  // The main run first (Space from the tab bar): comparisons are drawn against it.
  setupTabs(w)->tabBar()->setFocus();
  QTest::keyClick(setupTabs(w)->tabBar(), Qt::Key_Space);
  REQUIRE(waitUntil([&] { return ui::test::runEnded(w); }, 30000));
  // Compare is an engineering tab: Ctrl+2 shows it.
  QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);
  REQUIRE(w.viewMode()->view() == ChartView::Engineering);
  ComparePanel* compare = w.comparePanel();
  showTabByKey(w, compare);
  QWidget* law = tabTo(compare->controllerChoice());
  REQUIRE(law);
  REQUIRE(pressUntil(law, Qt::Key_Down,
                     [&] { return compare->controllerChoice()->currentText().contains("ITSMC"); }));
  pressByTab(compare->addButton());
  REQUIRE(waitUntil([&] { return w.runController()->comparisons().size() == 1; }, 60000));
  CHECK(w.runController()->comparisons().front().label.contains("ITSMC"));
  // The metrics side by side: the table has the run's column and the comparison's.
  REQUIRE(waitUntil([&] { return compare->table()->columnCount() >= 2; }, 5000));
}

TEST_CASE("Tune for this patient by keys: budget typed, long session off, start, Apply, Ctrl+Z",
          "[keyboard]") {
  ui::test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  w.setDuration_s(4.0);  // a 4 s exercise tunes in a few candidates (as tests/ui/tune_panel)
  ControllerPanel* controller = w.controllerPanel();
  showTabByKey(w, controller);
  pressByTab(controller->tuneButton());
  auto* panel = controller->findChild<TunePanel*>();
  REQUIRE(panel);
  REQUIRE(waitUntil([&] { return panel->isVisible(); }, 2000));
  QWidget* budget = tabTo(panel->budgetBox());
  REQUIRE(budget);
  QTest::keyClick(budget, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(budget, "10");
  QWidget* long_session = tabTo(panel->longSessionCheck());
  REQUIRE(long_session);
  CHECK(panel->budgetBox()->value() == 10);  // taken when the focus left the box
  REQUIRE(panel->longSessionCheck()->isChecked());
  QTest::keyClick(long_session, Qt::Key_Space);
  REQUIRE_FALSE(panel->longSessionCheck()->isChecked());
  const ControllerParams paper = w.scenario().controller;
  pressByTab(panel->startButton());
  REQUIRE(waitUntil([&] { return panel->runner()->busy(); }, 2000));
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 120000));
  REQUIRE(panel->shown());
  const TuneResult& r = panel->shown()->result;
  INFO(r.message);
  REQUIRE(r.passes);
  // Apply by Tab and Space: the tuned gains; Ctrl+Z the paper's again.
  pressByTab(panel->applyButton());
  REQUIRE(waitUntil([&] { return w.scenario().controller.rho == r.after.rho; }, 2000));
  CHECK(w.scenario().controller.Mbar == r.after.Mbar);
  setupTabs(w)->tabBar()->setFocus();
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  REQUIRE(waitUntil([&] { return w.scenario().controller.rho == paper.rho; }, 2000));
  CHECK(w.scenario().controller.Mbar == paper.Mbar);
}

TEST_CASE("a protocol by keys: Alt+F, P (Open protocol…), the file typed, Space runs the session",
          "[keyboard]") {
  ui::test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  const QString file = qEnvironmentVariable("KJOSIM_PROFILES_DIR") +
                       "/protocols/strengthening-seated-extensions.json";
  REQUIRE(QFileInfo::exists(file));
  ui::test::answerFileDialog(file);
  // Alt+F opens the File menu; P, the mnemonic of Open protocol…, chooses it.
  QTest::keyClick(&w, Qt::Key_F, Qt::AltModifier);
  QMenu* menu = nullptr;
  REQUIRE(waitUntil(
      [&] {
        menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        return menu != nullptr;
      },
      2000));
  REQUIRE(menu->actions().contains(w.protocolTab().open));
  QTest::keyClick(menu, Qt::Key_P);
  REQUIRE(waitUntil([&] { return w.scenario().protocol.has_value(); }, 10000));
  // A window manager gives the focus back to the window when the dialog closes; offscreen, the
  // test does.
  QApplication::setActiveWindow(&w);
  CHECK(w.scenario().protocol->name == "Strengthening: 3 x 10 seated extensions");
  // The Protocol tab says Run this protocol is ticked; Space (from the tab bar) runs it.
  ProtocolPanel* panel = w.protocolTab().panel;
  auto* use = panel->findChild<QCheckBox*>("protocolUse");
  REQUIRE(use);
  CHECK(use->isChecked());
  showTabByKey(w, panel);
  QTest::keyClick(setupTabs(w)->tabBar(), Qt::Key_Space);
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; }, 5000));
  CHECK(w.bridge().protocolPlan() != nullptr);
  // Esc: the emergency stop ends the session.
  QTest::keyClick(&w, Qt::Key_Escape);
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Stopped; }, 5000));
}

TEST_CASE("the leg pushed by keys: Patient resists held down with Space during a run",
          "[keyboard]") {
  ui::test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  w.setDuration_s(3.0);
  w.setSpeedFactor(1.0);  // real time: the push is held for a known share of the run
  auto* leg = w.findChild<LegPanel*>("legPanel");
  REQUIRE(leg);
  showTabByKey(w, leg);
  QTest::keyClick(setupTabs(w)->tabBar(), Qt::Key_Space);
  REQUIRE(waitUntil([&] { return w.bridge().simTime_s() >= 1.0; }, 20000));
  QWidget* resist = tabTo(leg->resistButton());
  REQUIRE(resist == leg->resistButton());
  QTest::keyPress(resist, Qt::Key_Space);  // held: pushes while down
  spin(400);
  QTest::keyRelease(resist, Qt::Key_Space);
  REQUIRE(waitUntil([&] { return ui::test::runEnded(w); }, 20000));
  // The recording has the push: τext at the effort's size while Space was held, 0 otherwise.
  const QString csv = s.dir.path() + "/rows.csv";
  QString error;
  REQUIRE(w.exportCsv(csv, &error));
  QFile file(csv);
  REQUIRE(file.open(QIODevice::ReadOnly));
  const QStringList header = QString::fromUtf8(file.readLine()).trimmed().split(',');
  const int column = header.indexOf("tau_ext_Nm");
  REQUIRE(column >= 0);
  int pushed_rows = 0;
  while (!file.atEnd()) {
    const double tau_Nm = QString::fromUtf8(file.readLine()).split(',').at(column).toDouble();
    if (tau_Nm != 0.0) {
      ++pushed_rows;
      CHECK(std::abs(tau_Nm) == leg->effortSize()->value());
    }
  }
  CHECK(pushed_rows > 200);  // 400 ms held at 1 kHz, less the event loop's lag
}

TEST_CASE("a profile identified by keys: the recording's path typed, Fit, Use for this patient",
          "[keyboard]") {
  ui::test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  QString error;
  REQUIRE(w.loadSessionFile(QString::fromStdString(ui::test::identificationSessionPath()), &error));
  const std::string recording = ui::test::identificationRecording();
  // Alt+1, Tab to Identify from a recording…, Space: the dialog.
  auto* identify = w.findChild<QPushButton*>("identifyButton");
  REQUIRE(identify);
  showTabByKey(w, identify);
  pressByTab(identify);
  IdentifyDialog* dialog = identifyDialogOf(identify);
  REQUIRE(dialog);
  REQUIRE(waitUntil([&] { return dialog->isVisible(); }, 2000));
  // A window manager gives the new dialog the focus; offscreen, the test does.
  QApplication::setActiveWindow(dialog);
  REQUIRE(waitUntil(
      [&] {
        return QApplication::focusWidget() && QApplication::focusWidget()->window() == dialog;
      },
      2000));
  QWidget* path = tabTo(dialog->findChild<QLineEdit*>("recordingPath"));
  REQUIRE(path);
  QTest::keyClick(path, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(path, QString::fromStdString(recording));
  QTest::keyClick(path, Qt::Key_Return);
  REQUIRE(waitUntil([&] { return dialog->picker()->recording() != nullptr; }, 10000));
  // Tab to Fit, Space; then Tab to Use for this patient, Space: one edit of the profile.
  bool fitted = false;
  QObject::connect(dialog, &IdentifyDialog::fitFinished, [&] { fitted = true; });
  pressByTab(dialog->findChild<QPushButton*>("fitButton"));
  REQUIRE(waitUntil([&] { return fitted; }, 30000));
  REQUIRE(dialog->identified());
  pressByTab(dialog->findChild<QPushButton*>("identifyUse"));
  REQUIRE(waitUntil([&] { return w.scenario().profile.identification.has_value(); }, 2000));
  // Ctrl+Z in the dialog takes it back.
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
  REQUIRE(waitUntil([&] { return !w.scenario().profile.identification; }, 2000));
}
