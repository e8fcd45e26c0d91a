// The Rehearse tab (issue 11), driven as a user would: the tab clicked on the tab bar, the member
// count typed, Run and Cancel and Open worst case clicked, a field typed in the Patient tab.
// Checks the verdict in words at the end of a small study, Cancel within 100 ms with the UI
// thread never stalled (the longest gap between a 5 ms timer's ticks), the worst member loaded
// into the Patient tab, refusal of an invalid or continuous scenario, and a stale result.
#include <catch2/catch.hpp>

#include <QApplication>
#include <QChart>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <memory>
#include <vector>

#include "engine/io/io.h"
#include "engine/study/study_io.h"
#include "ui/rehearse/rehearse_panel.h"
#include "ui/rehearse/study_fan_chart.h"
#include "ui/rehearse/study_heat_map.h"
#include "ui/rehearse/study_results_view.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/widgets/live_chart.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;
using test::waitUntil;

namespace {

QTabBar* setupTabBar(MainWindow& w) {
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  REQUIRE(tabs);
  return tabs->tabBar();
}

int tabIndex(QTabBar* bar, const QString& text) {
  for (int i = 0; i < bar->count(); ++i) {
    if (bar->tabText(i) == text) return i;
  }
  return -1;
}

/// Clicks the Rehearse tab on the tab bar and returns its panel.
RehearsePanel* openRehearseTab(MainWindow& w) {
  QTabBar* bar = setupTabBar(w);
  const int i = tabIndex(bar, "Rehearse");
  REQUIRE(i >= 0);
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
  auto* panel = w.findChild<RehearsePanel*>();
  REQUIRE(panel);
  REQUIRE(waitUntil([&] { return panel->isVisible(); }, 2000));
  return panel;
}

void typeInto(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Tab);
}

void typeInto(QLineEdit* edit, const QString& text) {
  edit->setFocus();
  edit->selectAll();
  QTest::keyClicks(edit, text);
  QTest::keyClick(edit, Qt::Key_Tab);
}

void click(QPushButton* b) {
  REQUIRE(b->isEnabled());
  QTest::mouseClick(b, Qt::LeftButton);
}

/// The window with a 2 s exercise (the tool bar's duration typed) and the Rehearse tab open with
/// `members` typed.
RehearsePanel* smallStudy(MainWindow& w, int members) {
  auto* duration = w.findChild<QDoubleSpinBox*>();  // the tool bar's run length comes first
  REQUIRE(duration);
  w.setDuration_s(2.0);
  RehearsePanel* panel = openRehearseTab(w);
  typeInto(panel->membersBox(), QString::number(members));
  REQUIRE(panel->membersBox()->value() == members);
  return panel;
}

}  // namespace

