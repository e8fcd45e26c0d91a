// The window by keyboard alone: every visible, enabled control of every tab is reached by Tab,
// and a first run (tabs, start, the views, the guide, the emergency stop) needs no mouse.
#include <catch2/catch.hpp>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QFileInfo>
#include <QLineEdit>
#include <QScrollBar>
#include <QSet>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>

#include "ui/rehearse/rehearse_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/window/guide_dialog.h"
#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::named;
using test::spin;
using test::tabUntil;
using test::waitUntil;

namespace {

bool wantsTab(const QWidget* w) {
  if (!w->isVisible() || !w->isEnabled() || !(w->focusPolicy() & Qt::TabFocus)) return false;
  if (qobject_cast<const QScrollBar*>(w)) return false;
  // A spin box's or combo box's own line edit takes the focus for its box.
  if (qobject_cast<const QLineEdit*>(w) &&
      (qobject_cast<const QAbstractSpinBox*>(w->parentWidget()) ||
       qobject_cast<const QComboBox*>(w->parentWidget())))
    return false;
  return qobject_cast<const QAbstractButton*>(w) || qobject_cast<const QAbstractSpinBox*>(w) ||
         qobject_cast<const QComboBox*>(w) || qobject_cast<const QLineEdit*>(w) ||
         qobject_cast<const QAbstractSlider*>(w) || qobject_cast<const QAbstractItemView*>(w);
}

/// The controls of `page` that Tab from the window never reaches.
QStringList unreached(QWidget* page) {
  QSet<QWidget*> want;
  for (QWidget* c : page->findChildren<QWidget*>()) {
    if (wantsTab(c)) want.insert(c);
  }
  QSet<QWidget*> seen;
  QWidget* first = nullptr;
  for (int i = 0; i < 800 && !want.isEmpty(); ++i) {
    QWidget* focus = QApplication::focusWidget();
    if (!focus) break;
    if (i > 0 && focus == first) break;  // once round the chain
    if (!first) first = focus;
    seen.insert(focus);
    if (focus->focusProxy()) seen.insert(focus->focusProxy());
    // A box's line edit has the focus for its box.
    if (focus->parentWidget()) seen.insert(focus->parentWidget());
    QTest::keyClick(focus, Qt::Key_Tab);
  }
  QStringList missed;
  for (QWidget* c : want) {
    if (!seen.contains(c))
      missed << QString("%1 '%2' (%3)")
                    .arg(c->metaObject()->className(), c->objectName(), c->accessibleName());
  }
  missed.sort();
  return missed;
}

}  // namespace

TEST_CASE("Tab reaches every control of every tab, in both views", "[keyboard]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  QTabWidget* tabs = test::setupTabs(w);
  int pages = 0;
  for (const ChartView view : {ChartView::Clinical, ChartView::Engineering}) {
    w.viewMode()->setView(view);
    for (int i = 0; i < tabs->count(); ++i) {
      if (!tabs->isTabVisible(i)) continue;
      // Alt+number shows the tab, as the View menu says.
      QTest::keyClick(&w, static_cast<Qt::Key>(Qt::Key_1 + i), Qt::AltModifier);
      spin(30);
      REQUIRE(tabs->currentIndex() == i);
      tabs->tabBar()->setFocus();
      spin(10);
      const QStringList missed = unreached(tabs->widget(i));
      INFO("view " << ViewModeSwitch::token(view).toStdString() << ", tab "
                   << tabs->tabText(i).toStdString() << ":\n  "
                   << missed.join("\n  ").toStdString());
      CHECK(missed.isEmpty());
      // No table keeps Tab for its cells (keyboard_rules.h): Tab always leaves it.
      for (const QAbstractItemView* view : tabs->widget(i)->findChildren<QAbstractItemView*>()) {
        INFO(view->objectName().toStdString());
        CHECK_FALSE(view->tabKeyNavigation());
      }
      ++pages;
    }
  }
  CHECK(pages >= 12);
}

