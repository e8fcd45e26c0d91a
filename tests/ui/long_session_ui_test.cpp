// The long-session warning (issue 14, part 4; ui/run/long_session_notice.h): shown
// for a continuous session with the paper's decaying pseudo-sign, with the chattering of the first
// and the latest 10 s while it runs; its button sets the χ floor as an undoable edit before a run
// and as a live change during one. Driven with real clicks and keys.
#include <QCheckBox>
#include <QLineEdit>
#include <QPushButton>
#include <QStyle>
#include <QStyleOptionButton>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>

#include "ui/run/long_session_notice.h"
#include "ui/setup/controller_panel.h"
#include "ui/setup/edit_history.h"
#include "ui/setup/field_form.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;
using namespace kjosim::ui::test;

namespace {
/// By its name: on a narrow window the tool bar's most compact form shows the box without words.
QCheckBox* continuousBox(MainWindow& w) {
  auto* box = w.findChild<QCheckBox*>("continuousRun");
  if (!box) FAIL("no Continuous box");
  return box;
}

/// A click on the box's square, where a user clicks when the box shows no words.
void clickBox(QCheckBox* box) {
  QStyleOptionButton option;
  option.initFrom(box);
  const QRect square = box->style()->subElementRect(QStyle::SE_CheckBoxIndicator, &option, box);
  QTest::mouseClick(box, Qt::LeftButton, {}, square.center());
}
}  // namespace

TEST_CASE("ChatteringWindows: total variation per second of the first and the latest 10 s",
          "[long_session_ui]") {
  // Rows of a 40 s default run; the expectation sums |i(n+1) - i(n)| directly.
  Scenario sc = defaultScenario();
  sc.run.duration_s = 40.0;
  Simulation sim(sc);
  std::vector<Sample> rows;
  while (sim.advance()) rows.push_back(sim.sample());
  ChatteringWindows w(10);
  double first = 0.0, latest = 0.0;
  for (std::size_t n = 0; n < rows.size(); ++n) {
    w.add(rows[n].t_s, rows[n].current_A);
    if (n == 0) continue;
    const double d = std::fabs(rows[n].current_A - rows[n - 1].current_A);
    const double t_pair = rows[n - 1].t_s;  // a pair belongs to the second of its first row
    if (t_pair < 10.0 - 1e-9) first += d;
    if (t_pair >= 29.0 - 1e-9 && t_pair < 39.0 - 1e-9) latest += d;
  }
  // At t = 40 s the seconds 0..39 are closed... except the one being filled (39..40).
  REQUIRE(w.first_A_per_s());
  REQUIRE(w.latest_A_per_s());
  CHECK(*w.first_A_per_s() == Approx(first / 10.0).epsilon(1e-12));
  CHECK(*w.latest_A_per_s() == Approx(latest / 10.0).epsilon(1e-12));
  CHECK(*w.latest_A_per_s() > 2.0 * *w.first_A_per_s());  // the paper's chi(t) fades
  // A new run (time back to 0) starts over.
  w.add(0.0, 0.0);
  CHECK_FALSE(w.first_A_per_s());
}

TEST_CASE("the notice before a run: shown for a continuous pseudo-sign session, fixed and undone",
          "[long_session_ui]") {
  ShownWindow shown;
  MainWindow& window = shown.window;
  auto* notice = window.findChild<LongSessionNotice*>();
  REQUIRE(notice != nullptr);
  CHECK(notice->isHidden());  // a 20 s run: the paper's scenario, no warning
  QCheckBox* continuous = continuousBox(window);
  clickBox(continuous);
  REQUIRE(continuous->isChecked());
  REQUIRE(waitUntil([&] { return !notice->isHidden(); }, 2000));
  CHECK(notice->text().contains("chatters more the longer it runs"));
  // The history merges edits until a field is confirmed; a checkbox toggle is not such a
  // confirmation, so seal it here: the fix below is then an undo step of its own.
  window.editHistory()->flush();
  window.editHistory()->seal();

  // One click: the χ floor is typed into the Controller tab.
  FieldForm* form = window.controllerPanel()->controllerForm();
  QTest::mouseClick(notice->fixButton(), Qt::LeftButton);
  CHECK(form->text("chi_min") == "0.01");
  CHECK(window.scenario().controller.chi_min == 0.01);
  CHECK(waitUntil([&] { return notice->isHidden(); }, 2000));
  // Edit > Undo (Ctrl+Z) takes it back, and the warning returns.
  window.activateWindow();  // a shortcut reaches only the active window (offscreen: not at once)
  REQUIRE(QTest::qWaitForWindowActive(&window));
  window.editHistory()->flush();
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  CHECK(waitUntil([&] { return form->text("chi_min") == "0"; }, 2000));
  CHECK(window.scenario().controller.chi_min == 0.0);
  CHECK(waitUntil([&] { return !notice->isHidden(); }, 2000));
  // Another switching function keeps its boundary layer: no warning.
  auto* tanh = qobject_cast<QWidget*>(form->editor("switching"));
  REQUIRE(tanh != nullptr);
  form->setText("switching", "tanh");
  CHECK(waitUntil([&] { return notice->isHidden(); }, 2000));
}

TEST_CASE("the notice during a run: the growing chattering, then the live fix",
          "[long_session_ui]") {
  ShownWindow shown;
  MainWindow& window = shown.window;
  auto* notice = window.findChild<LongSessionNotice*>();
  REQUIRE(notice != nullptr);
  clickBox(continuousBox(window));
  window.setSpeedFactor(0.0);  // max
  window.startRun();
  REQUIRE(waitUntil([&] { return !window.history().empty(); }, 10000));
  // The first figures come once 10 s of the session are in.
  REQUIRE(waitUntil([&] { return window.history().endTime_s() > 60.0; }, 60000));
  const auto first = notice->chattering().first_A_per_s();
  const auto latest = notice->chattering().latest_A_per_s();
  REQUIRE(first);
  REQUIRE(latest);
  CAPTURE(*first, *latest, notice->text().toStdString());
  CHECK(*latest > 3.0 * *first);  // grows: the pseudo-sign is becoming the sign
  CHECK(notice->text().contains(QString("first 10 s %1 A/s").arg(*first, 0, 'f', 1)) ==
        (notice->text().contains("first 10 s")));
  CHECK(notice->text().contains("last 10 s"));

  QTest::mouseClick(notice->fixButton(), Qt::LeftButton);
  // Applied to the running session at once (a live change, recorded with the run).
  REQUIRE(waitUntil(
      [&] {
        for (const auto& c : window.bridge().appliedChanges()) {
          if (c.name == "chi_min" && c.value == 0.01) return true;
        }
        return false;
      },
      5000));
  CHECK(waitUntil([&] { return notice->isHidden(); }, 2000));
  window.emergencyStop();
  REQUIRE(waitUntil([&] { return runEnded(window); }, 10000));
}
