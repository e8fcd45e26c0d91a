// The built-in guide (guide_dialog.h): F1 opens it, every page is there with its title, every
// picture loads from the program's resources, every link leads to a page of the guide; each
// panel of the window answers "What is this?".
#include <catch2/catch.hpp>

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QListWidget>
#include <QLocale>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QTest>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextFragment>
#include <QUrl>

#include "ui/run/compare.h"
#include "ui/run/metrics_panel.h"
#include "ui/run/verdict_banner.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/window/guide_dialog.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;

namespace {

/// Every link target and image name of the document shown.
void linksAndImages(const QTextDocument* doc, QStringList* links, QStringList* images) {
  for (QTextBlock b = doc->begin(); b != doc->end(); b = b.next()) {
    for (auto it = b.begin(); !it.atEnd(); ++it) {
      const QTextCharFormat f = it.fragment().charFormat();
      if (f.isImageFormat()) images->append(f.toImageFormat().name());
      if (f.isAnchor()) links->append(f.anchorHref());
    }
  }
}

}  // namespace

TEST_CASE("every guide page loads with its pictures, and its links lead to guide pages",
          "[guide]") {
  // English, then German (the pages of resources/guide/de/, read when the locale is German).
  const QLocale before;
  const auto language = GENERATE(as<QString>{}, "en", "de");
  QLocale::setDefault(QLocale(language));
  CHECK(GuideDialog::pageFolder() == (language == "de" ? ":/kjosim/guide/de/" : ":/kjosim/guide/"));
  GuideDialog guide;
  guide.show();
  REQUIRE(QTest::qWaitForWindowExposed(&guide));
  const QStringList pages = GuideDialog::pages();
  REQUIRE(pages.size() == 7);
  auto* list = guide.findChild<QListWidget*>("guidePages");
  REQUIRE(list);
  REQUIRE(list->count() == pages.size());
  int pictures = 0;
  for (int i = 0; i < pages.size(); ++i) {
    INFO("page " << pages[i].toStdString());
    list->setCurrentRow(i);  // as a click on the list does
    spin(20);
    CHECK(guide.currentPage() == pages[i]);
    const QTextDocument* doc = guide.browser()->document();
    CHECK(doc->toPlainText().size() > 400);
    // The list names the page by its heading, the first line of the page.
    CHECK(doc->toPlainText().startsWith(list->item(i)->text()));
    QStringList links, images;
    linksAndImages(doc, &links, &images);
    for (const QString& image : images) {
      INFO("image " << image.toStdString());
      const QUrl url = guide.browser()->source().resolved(QUrl(image));
      const QImage picture(":" + url.path());
      CHECK_FALSE(picture.isNull());
      CHECK(picture.width() >= 600);  // a picture of the real window, readable
      // A language's pages show the window in that language (its own img/ folder).
      CHECK(url.path().startsWith(GuideDialog::pageFolder().mid(1) + "img/"));
      ++pictures;
    }
    if (pages[i] != "index") CHECK(images.size() == 1);
    for (const QString& link : links) {
      INFO("link " << link.toStdString());
      CHECK(pages.contains(QString(link).remove(".md")));
    }
    if (pages[i] == "index") CHECK(links.size() == 6);  // the contents: every other page
  }
  CHECK(pictures == 6);
  // A link followed in the text shows its page and selects it in the list; Back returns.
  guide.showPage("index");
  spin(20);
  guide.browser()->setSource(QUrl("tune.md"));
  spin(20);
  CHECK(guide.currentPage() == "tune");
  CHECK(list->currentItem()->text() ==
        (language == "de" ? "Für diesen Patienten abstimmen" : "Tune for this patient"));
  guide.browser()->backward();
  spin(20);
  CHECK(guide.currentPage() == "index");
  CHECK_FALSE(guide.showPage("no-such-page"));
  QLocale::setDefault(before);
}

TEST_CASE("F1 opens the guide; every panel answers What is this?", "[guide]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  QTest::keyClick(&w, Qt::Key_F1);
  GuideDialog* guide = test::shownDialog<GuideDialog>(w);
  REQUIRE(guide);
  CHECK(guide->currentPage() == "index");
  guide->close();
  // A second F1 raises the same dialog, not another one.
  QTest::keyClick(&w, Qt::Key_F1);
  spin(50);
  CHECK(w.findChildren<GuideDialog*>().size() == 1);
  CHECK(guide->isVisible());
  guide->close();
  // Help ▸ What is this? is there, with its Shift+F1.
  bool whats_this = false;
  for (QAction* a : w.menuBar()->actions()) {
    if (!a->menu() || a->text() != "&Help") continue;
    for (QAction* h : a->menu()->actions())
      whats_this |=
          h->text().contains("What is") && h->shortcut() == QKeySequence(Qt::SHIFT | Qt::Key_F1);
  }
  CHECK(whats_this);
  for (QWidget* panel : std::initializer_list<QWidget*>{
           w.profilePanel(), w.trajectoryPanel(), w.controllerPanel(), w.comparePanel(), w.charts(),
           w.metricsPanel(), w.verdictBanner()}) {
    INFO(panel->metaObject()->className());
    CHECK(panel->whatsThis().contains("<b>"));
    CHECK(panel->whatsThis().contains("Getting started"));
  }
  for (const char* name : {"patient", "exercise", "controller", "compare", "leg", "rehearse",
                           "protocol", "charts", "metrics", "verdict", "run"}) {
    INFO(name);
    CHECK(panelHelpText(name).size() > 80);
  }
  CHECK(panelHelpText("no-such-panel").isEmpty());
}
