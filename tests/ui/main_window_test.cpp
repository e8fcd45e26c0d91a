// The main window, driven as a user would (actions, form fields, mouse on the preview):
// builds on the default scenario; a run from the controls fills every chart and its metrics
// match a headless run; pause stops time and answers fast at max speed; stop and close join the
// engine thread; invalid input disables Start with the reason and saves nothing; live gain
// changes; compare; sessions; CSV export.
#include <catch2/catch.hpp>

#include <QAction>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "engine/io/recorder.h"
#include "ui/run/chart_table.h"
#include "ui/run/charts_panel.h"
#include "ui/run/metrics_panel.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/widgets/chart_legend.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::runEnded;
using test::spin;
using test::waitUntil;

namespace {

QString metricText(const RunMetrics& m, const QString& key) {
  for (const MetricRow& r : metricRows(m)) {
    if (r.key == key) return r.value;
  }
  return {};
}

}  // namespace

TEST_CASE("the main window builds on the default scenario", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  REQUIRE(w.profilePanel()->currentPath().endsWith("reference-adult.json"));
  REQUIRE(w.profilePanel()->isBundled());
  const Scenario sc = w.scenario();
  REQUIRE(sc.trajectory.type == TrajectoryType::Sinusoid);
  REQUIRE(sc.trajectory.amplitude_deg == 30.0);
  REQUIRE(sc.controller.type == ControllerType::Ffoasmc);
  REQUIRE(sc.run.duration_s == 20.0);
  REQUIRE(w.scenarioProblems().isEmpty());
  REQUIRE(w.startAction()->isEnabled());
  REQUIRE_FALSE(w.stopAction()->isEnabled());
  REQUIRE(w.problemBannerText().isEmpty());
  // The session the GUI would run is the CLI's default scenario.
  REQUIRE(sessionToJson(sc) == sessionToJson(test::defaultScenario()));
}

TEST_CASE("a run from the controls fills every chart and matches a headless run", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  w.setDuration_s(2.0);
  w.setSpeedFactor(0.0);
  const Scenario sc = w.scenario();
  w.startAction()->trigger();
  REQUIRE(w.bridge().runActive());
  REQUIRE_FALSE(w.startAction()->isEnabled());
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  REQUIRE(w.bridge().state() == EngineBridge::State::Finished);
  spin(100);

  REQUIRE(w.history().rowCount() == 2001);  // t = 0, 1 ms, ..., 2 s
  for (ChartId id :
       {ChartId::Angle, ChartId::Error, ChartId::Surface, ChartId::Current, ChartId::Estimates}) {
    INFO("chart " << static_cast<int>(id));
    REQUIRE(w.charts()->mainPointCount(id) > 100);
  }
  const RunMetrics headless = runToEnd(sc);
  const RunMetrics shown = w.bridge().metrics();
  REQUIRE(shown.rms_error_rad == headless.rms_error_rad);
  REQUIRE(shown.peak_current_A == headless.peak_current_A);
  REQUIRE(shown.chattering_index_A_per_s == headless.chattering_index_A_per_s);
  for (const MetricRow& r : metricRows(headless)) {
    INFO(r.key.toStdString());
    REQUIRE(w.metricsPanel()->value(r.key) == r.value);
  }
  // What is judged comes first (issue 23 item 12): the verdict's values after the start-up, with
  // their limits, above the whole run's, "Max |error| incl. start-up (not judged)" among those.
  CHECK(w.metricsPanel()->judgedValuesText().toStdString() == shown.verdict.summary);
  CHECK_THAT(w.metricsPanel()->judgedValuesText().toStdString(),
             Catch::Contains("max |error|") && Catch::Contains("(limit"));
  const auto* judged_head = w.metricsPanel()->findChild<QLabel*>("judgedHeading");
  const auto* whole_head = w.metricsPanel()->findChild<QLabel*>("unjudgedHeading");
  const auto* judged_values = w.metricsPanel()->findChild<QLabel*>("judgedValues");
  REQUIRE(judged_head);
  REQUIRE(whole_head);
  REQUIRE(judged_values);
  QLabel* max_error = nullptr;
  for (auto* l : w.metricsPanel()->findChildren<QLabel*>())
    if (l->text() == "Max |error| incl. start-up (not judged)") max_error = l;
  REQUIRE(max_error);
  CHECK(judged_head->y() < judged_values->y());
  CHECK(judged_values->y() < whole_head->y());
  CHECK(whole_head->y() < max_error->y());
  REQUIRE(w.charts()->view() == ChartsPanel::View::Whole);  // finished: the whole run
  REQUIRE(w.resetAction()->isEnabled());

  // Export: the full-rate recording, docs/model.md §5 columns.
  const QString csv = dir.path() + "/export.csv";
  QString error;
  REQUIRE(w.exportCsv(csv, &error));
  QFile f(csv);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = f.readAll().split('\n');
  REQUIRE(lines.front().toStdString() + "\n" == csvHeader(4));
  REQUIRE(lines.size() == 2001 + 2);
  REQUIRE(w.exportChartPng(ChartId::Angle, dir.path() + "/angle.png"));
  REQUIRE(QImage(dir.path() + "/angle.png").width() > 100);

  w.resetAction()->trigger();
  REQUIRE(w.history().empty());
  REQUIRE(w.charts()->mainPointCount(ChartId::Angle) == 0);
}

