// The emergency stop as a user reaches it: the real Esc and F12 keys pressed on the window (also
// while typing in a gain field) and a mouse click on the tool bar's STOP button, each during a
// live run. Each must end the run at once as an emergency stop: engine thread joined, state
// Stopped, a zero-current row at the stop time, the notice shown. (The action's own behaviour is
// covered in safety_test.cpp; this file checks that the inputs reach it.)
#include <catch2/catch.hpp>

#include <QAbstractSpinBox>
#include <QAction>
#include <QLineEdit>
#include <QTest>
#include <QToolButton>
#include <functional>

#include "ui/run/engine_bridge.h"
#include "ui/run/run_history.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using test::waitUntil;

namespace {

// Starts a continuous real-time run in an active window, lets it run 0.3 s of simulated time,
// applies `press` and checks that it was an emergency stop, triggered exactly once.
void checkStopsTheRun(const std::function<void(MainWindow&)>& press) {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  w.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&w, 5000));
  w.setContinuous(true);
  w.setSpeedFactor(1.0);
  int triggered = 0;
  QObject::connect(w.stopAction(), &QAction::triggered, [&] { ++triggered; });
  w.startAction()->trigger();
  REQUIRE(waitUntil([&] { return w.history().endTime_s() > 0.3; }, 10000));
  REQUIRE(w.bridge().runActive());
  REQUIRE(w.runNoticeText().isEmpty());

  press(w);

  // Synchronous: the stop joins the engine thread before the key or click returns.
  CHECK(triggered == 1);
  REQUIRE(w.bridge().state() == EngineBridge::State::Stopped);
  CHECK_FALSE(w.bridge().threadJoinable());
  CHECK(w.bridge().emergencyStopped());
  const double t_stop = w.bridge().simTime_s();
  CHECK(w.runNoticeText() ==
        QString("Emergency stop at t = %1 s: motor current set to 0 A").arg(t_stop, 0, 'f', 3));
  const auto last = w.history().valueAt(t_stop + 1.0);
  REQUIRE(last);
  CHECK(last->t_s == t_stop);
  CHECK(last->values[channelIndex(Signal::Current)] == 0.0f);
  w.close();
}

}  // namespace

TEST_CASE("Esc pressed on the window is an emergency stop", "[stop_keys]") {
  checkStopsTheRun([](MainWindow& w) { QTest::keyClick(&w, Qt::Key_Escape); });
}

TEST_CASE("F12 pressed on the window is an emergency stop", "[stop_keys]") {
  checkStopsTheRun([](MainWindow& w) { QTest::keyClick(&w, Qt::Key_F12); });
}

TEST_CASE("Esc stops the run while the user is typing in a gain field", "[stop_keys]") {
  // Focus in a number field of the controller panel (a therapist editing a gain mid-run): the
  // field must not swallow Esc.
  checkStopsTheRun([](MainWindow& w) {
    QWidget* field = nullptr;
    for (auto* spin : w.findChildren<QAbstractSpinBox*>()) {
      if (spin->isVisible() && spin->isEnabled()) {
        field = spin;
        break;
      }
    }
    if (!field) {
      for (auto* edit : w.findChildren<QLineEdit*>()) {
        if (edit->isVisible() && edit->isEnabled() && !edit->isReadOnly()) {
          field = edit;
          break;
        }
      }
    }
    REQUIRE(field);
    field->setFocus(Qt::OtherFocusReason);
    REQUIRE(waitUntil([&] { return field->hasFocus(); }, 2000));
    QTest::keyClick(field, Qt::Key_Escape);
  });
}

TEST_CASE("a mouse click on the tool bar's STOP button is an emergency stop", "[stop_keys]") {
  checkStopsTheRun([](MainWindow& w) {
    auto* button = w.findChild<QToolButton*>("emergencyStop");
    REQUIRE(button);
    REQUIRE(button->isVisible());
    REQUIRE(button->isEnabled());
    QTest::mouseClick(button, Qt::LeftButton, Qt::NoModifier, button->rect().center());
  });
}
