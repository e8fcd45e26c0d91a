// The device between controller and plant (docs/model.md §9, device.h): each part against an
// expectation computed here independently (closed forms, a fine integration of the continuous
// system), and every part off = the ideal loop, bit for bit.
#include "engine/model/device.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/control/control_law.h"
#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "test_support.h"

using namespace kjosim;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::vector<Sample> rowsOf(const Scenario& sc) {
  std::vector<Sample> rows;
  test::runWith(sc, [&](const Sample& s) { rows.push_back(s); });
  return rows;
}

std::string csvOf(const Scenario& sc) {
  Simulation sim(sc);
  std::string out = csvHeader(sim.regressorSize());
  while (sim.advance()) appendCsvRow(out, sim.sample(), sim.regressorSize());
  return out;
}

Scenario shortDefault(double duration_s = 2.0) {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = duration_s;
  return sc;
}
}  // namespace

TEST_CASE("Encoder: the reading is a whole count within half a count of the angle", "[device]") {
  SensingData d;
  d.encoder_counts_per_rev = 4096;
  Sensor sensor(d, 1e-3, {});
  const double q = 2.0 * kPi / 4096.0;
  CHECK(sensor.countSize_rad() == Approx(q).epsilon(1e-15));
  double worst = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    const double theta = -0.1 + 2.3 * i / 100000.0;
    const double m = sensor.quantise(theta);
    const double counts = m / q;
    CHECK(std::fabs(counts - std::round(counts)) < 1e-9);  // a whole count
    worst = std::max(worst, std::fabs(m - theta));
  }
  CHECK(worst <= 0.5 * q * (1.0 + 1e-12));
  CHECK(worst > 0.49 * q);  // and the bound is reached: it is quantising at all
  // In a run: every row's measured angle is within half a count of the true one.
  Scenario sc = shortDefault();
  sc.profile.sensing.encoder_counts_per_rev = 4096;
  double run_worst = 0.0;
  for (const Sample& r : rowsOf(sc)) {
    run_worst = std::max(run_worst, std::fabs(r.theta_meas_rad - r.theta_rad));
    CHECK(r.omega_meas_rad_s == r.omega_rad_s);  // filter off: the exact velocity
  }
  CHECK(run_worst <= 0.5 * q * (1.0 + 1e-12));
  CHECK(run_worst > 0.4 * q);
}

TEST_CASE("Velocity filter: velocity-step and angle-step responses equal the continuous filter",
          "[device]") {
  const double h = 1e-3, fc = 50.0, wc = 2.0 * kPi * fc;
  SensingData d;
  d.velocity_filter_Hz = fc;
  SECTION("angle ramp from rest (a velocity step): w(t) = v (1 - exp(-2 pi f_c t))") {
    Sensor sensor(d, h, {0.0, 0.0});
    const double v = 0.7;  // rad/s
    for (int n = 0; n <= 200; ++n) {
      const double t = n * h;
      const PlantState m = sensor.measure({v * t, v});
      CHECK(m.theta_rad == v * t);  // no encoder, no noise: the angle is exact
      CHECK(m.omega_rad_s == Approx(v * (1.0 - std::exp(-wc * t))).epsilon(0).margin(1e-12));
    }
  }
  SECTION("angle step of D at t_1: a pulse D/h on (0, h], then the filter's decay") {
    Sensor sensor(d, h, {0.0, 0.0});
    const double D = 0.01;
    CHECK(sensor.measure({0.0, 0.0}).omega_rad_s == 0.0);
    for (int n = 1; n <= 100; ++n) {
      const double t = n * h;
      const double expected = D / h * (1.0 - std::exp(-wc * h)) * std::exp(-wc * (t - h));
      CHECK(sensor.measure({D, 0.0}).omega_rad_s == Approx(expected).epsilon(0).margin(1e-12));
    }
  }
  SECTION("settled at the initial velocity; cutoff 0 = the exact velocity") {
    Sensor settled(d, h, {0.3, -1.5});
    CHECK(settled.measure({0.3, -1.5}).omega_rad_s == -1.5);
    SensingData off;
    off.encoder_counts_per_rev = 1000;
    Sensor exact(off, h, {});
    CHECK(exact.measure({0.1, 2.25}).omega_rad_s == 2.25);
  }
}

