// The chart channels (channels.h: the signal table's kChart rows) and the chart table
// (chart_table.h): every channel reads its own Sample field in its display unit; every built chart
// carries its table row's axis title and unit; the human-torque chart (one row of the table) draws
// a run's torque; and a row added to a table is a chart in the panel.
#include <catch2/catch.hpp>

#include <QGridLayout>
#include <QTabBar>
#include <QTest>
#include <QToolBar>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include "engine/control/control_law.h"
#include "ui/run/channels.h"
#include "ui/run/chart_table.h"
#include "ui/run/charts_panel.h"
#include "ui/run/compare.h"
#include "ui/run/overlay_look.h"
#include "ui/run/run_history.h"
#include "ui/widgets/chart_legend.h"
#include "ui/widgets/tuning_overlay_labels.h"
#include "ui/window/main_window.h"
#include "ui/window/view_mode.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

constexpr double kDeg = 57.295779513082320876798;

/// A row with a different value in every field.
Sample distinctSample() {
  Sample r{};
  r.t_s = 1.25;
  r.theta_d_rad = 0.11;
  r.theta_rad = 0.22;
  r.omega_d_rad_s = 0.33;
  r.omega_rad_s = 0.44;
  r.error_rad = 0.055;
  r.surface_rad_s = 0.66;
  r.current_A = 0.77;
  r.current_cmd_A = 0.88;
  r.psi = {1.1, 1.2, 1.3, 1.4, 1.5};
  r.human_torque_Nm = 2.5;
  r.theta_meas_rad = 0.23;
  r.omega_meas_rad_s = 0.45;
  r.external_torque_Nm = -3.5;
  return r;
}

}  // namespace

TEST_CASE("every channel reads its own Sample field, in its display unit", "[channels]") {
  const Sample r = distinctSample();
  // By CSV column: the value the charts draw (degrees for angles), by hand.
  const std::map<std::string, double> expected = {
      {"theta_d_rad", 0.11 * kDeg},
      {"theta_rad", 0.22 * kDeg},
      {"error_rad", 0.055 * kDeg},
      {"s", 0.66},
      {"current_A", 0.77},
      {"psi_1", 1.1},
      {"psi_2", 1.2},
      {"psi_3", 1.3},
      {"psi_4", 1.4},
      {"psi_5", 1.5},
      {"tau_k_Nm", 2.5},
      {"theta_meas_rad", 0.23 * kDeg},
      {"omega_meas_rad_s", 0.45 * kDeg},
      {"tau_ext_Nm", -3.5},
  };
  REQUIRE(expected.size() == static_cast<std::size_t>(kChannelCount));
  const ChannelValues v = toChannels(r);
  for (int c = 0; c < kChannelCount; ++c) {
    const SignalSpec& ch = signalSpec(kChannels[static_cast<std::size_t>(c)]);
    INFO("channel " << ch.column);
    REQUIRE(expected.count(ch.column) == 1);
    CHECK(displayValue(ch, r) == Approx(expected.at(ch.column)).epsilon(1e-12));
    CHECK(v[static_cast<std::size_t>(c)] == Approx(expected.at(ch.column)).epsilon(1e-6));
    CHECK(channelIndex(ch.key) == c);
  }
  // What RunHistory keeps is what the table reads.
  RunHistory h(64);
  h.append(r);
  const auto at = h.valueAt(r.t_s);
  REQUIRE(at);
  CHECK(at->values == v);
}

TEST_CASE("the channels are the signal table's chart rows, in its order", "[channels]") {
  int c = 0;
  for (const SignalSpec& s : kSignals) {
    INFO("signal " << s.column);
    CHECK(isChannel(s.key) == ((s.flags & kChart) != 0));
    CHECK(channelIndex(s.key) == (isChannel(s.key) ? c++ : -1));
  }
  CHECK(c == kChannelCount);
  // Every trace of the default charts draws a channel (a non-channel has no RunHistory column).
  for (const ChartSpec& chart : defaultCharts()) {
    for (const TraceSpec& t : chart.traces) CHECK(isChannel(t.channel));
  }
  // The torque chart's tooltip names the CSV columns the recorder writes.
  bool named = false;
  for (const ChartSpec& chart : defaultCharts()) {
    if (chart.id == ChartId::HumanTorque)
      named = chart.legend_tooltip.contains("columns are tau_k_Nm and tau_ext_Nm.");
  }
  CHECK(named);
}