TEST_CASE("pause stops time advancing; resume continues", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.show();
  w.setContinuous(true);
  w.startAction()->trigger();
  spin(400);
  REQUIRE(w.bridge().simTime_s() > 0.2);
  w.pauseAction()->trigger();
  REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Paused; }, 2000));
  spin(100);
  const double t_paused = w.bridge().simTime_s();
  const long long rows = w.history().rowCount();
  spin(400);
  REQUIRE(w.bridge().simTime_s() == t_paused);
  REQUIRE(w.history().rowCount() == rows);
  REQUIRE(w.pauseAction()->text() == "Resume");
  REQUIRE(w.charts()->view() == ChartsPanel::View::Whole);

  w.stepAction()->trigger();  // one control step while paused
  REQUIRE(waitUntil([&] { return w.history().rowCount() == rows + 1; }, 2000));

  w.pauseAction()->trigger();  // resume
  spin(400);
  REQUIRE(w.bridge().simTime_s() > t_paused + 0.2);
  w.stopAction()->trigger();
  REQUIRE(w.bridge().state() == EngineBridge::State::Stopped);
  REQUIRE_FALSE(w.bridge().threadJoinable());
}

TEST_CASE("at max speed the UI stays responsive and Pause lands within 100 ms", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  w.setContinuous(true);
  w.setSpeedFactor(0.0);
  QElapsedTimer clock;
  clock.start();
  // The longest gap between two 10 ms ticks of the UI event loop while the engine races.
  qint64 last_tick_ms = 0, worst_gap_ms = 0;
  QTimer ticker;
  ticker.setInterval(10);
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    if (last_tick_ms > 0) worst_gap_ms = std::max(worst_gap_ms, now - last_tick_ms);
    last_tick_ms = now;
  });
  qint64 paused_seen_ns = -1;
  QObject::connect(&w.bridge(), &EngineBridge::stateChanged, &w, [&](EngineBridge::State s) {
    if (s == EngineBridge::State::Paused && paused_seen_ns < 0)
      paused_seen_ns = clock.nsecsElapsed();
  });
  w.startAction()->trigger();
  ticker.start();
  // Three 500 ms windows: a UI thread that is blocked stalls in (nearly) every one of them, a
  // neighbour process that takes the core once stalls only one. The bound is on the median.
  std::vector<qint64> gaps_ms;
  for (int window = 0; window < 3; ++window) {
    worst_gap_ms = 0;
    spin(500);
    gaps_ms.push_back(worst_gap_ms);
  }
  REQUIRE(w.bridge().simTime_s() > 2.0);
  // Up to 3 pause requests (resumed in between): the bound holds for the best of them.
  std::vector<double> latencies_ms;
  for (int attempt = 0; attempt < 3; ++attempt) {
    paused_seen_ns = -1;
    const qint64 requested_ns = clock.nsecsElapsed();
    w.pauseAction()->trigger();
    REQUIRE(waitUntil([&] { return paused_seen_ns >= 0; }, 2000));
    latencies_ms.push_back((paused_seen_ns - requested_ns) / 1e6);
    if (latencies_ms.back() < 100.0) break;
    w.pauseAction()->trigger();  // resume
    REQUIRE(waitUntil([&] { return w.bridge().state() == EngineBridge::State::Running; }, 2000));
    spin(200);
  }
  ticker.stop();
  std::vector<qint64> sorted_gaps_ms = gaps_ms;
  std::sort(sorted_gaps_ms.begin(), sorted_gaps_ms.end());
  const qint64 median_gap_ms = sorted_gaps_ms[1];
  WARN("max speed: pause latencies " << Catch::Detail::stringify(latencies_ms)
                                     << " ms (request -> engine paused -> UI event), worst UI "
                                     << "tick gap per 0.5 s window "
                                     << Catch::Detail::stringify(gaps_ms) << " ms, simulated "
                                     << w.bridge().simTime_s() << " s");
  REQUIRE(latencies_ms.back() < 100.0);
  // The event loop never stalls for long while the engine races (typically 15-70 ms on a busy
  // 2-core VM, where other processes also take turns); this bound catches a blocked UI thread.
  REQUIRE(median_gap_ms < 250);
  w.close();
}