TEST_CASE("Computation delay: the command of t_n is applied over [t_(n+1), t_(n+2))", "[device]") {
  Scenario ideal = shortDefault(1.0);
  Scenario late = ideal;
  late.profile.sensing.delay_periods = 1;
  const auto a = rowsOf(ideal), b = rowsOf(late);
  REQUIRE(a.size() == b.size());
  const double i_max = ideal.profile.drive.i_max_A;
  auto clamp = [&](double c) { return std::clamp(c, -i_max, i_max); };
  // The same state at t_0, so the same first command; the delayed drive delivers 0 A over the
  // first period and then the previous row's command, exactly.
  CHECK(b[0].current_cmd_A == a[0].current_cmd_A);
  CHECK(b[0].current_A == 0.0);
  CHECK(a[0].current_A == clamp(a[0].current_cmd_A));
  for (std::size_t n = 1; n < b.size(); ++n) {
    CAPTURE(n);
    REQUIRE(b[n].current_A == clamp(b[n - 1].current_cmd_A));
    REQUIRE(a[n].current_A == clamp(a[n].current_cmd_A));
    REQUIRE(b[n].theta_meas_rad == b[n].theta_rad);  // only the command is late
  }
  // The plant of the delayed run coasts with 0 A over [0, h): a textbook RK4 over derivatives().
  Plant plant(derivePlant(late.profile), nullptr);
  PlantState x{late.run.theta0_deg * kDeg, late.run.omega0_deg_s * kDeg};
  const double dt = late.run.dt_s / static_cast<double>(late.run.substeps);
  for (long long k = 0; k < late.run.substeps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const PlantState k1 = plant.derivatives(t, x, 0.0);
    const PlantState k2 = plant.derivatives(
        t + dt / 2, {x.theta_rad + dt / 2 * k1.theta_rad, x.omega_rad_s + dt / 2 * k1.omega_rad_s},
        0.0);
    const PlantState k3 = plant.derivatives(
        t + dt / 2, {x.theta_rad + dt / 2 * k2.theta_rad, x.omega_rad_s + dt / 2 * k2.omega_rad_s},
        0.0);
    const PlantState k4 = plant.derivatives(
        t + dt, {x.theta_rad + dt * k3.theta_rad, x.omega_rad_s + dt * k3.omega_rad_s}, 0.0);
    x.theta_rad += dt / 6 * (k1.theta_rad + 2 * k2.theta_rad + 2 * k3.theta_rad + k4.theta_rad);
    x.omega_rad_s +=
        dt / 6 * (k1.omega_rad_s + 2 * k2.omega_rad_s + 2 * k3.omega_rad_s + k4.omega_rad_s);
  }
  CHECK(b[1].theta_rad == Approx(x.theta_rad).epsilon(0).margin(1e-14));
  CHECK(b[1].omega_rad_s == Approx(x.omega_rad_s).epsilon(0).margin(1e-12));
  CHECK(a[1].omega_rad_s !=
        Approx(x.omega_rad_s).epsilon(0).margin(1e-6));  // the ideal drive did push
}