TEST_CASE("a small rehearsal runs to its end and says its verdict in words", "[rehearse]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  // The six setup tabs are on the bar at the smallest size (none behind a scroll arrow); the
  // Protocol tab, the seventh, is behind it there.
  QTabBar* bar = setupTabBar(w);
  REQUIRE(bar->count() == 7);
  CHECK(bar->tabRect(5).right() <= bar->width());
  CHECK(bar->tabText(3) == "Leg");
  CHECK(bar->tabText(5) == "Rehearse");

  RehearsePanel* panel = smallStudy(w, 20);
  std::shared_ptr<const FinishedStudy> emitted;
  QObject::connect(panel, &RehearsePanel::studyFinished,
                   [&](std::shared_ptr<const FinishedStudy> f) { emitted = std::move(f); });
  CHECK(panel->verdictChip()->text() == QString::fromUtf8("\u2014"));
  click(panel->runButton());
  CHECK(panel->runner()->busy());
  CHECK(panel->cancelButton()->isEnabled());
  CHECK_FALSE(panel->runButton()->isEnabled());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 60000));
  REQUIRE(emitted);
  CHECK(emitted == panel->shown());
  CHECK_FALSE(emitted->result.cancelled);
  CHECK(emitted->study.members == 20);
  CHECK(emitted->result.runs_done == 20);
  CHECK(emitted->study.base.run.duration_s == 2.0);
  CHECK(emitted->study.variations.size() == 8);  // the typical preset on the reference adult
  CHECK(panel->progressBar()->value() == 20);
  CHECK(panel->progressBar()->maximum() == 20);
  const QString words = panel->verdictText()->text();
  INFO(words.toStdString());
  CHECK(words.toStdString() ==
        studyVerdictWords(emitted->study, emitted->samples, emitted->result.results));
  CHECK(words.contains("likely variations of this patient"));
  CHECK(words.contains("20"));
  const QString chip = panel->verdictChip()->text();
  CHECK((chip.contains("OK") || chip.contains("CAUTION")));
  CHECK(panel->verdictContext()->text().contains("20 variations of Reference adult"));
  CHECK(panel->progressText()->text().contains("20 runs in"));
  CHECK(panel->worstCaseButton()->isEnabled());
  CHECK_FALSE(panel->stale());
  CHECK(panel->staleText()->isHidden());

  // The results view under the verdict shows this study (the tab wires it in addRehearseTab).
  auto* view = panel->findChild<StudyResultsView*>();
  REQUIRE(view);
  CHECK(view->isVisible());
  CHECK(view->hasResults());
  CHECK_FALSE(view->isStale());
  // The Charts page shows, not the (gridless) pass-rate page drawn over it.
  CHECK(view->errorChart()->isVisible());
  CHECK_FALSE(view->heatMap()->isVisible());
  // Each fan chart keeps a plot tall enough for its tick and time labels at 1024x700 (the error
  // chart was squeezed until its time labels read "…").
  for (StudyFanChart* fan : {view->errorChart(), view->currentChart()}) {
    INFO(fan->chart()->chart()->plotArea().height());
    CHECK(fan->chart()->chart()->plotArea().height() >= 80.0);
  }

  // An edit of the scenario after the study marks the shown result stale; undoing it clears it.
  w.setDuration_s(3.0);
  spin(20);
  CHECK(panel->stale());
  CHECK(view->isStale());
  CHECK(panel->staleText()->isVisible());
  CHECK(panel->staleText()->text().startsWith("Stale"));
  w.setDuration_s(2.0);
  spin(20);
  CHECK_FALSE(panel->stale());
  CHECK_FALSE(view->isStale());
}

TEST_CASE("Cancel stops a rehearsal within 100 ms and the UI thread never stalls", "[rehearse]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  // 5000 variations of the 20 s default exercise: minutes of work even on a fast, quiet machine
  // (200 took 1.5 s there, so the study ended before the five windows below).
  RehearsePanel* panel = openRehearseTab(w);
  REQUIRE(panel->membersBox()->value() == 200);
  typeInto(panel->membersBox(), "5000");
  REQUIRE(panel->membersBox()->value() == 5000);
  // The UI thread's longest gap between two ticks of a 5 ms timer while the study runs.
  QElapsedTimer gap_clock;
  qint64 max_gap_ms = 0;
  QTimer ticker;
  ticker.setInterval(5);
  ticker.setTimerType(Qt::PreciseTimer);
  QObject::connect(&ticker, &QTimer::timeout,
                   [&] { max_gap_ms = std::max(max_gap_ms, gap_clock.restart()); });
  click(panel->runButton());
  gap_clock.start();
  ticker.start();
  // Five 300 ms windows while it runs: a UI thread that our code blocks stalls in (nearly) every
  // one of them, a neighbour process that takes the core once (the 2-core machine is shared)
  // stalls one; the 100 ms bound (issue 11) is on the median window, as in main_window_test.
  REQUIRE(waitUntil([&] { return panel->runner()->done() >= 1; }, 60000));
  std::vector<qint64> gaps_ms;
  for (int window = 0; window < 5; ++window) {
    max_gap_ms = 0;
    spin(300);
    gaps_ms.push_back(max_gap_ms);
  }
  REQUIRE(panel->runner()->busy());
  CHECK(panel->progressBar()->value() >= 1);
  CHECK(panel->progressText()->text().contains("left"));
  std::vector<qint64> sorted = gaps_ms;
  std::sort(sorted.begin(), sorted.end());
  const qint64 median_gap_ms = sorted[2];
  QElapsedTimer cancel_clock;
  cancel_clock.start();
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  const qint64 click_ms = cancel_clock.elapsed();
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 5000));
  const qint64 cancel_ms = cancel_clock.elapsed();
  ticker.stop();
  WARN("rehearse: Cancel click returned after "
       << click_ms << " ms, study ended after " << cancel_ms << " ms; longest UI gap per 0.3 s "
       << "window while running " << Catch::Detail::stringify(gaps_ms) << " ms, "
       << panel->shown()->result.runs_done << " runs done");
  CHECK(click_ms < 100);
  CHECK(cancel_ms < 100);
  CHECK(median_gap_ms < 100);
  REQUIRE(panel->shown());
  CHECK(panel->shown()->result.cancelled);
  CHECK(panel->shown()->result.runs_done < 5000);
  CHECK(panel->verdictText()->text().startsWith("Cancelled after"));
  CHECK_FALSE(panel->worstCaseButton()->isEnabled());
  // Run again: it starts (nothing left over from the cancelled one).
  click(panel->runButton());
  CHECK(panel->runner()->busy());
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 5000));
}

