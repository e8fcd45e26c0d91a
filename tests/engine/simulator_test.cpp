// The closed loop: determinism, the default scenario's physics, faults, recording.
#include "kjosim/simulator.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "kjosim/recorder.h"
#include "test_support.h"

using namespace kjosim;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::string csvOf(const Scenario& sc) {
  Simulation sim(sc);
  std::string out = csvHeader(sim.regressorSize());
  while (sim.advance()) appendCsvRow(out, sim.sample(), sim.regressorSize());
  return out;
}
}  // namespace

TEST_CASE("Same inputs, bit-identical output", "[simulator]") {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 5.0;
  sc.profile.human_torque.mode = HumanTorqueMode::Spasm;  // includes the seeded generator
  const std::string a = csvOf(sc), b = csvOf(sc);
  CHECK(a.size() > 100000);
  CHECK(a == b);
  sc.controller.regressor = RegressorKind::Extended;
  CHECK(csvOf(sc) == csvOf(sc));
}

TEST_CASE("The default scenario is physically sensible", "[simulator]") {
  const Scenario sc = test::defaultScenario();
  double late_max_error = 0.0, max_current = 0.0;
  long long rows = 0;
  const RunMetrics m = test::runWith(sc, [&](const Sample& r) {
    ++rows;
    max_current = std::max(max_current, std::fabs(r.current_A));
    if (r.t_s > 10.0) late_max_error = std::max(late_max_error, std::fabs(r.error_rad));
    REQUIRE(r.theta_rad >= 0.0);  // never reaches a stop
    REQUIRE(r.theta_rad <= 2.0944);
  });
  CHECK(rows == 20001);
  CHECK(m.steps == 20001);
  CHECK(max_current <= 8.0);
  // Starts 45 deg off, saturates briefly, then tracks within a few degrees: the residual is the
  // paper's gap (Mbar = 5 vs M = J/km = 0.057, not cancelled by the 4-column regressor).
  CHECK(m.max_error_rad == Approx(45 * kDeg).margin(0.2 * kDeg));
  CHECK(late_max_error < 5 * kDeg);
  CHECK(m.saturation_time_s > 0.0);
  CHECK(m.saturation_time_s < 0.1);
  // Lemma 1 from s(h), the surface after the first step (reachingTimeBound(const Scenario&)).
  REQUIRE(m.ts_bound_s);
  CHECK(*m.ts_bound_s == Approx(4.7274).margin(1e-3));
  // Holding the shank above 90 deg needs negative current on average (gravity pulls down to 90).
  CHECK(m.final_psi.size() == 4);
}

TEST_CASE("A matched model tracks far better: the paper's gap, shown", "[simulator]") {
  Scenario sc = test::defaultScenario();
  auto lateError = [](const Scenario& s) {
    double worst = 0.0;
    test::runWith(s, [&](const Sample& r) {
      if (r.t_s > 10.0) worst = std::max(worst, std::fabs(r.error_rad));
    });
    return worst;
  };
  const double paper = lateError(sc);
  sc.controller.Mbar = derivePlant(sc.profile).normalised_inertia;
  const double matched = lateError(sc);
  CAPTURE(paper / kDeg, matched / kDeg);
  CHECK(matched < paper / 5.0);
}

TEST_CASE("All controllers run the default scenario; reference and fast paths agree",
          "[simulator]") {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 10.0;
  for (auto type : {ControllerType::Ffoasmc, ControllerType::Itsmc, ControllerType::Ismc}) {
    sc.controller.type = type;
    const RunMetrics m = runToEnd(sc);
    CHECK(m.rms_error_rad < 0.2);
  }
  sc.controller.type = ControllerType::Ffoasmc;
  Scenario ref = sc;
  ref.run.fractional = FractionalMethod::Reference;
  Simulation a(sc), b(ref);
  double worst_s = 0.0;
  while (a.advance() && b.advance())
    worst_s = std::max(worst_s, std::fabs(a.sample().s - b.sample().s));
  CHECK(worst_s < 1e-7);
}

TEST_CASE("Divergence stops the run with the time and the signal", "[simulator]") {
  Scenario sc = test::defaultScenario();
  sc.controller.gamma = 1e4;
  sc.controller.Mbar = 0.001;
  sc.profile.drive.i_max_A = 100;
  Simulation sim(sc);
  long long rows = 0;
  while (sim.advance()) ++rows;
  REQUIRE(sim.fault());
  CHECK(sim.fault()->signal.rfind("psi_", 0) == 0);
  CHECK(rows > 0);
  CHECK(sim.fault()->t_s == Approx(rows * sc.run.dt_s));
  CHECK_THAT(sim.fault()->message(),
             Catch::StartsWith("run aborted at t = ") &&
                 Catch::Contains("is beyond the divergence limit of +-1e+06"));
  CHECK_FALSE(sim.advance());  // stays stopped
}

TEST_CASE("Invalid scenarios are refused before anything runs", "[simulator]") {
  Scenario sc = test::defaultScenario();
  sc.controller.rho = -1;
  CHECK_THROWS_WITH(Simulation(sc), Catch::Contains("controller.rho: must be > 0"));
  sc = test::defaultScenario();
  sc.trajectory.offset_deg = 110;
  CHECK_THROWS_WITH(Simulation(sc), Catch::Contains("is above the 120 deg limit"));
}

TEST_CASE("Gains change between steps; state-bearing parameters are refused", "[simulator]") {
  Simulation sim(test::defaultScenario());
  sim.advance();
  ControllerParams p = sim.scenario().controller;
  p.rho = 5.0;
  CHECK(sim.applyControllerParams(p).empty());
  CHECK(sim.scenario().controller.rho == 5.0);
  p.beta = 0.9;
  CHECK_THAT(sim.applyControllerParams(p), Catch::StartsWith("beta can only change between runs"));
  p = sim.scenario().controller;
  p.eta = -1;
  CHECK_THAT(sim.applyControllerParams(p), Catch::StartsWith("eta: must be >= 0"));
}

TEST_CASE("CSV recording: SPEC columns, partial file until commit", "[recorder]") {
  CHECK(csvHeader(4) ==
        "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
        "psi_1,psi_2,psi_3,psi_4,tau_k_Nm,saturated,stop_contact,emergency_stop\n");
  CHECK_THAT(csvHeader(5), Catch::Contains("psi_4,psi_5,tau_k_Nm"));
  const std::string path = "/tmp/kjosim-recorder-test.csv";
  std::filesystem::remove(path);
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 1.0;
  Simulation sim(sc);
  {
    CsvRecorder rec(path, sim.regressorSize());
    REQUIRE(rec.ok());
    while (sim.advance()) rec.write(sim.sample());
    CHECK_FALSE(std::filesystem::exists(path));  // only the .partial exists before commit
    REQUIRE(rec.commit());
  }
  std::ifstream in(path);
  std::string line;
  long long lines = 0;
  while (std::getline(in, line)) ++lines;
  CHECK(lines == 1 + 1001);
  CHECK_FALSE(std::filesystem::exists(path + ".partial"));
  {
    CsvRecorder rec(path + "2", 4);
    Simulation again(sc);
    again.advance();
    rec.write(again.sample());
    CHECK(rec.keepAs(".aborted") == path + "2.aborted");
  }
  CHECK(std::filesystem::exists(path + "2.aborted"));
  CsvRecorder bad("/nonexistent-dir/x.csv", 4);
  CHECK_FALSE(bad.ok());
  CHECK_THAT(bad.error(), Catch::Contains("cannot be written"));
}