TEST_CASE("closing the window stops and joins a running engine thread", "[main_window]") {
  QTemporaryDir dir;
  auto w = std::make_unique<MainWindow>(test::windowOptions(dir));
  w->show();
  w->setContinuous(true);
  w->setSpeedFactor(0.0);
  w->startAction()->trigger();
  spin(300);
  REQUIRE(w->bridge().runActive());
  QElapsedTimer clock;
  clock.start();
  REQUIRE(w->close());
  REQUIRE(clock.elapsed() < 2000);
  REQUIRE_FALSE(w->bridge().threadJoinable());
  REQUIRE(w->bridge().state() == EngineBridge::State::Stopped);
  w.reset();  // destruction after close: nothing left to join, no hang
  REQUIRE(clock.elapsed() < 3000);
}

TEST_CASE("an invalid profile field disables Start with the reason and saves nothing",
          "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.show();
  FieldForm* form = w.profilePanel()->form();
  auto* mass = qobject_cast<QLineEdit*>(form->editor("patient.body_mass_kg"));
  REQUIRE(mass);
  mass->selectAll();
  QTest::keyClicks(mass, "500");  // typed, as a therapist would
  REQUIRE(mass->text() == "500");
  REQUIRE(form->message("patient.body_mass_kg").contains("<= 250"));
  REQUIRE_FALSE(w.startAction()->isEnabled());
  REQUIRE(w.startAction()->toolTip().contains("body_mass_kg"));
  REQUIRE(w.problemBannerText().contains("body_mass_kg"));
  w.startRun();
  REQUIRE(w.bridge().state() == EngineBridge::State::Idle);

  REQUIRE_FALSE(w.profilePanel()->saveAs("Heavy").isEmpty());
  REQUIRE_FALSE(w.profilePanel()->duplicate().isEmpty());
  REQUIRE_FALSE(w.profilePanel()->save().isEmpty());
  REQUIRE(QDir(dir.path() + "/profiles").entryList(QDir::Files).isEmpty());

  form->setText("patient.body_mass_kg", "80");
  REQUIRE(w.startAction()->isEnabled());
  REQUIRE(form->message("patient.body_mass_kg").isEmpty());
  // Now valid: Save as writes into the user folder, and the list offers it.
  REQUIRE(w.profilePanel()->saveAs("Patient 80 kg").isEmpty());
  REQUIRE(QFile::exists(dir.path() + "/profiles/patient-80-kg.json"));
  REQUIRE(w.profilePanel()->currentPath() == dir.path() + "/profiles/patient-80-kg.json");
  REQUIRE_FALSE(w.profilePanel()->isBundled());
}

TEST_CASE("a trajectory that breaks a limit disables Start and is marked", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  FieldForm* form = w.trajectoryPanel()->form();
  form->setText("offset_deg", "90");  // 90 +- 30 deg peaks at 120: still allowed
  REQUIRE(w.scenarioProblems().isEmpty());
  form->setText("amplitude_deg", "40");  // 130 deg: above the stop
  REQUIRE_FALSE(w.startAction()->isEnabled());
  const QStringList messages = w.trajectoryPanel()->violationMessages();
  REQUIRE_FALSE(messages.isEmpty());
  REQUIRE(messages.front().contains("above the 120 deg limit"));
  REQUIRE(w.trajectoryPanel()->preview()->markCount() > 0);
  REQUIRE(w.problemBannerText().contains("trajectory"));

  form->setText("amplitude_deg", "20");
  REQUIRE(w.startAction()->isEnabled());
  REQUIRE(w.trajectoryPanel()->preview()->markCount() == 0);

  // Velocity: 30 deg at 2 Hz is 377 deg/s, over the 180 deg/s limit.
  form->setText("amplitude_deg", "30");
  form->setText("frequency_Hz", "2");
  REQUIRE_FALSE(w.startAction()->isEnabled());
  REQUIRE(w.trajectoryPanel()->violationMessages().join(" ").contains("velocity"));
}

