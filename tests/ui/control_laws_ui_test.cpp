// The fourth control law, PD + gravity comp., picked as a user picks it: in the controller
// panel (only its own rows show) and in Compare (as the comparison controller, its column in the
// table). Both lists come from the table of control laws.
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <catch2/catch.hpp>

#include "engine/control/control_law.h"
#include "ui/run/charts_panel.h"
#include "ui/run/compare.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::runEnded;
using test::waitUntil;

namespace {

/// Opens the drop-down with the mouse and picks the item `token` with the arrow keys and Enter.
void pickWithKeys(QComboBox* box, const QString& token) {
  const int target = box->findData(token);
  REQUIRE(target >= 0);
  QTest::mouseClick(box, Qt::LeftButton);
  REQUIRE(waitUntil([&] { return box->view()->isVisible(); }, 2000));
  QWidget* view = box->view();
  QTest::keyClick(view, Qt::Key_Home);
  for (int i = 0; i < target; ++i) QTest::keyClick(view, Qt::Key_Down);
  QTest::keyClick(view, Qt::Key_Return);
  REQUIRE(waitUntil([&] { return !box->view()->isVisible(); }, 2000));
  REQUIRE(box->currentData().toString() == token);
}

bool rowShown(FieldForm* form, const char* key) {
  QWidget* editor = form->editor(key);
  REQUIRE(editor != nullptr);
  return editor->isVisibleTo(form);
}

}  // namespace

TEST_CASE("picking PD in the controller panel shows only its rows", "[control_laws_ui]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1024, 700);
  w.show();
  REQUIRE(w.showTab("controller"));
  ControllerPanel* panel = w.controllerPanel();
  FieldForm* form = panel->controllerForm();
  auto* type = qobject_cast<QComboBox*>(form->editor("type"));
  REQUIRE(type != nullptr);
  // One item per law of the table, with its choice label.
  REQUIRE(type->count() == static_cast<int>(controlLaws().size()));
  CHECK(type->itemText(type->findData("pd")) == "PD + gravity comp.  (commercial baseline)");
  CHECK_FALSE(rowShown(form, "Kp"));  // a sliding-mode law is chosen
  CHECK(rowShown(form, "rho"));

  pickWithKeys(type, "pd");
  CHECK(w.scenario().controller.type == ControllerType::Pd);
  CHECK(rowShown(form, "Kp"));
  CHECK(rowShown(form, "Kd"));
  for (const char* sliding :
       {"rho", "k", "alpha", "Mbar", "lambda", "beta", "eta", "mu", "gamma", "chi_n", "phi",
        "switching", "regressor", "psi0", "itsmc_error_floor_rad", "sign_smoothing_rad_s"}) {
    CAPTURE(sliding);
    CHECK_FALSE(rowShown(form, sliding));
  }
  // The Lemma 1 bound does not apply; the panel says so.
  REQUIRE(waitUntil([&] { return panel->tsBoundText().contains("n/a"); }, 5000));
  CHECK(panel->tsBoundText().contains("sliding-mode laws"));

  // A gain typed into Kp reaches the scenario.
  auto* kp = qobject_cast<QLineEdit*>(form->editor("Kp"));
  REQUIRE(kp != nullptr);
  QTest::mouseDClick(kp, Qt::LeftButton);
  QTest::keyClick(kp, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(kp, "75");
  QTest::keyClick(kp, Qt::Key_Return);
  CHECK(w.scenario().controller.Kp == 75.0);

  pickWithKeys(type, "itsmc");
  CHECK_FALSE(rowShown(form, "Kp"));
  CHECK(rowShown(form, "alpha"));
  CHECK(rowShown(form, "itsmc_error_floor_rad"));
  CHECK_FALSE(rowShown(form, "beta"));
}

TEST_CASE("PD + gravity comp. as the comparison controller in Compare", "[control_laws_ui]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1024, 700);
  w.show();
  REQUIRE(w.showTab("compare"));
  w.setSpeedFactor(0.0);  // max speed
  w.startAction()->trigger();
  REQUIRE(waitUntil([&] { return runEnded(w); }, 60000));
  ComparePanel* panel = w.comparePanel();
  QComboBox* choice = panel->controllerChoice();
  REQUIRE(choice->count() == static_cast<int>(controlLaws().size()));
  CHECK(panel->switchingChoice()->isEnabled());

  pickWithKeys(choice, "pd");
  CHECK_FALSE(panel->switchingChoice()->isEnabled());  // PD has no switching function
  QString label;
  QObject::connect(&w, &MainWindow::comparisonFinished, &w, [&](const QString& l) { label = l; });
  REQUIRE(waitUntil([&] { return panel->addButton()->isEnabled(); }, 10000));
  QTest::mouseClick(panel->addButton(), Qt::LeftButton);
  REQUIRE(waitUntil([&] { return !label.isEmpty(); }, 30000));
  CHECK(label == "PD + gravity comp.");
  QTableWidget* table = panel->table();
  REQUIRE(table->columnCount() == 2);
  CHECK(table->horizontalHeaderItem(0)->text().startsWith("FFOASMC"));
  CHECK(table->horizontalHeaderItem(1)->text() == "PD + gravity comp.");
  // Its metrics are the headless run's: same scenario with the PD law.
  Scenario pd = w.bridge().scenario();
  pd.controller.type = ControllerType::Pd;
  Simulation sim(pd);
  while (sim.advance()) {
  }
  const QString verdict = table->item(0, 1)->text();
  CHECK(verdict.contains(sim.metrics().verdict.level == VerdictLevel::Ok ? "OK" : "Caution"));
}

TEST_CASE("STA in Compare: listed from the table, no switching choice, its own line colour",
          "[control_laws_ui]") {
  ComparePanel panel;
  QComboBox* choice = panel.controllerChoice();
  REQUIRE(choice->count() == static_cast<int>(controlLaws().size()));
  const int sta = choice->findData("sta");
  REQUIRE(sta >= 0);
  // Its name in the box, its words on hover (whole, a longer language's were cut in the box).
  CHECK(choice->itemText(sta) == "STA");
  CHECK(choice->itemData(sta, Qt::ToolTipRole).toString() ==
        "STA  super-twisting (2nd-order sliding mode)");
  choice->setCurrentIndex(sta);
  CHECK_FALSE(panel.switchingChoice()->isEnabled());  // STA has no switching function
  // The overlay's colour is the row's; the label "STA" (controllerLabel) carries no switching.
  ControllerParams p;
  p.type = ControllerType::Sta;
  CHECK(controllerLabel(p) == "STA");
  CHECK(overlayLineWords(controllerLabel(p)) == "dark yellow, dashed");
  CHECK(overlayLineWords("ITSMC, sign") == "reddish purple, dotted");
  CHECK(overlayLineWords("PD + gravity comp.") == "vermillion, dashed");
}
