// The closed loop: determinism, the default scenario's physics, faults, recording.
#include "engine/run/simulator.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/io/recorder.h"
#include "test_support.h"

using namespace kjosim;

namespace {
constexpr double kDeg = M_PI / 180.0;
double sig(double x, double a) {
  return std::copysign(std::pow(std::fabs(x), a), x);
}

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
  const PlantParameters d = derivePlant(sc.profile);
  double late_max_error = 0.0, first_error = -1.0, worst_after_start = 0.0;
  long long rows = 0;
  // Whole periods of the sinusoid (T = 1/0.16 = 6.25 s) after the start-up: [7.5, 20) s.
  const double t1 = 7.5, t2 = 20.0;
  double sum_i = 0.0, sum_cos = 0.0, sum_sgn = 0.0, theta1 = 0, omega1 = 0, theta2 = 0, omega2 = 0;
  long long window_rows = 0;
  const double eps = sc.profile.plant.friction_smoothing_rad_s;
  const RunMetrics m = test::runWith(sc, [&](const Sample& r) {
    if (rows == 0) first_error = r.error_rad;
    ++rows;
    if (r.t_s > 10.0) late_max_error = std::max(late_max_error, std::fabs(r.error_rad));
    if (r.t_s > 0.0) worst_after_start = std::max(worst_after_start, std::fabs(r.error_rad));
    REQUIRE(r.theta_rad >= 0.0);  // never reaches a stop
    REQUIRE(r.theta_rad <= 2.0944);
    REQUIRE(r.human_torque_Nm == 0.0);
    if (std::fabs(r.t_s - t1) < 1e-9) theta1 = r.theta_rad, omega1 = r.omega_rad_s;
    if (std::fabs(r.t_s - t2) < 1e-9) theta2 = r.theta_rad, omega2 = r.omega_rad_s;
    if (r.t_s >= t1 - 1e-9 && r.t_s < t2 - 1e-9) {
      // Each row's current is held over [t, t + h] (ZOH); the plant terms by the midpoint of
      // the two rows would be more accurate, the left sum is within the tolerance below.
      sum_i += r.current_A;
      sum_cos += std::cos(r.theta_rad);
      sum_sgn += std::tanh(r.omega_rad_s / eps);
      ++window_rows;
    }
  });
  CHECK(rows == 20001);
  CHECK(m.steps == 20001);
  // e(0) = theta_d(0) - theta(0) = pi/4 - 0. The error first grows a little: theta_d leaves at
  // v = theta_d'(0) = 0.5263789 rad/s while the shank starts at rest. With the current saturated
  // at +i_max the shank accelerates at a = (km i_max + tau_g - A)/J = (64 + 11.98922 - 0.5) /
  // 0.4534322 = 166.484 rad/s^2, catches up after v/a = 3.2 ms, and the error peaks v^2/(2a) =
  // 0.000832 rad above pi/4 (theta_d'' = 0 at t = 0). A weaker or wrong-signed push shows here.
  CHECK(first_error == Approx(M_PI / 4).epsilon(1e-15));
  CHECK(m.max_error_rad - M_PI / 4 == Approx(0.000832136).epsilon(0.05));
  CHECK(worst_after_start == m.max_error_rad);
  CHECK(late_max_error < 5 * kDeg);
  CHECK(m.saturation_time_s > 0.0);
  CHECK(m.saturation_time_s < 0.1);
  // Lemma 1 from s(h), the surface after the first step (reachingTimeBound(const Scenario&)).
  REQUIRE(m.ts_bound_s);
  CHECK(*m.ts_bound_s == Approx(4.7274).margin(1e-3));
  // Holding the shank above the hanging position (theta < 90 deg) needs negative current on
  // average: gravity +tau_g cos(theta) pulls it down toward 90 deg. Integrating the plant
  // J theta'' + B theta' + A sgn(theta') - tau_g cos(theta) = km i over the window gives
  //   km mean(i) = J (w2 - w1)/T + B (th2 - th1)/T + A mean(sgn w) - tau_g mean(cos theta)
  // (an identity of the plant, whatever the controller does), and over whole periods of a
  // tracked sinusoid the first three terms nearly vanish, leaving by hand, from theta_d alone:
  //   mean(cos theta_d) = cos(pi/4) J0(pi/6) = 0.7071068 * 0.9326260 = 0.6594654
  //   mean(i) ~ -tau_g/km * 0.6594654 = -(11.98922 / 8) * 0.6594654 = -0.988298 A.
  REQUIRE(window_rows == 12500);
  const double T = t2 - t1;
  const double mean_i = sum_i / static_cast<double>(window_rows);
  const double identity =
      (d.inertia_kgm2 * (omega2 - omega1) / T + d.viscous_Nms_per_rad * (theta2 - theta1) / T +
       d.coulomb_Nm * sum_sgn / static_cast<double>(window_rows) -
       d.gravity_Nm * sum_cos / static_cast<double>(window_rows)) /
      d.km_Nm_per_A;
  CAPTURE(mean_i, identity);
  CHECK(mean_i < 0.0);
  CHECK(mean_i == Approx(identity).margin(1e-5));  // measured to agree within 4e-8 A
  // Tracking within a few degrees moves mean(cos theta) by a few percent at most: 2 % margin
  // (measured -0.98469 A, 0.4 % from the hand value).
  CHECK(mean_i == Approx(-0.988298).epsilon(0.02));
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
  // Independent references for the RMS error over 10 s (10001 rows), from e0 = pi/4:
  //  - upper: the ideal closed loop of docs/model.md §2 (exact model, no current limit), integrated
  //  here
  //    by explicit Euler at 0.1 ms: s' = -rho s - mu sig(s)^lambda - eta s/(|s| + chi(t)) and
  //    e' = s - k sigma(e), with sigma(e) = e (ISMC) or sig(e)^alpha (ITSMC; FFOASMC with
  //    beta = 0.99 is within 1 % of it), s(0) = e'(0) + k sigma(e0). The plant's real M = 0.057
  //    is 88x below Mbar = 5, so the real loop reaches faster (until the current saturates): its
  //    RMS must not exceed the ideal one. Measured 0.157 / 0.157 / 0.174 against 0.193 / 0.202.
  //  - lower: what the current limit allows at all. |e''| <= (km i_max + tau_g + A)/J +
  //    max|theta_d''| = (64 + 11.99 + 0.5)/0.45343 + 0.529 = 169.2 rad/s^2, with e'(0) = +0.526
  //    rad/s, so e(t) >= e0 + 0.526 t - 169.2 t^2 / 2 until that reaches 0 (at ~0.1 s).
  //  - the run is converged in h: a run at h = 0.25 ms gives the same RMS within 1 %.
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 10.0;
  const ControllerParams& p = sc.controller;
  const double e0 = M_PI / 4, v0 = 0.5263789013914324;
  auto idealRms = [&](bool linear) {
    auto sigma = [&](double e) { return linear ? e : sig(e, p.alpha); };
    double e = e0, s = v0 + p.k * sigma(e0), sum = 0.0;
    const double h = 1e-4;
    for (int i = 0; i <= 100000; ++i) {
      if (i % 10 == 0) sum += e * e;
      const double t = i * h, chi = 1.0 / (1.0 + t * t);
      const double ds = -p.rho * s - p.mu * sig(s, p.lambda) - p.eta * s / (std::fabs(s) + chi);
      const double de = s - p.k * sigma(e);
      s += h * ds;
      e += h * de;
    }
    return std::sqrt(sum / 10001.0);
  };
  const double rms_linear = idealRms(true), rms_terminal = idealRms(false);
  double sum_limit = 0.0;
  for (int n = 0; n <= 10000; ++n) {
    const double t = n * 1e-3;
    sum_limit += std::pow(std::max(e0 + v0 * t - 0.5 * 169.2 * t * t, 0.0), 2);
  }
  const double rms_limit = std::sqrt(sum_limit / 10001.0);
  CHECK(rms_linear == Approx(0.202051).epsilon(1e-5));  // the same sums done apart (Python)
  CHECK(rms_terminal == Approx(0.193363).epsilon(1e-5));
  for (auto type : {ControllerType::Ffoasmc, ControllerType::Itsmc, ControllerType::Ismc}) {
    sc.controller.type = type;
    const RunMetrics m = runToEnd(sc);
    Scenario fine = sc;
    fine.run.dt_s = 2.5e-4;
    const RunMetrics mf = runToEnd(fine);
    const double upper = type == ControllerType::Ismc ? rms_linear : rms_terminal;
    CAPTURE(static_cast<int>(type), m.rms_error_rad, mf.rms_error_rad, upper, rms_limit);
    CHECK(m.rms_error_rad < upper);
    CHECK(m.rms_error_rad > rms_limit);
    CHECK(mf.rms_error_rad == Approx(m.rms_error_rad).epsilon(0.01));
  }
  sc.controller.type = ControllerType::Ffoasmc;
  Scenario ref = sc;
  ref.run.fractional = FractionalMethod::Reference;
  Simulation a(sc), b(ref);
  double worst_s = 0.0;
  while (a.advance() && b.advance())
    worst_s = std::max(worst_s, std::fabs(a.sample().surface_rad_s - b.sample().surface_rad_s));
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

TEST_CASE("CSV recording: the columns of docs/model.md §5, partial file until commit",
          "[recorder]") {
  CHECK(csvHeader(4) ==
        "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
        "psi_1,psi_2,psi_3,psi_4,tau_k_Nm,saturated,stop_contact,emergency_stop,theta_meas_rad,"
        "omega_meas_rad_s,tau_ext_Nm\n");  // the measured signals (docs/model.md §9), then the
                                           // external torque (§10), after the older columns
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

TEST_CASE("A recorded CSV reads back to the run's numbers, column by column", "[recorder]") {
  // Spasm torque (tau_k != 0), the extended regressor (psi_5), a stop contact (a spasm the weak
  // drive cannot hold pushes the shank into the 0 deg stop) and saturation: every column
  // carries information.
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 3.0;
  sc.profile.human_torque.mode = HumanTorqueMode::Spasm;
  sc.profile.human_torque.spasm_onsets_s = {{0.5}, {2.0}};
  sc.profile.human_torque.spasm_amplitude_Nm = -80.0;
  sc.profile.human_torque.spasm_duration_s = 1.0;  // an extensor spasm: into the 0 deg stop
  sc.profile.drive.i_max_A = 2.0;                  // 16 N m: the drive cannot hold it
  sc.controller.regressor = RegressorKind::Extended;
  sc.trajectory.offset_deg = 20.0;
  sc.trajectory.amplitude_deg = 15.0;
  const std::string path = "/tmp/kjosim-readback-test.csv";
  std::vector<Sample> rows;
  {
    Simulation sim(sc);
    CsvRecorder rec(path, sim.regressorSize());
    REQUIRE(rec.ok());
    // Stopped at 2.5 s so that the emergency-stop row (and its marker column) is read back too.
    while (sim.advance()) {
      rows.push_back(sim.sample());
      rec.write(sim.sample());
      if (sim.sample().t_s >= 2.5) break;
    }
    REQUIRE_FALSE(sim.fault());
    REQUIRE(sim.emergencyStop());
    rows.push_back(sim.sample());
    rec.write(sim.sample());
    REQUIRE(rec.commit());
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  CHECK(line + "\n" == csvHeader(5));
  std::size_t n = 0, saturated = 0, contact = 0, torque = 0, stops = 0;
  while (std::getline(in, line)) {
    REQUIRE(n < rows.size());
    const Sample& r = rows[n++];
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() == 9 + 5 + 4 + 2 + 1);
    const double expected[] = {r.t_s,           r.theta_d_rad, r.theta_rad,      r.omega_d_rad_s,
                               r.omega_rad_s,   r.error_rad,   r.surface_rad_s,  r.current_A,
                               r.current_cmd_A, r.psi[0],      r.psi[1],         r.psi[2],
                               r.psi[3],        r.psi[4],      r.human_torque_Nm};
    for (std::size_t c = 0; c < std::size(expected); ++c) {
      CAPTURE(n, c, cells[c]);
      // Shortest round-trip digits: the text reads back to the same double, bit for bit.
      CHECK(std::strtod(cells[c].c_str(), nullptr) == expected[c]);
    }
    CHECK(cells[15] == (r.saturated ? "1" : "0"));
    CHECK(cells[16] == (r.stop_contact ? "1" : "0"));
    CHECK(cells[17] == (r.emergency_stop ? "1" : "0"));
    CHECK(std::strtod(cells[18].c_str(), nullptr) == r.theta_meas_rad);
    CHECK(std::strtod(cells[19].c_str(), nullptr) == r.omega_meas_rad_s);
    CHECK(std::strtod(cells[20].c_str(), nullptr) == r.external_torque_Nm);
    stops += r.emergency_stop;
    saturated += r.saturated;
    contact += r.stop_contact;
    torque += r.human_torque_Nm != 0.0;
  }
  CHECK(n == rows.size());
  CHECK(n == 2502);  // t = 0 ... 2.5 s, then the stop row at 2.501 s
  CHECK(stops == 1);
  CHECK(rows.back().emergency_stop);
  CHECK(rows.back().current_A == 0.0);
  CAPTURE(saturated, contact, torque);
  CHECK(saturated > 0);  // the flags were exercised, not only written as 0
  CHECK(contact > 0);
  CHECK(torque > 0);
  std::filesystem::remove(path);
}
