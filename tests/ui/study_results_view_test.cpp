// The study results view (ui/rehearse/study_results_view.h): the fan charts against the engine's
// envelope, the percentile table against summary.json, the nominal run, stale/clear, the window.
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>
#include <QValueAxis>
#include <QWheelEvent>
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/study/study_io.h"
#include "study_results_support.h"
#include "ui/rehearse/study_fan_chart.h"
#include "ui/rehearse/study_heat_map.h"
#include "ui/rehearse/study_percentile_table.h"
#include "ui/rehearse/study_results_view.h"
#include "ui/widgets/chart_legend.h"
#include "ui/widgets/live_chart.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {
constexpr double kRadToDeg = 57.295779513082320876798;

/// Screenshots for a person to look at, when KJOSIM_STUDY_SHOTS names a folder.
void shoot(QWidget& w, const QString& name) {
  const QString dir = qEnvironmentVariable("KJOSIM_STUDY_SHOTS");
  if (dir.isEmpty()) return;
  QDir().mkpath(dir);
  w.grab().save(dir + "/" + name + ".png");
}

/// 23 members: p5 and p95 are then ranks 2 and 22 of nearest rank (ceil), which rounding or
/// interpolating would not give.
const RanStudy& smallRehearsal() {
  static const RanStudy r = runSmallStudy(smallStudy(23, 3.0));
  return r;
}
}  // namespace

TEST_CASE("fan charts draw the envelope's median and 5-95 % band per bin over the nominal run",
          "[study_results]") {
  const RanStudy& r = smallRehearsal();
  REQUIRE(r.result.runs_done == 23);
  StudyResultsView view;
  view.resize(400, 620);
  view.show();
  view.showResults(r.study, r.samples, r.result);
  REQUIRE(view.gridPoint() == 0);

  const StudyEnvelope& env = r.result.envelope;
  const double bin_s = static_cast<double>(r.study.stepsPerBin()) * r.study.base.run.dt_s;
  for (auto [chart, signal, scale] : {std::tuple{view.errorChart(), std::size_t{0}, kRadToDeg},
                                      std::tuple{view.currentChart(), std::size_t{1}, 1.0}}) {
    const QList<QPointF> lo = chart->bandLower(), mid = chart->median(), hi = chart->bandUpper();
    REQUIRE(lo.size() == env.bins());
    REQUIRE(mid.size() == env.bins());
    REQUIRE(hi.size() == env.bins());
    for (long long b = 0; b < env.bins(); ++b) {
      const EnvelopeStats& e = env.at(0, b, signal);
      const auto i = static_cast<int>(b);
      CHECK(lo[i].y() == e.quantile(0.05) * scale);
      CHECK(mid[i].y() == e.quantile(0.5) * scale);
      CHECK(hi[i].y() == e.quantile(0.95) * scale);
      // The middle of the bin (of the part inside the run, for a last, partial bin).
      const double t0 = static_cast<double>(b) * bin_s;
      const double t1 = std::min(t0 + bin_s, r.study.base.run.duration_s);
      CHECK(std::fabs(mid[i].x() - 0.5 * (t0 + t1)) < 1e-9);
      CHECK(lo[i].y() <= mid[i].y());
      CHECK(mid[i].y() <= hi[i].y());
    }
  }
  // Units on every axis, the current limit as reference lines in the legend.
  CHECK(view.errorChart()->chart()->yAxis()->titleText() == QString::fromUtf8("e [°]"));
  CHECK(view.currentChart()->chart()->yAxis()->titleText() == "i [A]");
  CHECK(view.errorChart()->chart()->xAxis()->titleText() == "t [s]");
  const QStringList entries = view.currentChart()->legend()->entries();
  CHECK(entries.contains(QString::fromUtf8("±i_max = 8 A")));
  CHECK(entries.contains(QString::fromUtf8("5–95 % of runs")));
  CHECK(entries.contains("median"));
  CHECK(view.currentChart()->chart()->yMax() == std::ceil(1.15 * 8.0));

  // The nominal run (member 0) is simulated in slices; its line keeps the run's extremes.
  REQUIRE(waitUntil([&] { return view.nominalReady(); }, 10000));
  const QList<QPointF> nominal = view.errorChart()->nominal();
  REQUIRE(nominal.size() > 100);
  double max_abs_deg = 0.0;
  for (const QPointF& p : nominal) max_abs_deg = std::max(max_abs_deg, std::fabs(p.y()));
  CHECK(max_abs_deg == r.result.results[0].metrics[1] * kRadToDeg);  // max_error_rad, member 0
  double peak_A = 0.0;
  for (const QPointF& p : view.currentChart()->nominal())
    peak_A = std::max(peak_A, std::fabs(p.y()));
  CHECK(peak_A == r.result.results[0].metrics[6]);  // peak_current_A, member 0
  CHECK(view.errorChart()->nominal().last().x() > r.study.base.run.duration_s - 0.01);
  shoot(view, "study-results-side-pane-400x620");
}