TEST_CASE("Open worst case loads that variation as a normal run in the Patient tab", "[rehearse]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  RehearsePanel* panel = smallStudy(w, 20);
  const double nominal_kg = w.scenario().profile.patient.body_mass_kg;
  click(panel->runButton());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 60000));
  REQUIRE(panel->shown());
  const FinishedStudy& f = *panel->shown();
  const long long worst = worstRun(f.result.results);
  REQUIRE(worst > 0);  // member 0 is the nominal one: the test wants a varied body mass
  REQUIRE(f.study.variations.at(0).field == "patient.body_mass_kg");
  const double expected_kg = f.samples.values.at(static_cast<std::size_t>(worst)).at(0);
  REQUIRE(expected_kg != nominal_kg);

  click(panel->worstCaseButton());
  spin(20);
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  CHECK(tabs->currentWidget() == w.profilePanel());  // the Patient tab shows the variant
  auto* mass = qobject_cast<QLineEdit*>(w.profilePanel()->form()->editor("patient.body_mass_kg"));
  REQUIRE(mass);
  INFO("Body mass field: " << mass->text().toStdString() << ", expected " << expected_kg);
  // To 4 significant digits, as the panel prints them, and whole in its box: the sampled value
  // (13 digits) was cut in the field (issue 23 item 8).
  const QString four = QString::number(expected_kg, 'g', 4);
  CHECK(mass->text() == four);
  CHECK(mass->fontMetrics().horizontalAdvance(mass->text()) <= mass->contentsRect().width());
  CHECK(w.scenario().profile.patient.body_mass_kg == four.toDouble());
  for (const StudyVariation& v : f.study.variations) {
    INFO(v.field);
    const FieldRef ref = findProfileField(w.scenario().profile, v.field);
    REQUIRE(ref.found);
    CHECK(QString::number(ref.value, 'g', 4).toDouble() == ref.value);  // ≤ 4 digits
    if (auto* edit = qobject_cast<QLineEdit*>(
            w.profilePanel()->form()->editor(QString::fromStdString(v.field)))) {
      CHECK(edit->fontMetrics().horizontalAdvance(edit->text()) <= edit->contentsRect().width());
    }
  }
  CHECK(w.scenarioProblems().isEmpty());
  CHECK(w.startAction()->isEnabled());
  CHECK(panel->stale());
  CHECK(panel->staleText()->text().contains("worst case"));
  // The same member as the study ran it, to 4 significant digits.
  const Scenario member = memberScenario(f.study, f.samples, worst);
  CHECK(w.scenario().profile.orthosis.inertia_kgm2 ==
        Approx(member.profile.orthosis.inertia_kgm2).epsilon(1e-3));
  // Edit > Undo returns to the studied patient, and the result is not stale any more.
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  spin(20);
  CHECK(w.scenario().profile.patient.body_mass_kg == nominal_kg);
  openRehearseTab(w);
  CHECK_FALSE(panel->stale());
}

