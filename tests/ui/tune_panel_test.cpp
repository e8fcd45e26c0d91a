// "Tune for this patient…" (issue 13), driven as a user would: the Controller tab clicked on the
// tab bar, the button clicked, the budget and the bounds typed, the long-session box clicked,
// Start / Cancel / Apply clicked, Ctrl+Z pressed. Checks the progress and the result tables of a
// small tuning, that nothing changes until Apply, that Apply is one undo step and Undo gives the
// gains before back exactly, the before/after overlay on the charts, a stale result, Cancel
// within a fraction of a second with the best set so far, a bad box refused before starting, and
// a device switched on after Apply: the tuning no longer applies, and "Tune again" tunes with it.
#include <catch2/catch.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include "engine/io/io.h"
#include "engine/schema/schema.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/device_preset_box.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/field_form.h"
#include "ui/tune/tune_box_editor.h"
#include "ui/tune/tune_panel.h"
#include "ui/tune/tuning_device_notice.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::spin;
using test::waitUntil;

namespace {

void click(QAbstractButton* b) {
  REQUIRE(b->isVisible());
  REQUIRE(b->isEnabled());
  QTest::mouseClick(b, Qt::LeftButton);
}

void typeInto(QLineEdit* e, const QString& text) {
  QTest::mouseClick(e, Qt::LeftButton);
  QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(e, text);
  QTest::keyClick(e, Qt::Key_Tab);
  QCoreApplication::processEvents();
}

void typeInto(QSpinBox* box, const QString& text) {
  box->setFocus();
  QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Tab);
  QCoreApplication::processEvents();
}

/// Clicks the Controller tab, then "Tune for this patient…"; returns the tuning page.
TunePanel* openTunePage(MainWindow& w) {
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  REQUIRE(tabs);
  QTabBar* bar = tabs->tabBar();
  int index = -1;
  for (int i = 0; i < bar->count(); ++i) {
    if (bar->tabText(i).contains("Controller")) index = i;
  }
  REQUIRE(index >= 0);
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(index).center());
  ControllerPanel* controller = w.controllerPanel();
  REQUIRE(waitUntil([&] { return controller->isVisible(); }, 2000));
  click(controller->tuneButton());
  auto* panel = controller->findChild<TunePanel*>();
  REQUIRE(panel);
  REQUIRE(waitUntil([&] { return panel->isVisible(); }, 2000));
  CHECK(controller->tunePageShown());
  return panel;
}

/// The window on a 4 s exercise (the error after the 2 s start-up is judged over 2 s) with the
/// tuning page open, `budget` typed and the 300 s long-session check unticked (a click).
TunePanel* smallTuning(MainWindow& w, int budget) {
  w.setDuration_s(4.0);
  TunePanel* panel = openTunePage(w);
  typeInto(panel->budgetBox(), QString::number(budget));
  REQUIRE(panel->budgetBox()->value() == budget);
  click(panel->longSessionCheck());
  REQUIRE_FALSE(panel->longSessionCheck()->isChecked());
  return panel;
}

std::string controllerJson(const ControllerParams& p) {
  Scenario sc = test::defaultScenario();
  sc.controller = p;
  return sessionToJson(sc);
}

QStringList overlayLabels(MainWindow& w) {
  QStringList out;
  for (const auto& c : w.runController()->comparisons()) out << c.label;
  return out;
}

}  // namespace

