// The study results view's scatter (what matters most) and pass-rate map (grid studies),
// driven with the mouse and the keyboard.
#include <QComboBox>
#include <QImage>
#include <QScrollBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "engine/study/study_io.h"
#include "engine/study/study_stats.h"
#include "study_results_support.h"
#include "ui/rehearse/study_fan_chart.h"
#include "ui/rehearse/study_heat_map.h"
#include "ui/rehearse/study_results_view.h"
#include "ui/rehearse/study_scatter.h"
#include "ui/widgets/live_chart.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {
void shoot(QWidget& w, const QString& name) {
  const QString dir = qEnvironmentVariable("KJOSIM_STUDY_SHOTS");
  if (dir.isEmpty()) return;
  w.grab().save(dir + "/" + name + ".png");
}

const RanStudy& gridStudy() {
  static const RanStudy r = [] {
    Study st = smallStudy(10, 3.0);
    st.grid = {gridAxis("rho", {1.0, 5.0}), gridAxis("Mbar", {0.05, 1.0, 5.0}),
               choiceAxis("switching", {"pseudo", "sat"})};
    return runSmallStudy(st);
  }();
  return r;
}

/// Every cell's rate and settings against summary.json's "grid" list.
void checkCells(const StudyHeatMap& map, const nlohmann::json& summary, const Study& st) {
  REQUIRE(map.columns() > 0);
  const QImage painted = map.canvas()->grab().toImage();
  for (int c = 0; c < map.columns(); ++c) {
    for (int row = 0; row < map.rows(); ++row) {
      const long long g = map.cellGridPoint(c, row);
      REQUIRE(g >= 0);
      const nlohmann::json& point = summary["grid"][static_cast<std::size_t>(g)];
      INFO("cell " << c << "," << row << " grid point " << g);
      CHECK(map.cellRate(c, row) == point["pass_rate"].get<double>());
      // What is painted: the cell's colour on the scale (a corner, away from the label).
      const QPoint corner = map.cellRect(c, row).topLeft() + QPoint(4, 4);
      CHECK(painted.pixelColor(corner) == passRateColour(point["pass_rate"].get<double>()));
      const QString expected =
          QString("%1 %").arg(std::lround(100.0 * point["pass_rate"].get<double>()));
      CHECK(map.cellText(c, row).startsWith(expected + "\n"));
      CHECK(map.cellText(c, row).endsWith(
          QString("%1/%2").arg(point["ok"].get<long long>()).arg(point["runs"].get<long long>())));
      // The column's (and row's) axis value is the grid point's setting.
      const StudyGridAxis& across = st.grid[static_cast<std::size_t>(map.columnAxis())];
      const nlohmann::json& set = point["settings"][across.name];
      if (across.choice) {
        CHECK(set.get<std::string>() == across.tokens[static_cast<std::size_t>(c)]);
      } else {
        CHECK(set.get<double>() == across.values[static_cast<std::size_t>(c)]);
      }
      const StudyGridAxis& down = st.grid[static_cast<std::size_t>(map.rowAxis())];
      const nlohmann::json& set_down = point["settings"][down.name];
      if (down.choice) {
        CHECK(set_down.get<std::string>() == down.tokens[static_cast<std::size_t>(row)]);
      } else {
        CHECK(set_down.get<double>() == down.values[static_cast<std::size_t>(row)]);
      }
    }
  }
}
}  // namespace

