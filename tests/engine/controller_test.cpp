// Controllers (SPEC §2): the control law term by term, the Lyapunov function, the Caputo
// start-up, the finite-time bound and chattering.
#include "kjosim/controller.h"

#include <cmath>

#include "test_support.h"

using namespace kjosim;

namespace {
constexpr double kDeg = M_PI / 180.0;
double sig(double x, double a) {
  return std::copysign(std::pow(std::fabs(x), a), x);
}
}  // namespace

TEST_CASE("One step of each controller matches the control law by hand", "[controller]") {
  const PlantState x{0.5, 0.2};
  const Reference r{0.8, 0.3, -0.4};
  const double e = 0.3, de = 0.1;
  Eigen::VectorXd psi0(4);
  psi0 << 0.1, -1.0, 0.05, 0.02;
  const double y[4] = {0.2, std::cos(0.5), std::tanh(0.2 / 1e-3), 1.0};
  const double y_psi = y[0] * 0.1 - y[1] * 1.0 + y[2] * 0.05 + y[3] * 0.02;
  ControllerParams p;
  p.switching = SwitchingFunction::Sign;
  const double h = 1e-3;
  auto reach = [&](double s) {
    return p.rho * s + p.mu * sig(s, p.lambda) + p.eta * (s > 0 ? 1 : -1);
  };

  SECTION("ISMC: s = e' + k e") {
    p.type = ControllerType::Ismc;
    Controller c(p, h, FractionalMethod::Fast, {}, psi0);
    const ControlOutput out = c.update(0.0, x, r);
    const double s = de + p.k * e;
    CHECK(out.s == Approx(s));
    CHECK(out.command_A == Approx(p.Mbar * (r.acceleration_rad_s2 + p.k * de + reach(s)) + y_psi));
    // Adaptive law: psi += h Gamma / Mbar * Y^T s.
    CHECK(c.state().psi_hat(1) == Approx(-1.0 + h * p.gamma / p.Mbar * y[1] * s));
  }
  SECTION("ITSMC: s = e' + k sig(e)^alpha") {
    p.type = ControllerType::Itsmc;
    Controller c(p, h, FractionalMethod::Fast, {}, psi0);
    const ControlOutput out = c.update(0.0, x, r);
    const double s = de + p.k * sig(e, p.alpha);
    CHECK(out.s == Approx(s));
    const double feed = p.k * p.alpha * std::pow(e, p.alpha - 1) * de;
    CHECK(out.command_A == Approx(p.Mbar * (r.acceleration_rad_s2 + feed + reach(s)) + y_psi));
  }
  SECTION("FFOASMC at t = 0: the integral and the Caputo derivative of g are 0") {
    Controller c(p, h, FractionalMethod::Fast, {}, psi0);
    const ControlOutput out = c.update(0.0, x, r);
    CHECK(out.s == Approx(de));
    CHECK(out.command_A == Approx(p.Mbar * (r.acceleration_rad_s2 + reach(de)) + y_psi));
  }
  SECTION("extended regressor: fifth column th_r'' = theta_d'' + k D^beta[g]") {
    p.type = ControllerType::Ismc;
    p.regressor = RegressorKind::Extended;
    Eigen::VectorXd psi5(5);
    psi5 << 0.1, -1.0, 0.05, 0.02, -2.0;
    Controller c(p, h, FractionalMethod::Fast, {}, psi5);
    const ControlOutput out = c.update(0.0, x, r);
    const double s = de + p.k * e;
    const double accel_r = r.acceleration_rad_s2 + p.k * de;
    CHECK(out.regressor_accel == Approx(accel_r));
    CHECK(out.command_A == Approx(p.Mbar * (accel_r + reach(s)) + y_psi - 2.0 * accel_r));
  }
}

TEST_CASE("Switching functions", "[controller]") {
  ControllerParams p;
  p.switching = SwitchingFunction::PseudoSign;  // s / (|s| + 1/(1 + t^n))
  CHECK(switchingValue(p, 0.5, 0.0) == Approx(0.5 / 1.5));
  CHECK(switchingValue(p, 0.5, 100.0) == Approx(1.0).margin(1e-3));
  CHECK(switchingValue(p, -0.5, 100.0) == Approx(-1.0).margin(1e-3));
  p.switching = SwitchingFunction::Sign;
  CHECK(switchingValue(p, 1e-9, 0.0) == 1.0);
  CHECK(switchingValue(p, 0.0, 0.0) == 0.0);
  p.switching = SwitchingFunction::Sat;
  p.phi = 0.1;
  CHECK(switchingValue(p, 0.05, 0.0) == Approx(0.5));
  CHECK(switchingValue(p, -3.0, 0.0) == -1.0);
  p.switching = SwitchingFunction::Tanh;
  CHECK(switchingValue(p, 0.05, 0.0) == Approx(std::tanh(0.5)));
}

TEST_CASE("The finite-time bound holds for the reaching law", "[controller]") {
  // s' = -rho s - mu sig(s)^lambda reaches 0 in finite time; Lemma 1 bounds that time.
  ControllerParams p;
  for (double s0 : {0.05, 0.5263789, 3.0}) {
    const double bound = reachingTimeBound(p, s0);
    double s = s0, t = 0.0;
    const double dt = 1e-5;
    while (s > 1e-12 && t < 100.0) {
      auto f = [&](double v) { return -p.rho * v - p.mu * sig(v, p.lambda); };
      const double k1 = f(s), k2 = f(s + 0.5 * dt * k1), k3 = f(s + 0.5 * dt * k2),
                   k4 = f(s + dt * k3);
      s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += dt;
    }
    CAPTURE(s0, bound, t);
    CHECK(t <= bound);
    CHECK(t >= 0.5 * bound);  // the bound is not vacuous
  }
  CHECK(reachingTimeBound(p, 0.0) == 0.0);
}