TEST_CASE("a small tuning shows progress and its checks; Apply is one undo step", "[tune_panel]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  TunePanel* panel = smallTuning(w, 10);
  const ControllerParams paper = w.scenario().controller;
  const QUndoStack* undo = w.editHistory()->stack();
  const int undo_steps = undo->count();
  // The box: one row per parameter of the law's default box, "now" = the Controller tab's value.
  const auto box = defaultTuneBox(paper.type);
  REQUIRE(panel->boxEditor()->keys().size() == static_cast<int>(box.size()));
  CHECK(panel->boxEditor()->currentLabel("rho")->text().startsWith(QString::number(paper.rho)));

  int progress_signals = 0;
  QObject::connect(panel->runner(), &TuneRunner::progressed,
                   [&](const TuneProgress&) { ++progress_signals; });
  click(panel->startButton());
  CHECK(panel->runner()->busy());
  CHECK(panel->cancelButton()->isEnabled());
  CHECK_FALSE(panel->startButton()->isEnabled());
  CHECK_FALSE(panel->applyButton()->isEnabled());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 60000));
  REQUIRE(panel->shown());
  const TuneResult& r = panel->shown()->result;
  INFO(r.message);
  REQUIRE_FALSE(r.invalid);
  REQUIRE(r.passes);  // a 4 s paper sinusoid reaches 0.25 deg in a few candidates

  // Progress was shown: the bar, the figures, the best cost.
  CHECK(progress_signals >= 1);
  CHECK(panel->progressBar()->maximum() == 10);
  // Done: the bar is full, and says so when the search stopped before its budget.
  CHECK(panel->progressBar()->value() == 10);
  if (r.candidates < 10) CHECK(panel->progressBar()->text().contains("stopped early"));
  CHECK(panel->progressText()->text().contains(QString("%1 candidate").arg(r.candidates)));
  // The result: chip, words, the tables filled with units.
  CHECK(panel->messageText()->text().contains("Tuned"));
  QTableWidget* checks = panel->constraintTable();
  REQUIRE(checks->rowCount() == static_cast<int>(r.constraints.size()));
  REQUIRE(checks->rowCount() > 0);
  CHECK(checks->columnCount() == 5);
  CHECK(checks->horizontalHeaderItem(3)->text() == "margin");
  bool degree_unit = false, amp_unit = false;
  for (int i = 0; i < checks->rowCount(); ++i) {
    degree_unit |= checks->item(i, 1)->text().endsWith(QString::fromUtf8("°"));
    amp_unit |= checks->item(i, 2)->text().endsWith(" A");
    CHECK(checks->item(i, 4)->text() == QString::fromUtf8("\u2714"));  // every check passes
  }
  CHECK(degree_unit);
  CHECK(amp_unit);
  CHECK(panel->gainsTable()->rowCount() >= 1);
  CHECK(panel->figuresTable()->item(0, 2)->text().endsWith(QString::fromUtf8("°")));

  // Before/after on the charts: two comparisons of their own labels.
  CHECK(overlayLabels(w) == QStringList({kBeforeTuningLabel, kTunedLabel}));
  CHECK(w.charts()->overlayPointCount(ChartId::Angle, 1) > 0);

  // Nothing changed without Apply.
  CHECK(controllerJson(w.scenario().controller) == controllerJson(paper));
  CHECK(undo->count() == undo_steps);
  REQUIRE_FALSE(panel->stale());

  // Apply: the tuned gains in the Controller tab, one undo step.
  click(panel->applyButton());
  spin(50);  // the edit history records the step once the click is handled
  CHECK(controllerJson(w.scenario().controller) == controllerJson(r.after));
  CHECK(w.controllerPanel()->controllerForm()->text("rho") ==
        QString::fromStdString(formatNumber(r.after.rho)));
  CHECK(undo->count() == undo_steps + 1);
  CHECK(panel->applied());
  CHECK_FALSE(panel->applyButton()->isEnabled());
  CHECK(panel->applyNote()->text().startsWith("Applied"));

  // Ctrl+Z: the paper's gains, exactly; the result is offered again.
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  spin(50);
  CHECK(controllerJson(w.scenario().controller) == controllerJson(paper));
  CHECK(w.scenario().controller.rho == paper.rho);
  CHECK(w.scenario().controller.Mbar == paper.Mbar);
  CHECK_FALSE(panel->applied());
  CHECK_FALSE(panel->stale());
  CHECK(panel->applyButton()->isEnabled());

  // An edit of the setup after the tuning: the result is stale, Apply is not offered.
  click(panel->backButton());
  CHECK_FALSE(w.controllerPanel()->tunePageShown());
  auto* k = qobject_cast<QLineEdit*>(w.controllerPanel()->controllerForm()->editor("k"));
  REQUIRE(k);
  typeInto(k, "2.5");
  CHECK(w.scenario().controller.k == 2.5);
  CHECK(panel->stale());
  CHECK_FALSE(panel->applyButton()->isEnabled());
  CHECK(panel->staleText()->text().startsWith("Stale"));
}