TEST_CASE("the scatter shows the variation that matters most, coloured by verdict",
          "[study_results]") {
  const RanStudy r = runSmallStudy(smallStudy(20, 3.0));
  StudyResultsView view;
  view.resize(400, 620);
  view.show();
  view.showResults(r.study, r.samples, r.result);
  QTabWidget* pages = view.pages();
  const int index = pages->indexOf(view.scatter());
  QTest::mouseClick(pages->tabBar(), Qt::LeftButton, {}, pages->tabBar()->tabRect(index).center());
  REQUIRE(pages->currentIndex() == index);

  const StudyScatter* s = view.scatter();
  long long levels[3] = {0, 0, 0};
  for (const MemberResult& m : r.result.results) ++levels[static_cast<int>(m.level)];
  REQUIRE(levels[0] > 0);
  REQUIRE(levels[0] < 20);
  // The metric shown first is the check the most failing runs fail, with its limit line.
  std::map<std::string, long long> kinds;
  for (const MemberResult& m : r.result.results)
    if (m.level != VerdictLevel::Ok) ++kinds[m.kind];
  const auto most = std::max_element(
      kinds.begin(), kinds.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  INFO("most often: " << most->first << " (" << most->second << ")");
  // Here: the peak current, at i_max in every run's start-up, the same in all: nothing to plot.
  const ScatterChoice c = chooseScatter(r.study, r.samples, r.result.results, 0);
  CHECK(c.flat_metric == std::size_t{6});  // peak_current_A
  CHECK(s->note().startsWith("Shown first: "));
  CHECK(s->note().contains("the metric that best tells"));
  CHECK(s->note().contains("has the same whole-run value in every run"));
  const double limit = scatterLimit(r.study, s->shownMetric());
  CHECK((std::isnan(limit) ? std::isnan(s->limitShown()) : s->limitShown() == limit));
  // Body mass (+-40 %) dominates the friction (+-1 %) whatever the metric: the second variation.
  CHECK(s->variation() == 1);
  const double rho_mass =
      scatterCorrelation(r.study, r.samples, r.result.results, 0, 1, s->shownMetric());
  const double rho_friction =
      scatterCorrelation(r.study, r.samples, r.result.results, 0, 0, s->shownMetric());
  INFO("metric " << kStudyMetricNames[s->shownMetric()] << " rho mass " << rho_mass << " friction "
                 << rho_friction);
  CHECK(std::fabs(rho_mass) > 0.6);
  CHECK(std::fabs(rho_mass) > 2.0 * std::fabs(rho_friction));
  // One point per run in the colour of its verdict; x in percent of the nominal body mass.
  int total = 0;
  for (int level = 0; level < 3; ++level) {
    for (const QPointF& p : s->points(level)) {
      CHECK(std::fabs(p.x()) <= 40.0 + 1e-9);
      ++total;
    }
  }
  CHECK(total == 20);
  long long not_ok = 0;
  for (const MemberResult& m : r.result.results) not_ok += m.level == VerdictLevel::NotOk ? 1 : 0;
  CHECK(s->points(2).size() == not_ok);
  CHECK(s->chart()->xAxis()->titleText() == "Body mass [% of nominal]");
  CHECK(s->chart()->yAxis()->titleText().contains("["));
  // The user picks the friction instead: the points move to its axis (+-1 %).
  QComboBox* box = s->variationBox();
  box->setFocus();
  QTest::keyClick(box, Qt::Key_Up);
  REQUIRE(s->variation() == 0);
  for (int level = 0; level < 3; ++level) {
    for (const QPointF& p : s->points(level)) CHECK(std::fabs(p.x()) <= 1.0 + 1e-9);
  }
  CHECK(s->chart()->xAxis()->titleText() == "Solid friction fsex [% of nominal]");
  QTest::keyClick(box, Qt::Key_Down);
  shoot(view, "study-results-scatter-400x620");
}

TEST_CASE("the pass-rate map shows each grid point's pass rate and re-slices by its drop-downs",
          "[study_results]") {
  const RanStudy& r = gridStudy();
  REQUIRE(r.result.runs_done == 120);
  StudyResultsView view;
  view.resize(420, 640);
  view.show();
  view.showResults(r.study, r.samples, r.result);
  QTabWidget* pages = view.pages();
  const int index = pages->indexOf(view.heatMap());
  REQUIRE(pages->isTabVisible(index));
  QTest::mouseClick(pages->tabBar(), Qt::LeftButton, {}, pages->tabBar()->tabRect(index).center());
  REQUIRE(pages->currentIndex() == index);
  const nlohmann::json summary =
      nlohmann::json::parse(summaryJson(r.study, r.samples, r.result.results, ""));

  StudyHeatMap* map = view.heatMap();
  CHECK(map->columnAxis() == 0);  // rho across
  CHECK(map->rowAxis() == 1);     // Mbar down
  CHECK(map->columns() == 2);
  CHECK(map->rows() == 3);
  REQUIRE(map->fixedValueBox(2));  // switching held at a value
  CHECK(map->fixedValueBox(2)->currentIndex() == 0);
  checkCells(*map, summary, r.study);
  shoot(view, "study-results-map-420x640");

  // switching = sat: every cell is another grid point (the last axis varies fastest).
  const long long before = map->cellGridPoint(0, 0);
  map->fixedValueBox(2)->setFocus();
  QTest::keyClick(map->fixedValueBox(2), Qt::Key_Down);
  CHECK(map->fixedValueBox(2)->currentIndex() == 1);
  CHECK(map->cellGridPoint(0, 0) == before + 1);
  checkCells(*map, summary, r.study);

  // Across := switching: the rows stay Mbar, rho is now held (at its first value).
  map->columnAxisBox()->setFocus();
  QTest::keyClick(map->columnAxisBox(), Qt::Key_End);
  CHECK(map->columnAxis() == 2);
  CHECK(map->rowAxis() == 1);
  CHECK(map->columns() == 2);
  REQUIRE(map->fixedValueBox(0));
  REQUIRE_FALSE(map->fixedValueBox(2));
  checkCells(*map, summary, r.study);
  // Down := switching too: the two swap (rho comes back? no: the rows take the old across).
  map->rowAxisBox()->setFocus();
  QTest::keyClick(map->rowAxisBox(), Qt::Key_End);
  CHECK(map->rowAxis() == 2);
  CHECK(map->columnAxis() == 1);
  CHECK(map->rows() == 2);
  CHECK(map->columns() == 3);
  checkCells(*map, summary, r.study);

  // A click on a cell shows that grid point in the fan charts and the scatter.
  const long long g = map->cellGridPoint(2, 1);
  QTest::mouseClick(map->canvas(), Qt::LeftButton, {}, map->cellCentre(2, 1));
  CHECK(view.gridPoint() == g);
  CHECK(view.gridPointBox()->currentIndex() == g);
  const EnvelopeStats& e = r.result.envelope.at(g, 10, 1);
  CHECK(view.currentChart()->median()[10].y() == e.quantile(0.5));
  // And the grid point drop-down chooses it back.
  view.gridPointBox()->setFocus();
  QTest::keyClick(view.gridPointBox(), Qt::Key_Home);
  CHECK(view.gridPoint() == 0);
  CHECK(view.currentChart()->median()[10].y() == r.result.envelope.at(0, 10, 1).quantile(0.5));
  shoot(view, "study-results-map-clicked-420x640");
}

TEST_CASE("at the side pane's width of a 1024x700 window nothing is cut", "[study_results]") {
  // The side pane is 390 px at least (main_window.cpp) and ~420 px at 1024x700.
  const RanStudy& r = gridStudy();
  StudyResultsView view;
  view.resize(390, 560);
  view.show();
  view.showResults(r.study, r.samples, r.result);
  QTabBar* bar = view.pages()->tabBar();
  for (int i = 0; i < bar->count(); ++i) {
    INFO("tab " << bar->tabText(i).toStdString());
    CHECK(bar->tabRect(i).right() < bar->width());  // all four tabs, no scroll arrows
  }
  for (int i = 0; i < view.pages()->count(); ++i) {
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
    REQUIRE(view.pages()->currentIndex() == i);
    spin(20);
    QWidget* page = view.pages()->currentWidget();
    CHECK(page->width() >= 380);
    CHECK(page->height() >= 300);
  }
  // The percentile table fits without a horizontal scroll bar; the numbers are not elided.
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(1).center());
  spin(20);
  const QTableWidget* table = view.findChild<QTableWidget*>("studyPercentiles");
  REQUIRE(table);
  int sum_px = 0;
  for (int col = 0; col < table->columnCount(); ++col) sum_px += table->columnWidth(col);
  INFO("columns " << sum_px << " px in a viewport of " << table->viewport()->width() << " px");
  CHECK(sum_px <= table->viewport()->width());
  CHECK(table->horizontalScrollBar()->maximum() == 0);
  for (int row = 0; row < table->rowCount(); ++row) {
    for (int col = 1; col < table->columnCount(); ++col) {
      const QString text = table->item(row, col)->text();
      CHECK(table->fontMetrics().horizontalAdvance(text) < table->columnWidth(col));
    }
  }
  // The pass-rate cells are large enough for their two lines of text.
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(3).center());
  spin(20);
  const StudyHeatMap* map = view.heatMap();
  const QFontMetrics fm(map->canvas()->font());
  for (int c = 0; c < map->columns(); ++c) {
    for (int row = 0; row < map->rows(); ++row) {
      CHECK(map->cellRect(c, row).height() >= 2 * fm.height());
      CHECK(map->cellRect(c, row).width() > fm.horizontalAdvance("100 %"));
      CHECK(map->cellRect(c, row).bottom() < map->canvas()->height());
    }
  }
}