TEST_CASE("a first run by keyboard alone: start, views, guide, emergency stop", "[keyboard]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  w.setDuration_s(30.0);
  QTabWidget* tabs = test::setupTabs(w);
  tabs->tabBar()->setFocus();  // not in a field: Space is Start
  QTest::keyClick(tabs->tabBar(), Qt::Key_Space);
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; }, 5000));
  QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);
  CHECK(w.viewMode()->view() == ChartView::Engineering);
  QTest::keyClick(&w, Qt::Key_1, Qt::ControlModifier);
  CHECK(w.viewMode()->view() == ChartView::Clinical);
  // F1: the guide; Escape closes it and leaves the run going.
  QTest::keyClick(&w, Qt::Key_F1);
  GuideDialog* guide = test::shownDialog<GuideDialog>(w);
  REQUIRE(guide);
  // A window manager gives the new dialog the focus; offscreen, the test does.
  QApplication::setActiveWindow(guide);
  REQUIRE(waitUntil(
      [&] { return QApplication::focusWidget() && QApplication::focusWidget()->window() == guide; },
      2000));
  // Tab to its Close button, Space: closed, the run still going.
  for (int i = 0; i < 12; ++i) {
    auto* b = qobject_cast<QAbstractButton*>(QApplication::focusWidget());
    if (b && b->text() == "Close") break;
    QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : guide, Qt::Key_Tab);
  }
  auto* close = qobject_cast<QAbstractButton*>(QApplication::focusWidget());
  REQUIRE(close);
  REQUIRE(close->text() == "Close");
  QTest::keyClick(close, Qt::Key_Space);
  REQUIRE(waitUntil([&] { return !guide->isVisible(); }, 2000));
  CHECK(w.bridge().state() == EngineBridge::State::Running);
  // Esc is the emergency stop from anywhere, the guide included (it does not close a dialog
  // first: a stop must never take two keys).
  QTest::keyClick(&w, Qt::Key_F1);
  REQUIRE(waitUntil([&] { return guide->isVisible(); }, 2000));
  QTest::keyClick(guide, Qt::Key_Escape);
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Stopped; }, 2000));
}

TEST_CASE("the README's workflows by keyboard: edit the patient and undo, rehearse, the report",
          "[keyboard]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  QTabWidget* tabs = test::setupTabs(w);
  // 1. The patient: Alt+1, Tab to the body mass, type 72, Enter; Ctrl+Z takes it back.
  QTest::keyClick(&w, Qt::Key_1, Qt::AltModifier);
  tabs->tabBar()->setFocus();
  QWidget* mass_editor = w.profilePanel()->form()->editor("patient.body_mass_kg");
  REQUIRE(mass_editor);
  QWidget* mass = tabUntil([&](QWidget* f) { return f == mass_editor; });
  REQUIRE(mass);
  QTest::keyClick(mass, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(mass, "72");
  QTest::keyClick(mass, Qt::Key_Return);
  REQUIRE(waitUntil([&] { return w.scenario().profile.patient.body_mass_kg == 72.0; }, 2000));
  tabs->tabBar()->setFocus();  // Ctrl+Z in the window, not the field's own undo
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  REQUIRE(waitUntil([&] { return w.scenario().profile.patient.body_mass_kg == 70.0; }, 2000));

  // 2. Rehearse: Alt+6 (the Rehearse tab), Tab to the number of patients, 5, Tab to Run, Space.
  int rehearse = -1;
  for (int i = 0; i < tabs->count(); ++i) {
    if (tabs->widget(i)->findChild<QWidget*>("rehearseRun")) rehearse = i;
  }
  REQUIRE(rehearse >= 0);
  QTest::keyClick(&w, static_cast<Qt::Key>(Qt::Key_1 + rehearse), Qt::AltModifier);
  tabs->tabBar()->setFocus();
  QWidget* members = tabUntil([](QWidget* f) { return named(f, "rehearseMembers"); });
  REQUIRE(members);
  QTest::keyClick(members, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(members, "5");
  QWidget* run = tabUntil([](QWidget* f) { return named(f, "rehearseRun"); });
  REQUIRE(run);
  QTest::keyClick(run, Qt::Key_Space);
  auto* panel = qobject_cast<RehearsePanel*>(tabs->widget(rehearse));
  REQUIRE(panel);
  REQUIRE(waitUntil([&] { return panel->shown() != nullptr; }, 120000));
  CHECK(panel->shown()->result.runs_done >= 5);  // 5 patients (a study may run each twice)

  // 3. The report of a run: Space (from the tab bar), then Ctrl+Shift+E and the file name typed.
  w.setDuration_s(2.0);
  tabs->tabBar()->setFocus();
  QTest::keyClick(tabs->tabBar(), Qt::Key_Space);
  REQUIRE(waitUntil([&] { return test::runEnded(w); }, 30000));
  const QString pdf = s.dir.path() + "/by-keyboard.pdf";
  test::answerFileDialog(pdf);
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
  REQUIRE(waitUntil([&] { return QFileInfo::exists(pdf); }, 60000));
}
