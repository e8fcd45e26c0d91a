// The leg view's data (ui/leg/leg_scene.h): a scenario's scene (stops, the exercise's range after
// the approach, the drive), and a pose from an engine row and from the charts' store.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "engine/model/plant.h"
#include "ui/leg/leg_scene.h"
#include "ui_test_support.h"

using namespace kjosim;
using namespace kjosim::ui;

namespace {
constexpr double kDeg = 0.017453292519943295769;
}

TEST_CASE("a scenario's leg scene: its stops, drive and the exercise's range", "[leg]") {
  Scenario sc = test::defaultScenario();  // the paper sinusoid 45° ± 30°
  const LegScene scene = legScene(sc);
  const PlantParameters plant = derivePlant(sc.profile);
  CHECK(scene.theta_min_rad == plant.theta_min_rad);
  CHECK(scene.theta_max_rad == plant.theta_max_rad);
  CHECK(scene.i_max_A == sc.profile.drive.i_max_A);
  CHECK(scene.km_Nm_per_A == plant.km_Nm_per_A);
  CHECK(scene.leg.shank_m == plant.shank_length_m);
  REQUIRE(scene.exercise_min_rad);
  REQUIRE(scene.exercise_max_rad);
  // Sampled every 10 ms: a turning point of a 0.16 Hz sine is missed by far under 0.01°.
  CHECK(*scene.exercise_min_rad == Approx(15.0 * kDeg).margin(0.01 * kDeg));
  CHECK(*scene.exercise_max_rad == Approx(75.0 * kDeg).margin(0.01 * kDeg));

  // With the approach from the rest angle (90°) the range is still the exercise's: the
  // approach's 90° is not part of it.
  sc.run.start = StartMode::Approach;
  sc.profile.patient.rest_angle_deg = 90.0;
  const LegScene approach = legScene(sc);
  REQUIRE(approach.exercise_max_rad);
  CHECK(*approach.exercise_max_rad == Approx(75.0 * kDeg).margin(0.01 * kDeg));
}

TEST_CASE("the signal table is searched by column name; τext comes from its row", "[leg]") {
  REQUIRE(signalByColumn("theta_rad") != nullptr);
  CHECK(signalByColumn("theta_rad")->key == Signal::Angle);
  CHECK(signalByColumn("tau_k_Nm")->key == Signal::HumanTorque);
  CHECK(signalByColumn("theta") == nullptr);
  CHECK(signalByColumn("no_such_column") == nullptr);
  if (const SignalSpec* ext = externalTorqueSignal()) {
    CHECK(std::string(ext->column) == "tau_ext_Nm");
  }
}

TEST_CASE("a pose from an engine row and from the charts' store", "[leg]") {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 1.0;
  const LegScene scene = legScene(sc);
  Simulation sim(sc);
  RunHistory history;
  Sample last{};
  while (sim.advance()) {
    last = sim.sample();
    history.append(last);
  }
  const LegPose row = legPose(last);
  CHECK(row.t_s == last.t_s);
  CHECK(row.theta_rad == last.theta_rad);
  REQUIRE(row.theta_d_rad);
  CHECK(*row.theta_d_rad == last.theta_d_rad);
  CHECK(row.current_A == last.current_A);
  CHECK(row.human_torque_Nm == last.human_torque_Nm);
  CHECK(row.stop_contact == last.stop_contact);
  CHECK(!row.drive_off);
  const SignalSpec* ext = externalTorqueSignal();
  CHECK(row.external_torque_Nm == (ext ? ext->read(last) : 0.0));

  // The store holds floats in degrees: the pose has them back in radians.
  const auto value = history.valueAt(last.t_s);
  REQUIRE(value);
  const LegPose stored = legPose(*value, scene, std::nullopt);
  CHECK(stored.t_s == last.t_s);
  CHECK(stored.theta_rad == Approx(last.theta_rad).margin(1e-6));
  CHECK(*stored.theta_d_rad == Approx(last.theta_d_rad).margin(1e-6));
  CHECK(stored.current_A == Approx(last.current_A).margin(1e-5));
  CHECK(stored.human_torque_Nm == Approx(last.human_torque_Nm).margin(1e-5));
  CHECK(!stored.stop_contact);
  CHECK(!stored.drive_off);
  // The drive is off from the emergency stop's time on.
  CHECK(legPose(*value, scene, last.t_s).drive_off);
  CHECK(!legPose(*value, scene, last.t_s + 1e-3).drive_off);

  // Past a stop: contact, from the angle alone (the store has no contact channel).
  Sample beyond = last;
  beyond.theta_rad = scene.theta_max_rad + 0.05;
  RunHistory past;
  past.append(beyond);
  CHECK(legPose(*past.valueAt(beyond.t_s), scene, std::nullopt).stop_contact);
  beyond.theta_rad = scene.theta_min_rad - 0.05;
  past.clear();
  past.append(beyond);
  CHECK(legPose(*past.valueAt(beyond.t_s), scene, std::nullopt).stop_contact);
}
