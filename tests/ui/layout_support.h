// Helpers of the layout tests (layout_test.cpp, layout_small_test.cpp): a window at the smallest
// supported size, a run to its end, where a widget is in its window. UI thread only.
#pragma once

#include <QAbstractScrollArea>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <catch2/catch.hpp>

#include "ui/run/compare.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

namespace kjosim::ui::test {

inline constexpr int kSmallW = 1024, kSmallH = 700;

/// Shows the window at 1024x700 and lets every layout settle.
inline void showSmall(MainWindow& w) {
  w.resize(kSmallW, kSmallH);
  w.show();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  spin(50);
}

/// Runs the scenario to its end at max speed from the Start button (duration `seconds`).
inline void runToEnd(MainWindow& w, double seconds) {
  w.setDuration_s(seconds);
  w.setSpeedFactor(0.0);
  auto* bar = w.findChild<QToolBar*>("runToolBar");
  REQUIRE(bar);
  QWidget* start = bar->widgetForAction(w.startAction());
  REQUIRE(start);
  QTest::mouseClick(start, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  spin(100);
}

/// The rectangle of `child` in window coordinates.
inline QRect inWindow(const QWidget* child) {
  return QRect(child->mapTo(child->window(), QPoint(0, 0)), child->size());
}

/// Clicks `b` on the Compare tab and waits for its column in the table.
inline void addComparison(ComparePanel* panel, QPushButton* b) {
  REQUIRE(b);
  REQUIRE(waitUntil([&] { return b->isEnabled(); }, 30000));
  const int before = panel->table()->columnCount();
  QTest::mouseClick(b, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return panel->table()->columnCount() == before + 1; }, 30000));
}

inline QTableWidget* compareTable(MainWindow& w) {
  return w.comparePanel()->table();
}

inline QPushButton* button(QWidget* root, const QString& text) {
  for (QPushButton* b : root->findChildren<QPushButton*>()) {
    if (b->text() == text || b->objectName() == text) return b;  // a layout test: by its name
  }
  return nullptr;
}

/// `child`'s rectangle is wholly inside every scroll viewport above it and inside the window.
inline bool window_contains(const QWidget& window, const QWidget* child) {
  return window.rect().contains(inWindow(child));
}

inline bool fullyVisible(const QWidget* child) {
  const QRect r = inWindow(child);
  if (!child->isVisible() || !child->window()->rect().contains(r)) return false;
  for (const QWidget* p = child->parentWidget(); p; p = p->parentWidget()) {
    if (auto* area = qobject_cast<const QAbstractScrollArea*>(p)) {
      if (!inWindow(area->viewport()).contains(r)) return false;
    }
  }
  return true;
}

}  // namespace kjosim::ui::test