TEST_CASE("an invalid or continuous scenario is refused with the reason", "[rehearse]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  auto* mass = qobject_cast<QLineEdit*>(w.profilePanel()->form()->editor("patient.body_mass_kg"));
  REQUIRE(mass);
  w.showTab("patient");
  typeInto(mass, "5");
  REQUIRE_FALSE(w.scenarioProblems().isEmpty());
  RehearsePanel* panel = openRehearseTab(w);
  CHECK_FALSE(panel->runButton()->isEnabled());
  INFO(panel->refusalText()->text().toStdString());
  CHECK(panel->refusalText()->isVisible());
  CHECK(panel->refusalText()->text().contains("Body mass must be between 10 and 250 kg"));
  QTest::mouseClick(panel->runButton(), Qt::LeftButton);  // disabled: nothing starts
  spin(30);
  CHECK_FALSE(panel->runner()->busy());
  CHECK_FALSE(panel->shown());

  w.showTab("patient");
  typeInto(mass, "70");
  REQUIRE(w.scenarioProblems().isEmpty());
  w.setContinuous(true);  // a study runs fixed-length runs (the reader's rule)
  openRehearseTab(w);
  CHECK_FALSE(panel->runButton()->isEnabled());
  CHECK(panel->refusalText()->text().contains("fixed-length"));
  w.setContinuous(false);
  spin(20);
  CHECK(panel->runButton()->isEnabled());
  CHECK(panel->refusalText()->isHidden());

  // The plan names what varies and, grouped by reason, what of the choice does not apply (it
  // said "8 fields vary; 8 of this choice do not apply", issue 23 item 12).
  const QString plan = panel->planText()->text();
  INFO(plan.toStdString());
  CHECK(plan.startsWith("Varied for this patient: 8 fields (Body mass, Height, "));
  CHECK(
      plan.contains("Not varied: 8 of the 16 fields of this choice, as they do not apply to "
                    "this patient: "));
  CHECK(plan.contains("8 worked out by the profile from others (Shank + foot mass "));
  CHECK_FALSE(plan.contains("do not apply (hover"));

  // Custom: nothing ticked is refused; a field the profile derives is listed as not varied.
  QComboBox* preset = panel->presetChoice();
  const int custom = preset->findData("custom");
  REQUIRE(custom >= 0);
  preset->setFocus();
  QTest::keyClick(preset, Qt::Key_End);  // straight from the typical preset to custom, the last
  REQUIRE(preset->currentIndex() == custom);
  QCheckBox* body = panel->customCheck("patient.body_mass_kg");
  REQUIRE(body);
  REQUIRE(body->isVisible());
  CHECK(body->isChecked());  // custom starts from the preset shown before
  for (const char* path :
       {"patient.body_mass_kg", "patient.height_m", "patient.knee_viscous_Nms_per_rad",
        "patient.knee_coulomb_Nm", "orthosis.inertia_kgm2", "orthosis.viscous_Nms_per_rad",
        "orthosis.coulomb_Nm", "drive.km_Nm_per_A"}) {
    QCheckBox* c = panel->customCheck(path);
    REQUIRE(c);
    if (c->isChecked()) QTest::mouseClick(c, Qt::LeftButton, {}, QPoint(6, c->height() / 2));
  }
  CHECK_FALSE(panel->runButton()->isEnabled());
  CHECK(panel->refusalText()->text().contains("nothing varies"));
  QCheckBox* shank = panel->customCheck("patient.shank_mass_kg");
  REQUIRE(shank);
  QTest::mouseClick(shank, Qt::LeftButton, {}, QPoint(6, shank->height() / 2));
  REQUIRE(shank->isChecked());
  CHECK_FALSE(panel->runButton()->isEnabled());  // derived: still nothing varies
  CHECK(panel->planText()->toolTip().contains("derives"));
  CHECK(panel->planText()->text().startsWith(
      "Varied for this patient: no field. Not varied: the one field of this choice, as it does "
      "not apply to this patient: 1 worked out by the profile from others (Shank + foot mass "));
  QTest::mouseClick(body, Qt::LeftButton, {}, QPoint(6, body->height() / 2));
  CHECK(panel->runButton()->isEnabled());
  const PreparedStudy prepared = panel->prepared();
  REQUIRE(prepared.study);
  REQUIRE(prepared.study->variations.size() == 1);
  CHECK(prepared.study->variations[0].field == "patient.body_mass_kg");
}

