// The external torque's pure functions (engine/model/external_torque.h): the drag spring's
// direction, damper and cap; the spasm pressed now against the profile's pulse; the effort's
// sign and its hold; the schedule's checks; and the cap's claim that a push of
// kMaxExternalTorque_Nm into a stop keeps the plant stable.
#include "engine/model/external_torque.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "test_support.h"

using namespace kjosim;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// The ankle at theta moved by d metres the way it goes when the knee flexes.
SagittalPoint alongFlexion(const LegGeometry& leg, double theta, double d_m) {
  const SagittalPoint a = anklePoint(leg, theta);
  return {a.x_m - d_m * std::sin(theta), a.y_m - d_m * std::cos(theta)};
}

std::string allProblems(const FieldProblems& problems) {
  std::string all;
  for (const FieldProblem& p : problems) all += p.str() + "\n";
  return all;
}
}  // namespace

TEST_CASE("the drag pulls the knee towards the pointer: + ahead in flexion, - behind",
          "[external_torque]") {
  const LegGeometry leg = legGeometry(test::referenceAdult());
  const DragSpring spring;
  for (double theta_deg : {5.0, 45.0, 90.0, 115.0}) {
    INFO("theta = " << theta_deg << " deg");
    const double theta = theta_deg * kDeg;
    const double ahead = dragTorque_Nm(spring, leg, alongFlexion(leg, theta, 0.1), theta, 0.0);
    const double behind = dragTorque_Nm(spring, leg, alongFlexion(leg, theta, -0.1), theta, 0.0);
    CHECK(ahead > 0.0);
    CHECK(behind < 0.0);
    // A 10 cm drag along the arc: k d l1 (the shank's lever), a few N m. Tolerance: rounding.
    CHECK(ahead == Approx(spring.stiffness_N_per_m * 0.1 * leg.shank_m).epsilon(1e-12));
    CHECK(ahead > 2.0);
    CHECK(ahead < 10.0);
    // On the knee-ankle line the spring only stretches the shank: no torque.
    const SagittalPoint a = anklePoint(leg, theta);
    CHECK(std::fabs(dragTorque_Nm(spring, leg, {1.3 * a.x_m, 1.3 * a.y_m}, theta, 0.0)) < 1e-12);
  }
}

TEST_CASE("the drag's damper opposes the knee's motion", "[external_torque]") {
  const LegGeometry leg = legGeometry(test::referenceAdult());
  const DragSpring spring;
  const double theta = 60.0 * kDeg;
  const SagittalPoint at_ankle = anklePoint(leg, theta);
  const double flexing = dragTorque_Nm(spring, leg, at_ankle, theta, 2.0);
  const double extending = dragTorque_Nm(spring, leg, at_ankle, theta, -2.0);
  CHECK(flexing < 0.0);
  CHECK(extending > 0.0);
  // -c l1^2 omega; tolerance: rounding of the products.
  CHECK(flexing ==
        Approx(-spring.damping_Ns_per_m * leg.shank_m * leg.shank_m * 2.0).epsilon(1e-12));
  CHECK(dragTorque_Nm(spring, leg, at_ankle, theta, 0.0) == 0.0);
}