TEST_CASE("the percentile table shows summary.json's p5/p50/p95/max in the metrics panel's words",
          "[study_results]") {
  const RanStudy& r = smallRehearsal();
  StudyResultsView view;
  view.resize(420, 620);
  view.show();
  view.showResults(r.study, r.samples, r.result);
  // A user opens the Percentiles page.
  QTabWidget* pages = view.pages();
  QTabBar* bar = pages->tabBar();
  const int index = pages->indexOf(view.percentileTable());
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(index).center());
  REQUIRE(pages->currentIndex() == index);

  const nlohmann::json summary =
      nlohmann::json::parse(summaryJson(r.study, r.samples, r.result.results, ""));
  const StudyPercentileTable* table = view.percentileTable();
  int checked = 0;
  for (std::size_t k = 0; k < kStudyMetricNames.size(); ++k) {
    const int row = table->rowOf(k);
    if (row < 0) continue;
    const nlohmann::json& m = summary["metrics"][std::string(kStudyMetricNames[k])];
    CHECK(table->item(row, StudyPercentileTable::Metric)
              ->data(StudyPercentileTable::kValueRole)
              .toDouble() == m["count"].get<double>());
    if (m["count"].get<long long>() == 0) continue;
    const std::pair<int, const char*> cols[] = {{StudyPercentileTable::P5, "p5"},
                                                {StudyPercentileTable::P50, "p50"},
                                                {StudyPercentileTable::P95, "p95"},
                                                {StudyPercentileTable::Max, "max"}};
    for (const auto& [col, key] : cols) {
      INFO(kStudyMetricNames[k] << " " << key);
      CHECK(table->item(row, col)->data(StudyPercentileTable::kValueRole).toDouble() ==
            m[key].get<double>());
      ++checked;
    }
  }
  CHECK(checked >= 28);  // rows with a value in some run
  // The printed text is the metrics panel's: degrees with 3 decimals, A with 2, counts whole.
  auto text = [&](const char* metric, int col) {
    for (std::size_t k = 0; k < kStudyMetricNames.size(); ++k) {
      if (kStudyMetricNames[k] == metric) return table->item(table->rowOf(k), col)->text();
    }
    return QString();
  };
  const double rms_p50 = summary["metrics"]["rms_error_rad"]["p50"].get<double>();
  CHECK(text("rms_error_rad", StudyPercentileTable::P50) ==
        QString::number(rms_p50 * kRadToDeg, 'f', 3) + QString::fromUtf8(" °"));
  const double peak_max = summary["metrics"]["peak_current_A"]["max"].get<double>();
  CHECK(text("peak_current_A", StudyPercentileTable::Max) ==
        QString::number(peak_max, 'f', 2) + " A");
  const double chat_p95 = summary["metrics"]["chattering_index_A_per_s"]["p95"].get<double>();
  CHECK(text("chattering_index_A_per_s", StudyPercentileTable::P95) ==
        QString::number(chat_p95, 'f', 2) + " A/s");
  const double events_p50 = summary["metrics"]["saturation_events"]["p50"].get<double>();
  CHECK(text("saturation_events", StudyPercentileTable::P50) ==
        QString::number(static_cast<long long>(events_p50)));
  shoot(view, "study-results-percentiles-420x620");
}

