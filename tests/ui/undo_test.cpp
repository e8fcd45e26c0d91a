// Undo/redo of the setup as a user does it: typing into the real fields, leaving them with Tab,
// Ctrl+Z / Ctrl+Shift+Z on the keyboard, a profile picked in the drop-down, the Edit menu, and
// no undo while a run locks the form.
#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <catch2/catch.hpp>

#include "ui/rehearse/rehearse_panel.h"
#include "ui/rehearse/study_runner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {

QLineEdit* field(FieldForm* form, const QString& path) {
  auto* e = qobject_cast<QLineEdit*>(form->editor(path));
  REQUIRE(e != nullptr);
  return e;
}

/// Clicks into the field, replaces its text by typing, and leaves it with Tab.
void typeInto(QLineEdit* e, const QString& text) {
  QTest::mouseClick(e, Qt::LeftButton);
  QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
  for (const QChar c : text) {
    QTest::keyClicks(e, QString(c));
    QCoreApplication::processEvents();  // one keystroke at a time, as typed
  }
  QTest::keyClick(e, Qt::Key_Tab);
  QCoreApplication::processEvents();
}

/// Answers the next message box with `button`, as a user clicking it.
void answerMessageBox(QMessageBox::StandardButton button) {
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, button] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || !box->isVisible()) return;
    poll->stop();
    poll->deleteLater();
    QTest::mouseClick(static_cast<QWidget*>(box->button(button)), Qt::LeftButton);
  });
  poll->start();
}

void press(QWidget* w, Qt::Key key, Qt::KeyboardModifiers mods) {
  QWidget* target = QApplication::focusWidget() ? QApplication::focusWidget() : w;
  QTest::keyClick(target, key, mods);
  QCoreApplication::processEvents();
}

}  // namespace