TEST_CASE("Current loop: a first-order lag i(t) = r (1 - exp(-2 pi f_c t)) before the clamp",
          "[device]") {
  const double h = 1e-3, fc = 500.0, w = 2.0 * kPi * fc;
  const long long substeps = 10;
  const double d = h / substeps;
  SECTION("constant reference from 0 A: the state and each substep's mean on the closed form") {
    CurrentLoop loop(fc, h, substeps);
    const double r = 3.0, i_max = 8.0;
    for (int n = 0; n < 20; ++n) {
      const double t = n * h;
      CHECK(loop.startPeriod(r, i_max) ==
            Approx(r * (1.0 - std::exp(-w * t))).epsilon(0).margin(1e-13));
      for (long long k = 0; k < substeps; ++k) {
        const double t0 = t + k * d, t1 = t0 + d;
        // Mean of r (1 - exp(-w t)) over [t0, t1].
        const double mean = r * (1.0 - (std::exp(-w * t0) - std::exp(-w * t1)) / (w * d));
        CHECK(loop.substepCurrents()[k] == Approx(mean).epsilon(0).margin(1e-13));
      }
      CHECK(loop.state_A() == Approx(r * (1.0 - std::exp(-w * (t + h)))).epsilon(0).margin(1e-13));
    }
  }
  SECTION("the clamp acts after the lag") {
    CurrentLoop loop(fc, h, substeps);
    for (int n = 0; n < 5; ++n) loop.startPeriod(20.0, 8.0);
    CHECK(loop.state_A() == Approx(20.0 * (1.0 - std::exp(-w * 5 * h))).epsilon(0).margin(1e-12));
    for (long long k = 0; k < substeps; ++k) CHECK(loop.substepCurrents()[k] <= 8.0);
    CHECK(loop.startPeriod(20.0, 8.0) == 8.0);
  }
  SECTION("in a run: the row's current follows the continuous lag of the commands") {
    Scenario sc = shortDefault(0.5);
    sc.profile.drive.i_max_A = 100.0;  // no clamp, so the rows show the loop's state
    sc.profile.drive.current_bandwidth_Hz = fc;
    const auto rows = rowsOf(sc);
    CHECK(rows[0].current_A == 0.0);  // the drive starts at 0 A
    for (std::size_t n = 1; n < rows.size(); ++n) {
      CAPTURE(n);
      // Exact solution over the whole period with the command held: i(t_n) from i(t_(n-1)).
      const double r = rows[n - 1].current_cmd_A, i0 = rows[n - 1].current_A;
      REQUIRE(rows[n].current_A ==
              Approx(r + (i0 - r) * std::exp(-w * h)).epsilon(0).margin(1e-12));
    }
  }
  SECTION("in a run: the plant's first period against a fine integration of (theta, omega, i)") {
    // From a moving knee at 40 deg: away from the stops and from the friction's sign change
    // (a kink of width 1e-3 rad/s that the plant's own RK4 step does not resolve).
    Scenario sc = shortDefault(0.01);
    sc.run.theta0_deg = 40.0;
    sc.run.omega0_deg_s = 20.0;
    sc.profile.drive.i_max_A = 100.0;  // the first command is not clamped
    sc.profile.drive.current_bandwidth_Hz = fc;
    const auto rows = rowsOf(sc);
    const double r = rows[0].current_cmd_A;
    REQUIRE(std::fabs(r) < sc.profile.drive.i_max_A);
    REQUIRE(std::fabs(r) > 0.5);
    Plant plant(derivePlant(sc.profile), nullptr);
    // Classical RK4 on the augmented system with i' = w (r - i), 20000 steps over one period.
    struct X {
      double th, om, i;
    };
    auto f = [&](double t, const X& x) {
      const PlantState dx = plant.derivatives(t, {x.th, x.om}, x.i);
      return X{dx.theta_rad, dx.omega_rad_s, w * (r - x.i)};
    };
    X x{rows[0].theta_rad, rows[0].omega_rad_s, 0.0};
    const int N = 20000;
    const double dt = h / N;
    for (int k = 0; k < N; ++k) {
      const double t = k * dt;
      const X k1 = f(t, x);
      const X k2 =
          f(t + dt / 2, {x.th + dt / 2 * k1.th, x.om + dt / 2 * k1.om, x.i + dt / 2 * k1.i});
      const X k3 =
          f(t + dt / 2, {x.th + dt / 2 * k2.th, x.om + dt / 2 * k2.om, x.i + dt / 2 * k2.i});
      const X k4 = f(t + dt, {x.th + dt * k3.th, x.om + dt * k3.om, x.i + dt * k3.i});
      x.th += dt / 6 * (k1.th + 2 * k2.th + 2 * k3.th + k4.th);
      x.om += dt / 6 * (k1.om + 2 * k2.om + 2 * k3.om + k4.om);
      x.i += dt / 6 * (k1.i + 2 * k2.i + 2 * k3.i + k4.i);
    }
    CHECK(rows[1].current_A == Approx(x.i).epsilon(0).margin(1e-9));
    // Held-per-substep means: second-order accurate in the substep; the ideal drive's state
    // differs from this by ~1e-3 rad/s, so the tolerance tells the two apart.
    CHECK(rows[1].omega_rad_s == Approx(x.om).epsilon(0).margin(3e-7));
    CHECK(rows[1].theta_rad == Approx(x.th).epsilon(0).margin(2e-7));
    WARN("lagged run vs fine integration at t = h: dtheta = "
         << rows[1].theta_rad - x.th << " rad, domega = " << rows[1].omega_rad_s - x.om
         << " rad/s");
    Scenario ideal = sc;
    ideal.profile.drive.current_bandwidth_Hz = 0.0;
    const auto ideal_rows = rowsOf(ideal);
    CHECK(std::fabs(ideal_rows[1].omega_rad_s - x.om) > 1e-4);
    CHECK(std::fabs(ideal_rows[1].theta_rad - x.th) > 1e-6);
  }
}