TEST_CASE("stale results say so, clear empties the view, the window shows the same results",
          "[study_results]") {
  const RanStudy& r = smallRehearsal();
  StudyResultsView view;
  view.resize(400, 600);
  view.show();
  CHECK_FALSE(view.hasResults());
  CHECK_FALSE(view.openWindowButton()->isEnabled());
  view.showResults(r.study, r.samples, r.result);
  CHECK(view.hasResults());
  // No grid: no grid point choice, no pass-rate map page.
  CHECK_FALSE(view.gridPointBox()->isVisible());
  CHECK(view.pages()->indexOf(view.heatMap()) < 0);
  // What a user sees: the Charts page, not the map's page on top of it (a tab hidden with
  // setTabVisible left its page drawn over the Charts page in the real window).
  CHECK(view.pages()->currentWidget()->isVisible());
  CHECK(view.errorChart()->isVisible());
  CHECK_FALSE(view.heatMap()->isVisible());
  // A wheel turned over the page tabs (as when scrolling the Rehearse tab) walks the tabs there
  // are: never onto a map page that a study without a grid does not have.
  QTabBar* bar = view.pages()->tabBar();
  for (int turn = 0; turn < 6; ++turn) {
    QWheelEvent wheel(QPointF(10, 5), bar->mapToGlobal(QPointF(10, 5)), QPoint(), QPoint(0, -120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(bar, &wheel);
    CHECK_FALSE(view.heatMap()->isVisible());
  }
  view.setStale(true);
  const QLabel* note = view.findChild<QLabel*>("studyStaleNote");
  REQUIRE(note);
  CHECK(note->isVisible());
  QTest::mouseClick(view.openWindowButton(), Qt::LeftButton);
  REQUIRE(view.windowView());
  CHECK(view.windowView()->isStale());
  CHECK(view.windowView()->errorChart()->median() == view.errorChart()->median());
  REQUIRE(waitUntil([&] { return view.windowView()->nominalReady(); }, 10000));
  view.windowView()->window()->resize(1000, 720);
  view.windowView()->pages()->setCurrentIndex(0);
  shoot(*view.windowView()->window(), "study-results-window-1000x720");
  view.showResults(r.study, r.samples, r.result);
  CHECK_FALSE(view.isStale());
  view.clear();
  CHECK_FALSE(view.hasResults());
  CHECK(view.errorChart()->median().isEmpty());
  CHECK(view.windowView()->errorChart()->median().isEmpty());
}

// Not in ctest (hidden tag, ~5 s): the bundled studies as a therapist sees them, at the sizes
// the view has at 1024x700 (side pane) and in its own window at 1920x1080. Run with
// KJOSIM_STUDY_SHOTS=DIR kjosim_ui_tests "[.study_shots]" and look at DIR/*.png.
TEST_CASE("screenshots of the bundled studies", "[.study_shots]") {
  Problems problems;
  const std::string dir = qEnvironmentVariable("KJOSIM_PROFILES_DIR").toStdString() + "/studies/";
  auto rehearsal = loadStudy(dir + "seated-extension-rehearsal.json", profileDirs(), problems);
  auto map = loadStudy(dir + "seated-extension-gain-map.json", profileDirs(), problems);
  REQUIRE(rehearsal);
  REQUIRE(map);
  map->members = 8;  // 200 runs instead of 1000: the picture, not the figures
  for (auto& [study, name] :
       {std::pair{*rehearsal, QString("rehearsal")}, std::pair{*map, QString("map")}}) {
    const RanStudy r = runSmallStudy(study);
    for (QSize size : {QSize(400, 560), QSize(460, 860), QSize(1900, 1000)}) {
      StudyResultsView view;
      view.resize(size);
      view.show();
      view.showResults(r.study, r.samples, r.result);
      REQUIRE(waitUntil([&] { return view.nominalReady(); }, 20000));
      for (int page = 0; page < view.pages()->count(); ++page) {
        if (!view.pages()->isTabVisible(page)) continue;
        view.pages()->setCurrentIndex(page);
        spin(50);
        shoot(view,
              QString("%1-%2x%3-page%4").arg(name).arg(size.width()).arg(size.height()).arg(page));
      }
    }
  }
}