TEST_CASE("waypoints are edited in the table and by dragging on the preview", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  w.showTab("exercise");
  TrajectoryPanel* panel = w.trajectoryPanel();
  panel->form()->setText("type", "waypoints");
  REQUIRE(w.scenario().trajectory.type == TrajectoryType::Waypoints);
  QTableWidget* table = panel->waypointTable();
  REQUIRE(table->rowCount() == 3);
  table->item(1, 1)->setText("100");
  REQUIRE(w.scenario().trajectory.waypoints[1][1] == 100.0);

  // Drag the middle waypoint down by about 40 deg.
  QApplication::processEvents();
  TrajectoryPreview* preview = panel->preview();
  const QPoint from = preview->handlePosition(1).toPoint();
  const QPoint to = preview->valueToWidget(QPointF(2.0, 60.0)).toPoint();
  REQUIRE(from != QPoint());
  QTest::mousePress(preview->viewport(), Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseMove(preview->viewport(), (from + to) / 2);
  QTest::mouseMove(preview->viewport(), to);
  QTest::mouseRelease(preview->viewport(), Qt::LeftButton, Qt::NoModifier, to);
  const double dragged = w.scenario().trajectory.waypoints[1][1];
  REQUIRE(dragged == Approx(60.0).margin(3.0));
  REQUIRE(table->item(1, 1)->text().toDouble() == dragged);

  table->item(2, 0)->setText("1.5");  // before the previous point: invalid
  REQUIRE_FALSE(w.startAction()->isEnabled());
  REQUIRE(w.problemBannerText().contains("row 3"));
}

TEST_CASE("gain changes during a run are applied, structural ones refused with the reason",
          "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.show();
  w.setContinuous(true);
  w.startAction()->trigger();
  spin(200);
  FieldForm* form = w.controllerPanel()->controllerForm();
  form->setText("rho", "4");
  REQUIRE(waitUntil([&] { return w.bridge().scenario().controller.rho == 4.0; }, 3000));
  form->setText("beta", "0.9");
  spin(300);
  REQUIRE(w.bridge().scenario().controller.beta == 0.99);
  REQUIRE(w.profilePanel()->form()->editor("patient.body_mass_kg")->isEnabled() ==
          false);  // read-only while running
  w.stopAction()->trigger();
  REQUIRE(w.profilePanel()->form()->editor("patient.body_mass_kg")->isEnabled());
}

TEST_CASE("compare overlays another controller with its metrics", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  w.setDuration_s(2.0);
  w.setSpeedFactor(0.0);
  w.startAction()->trigger();
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  Scenario integer = w.scenario();
  integer.controller.type = ControllerType::Itsmc;
  QString label;
  QObject::connect(&w, &MainWindow::comparisonFinished, &w, [&](const QString& l) { label = l; });
  w.requestComparison(ControllerType::Itsmc, SwitchingFunction::PseudoSign);
  REQUIRE(waitUntil([&] { return !label.isEmpty(); }, 30000));
  REQUIRE(label == "ITSMC, pseudo-sign");
  REQUIRE(w.overlayCount() == 1);
  for (ChartId id :
       {ChartId::Angle, ChartId::Error, ChartId::Surface, ChartId::Current, ChartId::Estimates}) {
    REQUIRE(w.charts()->overlayPointCount(id, 0) > 100);
  }
  QTableWidget* table = w.comparePanel()->table();
  REQUIRE(table->columnCount() == 2);
  const RunMetrics headless = runToEnd(integer);
  // Row 0 is the verdict; the better value of a row carries a "✓ " mark (verdict_test.cpp).
  REQUIRE(table->verticalHeaderItem(1)->text() == "RMS error");
  auto shown = [&](int c) { return table->item(1, c)->text().remove(QString::fromUtf8("✓ ")); };
  REQUIRE(shown(1) == metricText(headless, "rms_error"));
  REQUIRE(shown(0) == metricText(runToEnd(w.bridge().scenario()), "rms_error"));
}

TEST_CASE("a session saves and loads as one JSON file", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.controllerPanel()->controllerForm()->setText("type", "ismc");
  w.controllerPanel()->controllerForm()->setText("eta", "0.25");
  w.trajectoryPanel()->form()->setText("frequency_Hz", "0.2");
  w.setDuration_s(7.5);
  const QString path = dir.path() + "/session.json";
  QString error;
  REQUIRE(w.saveSessionFile(path, &error));
  Problems problems;
  const auto loaded =
      loadSession(path.toStdString(), profileDirs(), problems);  // as kjosim-cli does
  REQUIRE(loaded);
  REQUIRE(loaded->controller.type == ControllerType::Ismc);
  REQUIRE(loaded->controller.eta == 0.25);
  REQUIRE(loaded->trajectory.frequency_Hz == 0.2);
  REQUIRE(loaded->run.duration_s == 7.5);

  MainWindow fresh(test::windowOptions(dir));
  REQUIRE(fresh.loadSessionFile(path, &error));
  REQUIRE(sessionToJson(fresh.scenario()) == sessionToJson(*loaded));
  REQUIRE(fresh.scenarioProblems().isEmpty());
}

TEST_CASE("the keyboard shortcuts help lines keys and actions up in a table", "[main_window]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.show();
  QAction* help = nullptr;
  for (QAction* menu : w.menuBar()->actions()) {
    if (!menu->menu()) continue;
    for (QAction* a : menu->menu()->actions())
      if (a->text().remove('&') == "Keyboard shortcuts") help = a;
  }
  REQUIRE(help);
  QString text;
  Qt::TextFormat format = Qt::PlainText;
  QTimer::singleShot(50, [&] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return;
    auto* label = box->findChild<QLabel*>("qt_msgbox_label");
    if (label) {
      text = label->text();
      format = label->textFormat();
    }
    box->accept();
  });
  help->trigger();  // modal: returns when the timer closed it
  // One row per shortcut, key and action in their own cells (tabs did not align them).
  CHECK(text.startsWith("<table"));
  CHECK(text.count("<tr>") == 15);
  CHECK(text.contains("<b>Ctrl+Z / Ctrl+Shift+Z</b></td><td>undo / redo a setup edit"));
  CHECK_FALSE(text.contains('\t'));
  CHECK(format != Qt::PlainText);
}