TEST_CASE("the legend names the engine's signals in the language installed", "[channels]") {
  // Every chart signal's label is listed for lupdate, and nothing else is (a stale entry keeps
  // a stale German).
  std::set<std::string> listed(signalLabelsForTranslation().begin(),
                               signalLabelsForTranslation().end());
  std::set<std::string> shown;
  for (const SignalSpec& s : kSignals) {
    if (s.flags & kChart) shown.emplace(s.label);
  }
  std::string missing;
  for (const std::string& l : shown) {
    if (!listed.count(l))
      missing += "      QT_TRANSLATE_NOOP(\"kjosim::signal\", \"" + l + "\"),\n";
  }
  if (!missing.empty()) std::cerr << "add to ui/run/chart_table.cpp:\n" << missing;
  CHECK(missing.empty());
  for (const std::string& l : listed) {
    INFO(l);
    CHECK(shown.count(l) == 1);
  }
  // In English the engine's words; in German the legend of the knee-angle chart is German.
  CHECK(signalLabel(Signal::AngleRef) == QString::fromUtf8("θd desired"));
  const test::LanguageScope german("de");
  const QString desired = signalLabel(Signal::AngleRef);
  CHECK(desired != QString::fromUtf8("θd desired"));
  CHECK(desired.startsWith(QString::fromUtf8("θd ")));
  ChartsPanel panel(defaultCharts());
  const QStringList entries = panel.legend(ChartId::Angle)->entries();
  INFO(entries.join(" | ").toStdString());
  CHECK(entries.contains(desired));
  CHECK(entries.contains(signalLabel(Signal::Angle)));
  CHECK_FALSE(entries.contains(QString::fromUtf8("θ knee")));
}

TEST_CASE("a comparison line's look and its words follow the controller, in the language installed",
          "[channels]") {
  // Every law's colour words are listed for lupdate.
  const std::vector<const char*>& listed = overlayColourWordsForTranslation();
  for (const ControlLawInfo& law : controlLaws()) {
    const std::string words(law.chart.words);
    INFO(words);
    CHECK(std::find_if(listed.begin(), listed.end(), [&](const char* w) { return words == w; }) !=
          listed.end());
  }
  const OverlayLook english = overlayLook("ITSMC, sign");
  CHECK(english.style == Qt::DotLine);
  CHECK(english.words.endsWith(", dotted"));
  CHECK(overlayLook(kTunedLabel).words == "bluish green, solid");
  CHECK(overlayDisplayName(kBeforeTuningLabel) == "before tuning");
  const test::LanguageScope german("de");
  const OverlayLook deutsch = overlayLook("ITSMC, sign");
  CHECK(deutsch.color == english.color);  // the same line, other words
  CHECK(deutsch.style == Qt::DotLine);
  CHECK(deutsch.words.endsWith(", gepunktet"));
  CHECK(overlayLook(kTunedLabel).words == QString::fromUtf8("bläuliches Grün, durchgezogen"));
  CHECK(overlayDisplayName(kBeforeTuningLabel) == "vor der Abstimmung");
  CHECK(overlayDisplayName("ITSMC, sign") == "ITSMC, sign");
  // A run's label in German, and its line still found by it: the law's colour, the dash of its
  // switching function.
  ControllerParams main_run;
  CHECK(controllerLabel(main_run) == "FFOASMC, Pseudo-Signum");
  main_run.type = ControllerType::Pd;
  const QString pd = controllerLabel(main_run);
  CHECK(pd.startsWith("PD + Schwerkraftkomp."));
  const LawChartStyle pd_style = controlLaw(ControllerType::Pd).chart;
  CHECK(overlayLook(pd).color == QColor(pd_style.red, pd_style.green, pd_style.blue));
  main_run.type = ControllerType::Itsmc;
  main_run.switching = SwitchingFunction::Tanh;
  CHECK(overlayLook(controllerLabel(main_run)).style == Qt::DashDotDotLine);
}

