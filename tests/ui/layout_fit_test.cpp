// What a look at the window under Xvfb found at 1024x700 (the smallest supported size) and
// 1280x800 after issue 23, pinned on real widgets: a window of that size, a run to its end, the
// comparisons added with the Compare page's buttons.
//  - every chart's time labels are inside what the chart shows, with legends on several lines;
//  - no legend entry breaks inside its label ("−τg/" + "km");
//  - the Compare page's table shows its result rows, not only its header;
//  - no law's comparison colour is near the colour of a chart's limit line or marker;
//  - the Controller tab leaves no empty band under the Ts bound, and a run's Apply box does not
//    move the gains.
#include <catch2/catch.hpp>

#include <QChart>
#include <QComboBox>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTest>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextLayout>
#include <QToolBar>

#include "engine/control/control_law.h"
#include "layout_support.h"
#include "ui/run/charts_panel.h"
#include "ui/run/compare.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/widgets/chart_legend.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;
using test::waitUntil;

namespace {

QRect inWindow(const QWidget* w, const QRect& r) {
  return r.translated(w->mapTo(w->window(), QPoint(0, 0)));
}

/// The part of `w` not clipped by its parents, in window coordinates.
QRect shownRect(const QWidget* w) {
  QRect shown = inWindow(w, w->rect());
  for (const QWidget* p = w->parentWidget(); p; p = p->parentWidget())
    shown &= inWindow(p, p->rect());
  return shown;
}

void runToEnd(MainWindow& w, double seconds) {
  w.setDuration_s(seconds);
  w.setSpeedFactor(0.0);
  auto* bar = w.findChild<QToolBar*>("runToolBar");
  REQUIRE(bar);
  QTest::mouseClick(bar->widgetForAction(w.startAction()), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return test::runEnded(w); }, 30000));
  spin(100);
}

/// A shown window of `size` after a 4 s run and three comparisons (the most the charts draw):
/// ITSMC, FFOASMC with sign(s), and super-twisting chosen in the drop-down.
/// Shows `w` at `size` with `tab` in front and lets every layout settle.
void showAt(MainWindow& w, QSize size, const QString& tab) {
  w.resize(size);
  w.show();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.showTab(tab);
  spin(50);
}

void showCompared(MainWindow& w, QSize size) {
  showAt(w, size, "patient");
  runToEnd(w, 4.0);
  w.showTab("compare");
  ComparePanel* compare = w.comparePanel();
  test::addComparison(compare, compare->fractionalVsIntegerButton());
  test::addComparison(compare, compare->chatteringButton());
  QComboBox* law = compare->controllerChoice();
  law->setCurrentIndex(law->findData("sta"));
  REQUIRE(law->currentIndex() >= 0);
  test::addComparison(compare, compare->addButton());
  spin(200);
}

/// The chart's text items under its plot (the time labels and the time axis title), in window
/// coordinates.
QList<QRect> timeLabelRects(LiveChart* chart) {
  QList<QRect> out;
  const double plot_bottom = chart->chart()->plotArea().bottom();
  for (QGraphicsItem* item : chart->scene()->items()) {
    auto* text = dynamic_cast<QGraphicsTextItem*>(item);
    if (!text || !text->isVisible() || text->toPlainText().isEmpty()) continue;
    const QRectF r = text->sceneBoundingRect();
    if (r.top() < plot_bottom - 1.0) continue;
    const QRect in_view = chart->mapFromScene(r).boundingRect();
    out << inWindow(chart->viewport(), in_view);
  }
  return out;
}

}  // namespace

TEST_CASE("every chart's time labels are shown whole, with legends on several lines", "[layout]") {
  for (const QSize size : {QSize(1024, 700), QSize(1280, 800)}) {
    QTemporaryDir dir;
    MainWindow w(test::windowOptions(dir));
    showCompared(w, size);
    INFO("window " << w.width() << "x" << w.height());
    CHECK(w.height() <= size.height());
    ChartsPanel* charts = w.charts();
    int wrapped = 0;
    for (int c = 0; c < charts->chartCount(); ++c) {
      LiveChart* chart = charts->chartAt(c);
      ChartLegend* legend = charts->legend(charts->specAt(c).id);
      if (!chart->isVisible()) continue;  // behind the live metrics' tab
      const int lines = legend->height() / std::max(1, legend->fontMetrics().lineSpacing());
      if (lines >= 3) ++wrapped;
      INFO("chart " << legend->title().toStdString() << ": legend " << legend->height()
                    << " px, chart " << chart->height() << " px in a frame of "
                    << chart->parentWidget()->height() << " px");
      const QRect shown = shownRect(chart->viewport());
      const QList<QRect> labels = timeLabelRects(chart);
      REQUIRE(labels.size() >= 3);
      for (const QRect& r : labels) {
        INFO("label at y " << r.top() << ".." << r.bottom() << ", chart shown to y "
                           << shown.bottom());
        CHECK(shown.contains(r));
      }
      // The legend is not cut either.
      CHECK(shownRect(legend) == inWindow(legend, legend->rect()));
    }
    if (size.width() == 1024) CHECK(wrapped >= 2);  // the case the test is about
  }
}

