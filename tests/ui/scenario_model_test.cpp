// The scenario model: one edit typed into a real field is one checkScenario and one Ts-bound
// probe, the panels show the model's problems and bound, and loading a whole scenario is one
// check too. Also measures the time of a keystroke in Body mass (printed, not asserted: the
// machine is shared).
#include <QElapsedTimer>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <catch2/catch.hpp>
#include <cstdio>

#include "ui/setup/controller_panel.h"
#include "ui/setup/field_form.h"
#include "ui/setup/profile_panel.h"
#include "ui/setup/scenario_model.h"
#include "ui/window/main_window.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {

QLineEdit* bodyMass(MainWindow& w) {
  auto* e = qobject_cast<QLineEdit*>(w.profilePanel()->form()->editor("patient.body_mass_kg"));
  REQUIRE(e != nullptr);
  return e;
}

}  // namespace

TEST_CASE("one keystroke in Body mass is one check and one bound", "[scenario_model]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  REQUIRE(w.showTab("patient"));
  ScenarioModel* model = w.scenarioModel();
  REQUIRE(model->valid());
  QLineEdit* mass = bodyMass(w);
  QTest::mouseClick(mass, Qt::LeftButton);
  QTest::keyClick(mass, Qt::Key_End);
  QCoreApplication::processEvents();

  QTest::keyClick(mass, Qt::Key_Backspace);  // "70" -> "7": below the 10 kg minimum
  QCoreApplication::processEvents();
  REQUIRE_FALSE(model->valid());

  const ScenarioModel::Counts before = model->counts();
  QSignalSpy changed(model, &ScenarioModel::scenarioChanged);
  QTest::keyClick(mass, Qt::Key_5);  // "7" -> "75": valid again
  QCoreApplication::processEvents();
  const ScenarioModel::Counts after = model->counts();
  CHECK(after.checks - before.checks == 1);
  CHECK(after.bounds - before.bounds == 1);
  CHECK(after.updates - before.updates == 1);
  CHECK(changed.count() == 1);
  CHECK(model->scenario().profile.patient.body_mass_kg == 75.0);
  // The panel shows the model's bound and Start follows the model.
  REQUIRE(model->valid());
  CHECK(model->bound().bound_s.has_value());
  CHECK(w.startAction()->isEnabled());
  CHECK(w.scenario().profile.patient.body_mass_kg == 75.0);

  // An invalid value: one check, no bound probe, the problem named, Start disabled.
  const ScenarioModel::Counts valid_counts = model->counts();
  QTest::keyClick(mass, Qt::Key_5);  // "755" is above the 250 kg maximum
  QCoreApplication::processEvents();
  CHECK(model->counts().checks - valid_counts.checks == 1);
  CHECK(model->counts().bounds == valid_counts.bounds);
  REQUIRE_FALSE(model->valid());
  CHECK(model->problems().front().startsWith("profile.patient.body_mass_kg"));
  CHECK_FALSE(w.startAction()->isEnabled());
  CHECK(w.controllerPanel()->tsBoundText().contains("n/a"));
  QTest::keyClick(mass, Qt::Key_Backspace);
  QCoreApplication::processEvents();
  CHECK(model->valid());
  CHECK(w.startAction()->isEnabled());
}

TEST_CASE("loading a whole scenario into the panels is one check", "[scenario_model]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.show();
  ScenarioModel* model = w.scenarioModel();
  Scenario sc = test::defaultScenario();
  sc.profile.patient.body_mass_kg = 81.0;
  sc.controller.type = ControllerType::Itsmc;
  sc.run.duration_s = 7.5;
  const ScenarioModel::Counts before = model->counts();
  w.setScenario(sc, "test");
  CHECK(model->counts().checks - before.checks == 1);
  CHECK(model->counts().bounds - before.bounds == 1);
  CHECK(model->scenario().profile.patient.body_mass_kg == 81.0);
  CHECK(model->scenario().controller.type == ControllerType::Itsmc);
  CHECK(model->scenario().run.duration_s == 7.5);
  CHECK(model->bound().note == reachingTimeBound(model->scenario()).note);
}

TEST_CASE("the model alone: a batch is one check; problems split by panel", "[scenario_model]") {
  ScenarioModel model;
  Scenario sc = test::defaultScenario();
  {
    ScenarioModel::Batch batch(&model);
    model.setProfile(sc.profile, {});
    model.setTrajectory(sc.trajectory, {});
    model.setController(sc.controller, sc.run, {});
    model.setRunLength(sc.run.duration_s, false);
  }
  CHECK(model.counts().checks == 1);
  CHECK(model.counts().bounds == 1);
  CHECK(model.valid());
  // An exercise beyond the profile's range: a trajectory problem, shown by the exercise panel.
  TrajectorySpec far = sc.trajectory;
  far.amplitude_deg = 200.0;
  model.setTrajectory(far, {});
  CHECK(model.counts().checks == 2);
  CHECK(model.counts().bounds == 1);
  REQUIRE_FALSE(model.valid());
  CHECK_FALSE(model.inlineProblems().trajectory.empty());
  // A form problem hides the engine's problems of the same section (they judge a stale value).
  model.setTrajectory(far, {"amplitude_deg: not a number"});
  CHECK(model.problems().front() == "trajectory.amplitude_deg: not a number");
}

TEST_CASE("time of a keystroke in Body mass", "[scenario_model]") {
  QTemporaryDir dir;
  MainWindow w(test::windowOptions(dir));
  w.resize(1280, 800);
  w.show();
  REQUIRE(w.showTab("patient"));
  QLineEdit* mass = bodyMass(w);
  QTest::mouseClick(mass, Qt::LeftButton);
  QTest::keyClick(mass, Qt::Key_End);
  const long long checks_before = w.scenarioModel()->counts().checks;
  constexpr int kKeys = 200;
  QElapsedTimer clock;
  qint64 total_ns = 0;
  for (int i = 0; i < kKeys; ++i) {
    QCoreApplication::processEvents();
    clock.start();
    QTest::keyClick(mass, i % 2 ? Qt::Key_Backspace : Qt::Key_5);  // "705" / "70"
    QCoreApplication::processEvents();                             // the repaint of what changed
    total_ns += clock.nsecsElapsed();
  }
  CHECK(w.scenarioModel()->counts().checks - checks_before == kKeys);
  std::printf("scenario_model: %.3f ms per keystroke in Body mass (%d keystrokes)\n",
              static_cast<double>(total_ns) / 1e6 / kKeys, kKeys);
}