TEST_CASE("Cancel stops the tuning within a fraction of a second with the best set so far",
          "[tune_panel]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  w.setDuration_s(20.0);
  TunePanel* panel = openTunePage(w);
  // A target no set reaches: the search would use the whole budget (minutes).
  typeInto(panel->targetEdit(), "0.0001");
  typeInto(panel->budgetBox(), "5000");
  const std::string before = controllerJson(w.scenario().controller);
  click(panel->startButton());
  REQUIRE(waitUntil([&] { return panel->runner()->progress().candidates >= 3; }, 60000));
  CHECK(panel->progressText()->text().contains("best so far"));
  QElapsedTimer clock;
  clock.start();
  click(panel->cancelButton());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 5000));
  const qint64 cancel_ms = clock.elapsed();
  WARN("tuning: finished " << cancel_ms << " ms after Cancel");
  CHECK(cancel_ms < 500);
  REQUIRE(panel->shown());
  const TuneResult& r = panel->shown()->result;
  CHECK(r.cancelled);
  CHECK(r.candidates >= 3);
  CHECK(r.candidates < 5000);
  CHECK(panel->progressText()->text().startsWith("Cancelled after"));
  CHECK(panel->messageText()->text().size() > 0);
  CHECK(panel->constraintTable()->rowCount() == static_cast<int>(r.constraints.size()));
  // The best set so far is drawn and offered only if it passes every check; nothing changed.
  // It is not called tuned (issue 23 item 7).
  CHECK(overlayLabels(w).contains(QString("best set so far (tuning cancelled)")));
  CHECK_FALSE(overlayLabels(w).contains(kTunedLabel));
  CHECK(panel->applyButton()->isEnabled() == r.passes);
  CHECK(controllerJson(w.scenario().controller) == before);
  CHECK(panel->startButton()->isEnabled());  // a new tuning may start
}

TEST_CASE("a bad box or target is refused with a message before anything starts", "[tune_panel]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  TunePanel* panel = smallTuning(w, 5);
  TuneBoxEditor* box = panel->boxEditor();
  const std::string before = controllerJson(w.scenario().controller);

  typeInto(box->lowEdit("rho"), "10");
  typeInto(box->highEdit("rho"), "1");
  click(panel->startButton());
  CHECK_FALSE(panel->runner()->busy());
  CHECK(panel->refusalText()->isVisible());
  CHECK(panel->refusalText()->text().contains("low bound (10) must be below the high bound (1)"));
  CHECK_FALSE(panel->shown());

  typeInto(box->highEdit("rho"), "abc");
  click(panel->startButton());
  CHECK_FALSE(panel->runner()->busy());
  CHECK(panel->refusalText()->text().contains("high bound must be a number"));

  // A log-scaled bound at 0.
  typeInto(box->lowEdit("rho"), "0");
  typeInto(box->highEdit("rho"), "100");
  click(panel->startButton());
  CHECK_FALSE(panel->runner()->busy());
  CHECK(panel->refusalText()->text().contains("log scale"));

  // Every parameter unticked: an empty box.
  click(panel->resetBoxButton());
  for (const QString& key : box->keys()) click(box->tunedCheck(key));
  click(panel->startButton());
  CHECK_FALSE(panel->runner()->busy());
  CHECK(panel->refusalText()->text().contains("Nothing is ticked"));

  // A target of 0.
  click(panel->resetBoxButton());
  typeInto(panel->targetEdit(), "0");
  click(panel->startButton());
  CHECK_FALSE(panel->runner()->busy());
  CHECK(panel->refusalText()->text().contains("target"));
  CHECK_FALSE(panel->shown());
  CHECK(controllerJson(w.scenario().controller) == before);

  // Fixed: it starts, and the refusal goes.
  typeInto(panel->targetEdit(), "0,25");  // a decimal comma, as in every field
  click(panel->startButton());
  CHECK(panel->runner()->busy());
  CHECK_FALSE(panel->refusalText()->isVisible());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 60000));
  CHECK(panel->shown());
}

TEST_CASE("an invalid or continuous setup keeps Start disabled, in words", "[tune_panel]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  TunePanel* panel = openTunePage(w);
  CHECK(panel->startButton()->isEnabled());
  w.setContinuous(true);
  CHECK_FALSE(panel->startButton()->isEnabled());
  CHECK(panel->refusalText()->text().contains("continuous"));
  w.setContinuous(false);
  CHECK(panel->startButton()->isEnabled());
  CHECK_FALSE(panel->refusalText()->isVisible());
}