TEST_CASE("the drag's torque is capped, and a point that is not a number pushes nothing",
          "[external_torque]") {
  const LegGeometry leg = legGeometry(test::referenceAdult());
  DragSpring spring;
  const double theta = 1.0;
  CHECK(dragTorque_Nm(spring, leg, alongFlexion(leg, theta, 50.0), theta, 0.0) == spring.cap_Nm);
  CHECK(dragTorque_Nm(spring, leg, alongFlexion(leg, theta, -50.0), theta, 0.0) == -spring.cap_Nm);
  spring.cap_Nm = 2.0;
  CHECK(dragTorque_Nm(spring, leg, alongFlexion(leg, theta, 0.1), theta, 0.0) == 2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(dragTorque_Nm(spring, leg, {nan, 0.0}, theta, 0.0) == 0.0);
  CHECK(dragTorque_Nm(spring, leg, {0.0, 0.0}, theta, nan) == 0.0);
}

TEST_CASE("the drag's cap lifts every bundled adult's leg, and the drive can still beat it",
          "[external_torque]") {
  // DragSpring::cap_Nm's reason: above tau_g, below km i_max, for each adult profile.
  for (const char* name : {"reference-adult", "large-adult", "spastic-adult", "small-elderly"}) {
    Problems problems;
    const auto p = loadProfile(test::bundledProfilesDir() + "/" + name + ".json", problems);
    REQUIRE(p);
    const PlantParameters plant = derivePlant(*p);
    INFO(name << ": tau_g = " << plant.gravity_Nm << " N m");
    CHECK(plant.gravity_Nm < DragSpring{}.cap_Nm);
    CHECK(plant.km_Nm_per_A * p->drive.i_max_A > DragSpring{}.cap_Nm);
  }
}

TEST_CASE("a spasm pressed now is the profile's pulse, + flexor, - extensor", "[external_torque]") {
  HumanTorqueData shape;
  shape.spasm_amplitude_Nm = -6.0;  // the sign comes from the press, the size from the profile
  shape.spasm_duration_s = 0.4;
  CHECK(spasmPulseTorque_Nm(shape, 0.2, true) == Approx(6.0).epsilon(1e-15));
  CHECK(spasmPulseTorque_Nm(shape, 0.2, false) == Approx(-6.0).epsilon(1e-15));
  CHECK(spasmPulseTorque_Nm(shape, 0.1, true) == Approx(3.0).epsilon(1e-12));  // sin^2(pi/4)
  CHECK(spasmPulseTorque_Nm(shape, -1e-9, true) == 0.0);
  CHECK(spasmPulseTorque_Nm(shape, 0.4, true) == 0.0);
  CHECK(spasmPulseTorque_Nm(shape, 0.0, true) == 0.0);

  // The same formula as the profile's pulses, to the bit: a listed onset at 1 s.
  shape.mode = HumanTorqueMode::Spasm;
  shape.spasm_amplitude_Nm = 6.0;
  shape.spasm_onsets_s = {{0.0}};
  const HumanTorque profile_pulse(shape, 10.0);
  for (double age : {0.0, 0.013, 0.1, 0.2, 0.333, 0.399}) {
    INFO("age " << age);
    CHECK(spasmPulseTorque_Nm(shape, age, true) == profile_pulse.torque(age, 0.0, 0.0));
  }
}

TEST_CASE("the effort pushes against (resists) or with (helps) the exercise, and holds its way",
          "[external_torque]") {
  double direction = 1.0;
  CHECK(effortTorque_Nm(Effort::Resists, 5.0, 0.5, direction) == -5.0);
  CHECK(effortTorque_Nm(Effort::Helps, 5.0, 0.5, direction) == 5.0);
  CHECK(effortTorque_Nm(Effort::Resists, 5.0, -0.5, direction) == 5.0);
  CHECK(direction == -1.0);
  // A hold of the exercise (theta_d' ~ 0): the patient keeps pushing the way it last moved.
  CHECK(effortTorque_Nm(Effort::Resists, 5.0, 0.0, direction) == 5.0);
  CHECK(effortTorque_Nm(Effort::Helps, 5.0, 0.5 * kEffortHoldSpeed_rad_s, direction) == -5.0);
  // None gives 0 but still follows the exercise, so a later press pushes the right way.
  CHECK(effortTorque_Nm(Effort::None, 5.0, 0.3, direction) == 0.0);
  CHECK(direction == 1.0);
  CHECK(effortTorque_Nm(Effort::Helps, -5.0, 0.0, direction) == 5.0);  // the size's magnitude
}

TEST_CASE("a schedule's rows: finite, within the cap and the run, times strictly increasing",
          "[external_torque]") {
  CHECK(checkExternalTorque({}, 10.0, false).empty());
  CHECK(checkExternalTorque({{0.0, 5.0}, {0.5, -150.0}, {10.0, 0.0}}, 10.0, false).empty());
  const double inf = std::numeric_limits<double>::infinity();
  const std::string all = allProblems(checkExternalTorque(
      {{0.5, 5.0}, {0.5, 1.0}, {0.4, 1.0}, {11.0, 0.0}, {-1.0, 0.0}, {12.0, 151.0}, {13.0, inf}},
      10.0, false));
  CHECK_THAT(all, Catch::Contains("external_torque[1]: t_s must be later than the previous row's"));
  CHECK_THAT(all, Catch::Contains("external_torque[2]: t_s must be later"));
  CHECK_THAT(
      all, Catch::Contains("external_torque[3]: t_s must be within the run, 0 to 10 s (got 11 s)"));
  CHECK_THAT(all, Catch::Contains("external_torque[4]: t_s must be within the run"));
  CHECK_THAT(all, Catch::Contains("external_torque[5]: torque_Nm must be a finite number from "
                                  "-150 to 150 N m (got 151 N m)"));
  CHECK_THAT(all, Catch::Contains("external_torque[6]: torque_Nm must be"));
  CHECK(checkExternalTorque({{0.5, 5.0}, {1e6, 0.0}}, 10.0, true).empty());  // continuous
  // Over the count cap: one problem, no row looked at.
  const std::vector<ExternalTorqueRow> many(kMaxExternalTorqueRows + 1, {-1.0, 1e9});
  const FieldProblems over = checkExternalTorque(many, 10.0, false);
  REQUIRE(over.size() == 1);
  CHECK(over[0].path == "external_torque");
  CHECK_THAT(over[0].rule, Catch::Contains("a session holds at most 200000"));
  CHECK(externalTorqueCountProblem(kMaxExternalTorqueRows).empty());
}

TEST_CASE("a push of the largest torque into either stop for a whole run keeps the plant stable",
          "[external_torque]") {
  // The cap's reason (external_torque.h): the closed loop at the default step stays finite and
  // the stop's spring holds the shank about tau / k_stop beyond it (17 deg at 150 N m and the
  // bundled 500 N m/rad), its first overshoot at most about twice that.
  for (const char* name : {"reference-adult", "paediatric"}) {
    for (double tau : {kMaxExternalTorque_Nm, -kMaxExternalTorque_Nm}) {
      INFO(name << ", tau_ext = " << tau << " N m");
      Problems problems;
      Scenario sc;
      sc.profile = *loadProfile(test::bundledProfilesDir() + "/" + name + ".json", problems);
      sc.external_torque = {{0.0, tau}};
      double lowest = 10.0, highest = -10.0, fastest = 0.0;
      Simulation sim(sc);
      while (sim.advance()) {
        lowest = std::min(lowest, sim.sample().theta_rad);
        highest = std::max(highest, sim.sample().theta_rad);
        fastest = std::max(fastest, std::fabs(sim.sample().omega_rad_s));
        REQUIRE(sim.sample().external_torque_Nm == tau);
      }
      REQUIRE_FALSE(sim.fault());
      const PlantParameters& p = sim.plant();
      const double into_stop = std::fabs(tau) / p.stop_stiffness_Nm_per_rad;
      CHECK(lowest > p.theta_min_rad - 2.5 * into_stop);
      CHECK(highest < p.theta_max_rad + 2.5 * into_stop);
      CHECK(fastest < 100.0);            // rad/s, far below the divergence limit of 1000
      CHECK(sim.sample().stop_contact);  // held at the stop, the drive pushing back
    }
  }
}