TEST_CASE("each chart carries its table row: title, axis unit, lines", "[channels]") {
  ChartsPanel panel;
  const std::vector<ChartSpec>& table = defaultCharts();
  REQUIRE(panel.chartCount() == static_cast<int>(table.size()));
  REQUIRE(defaultChartCount() == panel.chartCount());
  for (int i = 0; i < panel.chartCount(); ++i) {
    const ChartSpec& spec = table[static_cast<std::size_t>(i)];
    LiveChart* chart = panel.chartAt(i);
    INFO("chart " << spec.title.toStdString());
    CHECK(chart == panel.chart(spec.id));
    CHECK(panel.legend(spec.id)->title() == spec.title);
    CHECK(chart->yAxis()->titleText() == spec.y.title);
    for (const TraceSpec& t : spec.traces) {
      // The effort chart draws the current in % of its limit (TraceSpec::percent_of_current_limit).
      const QString unit = t.percent_of_current_limit
                               ? QString("% of limit")
                               : QString::fromUtf8(signalSpec(t.channel).display_unit);
      if (!unit.isEmpty()) CHECK(chart->yAxis()->titleText().contains("[" + unit + "]"));
    }
    // The time axis says seconds: in its title (bottom row) or in every label.
    CHECK((chart->xAxis()->titleText() == "t [s]" || chart->xAxis()->labelFormat().endsWith(" s")));
    CHECK(panel.legend(spec.id)->entries().size() >= 1);
  }
  // The human torque is a chart of the window, in newton metres.
  REQUIRE(panel.hasChart(ChartId::HumanTorque));
  CHECK(panel.chart(ChartId::HumanTorque)->yAxis()->titleText().contains(QString::fromUtf8("N·m")));
  // The 5-column regressor changes the estimates' axis to its extended title.
  panel.setRegressorSize(5);
  CHECK(panel.chart(ChartId::Estimates)->yAxis()->titleText().contains(QString::fromUtf8("ψ̂₅")));
  // The current limit lines follow i_max, and their legend says the value.
  panel.setCurrentLimit_A(6.0);
  CHECK(panel.chart(ChartId::Current)->yMax() == Approx(7.0));  // ceil(1.15 * 6)
  CHECK(panel.legend(ChartId::Current)->entries().contains(QString::fromUtf8("±i_max = 6 A")));
}

TEST_CASE("a row added to a chart table is one more chart of the panel", "[channels]") {
  std::vector<ChartSpec> table = {
      ChartSpec(ChartId::Angle, "Angle only")
          .trace({Signal::Angle, Qt::blue})
          .axis(QString::fromUtf8("θ [°]"), YFit::Free, 1.0),
      ChartSpec(ChartId::Error, "Error only")
          .trace({Signal::Error, Qt::blue})
          .axis(QString::fromUtf8("e [°]"), YFit::Symmetric, 1.0)
          .at(0, 1),
  };
  ChartsPanel before(table);
  CHECK(before.chartCount() == 2);
  CHECK_FALSE(before.hasChart(ChartId::HumanTorque));

  table.push_back(ChartSpec(ChartId::HumanTorque, "Torque row")
                      .trace({Signal::HumanTorque, Qt::red})
                      .axis(QString::fromUtf8("τk [N·m]"), YFit::Free, 2.0)
                      .at(1, 0));
  ChartsPanel panel(table);
  panel.resize(900, 600);
  panel.show();
  REQUIRE(QTest::qWaitForWindowExposed(&panel));
  REQUIRE(panel.chartCount() == 3);
  REQUIRE(panel.hasChart(ChartId::HumanTorque));
  LiveChart* added = panel.chart(ChartId::HumanTorque);
  CHECK(panel.legend(ChartId::HumanTorque)->title() == "Torque row");
  CHECK(added->yAxis()->titleText() == QString::fromUtf8("τk [N·m]"));
  CHECK(panel.legend(ChartId::HumanTorque)->entries() == QStringList{QString::fromUtf8("τk")});
  // In the grid cell its row names, visible beside the others.
  auto* grid = qobject_cast<QGridLayout*>(panel.chartGrid()->layout());
  REQUIRE(grid);
  QLayoutItem* cell = grid->itemAtPosition(1, 0);
  REQUIRE(cell);
  CHECK(cell->widget() == panel.chartFrame(ChartId::HumanTorque));
  CHECK(added->isVisible());
  // Only the bottom row keeps the "t [s]" title.
  CHECK(added->xAxis()->titleText() == "t [s]");
  CHECK(panel.chart(ChartId::Angle)->xAxis()->labelFormat().endsWith(" s"));

  // It draws the channel its row names: a ramp of torque 0..9 N m over 10 s.
  RunHistory history(1 << 14);
  for (int n = 0; n <= 10000; ++n) {
    Sample r{};
    r.t_s = n * 1e-3;
    r.human_torque_Nm = 9.0 * r.t_s / 10.0;
    r.current_A = -3.0;
    history.append(r);
  }
  panel.setMainHistory(&history, "ramp");
  panel.setView(ChartsPanel::View::Whole);
  REQUIRE(panel.redraw(false));
  CHECK(panel.mainPointCount(ChartId::HumanTorque) > 100);
  CHECK(added->yMax() >= 9.0);
  CHECK(added->yMin() <= 0.0);
  CHECK(added->yMax() < 30.0);  // fitted to the torque, not to something else
}