TEST_CASE("a device switched on after Apply: the tuning no longer applies, tune again with it",
          "[tune_panel]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  TunePanel* panel = smallTuning(w, 10);
  auto* notice = w.findChild<TuningDeviceNotice*>();
  REQUIRE(notice);
  click(panel->startButton());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 60000));
  REQUIRE(panel->shown());
  REQUIRE(panel->shown()->result.passes);
  click(panel->applyButton());
  spin(50);
  REQUIRE(panel->applied());
  CHECK(notice->isHidden());  // tuned with the device the setup has

  // The Patient tab's Device choice, with the keyboard: the typical device.
  auto* device = w.findChild<DevicePresetBox*>();
  REQUIRE(device);
  QComboBox* combo = device->combo();
  w.showTab("patient");
  REQUIRE(waitUntil([&] { return combo->isVisible(); }, 2000));
  combo->setFocus();
  QTest::keyClick(combo, Qt::Key_Down);
  REQUIRE(combo->currentText() == "Typical device");
  spin(20);
  // Said where the user is (the notice strip above the charts), and on the Tune page.
  REQUIRE(notice->isVisible());
  const QString words = notice->text();
  INFO(words.toStdString());
  CHECK(words.contains("The tuning no longer applies"));
  CHECK(words.contains("tuned with Ideal (the paper)"));
  CHECK(words.contains("now has Typical device"));
  CHECK(panel->stale());
  CHECK(panel->staleText()->text().startsWith("Stale: the device changed after this tuning"));
  CHECK_FALSE(panel->applyButton()->isEnabled());

  // "Tune again with this device": the Tune page opens and tunes the setup with the device.
  click(notice->tuneAgainButton());
  CHECK(w.controllerPanel()->tunePageShown());
  CHECK(panel->isVisible());
  CHECK(panel->runner()->busy());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 120000));
  REQUIRE(panel->shown());
  CHECK(sameDevice(panel->shown()->base, w.scenario()));
  CHECK(deviceName(panel->shown()->base) == "Typical device");
  CHECK(notice->isHidden());
  CHECK_FALSE(panel->stale());
}

TEST_CASE("a tuning that stops before its budget says so and why", "[tune_panel]") {
  test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  TunePanel* panel = smallTuning(w, 600);
  typeInto(panel->targetEdit(), "50");  // any passing set meets it: the search stops at once
  click(panel->startButton());
  REQUIRE(waitUntil([&] { return !panel->runner()->busy(); }, 120000));
  REQUIRE(panel->shown());
  const TuneResult& r = panel->shown()->result;
  REQUIRE(r.candidates < 600);
  CHECK(panel->progressBar()->value() == panel->progressBar()->maximum());  // full, not 3 of 600
  CHECK(panel->progressBar()->text().contains("stopped early"));
  CHECK(panel->progressText()->text().startsWith("Stopped early ("));
  if (r.stopped_because == "target")
    CHECK(panel->progressText()->text().contains("the target error was reached"));
}

TEST_CASE("the variation choice lists identified uncertainty only for an identified profile",
          "[tune_panel]") {
  test::ShownWindow s(QSize(1024, 700));
  MainWindow& w = s.window;
  TunePanel* panel = openTunePage(w);
  QComboBox* choice = panel->variationChoice();
  CHECK(choice->findData("identified-uncertainty") < 0);
  CHECK(choice->currentData().toString() == "table-uncertainty");
  CHECK(choice->itemData(choice->count() - 1).toString() == "none");

  test::selectIdentifiedAdult(w, s.dir);
  QString why;
  const int identified = choice->findData("identified-uncertainty");
  REQUIRE(identified >= 0);
  CHECK(choice->currentData().toString() == "table-uncertainty");  // the choice is kept
  choice->setCurrentIndex(identified);
  QStringList problems;
  CHECK(panel->options(&problems).variations == "identified-uncertainty");
  CHECK(problems.isEmpty());

  REQUIRE(w.selectProfile("reference-adult", &why));
  CHECK(choice->findData("identified-uncertainty") < 0);
  CHECK(choice->currentData().toString() == "table-uncertainty");
}