TEST_CASE("Lyapunov function does not increase beyond the discretisation", "[controller]") {
  // Matched model (Mbar = M, same sign regularisation as the plant), no saturation, no stops,
  // constant tau_k: V = s^2/2 + psi_tilde' Gamma^-1 psi_tilde / 2 has V' <= 0 in continuous time.
  // Start on the reference (e(0) = 0, so g(0) = 0: Caputo and RL coincide). What is left is the
  // discretisation (ZOH, explicit Euler on psi_hat), so the increases must shrink with h.
  auto worstIncrease = [](double h, double* v_start, double* v_end) {
    Scenario sc = test::defaultScenario();
    sc.profile.drive.i_max_A = 100.0;  // the peak command here is ~6 A
    sc.controller.Mbar = derivePlant(sc.profile).normalised_inertia;
    sc.run.dt_s = h;
    sc.run.duration_s = 10.0;
    sc.run.theta0_deg = 45.0;
    sc.run.omega0_deg_s = 30.0 * 2 * M_PI * 0.16;  // theta_d'(0)
    const DerivedPlant d = derivePlant(sc.profile);
    const Eigen::VectorXd psi = nominalEstimate(sc.controller, d, 0.0);
    double worst = 0.0, previous = -1.0;
    bool first = true;
    test::runWith(sc, [&](const Sample& row) {
      Eigen::VectorXd tilde(4);
      for (int j = 0; j < 4; ++j) tilde(j) = row.psi[j] - psi(j);
      const double v = 0.5 * row.s * row.s + 0.5 * tilde.squaredNorm() / sc.controller.gamma;
      REQUIRE_FALSE(row.saturated);
      REQUIRE_FALSE(row.stop_contact);
      if (first) *v_start = v;
      if (!first) worst = std::max(worst, v - previous);
      first = false;
      previous = v;
      *v_end = v;
    });
    return worst;
  };
  double v0 = 0, v1 = 0, u0 = 0, u1 = 0;
  const double coarse = worstIncrease(1e-3, &v0, &v1);
  const double fine = worstIncrease(2.5e-4, &u0, &u1);
  CAPTURE(coarse, fine, v0, v1);
  CHECK(v1 < v0);              // V has not grown over the run
  CHECK(coarse < 1e-3 * v0);   // per-step increases are tiny against V itself
  CHECK(fine < coarse / 8.0);  // and vanish like h^1.5 or faster (4x smaller h; measured ~h^2)
}

TEST_CASE("Caputo derivative: no current spike at start-up", "[controller]") {
  // e(0) = 45 deg, so g(0) = sig(e0)^alpha != 0. A Riemann-Liouville D^beta would add
  // g(0) t^-beta / Gamma(1 - beta) to k D^beta[g]: at t = h that alone is ~11.6 rad/s^2, i.e.
  // ~58 A of command through Mbar = 5. The Caputo term stays small from the first step on.
  Scenario sc = test::defaultScenario();
  const ControllerParams& p = sc.controller;
  const double h = sc.run.dt_s;
  const double g0 = std::pow(M_PI / 4, p.alpha);
  const double rl_extra = p.k * g0 * std::pow(h, -p.beta) / std::tgamma(1 - p.beta);
  REQUIRE(p.Mbar * rl_extra > 50.0);
  // Replay the controller on the simulated measurements to read its k D^beta[g] term.
  const auto trajectory = makeTrajectory(sc.trajectory);
  // Same SOE horizon as the simulation (duration + 2 h), hence the same exponentials.
  Controller replay(p, h, FractionalMethod::Fast, {sc.run.soe_tolerance, sc.run.duration_s + 2 * h},
                    Eigen::VectorXd::Zero(4));
  Simulation sim(sc);
  double worst_feed = 0.0, worst_jump_A = 0.0, previous_cmd = 0.0;
  for (int n = 0; n < 200 && sim.advance(); ++n) {
    const Sample& row = sim.sample();
    const Reference ref = trajectory->sample(row.t_s);
    const ControlOutput out = replay.update(row.t_s, {row.theta_rad, row.omega_rad_s}, ref);
    REQUIRE(out.command_A == row.current_cmd_A);  // the replay is the same computation
    worst_feed = std::max(worst_feed, std::fabs(out.regressor_accel - ref.acceleration_rad_s2));
    if (n >= 2) worst_jump_A = std::max(worst_jump_A, std::fabs(row.current_cmd_A - previous_cmd));
    previous_cmd = row.current_cmd_A;
  }
  CAPTURE(worst_feed, rl_extra, worst_jump_A);
  CHECK(worst_feed < 0.2 * rl_extra);  // 10x below what RL alone would add
  CHECK(worst_jump_A < 5.0);           // after the first period the command moves smoothly
}

TEST_CASE("Pseudo-sign avoids the chattering of sign", "[controller]") {
  Scenario sc = test::defaultScenario();
  const RunMetrics pseudo = runToEnd(sc);
  sc.controller.switching = SwitchingFunction::Sign;
  const RunMetrics sign = runToEnd(sc);
  CAPTURE(pseudo.chattering_index_A_per_s, sign.chattering_index_A_per_s);
  CHECK(sign.chattering_index_A_per_s >= 10.0 * pseudo.chattering_index_A_per_s);
}
