// The Patient tab's Device choice (ui/setup/device_preset_box.h): picking "Typical
// device" with the keyboard writes every setting of the preset into its field, Edit > Undo takes
// the whole preset back in one step, an edit away from it shows "Custom device", and a run locks
// the choice. Real key presses and clicks on the real widgets.
#include <QComboBox>
#include <QLineEdit>
#include <QMenu>
#include <QTest>
#include <QToolButton>
#include <catch2/catch.hpp>

#include "engine/run/device_presets.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/device_preset_box.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/field_form.h"
#include "ui/setup/trajectory_panel.h"
#include "ui/tune/tuning_device_notice.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {
/// Every setting of `token` holds in the window's scenario.
bool holds(MainWindow& w, const char* token) {
  for (const DeviceSetting& s : findDevicePreset(token)->settings) {
    if (scenarioFieldText(w.scenario(), s.path) != s.value) return false;
  }
  return true;
}
}  // namespace

TEST_CASE("Device: typical picked with the keyboard, undone in one step", "[device_preset_ui]") {
  ShownWindow shown;
  MainWindow& window = shown.window;
  REQUIRE(window.showTab("patient"));
  auto* box = window.findChild<DevicePresetBox*>();
  REQUIRE(box != nullptr);
  QComboBox* combo = box->combo();
  REQUIRE(combo->isVisible());
  CHECK(combo->currentText() == "Ideal (the paper)");
  CHECK(box->matchedToken() == "ideal");
  REQUIRE(holds(window, "ideal"));

  combo->setFocus();
  QTest::keyClick(combo, Qt::Key_Down);  // the next entry: Typical device (activated)
  REQUIRE(waitUntil([&] { return holds(window, "typical"); }, 2000));
  CHECK(combo->currentText() == "Typical device");
  CHECK(box->matchedToken() == "typical");
  CHECK(window.scenario().controller.chi_min == 0.01);
  CHECK(window.scenario().controller.adaptation_when_saturated == SaturatedAdaptation::Freeze);

  // One Ctrl+Z: every setting back to the ideal loop.
  window.editHistory()->flush();
  window.activateWindow();  // a shortcut reaches only the active window (offscreen: not at once)
  REQUIRE(QTest::qWaitForWindowActive(&window));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  REQUIRE(waitUntil([&] { return holds(window, "ideal"); }, 2000));
  CHECK(combo->currentText() == "Ideal (the paper)");
  // Redo brings the whole preset again.
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  REQUIRE(waitUntil([&] { return holds(window, "typical"); }, 2000));
}

TEST_CASE("Device: an edit away from the preset shows a custom device; a run locks it",
          "[device_preset_ui]") {
  ShownWindow shown;
  MainWindow& window = shown.window;
  REQUIRE(window.showTab("patient"));
  auto* box = window.findChild<DevicePresetBox*>();
  REQUIRE(box != nullptr);
  QComboBox* combo = box->combo();
  combo->setFocus();
  QTest::keyClick(combo, Qt::Key_Down);
  REQUIRE(waitUntil([&] { return box->matchedToken() == "typical"; }, 2000));

  // Type another χ floor into the Controller tab.
  REQUIRE(window.showTab("controller"));
  auto* chi =
      qobject_cast<QLineEdit*>(window.controllerPanel()->controllerForm()->editor("chi_min"));
  REQUIRE(chi != nullptr);
  QTest::mouseClick(chi, Qt::LeftButton);
  QTest::keyClick(chi, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(chi, "0.02");
  QTest::keyClick(chi, Qt::Key_Tab);
  REQUIRE(waitUntil([&] { return window.scenario().controller.chi_min == 0.02; }, 2000));
  CHECK(box->matchedToken().isEmpty());
  CHECK(combo->currentText() == "Custom device (edited)");

  // During a run the choice is locked with the profile; after it, free again.
  REQUIRE(window.showTab("patient"));
  window.setSpeedFactor(0.0);
  window.startRun();
  REQUIRE(waitUntil([&] { return !combo->isEnabled(); }, 5000));
  REQUIRE(waitUntil([&] { return runEnded(window); }, 30000));
  CHECK(waitUntil([&] { return combo->isEnabled(); }, 5000));
}

TEST_CASE("Device: picking an exercise keeps the device the user had", "[device_preset_ui]") {
  ShownWindow shown;
  MainWindow& window = shown.window;
  REQUIRE(window.showTab("exercise"));
  auto* box = window.findChild<DevicePresetBox*>();
  REQUIRE(box != nullptr);
  REQUIRE(box->combo()->currentText() == "Ideal (the paper)");
  QAction* pick = nullptr;
  for (QToolButton* b : window.trajectoryPanel()->findChildren<QToolButton*>()) {
    if (b->text() != "Examples") continue;
    for (QAction* a : b->menu()->actions())
      if (a->text().contains("Seated knee extension")) pick = a;
  }
  REQUIRE(pick != nullptr);
  pick->trigger();  // the Examples menu's entry, as clicked
  spin(20);
  // The exercise brings its own start (the approach): an exercise, not a device, choice.
  REQUIRE(window.scenario().run.start == StartMode::Approach);
  CHECK(box->combo()->currentText() == "Ideal (the paper)");
  CHECK(box->combo()->findText("Custom device (edited)") < 0);
  // The tuning's stale-device notice names the device by the same rule (it said "a custom
  // device" for this ideal loop on a seated exercise).
  CHECK(deviceName(window.scenario()) == "Ideal (the paper)");
  // The typical device on the same exercise is still the typical device.
  REQUIRE(window.showTab("patient"));
  box->combo()->setFocus();
  QTest::keyClick(box->combo(), Qt::Key_Down);
  REQUIRE(waitUntil([&] { return holds(window, "typical"); }, 2000));
  CHECK(box->combo()->currentText() == "Typical device");
  CHECK(deviceName(window.scenario()) == "Typical device");
}