TEST_CASE("Noise: reproducible with its seed, another seed another run, its deviation as set",
          "[device]") {
  NormalSource a(7), b(7), c(8);
  double sum = 0.0, sum2 = 0.0;
  bool differs = false;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = a.next();
    REQUIRE(z == b.next());
    differs = differs || z != c.next();
    sum += z;
    sum2 += z * z;
  }
  CHECK(differs);
  CHECK(std::fabs(sum / n) < 5.0 / std::sqrt(n));  // 5 standard errors
  CHECK(sum2 / n == Approx(1.0).epsilon(0).margin(0.01));
  // In runs: the same seed gives the same CSV, another seed another; the measured angle's error
  // has the set standard deviation (no encoder: the noise alone).
  Scenario sc = shortDefault(5.0);
  sc.profile.sensing.angle_noise_deg = 0.02;
  sc.profile.sensing.noise_seed = 11;
  Scenario other = sc;
  other.profile.sensing.noise_seed = 12;
  const std::string first = csvOf(sc);
  CHECK(first == csvOf(sc));
  CHECK(first != csvOf(other));
  double e2 = 0.0;
  const auto rows = rowsOf(sc);
  for (const Sample& r : rows) e2 += std::pow(r.theta_meas_rad - r.theta_rad, 2);
  CHECK(std::sqrt(e2 / rows.size()) == Approx(0.02 * kDeg).epsilon(0.03));
}

TEST_CASE("Every part off: the ideal loop, bit for bit; measured columns equal the state",
          "[device]") {
  CHECK(sensingIsIdeal(SensingData{}));
  CHECK(driveIsIdeal(DriveData{}));
  // A profile file without a sensing section and without the bandwidth, and one that gives them
  // all as 0: the same run, and the measured columns repeat the true state.
  Problems problems;
  const Profile base = test::referenceAdult();
  std::string text = profileToJson(base);
  const auto loaded = parseProfile(text, "with.json", problems);
  REQUIRE(problems.empty());
  CHECK(text.find("\"sensing\"") != std::string::npos);
  Scenario with = shortDefault(), without = shortDefault();
  with.profile = *loaded;
  CHECK(csvOf(with) == csvOf(without));
  for (const Sample& r : rowsOf(without)) {
    REQUIRE(r.theta_meas_rad == r.theta_rad);
    REQUIRE(r.omega_meas_rad_s == r.omega_rad_s);
  }
}

TEST_CASE("Sensing and drive fields: validated, round-tripped in profile and session files",
          "[device]") {
  Profile p = test::referenceAdult();
  p.drive.current_bandwidth_Hz = 500;
  p.sensing.encoder_counts_per_rev = 4096;
  p.sensing.angle_noise_deg = 0.02;
  p.sensing.noise_seed = 42;
  p.sensing.velocity_filter_Hz = 50;
  p.sensing.delay_periods = 1;
  Problems problems;
  const auto back = parseProfile(profileToJson(p), "p.json", problems);
  REQUIRE(problems.empty());
  CHECK(back->drive.current_bandwidth_Hz == 500);
  CHECK(back->sensing.encoder_counts_per_rev == 4096);
  CHECK(back->sensing.angle_noise_deg == 0.02);
  CHECK(back->sensing.noise_seed == 42);
  CHECK(back->sensing.velocity_filter_Hz == 50);
  CHECK(back->sensing.delay_periods == 1);
  Scenario sc;
  sc.profile = p;
  const auto session = parseSession(sessionToJson(sc), "s.json", defaultProfileDirs(), problems);
  REQUIRE(problems.empty());
  CHECK(profileToJson(session->profile) == profileToJson(p));

  auto problemOf = [](const std::string& json) {
    Problems pr;
    parseProfile(json, "bad.json", pr);
    REQUIRE_FALSE(pr.empty());
    return pr.front().where + ": " + pr.front().what;
  };
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = profileToJson(test::referenceAdult());
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    return t.replace(at, from.size(), to);
  };
  CHECK(problemOf(with("\"angle_noise_deg\"", "\"angle_noise_dge\"")) ==
        "sensing.angle_noise_dge: unknown field (did you mean \"angle_noise_deg\"?)");
  CHECK(problemOf(with("\"delay_periods\": 0", "\"delay_periods\": 2")) ==
        "sensing.delay_periods: must be a whole number from 0 to 1 (got 2)");
  CHECK_THAT(problemOf(with("\"velocity_filter_Hz\": 0", "\"velocity_filter_Hz\": -5")),
             Catch::StartsWith("sensing.velocity_filter_Hz: must be >= 0 and <= 1e+05 Hz (got"));
  CHECK_THAT(problemOf(with("\"current_bandwidth_Hz\": 0", "\"current_bandwidth_Hz\": -1")),
             Catch::StartsWith("drive.current_bandwidth_Hz: must be >= 0 and <= 1e+05 Hz (got"));
  CHECK_THAT(problemOf(with("\"encoder_counts_per_rev\": 0", "\"encoder_counts_per_rev\": -1")),
             Catch::StartsWith("sensing.encoder_counts_per_rev: must be >= 0"));
  // checkScenario sees them too (a scenario built in code never went through a file).
  Scenario bad;
  bad.profile = test::referenceAdult();
  bad.profile.sensing.angle_noise_deg = -1;
  const auto issues = checkScenario(bad);
  REQUIRE(issues.size() == 1);
  CHECK(issues[0].path == "profile.sensing.angle_noise_deg");
}