namespace {

/// The text of each line the legend is drawn in (its label's laid-out document), with the
/// no-break characters the legend writes shown as what they are (spaces, hyphens, nothing).
QStringList drawnLines(const ChartLegend* legend) {
  const auto* doc = legend->findChild<QTextDocument*>();
  REQUIRE(doc);
  QStringList lines;
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
    const QTextLayout* layout = b.layout();
    for (int i = 0; i < layout->lineCount(); ++i) {
      const QTextLine line = layout->lineAt(i);
      QString text = b.text().mid(line.textStart(), line.textLength());
      text.replace(QChar(0x00A0), ' ').replace(QChar(0x2011), '-').remove(QChar(0x2060));
      lines << text;
    }
  }
  return lines;
}

}  // namespace

TEST_CASE("no legend entry breaks inside its label", "[layout]") {
  for (const QSize size : {QSize(1024, 700), QSize(1280, 800)}) {
    QTemporaryDir dir;
    MainWindow w(test::windowOptions(dir));
    showCompared(w, size);
    ChartsPanel* charts = w.charts();
    for (int c = 0; c < charts->chartCount(); ++c) {
      ChartLegend* legend = charts->legend(charts->specAt(c).id);
      if (!legend->isVisible()) continue;
      const QStringList lines = drawnLines(legend);
      INFO(size.width() << "x" << size.height()
                        << " legend lines: " << lines.join(" / ").toStdString());
      for (const QString& entry : legend->entries()) {
        INFO("entry '" << entry.toStdString() << "'");
        // The swatch, a space and the label on one line (the swatch once stayed at a line's end).
        const QRegularExpression whole(QString::fromUtf8("[━┈╍·●○■] ") +
                                       QRegularExpression::escape(entry));
        CHECK(std::any_of(lines.begin(), lines.end(),
                          [&](const QString& l) { return l.contains(whole); }));
      }
    }
  }
}

TEST_CASE("the Compare page's table shows its result rows at 1024x700", "[layout]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  showCompared(w, QSize(1024, 700));
  CHECK(w.height() <= 700);
  QTableWidget* table = w.comparePanel()->table();
  REQUIRE(w.comparePanel()->claimVerdicts()->isVisible());  // the tallest the page gets
  REQUIRE(table->rowCount() > 4);
  const QRect shown = shownRect(table->viewport());
  INFO("table viewport " << table->viewport()->height() << " px, shown " << shown.height()
                         << " px; rows 0-2 end at "
                         << table->rowViewportPosition(2) + table->rowHeight(2));
  CHECK(shown == inWindow(table->viewport(), table->viewport()->rect()));
  // The verdict and the first two metrics: whole rows in view.
  CHECK(table->rowViewportPosition(2) + table->rowHeight(2) <= table->viewport()->height());
}

TEST_CASE("the Controller tab has no empty band under the Ts bound", "[layout]") {
  for (const QSize size : {QSize(1024, 700), QSize(1280, 800)}) {
    QTemporaryDir dir;
    MainWindow w(test::windowOptions(dir));
    showAt(w, size, "controller");
    ControllerPanel* panel = w.controllerPanel();
    auto* ts_bound = panel->findChild<QLabel*>("derivedBox");
    auto* gains = panel->findChild<FieldForm*>();
    REQUIRE(ts_bound);
    REQUIRE(gains);
    const int gap_px =
        inWindow(gains, gains->rect()).top() - inWindow(ts_bound, ts_bound->rect()).bottom();
    INFO(size.width() << "x" << size.height() << ": " << gap_px << " px from the Ts bound to the "
                      << "gains");
    CHECK(gap_px <= 16);  // layout spacing, not a reserved band (it was ~60 px)
    // A run shows Apply and its note under the gains: the gains stay where they are.
    const QRect gains_before = inWindow(gains, gains->rect());
    w.setContinuous(true);
    w.startRun();
    REQUIRE(waitUntil([&] { return w.bridge().simTime_s() > 0.05; }, 10000));
    spin(50);
    CHECK(panel->applyButton()->isVisible());
    CHECK(inWindow(gains, gains->rect()).topLeft() == gains_before.topLeft());
    w.emergencyStop();
    spin(30);
  }
}

TEST_CASE("no law's comparison colour is near a chart's limit line or marker", "[layout]") {
  // The sliding surface's Ts bound was orange and super-twisting's comparison dark yellow: two
  // dashed lines of nearly one colour; the current limit was FFOASMC's vermillion.
  ChartsPanel panel;
  panel.setSurfaceMarkers(4.7, 1.0);
  for (const ChartId id : {ChartId::Surface, ChartId::Current}) {
    const ChartLegend* legend = panel.legend(id);
    for (int e = 0; e < legend->entries().size(); ++e) {
      const QString name = legend->entries()[e];
      if (!name.startsWith("Ts bound") && !name.startsWith(QString::fromUtf8("±i_max"))) continue;
      const QColor mark = legend->entryColors()[e];
      for (const ControlLawInfo& law : controlLaws()) {
        const double distance =
            std::hypot(mark.red() - law.chart.red, mark.green() - law.chart.green,
                       mark.blue() - law.chart.blue);
        INFO("'" << name.toStdString() << "' " << mark.name().toStdString() << " and " << law.label
                 << " (" << law.chart.words << "): " << distance);
        CHECK(distance > 120.0);  // RGB distance; orange vs dark yellow was 76
      }
    }
  }
}
