// Accessibility of the main window: every visible control, in both views and on every tab, has
// a name a screen reader says (QAccessible's, which Qt takes from the control's text, its
// buddy label, or its accessibleName), so nothing is announced as "button" or "edit" alone, and
// a description (its tooltip or accessible description) for when the user asks what it does.
#include <catch2/catch.hpp>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAccessible>
#include <QComboBox>
#include <QHeaderView>
#include <QLineEdit>
#include <QScrollBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>

#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;

namespace {

bool isControl(const QWidget* w) {
  return qobject_cast<const QAbstractButton*>(w) || qobject_cast<const QAbstractSpinBox*>(w) ||
         qobject_cast<const QComboBox*>(w) || qobject_cast<const QLineEdit*>(w) ||
         qobject_cast<const QAbstractSlider*>(w) || qobject_cast<const QAbstractItemView*>(w) ||
         qobject_cast<const QTabBar*>(w);
}

/// "QPushButton 'objectName' in ParentClass": where an unnamed control is.
std::string where(const QWidget* w) {
  std::string s = w->metaObject()->className();
  s += " '" + w->objectName().toStdString() + "'";
  for (const QWidget* p = w->parentWidget(); p; p = p->parentWidget()) {
    if (!p->objectName().isEmpty()) {
      s += " in '" + p->objectName().toStdString() + "'";
      break;
    }
  }
  return s;
}

/// What a screen reader lacks for the visible controls of `root`: a name, a description (what
/// it says when asked for more: Qt takes the accessible description, else the tooltip), and
/// for a drop-down a name of its own (on Linux a combo box without a buddy label is announced
/// by its current value alone).
QStringList missingWords(QWidget* root) {
  QStringList missing;
  for (QWidget* w : root->findChildren<QWidget*>()) {
    if (!w->isVisible() || !isControl(w)) continue;
    // Scroll bars are announced by their role and orientation ("vertical scroll bar").
    if (qobject_cast<QScrollBar*>(w)) continue;
    // A table's headers and corner button are announced through the table's cells.
    if (qobject_cast<QHeaderView*>(w) || qobject_cast<QAbstractItemView*>(w->parentWidget()))
      continue;
    // A spin box's or combo box's own line edit is named through its box.
    if (qobject_cast<QLineEdit*>(w) && (qobject_cast<QAbstractSpinBox*>(w->parentWidget()) ||
                                        qobject_cast<QComboBox*>(w->parentWidget())))
      continue;
    QAccessibleInterface* a = QAccessible::queryAccessibleInterface(w);
    const QString name = a ? a->text(QAccessible::Name).trimmed() : QString();
    if (name.isEmpty()) missing << QString::fromStdString("no name: " + where(w));
    // A tab bar says its tabs; its scroll arrows are Qt's own ("Scroll Left").
    if (qobject_cast<QTabBar*>(w) || qobject_cast<QTabBar*>(w->parentWidget())) continue;
    if (a && a->text(QAccessible::Description).trimmed().isEmpty())
      missing << QString::fromStdString("no description: " + where(w) + " (" + name.toStdString() +
                                        ")");
    if (qobject_cast<QComboBox*>(w) && w->accessibleName().isEmpty() && a &&
        a->relations(QAccessible::Label).isEmpty())
      missing << QString::fromStdString("named by its value alone: " + where(w));
  }
  missing.removeDuplicates();
  return missing;
}

}  // namespace

TEST_CASE("every visible control has an accessible name and description, in both views",
          "[accessibility]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  QTabWidget* tabs = test::setupTabs(w);
  int walked = 0;
  for (const ChartView view : {ChartView::Clinical, ChartView::Engineering}) {
    w.viewMode()->setView(view);
    for (int i = 0; i < tabs->count(); ++i) {
      if (!tabs->isTabVisible(i)) continue;
      tabs->setCurrentIndex(i);
      spin(30);
      const QStringList unnamed = missingWords(&w);
      INFO("view " << ViewModeSwitch::token(view).toStdString() << ", tab "
                   << tabs->tabText(i).toStdString() << ":\n  "
                   << unnamed.join("\n  ").toStdString());
      CHECK(unnamed.isEmpty());
      ++walked;
    }
  }
  CHECK(walked >= 12);
}