TEST_CASE("Quit (Ctrl+Q) closes the study results window with the main window", "[rehearse]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  RehearsePanel* panel = smallStudy(w, 4);
  click(panel->runButton());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 60000));
  auto* view = panel->findChild<StudyResultsView*>();
  REQUIRE(view);
  click(view->openWindowButton());
  REQUIRE(view->windowView());
  QWidget* results = view->windowView()->window();
  REQUIRE(results != &w);
  REQUIRE(waitUntil([&] { return results->isVisible(); }, 2000));
  // Inside the screen with room for a frame (720 px tall cut its lower chart at 1024x700).
  const QRect screen_px = results->screen()->availableGeometry();
  INFO("results " << results->width() << "x" << results->height() << " on a screen of "
                  << screen_px.width() << "x" << screen_px.height());
  CHECK(results->height() <= screen_px.height() - 40);
  CHECK(results->width() <= screen_px.width());
  // Back to the main window, as a user clicks it, then File > Quit by its shortcut.
  w.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(&w, Qt::Key_Q, Qt::ControlModifier);
  REQUIRE(waitUntil([&] { return !w.isVisible(); }, 2000));
  // No window of the app is left on screen (the process would run on behind it).
  QStringList visible;
  for (QWidget* top : QApplication::topLevelWidgets()) {
    if (top->isVisible()) visible << top->objectName() + " " + top->windowTitle();
  }
  INFO(visible.join("; ").toStdString());
  CHECK(visible.isEmpty());
  CHECK_FALSE(results->isVisible());
}

TEST_CASE("identified uncertainty is listed only for a profile that carries an identification",
          "[rehearse]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  RehearsePanel* panel = openRehearseTab(w);
  QComboBox* preset = panel->presetChoice();
  CHECK(preset->findData("identified-uncertainty") < 0);  // the reference adult: tables
  CHECK(preset->findData("table-uncertainty") >= 0);
  CHECK(panel->presetNote()->isVisible());
  CHECK(panel->presetNote()->text().contains("Identify from a recording"));

  // The same adult identified (as kjosim-cli identify writes it), chosen in the Patient tab.
  test::selectIdentifiedAdult(w, s.dir);
  QString why;
  openRehearseTab(w);
  const int identified = preset->findData("identified-uncertainty");
  REQUIRE(identified >= 0);
  CHECK(preset->findData("custom") == preset->count() - 1);
  CHECK_FALSE(panel->presetNote()->isVisible());
  preset->setCurrentIndex(identified);
  const PreparedStudy prepared = panel->prepared();
  REQUIRE(prepared.study);
  REQUIRE(prepared.study->variations.size() == 4);
  CHECK(prepared.study->variations[0].field == "overrides.inertia_kgm2");
  CHECK(prepared.study->variations[0].low == 0.40);
  CHECK(prepared.study->variations[3].high == 12.0);
  CHECK(panel->runButton()->isEnabled());
  INFO(panel->planText()->toolTip().toStdString());
  CHECK(panel->planText()->toolTip().contains("0.4 to 0.42"));  // the interval, not a ± %

  // Back to the table-based adult: the identified preset goes, the choice falls back.
  REQUIRE(w.selectProfile("reference-adult", &why));
  openRehearseTab(w);
  CHECK(preset->findData("identified-uncertainty") < 0);
  CHECK(preset->currentData().toString() == "table-uncertainty");
  CHECK(panel->presetNote()->isVisible());
  CHECK(panel->prepared().study->variations.size() == 8);
}