TEST_CASE("with no run fully OK the scatter shows the failing check, not the RMS error",
          "[study_results]") {
  // Every run a caution for chattering (issue 23 item 12: "Safe for 0 of 200" and a scatter of
  // the RMS error with a garbled caption).
  RanStudy r = runSmallStudy(smallStudy(20, 3.0));
  for (MemberResult& m : r.result.results) {
    m.level = VerdictLevel::Caution;
    m.kind = "chattering";
  }
  const ScatterChoice c = chooseScatter(r.study, r.samples, r.result.results, 0);
  CHECK(kStudyMetricNames[c.metric] == "chattering_index_A_per_s");
  CHECK(c.by_failure);
  CHECK(c.failing == 20);
  StudyScatter s;
  s.resize(500, 500);
  s.show();
  s.showResults(r.study, r.samples, r.result.results, 0);
  CHECK(kStudyMetricNames[s.shownMetric()] == "chattering_index_A_per_s");
  CHECK(s.limitShown() == r.study.base.profile.clinical.max_chattering_A_per_s);
  CHECK(s.chart()->yAxis()->titleText() == "Chattering index [A/s]");
  INFO(s.note().toStdString());
  CHECK(
      s.note().startsWith("Shown first: chattering, the check the runs fail most often here "
                          "(the first reason of 20 of the 20 runs that are not fully OK, out "
                          "of 20)."));
  CHECK_FALSE(s.note().contains("nothing separates"));
}