TEST_CASE("A run's CSV read as a trajectory takes theta_rad, not theta_meas_rad", "[device]") {
  Scenario sc = shortDefault(0.2);
  sc.profile.sensing.encoder_counts_per_rev = 500;  // theta_meas differs from theta
  const std::string csv = csvOf(sc);
  CHECK(csv.substr(0, csv.find('\n') + 1) == csvHeader(4));
  CHECK(isRunCsvHeader(csvHeader(4)));
  CHECK(isRunCsvHeader(
      "t_s,theta_d_rad,theta_rad,omega_d_rad_s,omega_rad_s,error_rad,s,current_A,current_cmd_A,"
      "psi_1,psi_2,psi_3,psi_4,psi_5,tau_k_Nm,saturated,stop_contact,emergency_stop\n"));
  CHECK_FALSE(isRunCsvHeader("t_s,theta_rad\n"));
  Problems problems;
  const auto spec = parseTrajectoryCsv(csv, "run.csv", problems);
  REQUIRE(problems.empty());
  const auto rows = rowsOf(sc);
  const auto tr = makeTrajectory(*spec);
  for (std::size_t n = 0; n < rows.size(); n += 37)
    CHECK(tr->sample(rows[n].t_s).angle_rad == Approx(rows[n].theta_rad).epsilon(0).margin(1e-12));
}

TEST_CASE("The controller sees only the measured signals, the plant keeps the truth", "[device]") {
  // Replay the controller on the rows' measured columns: the same commands. Replayed on the true
  // state it computes other ones, so the measurement is what it was fed.
  Scenario sc = shortDefault(0.5);
  sc.profile.sensing.encoder_counts_per_rev = 4096;
  sc.profile.sensing.angle_noise_deg = 0.02;
  sc.profile.sensing.velocity_filter_Hz = 50;
  const ControllerParams& p = sc.controller;
  const double h = sc.run.dt_s;
  const auto trajectory = makeTrajectory(sc.trajectory);
  auto replayer = [&] {
    return Controller(p, ControlLawContext{h,
                                           FractionalMethod::Fast,
                                           {sc.run.soe_tolerance, sc.run.duration_s + 2 * h},
                                           Eigen::VectorXd::Zero(4),
                                           derivePlant(sc.profile)});
  };
  Controller on_measured = replayer(), on_truth = replayer();
  std::size_t differ = 0, n = 0;
  for (const Sample& row : rowsOf(sc)) {
    CAPTURE(n++);
    const Reference ref = trajectory->sample(row.t_s);
    const ControlOutput m =
        on_measured.update(row.t_s, {row.theta_meas_rad, row.omega_meas_rad_s}, ref);
    const ControlOutput t = on_truth.update(row.t_s, {row.theta_rad, row.omega_rad_s}, ref);
    // cos(theta_m) in the simulator comes from the true angle's cos and sin (a series in the
    // small difference): equal to std::cos to rounding.
    REQUIRE(m.command_A == Approx(row.current_cmd_A).epsilon(1e-9).margin(1e-9));
    REQUIRE(m.surface_rad_s == Approx(row.surface_rad_s).epsilon(1e-9).margin(1e-9));
    differ += std::fabs(t.command_A - row.current_cmd_A) > 1e-6;
    // The recorded error is the true one.
    REQUIRE(row.error_rad == ref.angle_rad - row.theta_rad);
  }
  CHECK(differ > n / 2);
}
