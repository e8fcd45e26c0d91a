// Issue 26's chain through the GUI, every step by the real widgets: identify the patient from a
// device recording (Patient tab, "Identify from a recording…", Fit, Use for this patient),
// rehearse over what is known (the Rehearse tab's "identified uncertainty"), tune for it (the
// Controller tab's tuning with that variation set, Apply), and the clinic report (File > Export
// report…) that carries the identification and the tuning.
#include <catch2/catch.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include "identify_support.h"
#include "report_test_support.h"
#include "ui/rehearse/rehearse_panel.h"
#include "ui/rehearse/study_runner.h"
#include "ui/report/report_identification.h"
#include "ui/setup/controller_panel.h"
#include "ui/tune/tune_panel.h"
#include "ui/tune/tune_runner.h"

using namespace kjosim;
using namespace kjosim::ui;
using ui::test::waitUntil;

namespace {

/// Clicks the setup tab whose title contains `title`.
void clickTab(MainWindow& w, const QString& title) {
  auto* tabs = w.findChild<QTabWidget*>("setupTabs");
  REQUIRE(tabs);
  QTabBar* bar = tabs->tabBar();
  int index = -1;
  for (int i = 0; i < bar->count(); ++i) {
    if (bar->tabText(i).contains(title)) index = i;
  }
  REQUIRE(index >= 0);
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(index).center());
}

void typeInto(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Tab);
  QCoreApplication::processEvents();
}

}  // namespace

TEST_CASE("identify, use, rehearse over the identified uncertainty, tune, report: by the widgets",
          "[identify_chain]") {
  ui::test::ShownWindow s(QSize(1280, 800));
  MainWindow& w = s.window;
  REQUIRE(QTest::qWaitForWindowExposed(&w));
  w.setDuration_s(4.0);  // the paper sinusoid, short enough for a tuning of a few candidates

  // 1. Identify: the recording of the bundled identification session (the reference adult with
  // the typical device), fitted and used for this patient.
  IdentifyDialog* dialog = ui::test::openIdentifyDialog(w);
  ui::test::typeRecordingPath(dialog, QString::fromStdString(ui::test::identificationRecording()));
  ui::test::clickFit(dialog);
  REQUIRE(dialog->identified());
  ui::test::checkRecovered(ui::test::shownEstimates(dialog),
                           ui::test::identificationSession().profile);
  QTest::mouseClick(dialog->findChild<QPushButton*>("identifyUse"), Qt::LeftButton);
  ui::test::spin(50);
  REQUIRE(w.scenario().profile.identification);
  const IdentificationRecord record = *w.scenario().profile.identification;
  dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Close)->click();

  // 2. Rehearse over what is known: the preset is offered for the identified profile.
  clickTab(w, "Rehearse");
  auto* rehearse = w.findChild<RehearsePanel*>();
  REQUIRE(rehearse);
  REQUIRE(waitUntil([&] { return rehearse->isVisible(); }, 2000));
  ui::test::chooseInCombo(rehearse->presetChoice(),
                          rehearse->presetChoice()->findData("identified-uncertainty"));
  typeInto(rehearse->membersBox(), "12");
  REQUIRE(rehearse->membersBox()->value() == 12);
  const PreparedStudy prepared = rehearse->prepared();
  REQUIRE(prepared.study);
  REQUIRE(prepared.study->variations.size() == 4);
  CHECK(prepared.study->variations[0].field == "overrides.inertia_kgm2");
  CHECK(prepared.study->variations[0].low == Approx(record.inertia_kgm2.low));
  CHECK(prepared.study->variations[0].high == Approx(record.inertia_kgm2.high));
  REQUIRE(waitUntil([&] { return rehearse->runButton()->isEnabled(); }, 5000));
  QTest::mouseClick(rehearse->runButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return rehearse->shown() && !rehearse->runner()->busy(); }, 120000));
  CHECK_FALSE(rehearse->stale());
  CHECK_FALSE(rehearse->verdictText()->text().isEmpty());

  // 3. Tune for it: the Controller tab's tuning, each candidate also checked on the identified
  // variations; Apply.
  clickTab(w, "Controller");
  ControllerPanel* controller = w.controllerPanel();
  REQUIRE(waitUntil([&] { return controller->isVisible(); }, 2000));
  QTest::mouseClick(controller->tuneButton(), Qt::LeftButton);
  auto* tune = controller->findChild<TunePanel*>();
  REQUIRE(tune);
  REQUIRE(waitUntil([&] { return tune->isVisible(); }, 2000));
  typeInto(tune->budgetBox(), "10");
  QTest::mouseClick(tune->longSessionCheck(), Qt::LeftButton);
  REQUIRE_FALSE(tune->longSessionCheck()->isChecked());
  ui::test::chooseInCombo(tune->variationChoice(),
                          tune->variationChoice()->findData("identified-uncertainty"));
  QTest::mouseClick(tune->startButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return tune->shown() && !tune->runner()->busy(); }, 180000));
  const TuneResult tuned = tune->shown()->result;
  INFO(tuned.message);
  REQUIRE_FALSE(tuned.invalid);
  CHECK(tuned.variations == "identified-uncertainty");
  REQUIRE(tune->applyButton()->isEnabled());
  QTest::mouseClick(tune->applyButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return tune->applied(); }, 2000));
  CHECK(w.scenario().profile.identification);  // the patient is still the identified one

  // 4. The report: the identification and the tuning with its variation set.
  const QString pdf = s.dir.path() + "/chain.pdf";
  ui::test::answerFileDialog(pdf);
  w.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&w));
  QTest::keyClick(&w, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
  REQUIRE(waitUntil([&] { return QFileInfo::exists(pdf); }, 60000));
  const QString text = ui::test::pdfWords(pdf);
  CHECK(text.contains(identificationSectionTitle()));
  CHECK(text.contains(QString::fromStdString(record.recording_sha256)));
  CHECK(text.contains(QString::fromStdString(record.recording)));
  CHECK(text.contains("Tuning of the controller: before and after"));
  CHECK(text.contains("identified-uncertainty"));
}