TEST_CASE("typing into a field is one undo step; Ctrl+Z and Ctrl+Shift+Z", "[undo]") {
  ShownWindow shown;
  MainWindow& window = shown.window;
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  QUndoStack* stack = window.editHistory()->stack();
  REQUIRE(stack->count() == 0);
  REQUIRE_FALSE(window.isWindowModified());
  const double mass0_kg = window.scenario().profile.patient.body_mass_kg;
  REQUIRE(mass0_kg != 81.5);

  QLineEdit* mass = field(window.profilePanel()->form(), "patient.body_mass_kg");
  typeInto(mass, "81.5");
  CHECK(window.scenario().profile.patient.body_mass_kg == 81.5);
  CHECK(stack->count() == 1);  // four keystrokes, one field edit
  CHECK(window.isWindowModified());
  CHECK(window.windowTitle().contains("[*]"));

  // With the focus in another field (a line edit of its own), Ctrl+Z still undoes the setup.
  QLineEdit* height = field(window.profilePanel()->form(), "patient.height_m");
  QTest::mouseClick(height, Qt::LeftButton);
  REQUIRE(QApplication::focusWidget() == height);
  press(&window, Qt::Key_Z, Qt::ControlModifier);
  CHECK(window.scenario().profile.patient.body_mass_kg == mass0_kg);
  CHECK(mass->text().toDouble() == mass0_kg);
  CHECK_FALSE(window.isWindowModified());  // back to the state as loaded
  press(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  CHECK(window.scenario().profile.patient.body_mass_kg == 81.5);
  CHECK(mass->text() == "81.5");
  CHECK(window.isWindowModified());

  SECTION("edits of two fields undo one at a time, newest first, across panels") {
    window.showTab("controller");
    QLineEdit* k = field(window.controllerPanel()->controllerForm(), "k");
    QLineEdit* rho = field(window.controllerPanel()->controllerForm(), "rho");
    const double k0 = window.scenario().controller.k;
    typeInto(k, "1.5");
    typeInto(rho, "7");
    CHECK(window.scenario().controller.k == 1.5);
    CHECK(window.scenario().controller.rho == 7.0);
    press(&window, Qt::Key_Z, Qt::ControlModifier);
    CHECK(window.scenario().controller.rho != 7.0);
    CHECK(window.scenario().controller.k == 1.5);
    press(&window, Qt::Key_Z, Qt::ControlModifier);
    CHECK(window.scenario().controller.k == k0);
    CHECK(k->text().toDouble() == k0);
    press(&window, Qt::Key_Z, Qt::ControlModifier);  // the body mass of the profile
    CHECK(window.scenario().profile.patient.body_mass_kg == mass0_kg);
    CHECK(window.scenarioProblems().isEmpty());  // the scenario was validated again
  }
  SECTION("an exercise field and an invalid value: undo restores the valid value") {
    window.showTab("exercise");
    QLineEdit* amp = field(window.trajectoryPanel()->form(), "amplitude_deg");
    const double amp0 = window.scenario().trajectory.amplitude_deg;
    typeInto(amp, "75");  // above the 60 deg rule: Start is disabled
    CHECK_FALSE(window.scenarioProblems().isEmpty());
    CHECK_FALSE(window.startAction()->isEnabled());
    press(&window, Qt::Key_Z, Qt::ControlModifier);
    CHECK(window.scenario().trajectory.amplitude_deg == amp0);
    CHECK(window.scenarioProblems().isEmpty());
    CHECK(window.startAction()->isEnabled());
  }
  SECTION("a profile picked in the drop-down is undone back to the previous one") {
    auto* list = window.profilePanel()->findChild<QComboBox*>();
    const QString before = list->currentText();
    answerMessageBox(QMessageBox::Yes);  // "The profile has unsaved changes. Discard them?"
    list->setCurrentIndex(list->findText("Spastic adult", Qt::MatchStartsWith));
    QCoreApplication::processEvents();
    REQUIRE(window.scenario().profile.name == "Spastic adult (post-stroke)");
    window.activateWindow();  // the question has gone (offscreen does not give the focus back)
    REQUIRE(QTest::qWaitForWindowActive(&window));
    CHECK(stack->index() == 2);
    press(&window, Qt::Key_Z, Qt::ControlModifier);
    CHECK(list->currentText() == before);
    CHECK(window.scenario().profile.patient.body_mass_kg == 81.5);  // with the edit on top
    press(&window, Qt::Key_Z, Qt::ControlModifier);
    CHECK(window.scenario().profile.patient.body_mass_kg == mass0_kg);
  }
}

TEST_CASE("undo is disabled while a run locks the form; the Edit menu has it", "[undo]") {
  ShownWindow shown;
  MainWindow& window = shown.window;
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  QMenu* edit = nullptr;
  for (QAction* a : window.menuBar()->actions()) {
    if (a->text().remove('&') == "Edit") edit = a->menu();
  }
  REQUIRE(edit != nullptr);
  REQUIRE(edit->actions().contains(window.editHistory()->undoAction()));
  REQUIRE(edit->actions().contains(window.editHistory()->redoAction()));
  CHECK(window.editHistory()->undoAction()->shortcut() == QKeySequence::Undo);

  QLineEdit* mass = field(window.profilePanel()->form(), "patient.body_mass_kg");
  typeInto(mass, "70");
  REQUIRE(window.editHistory()->undoAction()->isEnabled());
  window.setContinuous(true);
  window.markSetupUnmodified();
  typeInto(mass, "71");
  window.startAction()->trigger();
  REQUIRE(waitUntil([&] { return window.bridge().runActive(); }, 2000));
  CHECK_FALSE(window.editHistory()->undoAction()->isEnabled());
  press(&window, Qt::Key_Z, Qt::ControlModifier);
  CHECK(window.scenario().profile.patient.body_mass_kg == 71.0);
  window.emergencyStop();
  REQUIRE(waitUntil([&] { return !window.bridge().runActive(); }, 2000));
  CHECK(window.editHistory()->undoAction()->isEnabled());
  press(&window, Qt::Key_Z, Qt::ControlModifier);
  CHECK(window.scenario().profile.patient.body_mass_kg == 70.0);
}

namespace {

/// Double-clicks a waypoint cell, types `text` and presses Enter, as a user edits the table.
void typeIntoCell(QTableWidget* table, int row, int column, const QString& text) {
  const QRect cell = table->visualItemRect(table->item(row, column));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
  QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
  QCoreApplication::processEvents();
  QWidget* editor = QApplication::focusWidget();
  REQUIRE(editor != nullptr);
  QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(editor, text);
  QTest::keyClick(editor, Qt::Key_Return);
  QCoreApplication::processEvents();
}

QString undoText(MainWindow& w) {
  return w.editHistory()->undoAction()->text();
}

}  // namespace

TEST_CASE("each undo step is named in the form's words and undoes exactly that step", "[undo]") {
  ShownWindow shown(QSize(1280, 800));
  MainWindow& window = shown.window;
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  QString error;
  REQUIRE(window.loadTrajectoryFile(
      QString::fromStdString(profileDirs().bundled) + "/trajectories/seated-extension.json",
      &error));
  window.setDuration_s(4.0);
  window.editHistory()->flush();
  // A rehearsal of this setup, to open its worst case later (20 runs of 4 s).
  window.showTab("rehearse");
  auto* rehearse = window.findChild<RehearsePanel*>();
  REQUIRE(rehearse != nullptr);
  rehearse->membersBox()->setValue(20);
  QTest::mouseClick(rehearse->runButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return rehearse->shown() && !rehearse->runner()->busy(); }, 60000));

  const double mass0_kg = window.scenario().profile.patient.body_mass_kg;
  window.showTab("patient");
  typeInto(field(window.profilePanel()->form(), "patient.body_mass_kg"), "85");
  CHECK(undoText(window) == QString::fromUtf8("Undo Body mass %1 → 85 kg")
                                .arg(QString::fromStdString(formatNumber(mass0_kg))));

  // The last waypoint's angle, typed into its cell (a cell the exercise's table refills too).
  window.showTab("exercise");
  QTableWidget* table = window.trajectoryPanel()->waypointTable();
  const int last = table->rowCount() - 1;
  REQUIRE(table->item(last, 1)->text() == "90");
  typeIntoCell(table, last, 1, "85");
  REQUIRE(window.scenario().trajectory.waypoints.back().at(1) == 85.0);
  CHECK(undoText(window) == QString::fromUtf8("Undo Waypoint %1 angle 90 → 85°").arg(last + 1));

  window.showTab("rehearse");
  QTest::mouseClick(rehearse->worstCaseButton(), Qt::LeftButton);
  spin(20);
  REQUIRE(window.scenario().profile.name.rfind("Worst case", 0) == 0);
  CHECK(undoText(window) == "Undo Open worst case");

  // Edit > Undo (the menu's action) takes back the worst case only: the edits before it stay.
  window.editHistory()->undoAction()->trigger();
  spin(20);
  CHECK(window.scenario().profile.name.rfind("Worst case", 0) != 0);
  CHECK(window.scenario().profile.patient.body_mass_kg == 85.0);
  CHECK(window.scenario().trajectory.waypoints.back().at(1) == 85.0);
  CHECK(undoText(window) == QString::fromUtf8("Undo Waypoint %1 angle 90 → 85°").arg(last + 1));
  window.editHistory()->undoAction()->trigger();
  CHECK(window.scenario().trajectory.waypoints.back().at(1) == 90.0);
  CHECK(window.scenario().profile.patient.body_mass_kg == 85.0);
  CHECK(undoText(window).startsWith("Undo Body mass"));
  CHECK(window.editHistory()->redoAction()->text() ==
        QString::fromUtf8("Redo Waypoint %1 angle 90 → 85°").arg(last + 1));
}
