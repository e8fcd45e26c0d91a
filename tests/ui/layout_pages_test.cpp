// The scrolling pages of the setup tabs (the Tune page, the Rehearse tab: ui/widgets/job_page.h)
// scroll up and down only, so a page wider than its column would cut every line at its right
// edge. At 1024x700 each page's minimum width fits its viewport, in English and (the layout
// test's German and pseudo runs) in a longer language. It failed in German (the Tune page's
// unbroken title, 445 > 444 px) and in the pseudo locale (its long-session check box, 476 >
// 422 px) before the title wrapped and the check box's words were shortened.
#include <catch2/catch.hpp>

#include <QScrollArea>
#include <QTabWidget>

#include "ui/rehearse/rehearse_panel.h"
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
