// The window by keyboard alone: every visible, enabled control of every tab is reached by Tab,
// and a first run (tabs, start, the views, the guide, the emergency stop) needs no mouse.
#include <catch2/catch.hpp>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QLineEdit>
#include <QScrollBar>
#include <QSet>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>

#include "ui/window/guide_dialog.h"
#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;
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
  MainWindow& w = s.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.activateWindow();
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  REQUIRE(tabs);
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
      ++pages;
    }
  }
  CHECK(pages >= 12);
}

TEST_CASE("a first run by keyboard alone: start, views, guide, emergency stop", "[keyboard]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.activateWindow();
  w.setDuration_s(30.0);
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  tabs->tabBar()->setFocus();  // not in a field: Space is Start
  QTest::keyClick(tabs->tabBar(), Qt::Key_Space);
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; }, 5000));
  QTest::keyClick(&w, Qt::Key_2, Qt::ControlModifier);
  CHECK(w.viewMode()->view() == ChartView::Engineering);
  QTest::keyClick(&w, Qt::Key_1, Qt::ControlModifier);
  CHECK(w.viewMode()->view() == ChartView::Clinical);
  // F1: the guide; Escape closes it and leaves the run going.
  QTest::keyClick(&w, Qt::Key_F1);
  GuideDialog* guide = nullptr;
  REQUIRE(waitUntil(
      [&] {
        guide = w.findChild<GuideDialog*>();
        return guide && guide->isVisible();
      },
      2000));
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