TEST_CASE("the human-torque chart shows a run's torque", "[channels]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.viewMode()->setView(ChartView::Engineering);  // the torque chart is an engineering chart
  w.resize(1024, 700);
  w.show();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  QString error;
  REQUIRE(w.selectProfile("spastic-adult", &error));
  w.setDuration_s(4.0);
  w.setSpeedFactor(0.0);
  auto* bar = w.findChild<QToolBar*>("runToolBar");
  REQUIRE(bar);
  QTest::mouseClick(bar->widgetForAction(w.startAction()), Qt::LeftButton);
  REQUIRE(
      test::waitUntil([&] { return w.bridge().state() == EngineBridge::State::Finished; }, 30000));
  test::spin(100);

  ChartsPanel* charts = w.charts();
  REQUIRE(charts->hasChart(ChartId::HumanTorque));
  // At 1024x700 it shares the bottom-right cell with the live metrics: its tab shows it.
  QTabBar* tab_bar = charts->findChild<QTabBar*>("sharedChartTabs");
  REQUIRE(tab_bar);
  int tab = -1;
  for (int i = 0; i < tab_bar->count(); ++i) {
    if (tab_bar->tabText(i).startsWith("Torques")) tab = i;
  }
  REQUIRE(tab >= 0);
  QTest::mouseClick(tab_bar, Qt::LeftButton, {}, tab_bar->tabRect(tab).center());
  REQUIRE(test::waitUntil([&] { return tab_bar->currentIndex() == tab; }, 2000));
  // It is the page on top of the cell: what is under the middle of the cell is the chart.
  QWidget* frame = charts->chartFrame(ChartId::HumanTorque);
  const QPoint middle = frame->mapTo(&w, frame->rect().center());
  QWidget* under = w.childAt(middle);
  REQUIRE(under);
  CHECK((under == frame || frame->isAncestorOf(under)));
  test::spin(100);

  // The run's own torque: its extremes (from the run history) are inside the fitted axis, and
  // the spastic reflex made it non-zero.
  double lo = 0.0, hi = 0.0;
  for (double t = 0.0; t <= 4.0; t += 0.002) {
    const auto v = w.history().valueAt(t);
    REQUIRE(v);
    const float tau = v->values[static_cast<std::size_t>(channelIndex(Signal::HumanTorque))];
    lo = std::min(lo, static_cast<double>(tau));
    hi = std::max(hi, static_cast<double>(tau));
  }
  REQUIRE(std::max(-lo, hi) > 0.1);  // N m
  LiveChart* chart = charts->chart(ChartId::HumanTorque);
  CHECK(charts->mainPointCount(ChartId::HumanTorque) > 100);
  CHECK(chart->yMin() <= lo);
  CHECK(chart->yMax() >= hi);
  CHECK(chart->yMax() - chart->yMin() < 4.0 * std::max(hi - lo, 2.0));

  // Hovering it reads the torque at the pointer, with its unit.
  const QRectF plot = chart->chart()->plotArea();
  QTest::mouseMove(chart->viewport(), plot.center().toPoint());
  REQUIRE(test::waitUntil([&] { return charts->readoutText().contains(QString::fromUtf8("τk ")); },
                          2000));
  CHECK(charts->readoutText().contains(QString::fromUtf8(" N·m")));
}

TEST_CASE("many controller changes are marked in at most kMaxChangeMarks groups", "[channels]") {
  // One scene item per mark and chart, each re-laid out with its siblings: 20 000 marks made a
  // report run past 100 s. A few changes keep one mark each; more are grouped, all counted.
  ChartsPanel panel;
  std::vector<ControllerChange> changes;
  for (int i = 0; i < 3; ++i) changes.push_back({0.5 * i, "k", 1.5, {}});
  panel.setRunEvents(changes, 9.0);
  const ChartEventMarkers& m = panel.eventMarkers(ChartId::Current);
  REQUIRE(m.events().size() == 4);  // three changes and the stop
  CHECK(m.events().front().label == "k 1.5");

  changes.clear();
  for (std::size_t i = 0; i < kMaxControllerChanges; ++i)
    changes.push_back({0.01 * static_cast<double>(i), i % 2 ? "k" : "rho", 1.5, {}});
  panel.setRunEvents(changes, std::nullopt);
  const QList<ChartEvent>& events = panel.eventMarkers(ChartId::Current).events();
  REQUIRE(events.size() <= static_cast<qsizetype>(ChartsPanel::kMaxChangeMarks));
  REQUIRE(events.size() >= static_cast<qsizetype>(ChartsPanel::kMaxChangeMarks) - 1);
  int counted = 0;
  for (const ChartEvent& e : events) {
    REQUIRE(e.label.endsWith(" changes"));
    counted += e.label.section(' ', 0, 0).toInt();
  }
  CHECK(counted == static_cast<int>(kMaxControllerChanges));
  CHECK(events.front().t_s == 0.0);
  CHECK(events.front().tooltip.contains("of 1000 in the run"));
}
