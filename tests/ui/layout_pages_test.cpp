// The scrolling pages of the setup tabs (the Tune page, the Rehearse tab: ui/widgets/job_page.h)
// scroll up and down only, so a page wider than its column would cut every line at its right
// edge. At 1024x700 each page's minimum width fits its viewport, in English and (the layout
// test's German and pseudo runs) in a longer language. It failed in German (the Tune page's
// unbroken title, 445 > 444 px) and in the pseudo locale (its long-session check box, 476 >
// 422 px) before the title wrapped and the check box's words were shortened.
// The Compare tab does not scroll at all: with three comparisons and the claims' verdicts (its
// tallest) its contents fit its area and its table is whole on the page with a column in view.
#include <catch2/catch.hpp>

#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QLayout>
#include <QScrollArea>
#include <QStyle>
#include <QTabWidget>
#include <QTableWidget>

#include "layout_support.h"
#include "ui/rehearse/rehearse_panel.h"
#include "ui/run/compare.h"
#include "ui/setup/controller_panel.h"
#include "ui/tune/tune_panel.h"
#include "ui_test_support.h"

using namespace kjosim::ui;

namespace {

/// The page's minimum width against its viewport's width, once laid out.
void requirePageFits(QWidget* panel, const char* what) {
  auto* scroll = panel->findChild<QScrollArea*>();
  REQUIRE(scroll);
  REQUIRE(scroll->widget());
  INFO(what << ": page needs " << scroll->widget()->minimumSizeHint().width() << " px, its view is "
            << scroll->viewport()->width() << " px");
  CHECK(scroll->widget()->minimumSizeHint().width() <= scroll->viewport()->width());
  CHECK(scroll->widget()->width() <= scroll->viewport()->width());
}

}  // namespace

TEST_CASE("the Tune page and the Rehearse tab fit their column at 1024x700", "[layout]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.active();
  REQUIRE(w.showTab("controller"));
  w.controllerPanel()->showTunePage(true);
  test::spin(100);
  auto* tune = w.controllerPanel()->findChild<TunePanel*>();
  REQUIRE(tune);
  REQUIRE(tune->isVisible());
  requirePageFits(tune, "Tune page");
  REQUIRE(w.showTab("rehearse"));
  test::spin(100);
  auto* rehearse = w.findChild<RehearsePanel*>();
  REQUIRE(rehearse);
  requirePageFits(rehearse, "Rehearse tab");
}

namespace {

/// The part of `w` its parents do not clip, in window coordinates.
QRect shownPart(const QWidget* w) {
  QRect shown = test::inWindow(w);
  for (const QWidget* p = w->parentWidget(); p; p = p->parentWidget()) shown &= test::inWindow(p);
  return shown;
}

}  // namespace

TEST_CASE("the Compare tab fits its area at 1024x700 with its table on the page", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  test::showSmall(w);
  test::runToEnd(w, 4.0);
  REQUIRE(w.showTab("compare"));
  ComparePanel* panel = w.comparePanel();
  test::addComparison(panel, panel->fractionalVsIntegerButton());
  test::addComparison(panel, panel->chatteringButton());
  QComboBox* law = panel->controllerChoice();
  law->setCurrentIndex(law->findData("sta"));
  test::addComparison(panel, panel->addButton());
  test::spin(200);
  REQUIRE(panel->claimVerdicts()->isVisible());  // the tallest the tab gets
  INFO("window " << w.width() << "x" << w.height() << ", Compare tab " << panel->width() << "x"
                 << panel->height() << ", its contents need " << panel->minimumSizeHint().width()
                 << "x" << panel->minimumSizeHint().height());
  CHECK(w.width() <= test::kSmallW);
  CHECK(w.height() <= test::kSmallH);
  // Its contents no wider and no taller than its area (it does not scroll: what is wider is cut).
  CHECK(panel->minimumSizeHint().width() <= panel->width());
  CHECK(panel->minimumSizeHint().height() <= panel->height());
  // The height its wrapped words take at its width (a button's words on two lines) fits too:
  // beyond it the layout lays its widgets over each other.
  REQUIRE(panel->layout()->hasHeightForWidth());
  INFO("at its width it needs " << panel->layout()->minimumHeightForWidth(panel->width()) << " px");
  CHECK(panel->layout()->minimumHeightForWidth(panel->width()) <= panel->height());
  // Each of its controls whole on the page.
  for (QWidget* child : panel->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly)) {
    if (!child->isVisible()) continue;
    INFO(child->metaObject()->className()
         << " '" << child->objectName().toStdString() << "' at " << child->x() << ".."
         << child->x() + child->width() << ", needs " << child->minimumSizeHint().width());
    CHECK(shownPart(child) == test::inWindow(child));
    CHECK(child->minimumSizeHint().width() <= child->width());
    // As tall as its wrapped words at that width (a button's two lines of a longer language).
    if (child->hasHeightForWidth()) CHECK(child->height() >= child->heightForWidth(child->width()));
  }
  // The table: whole on the page, its header and the verdict with two metrics in view, and a
  // column and the row names readable (not squeezed to an ellipsis).
  QTableWidget* table = panel->table();
  REQUIRE(table->isVisible());
  CHECK(shownPart(table) == test::inWindow(table));
  CHECK(shownPart(table->viewport()) == test::inWindow(table->viewport()));
  INFO("table viewport " << table->viewport()->width() << "x" << table->viewport()->height()
                         << ", first column " << table->columnWidth(0) << " px, row names "
                         << table->verticalHeader()->width() << " px");
  CHECK(table->rowViewportPosition(2) + table->rowHeight(2) <= table->viewport()->height());
  CHECK(table->columnWidth(0) <= table->viewport()->width());
  CHECK(table->verticalHeader()->width() >= table->viewport()->width() / 3);
}

TEST_CASE("the Compare tab's note before a run is in two lines beside its buttons, never cut",
          "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  test::showSmall(w);
  REQUIRE(w.showTab("compare"));
  test::spin(100);
  QLabel* note = w.comparePanel()->note();
  REQUIRE(note->isVisible());
  const QString whole = note->toolTip();
  REQUIRE_FALSE(whole.isEmpty());  // "Start the main run first."
  const QStringList lines = note->text().split('\n');
  INFO("note " << note->width() << " px: " << note->text().toStdString());
  CHECK(lines.size() <= 2);
  for (const QString& line : lines)
    CHECK(note->fontMetrics().horizontalAdvance(line) <= note->contentsRect().width());
  // What it shows is the note, or its start with the mark that more is on hover.
  const QString shown = lines.join(' ');
  CHECK((shown == whole || shown.endsWith(QString::fromUtf8("…"))));
  CHECK(note->height() >= 2 * note->fontMetrics().lineSpacing());
}