TEST_CASE("each tab's first screen names things in the user's words, the paper's after them",
          "[main_window]") {
  // Issue 23 item 12: "sliding surface", "ψ̂", "Ts bound (paper Eq. 37)", "Regressor", "SOE
  // kernel tolerance" and "M̄" led the labels a new user reads first.
  test::ShownWindow shown({1280, 800});
  MainWindow& w = shown.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.setDuration_s(2.0);
  w.setSpeedFactor(0.0);
  w.startAction()->trigger();
  REQUIRE(waitUntil([&] { return runEnded(w); }, 30000));
  spin(100);
  const QStringList code_words = {
      "Regressor",       "regressor",         "SOE", "kernel", "Eq. 37", QString::fromUtf8("ψ̂"),
      "Sliding surface", "Adaptive estimates"};
  for (const QString tab : {"patient", "controller"}) {
    REQUIRE(w.showTab(tab));
    spin(50);
    int read = 0;
    for (QLabel* label : w.findChildren<QLabel*>()) {
      if (!label->isVisible()) continue;
      // A legend names its curves by symbol and meaning ("ψ̂₁ B/km"); its title is the words.
      const auto* legend = qobject_cast<ChartLegend*>(label);
      const QString text = legend ? legend->title() : label->text();
      INFO(tab.toStdString() << " tab: '" << text.toStdString() << "'");
      for (const QString& word : code_words) CHECK_FALSE(text.contains(word));
      CHECK_FALSE(text.startsWith(QString::fromUtf8("M̄")));
      ++read;
    }
    CHECK(read > 30);
  }
  CHECK(w.charts()->legend(ChartId::Surface)->title().startsWith("Combined error"));
}
