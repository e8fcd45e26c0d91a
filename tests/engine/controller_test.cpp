// Controllers (docs/model.md §2): the control law term by term, the Lyapunov function, the Caputo
// start-up, the finite-time bound and chattering.
#include "engine/control/controller.h"
#include "engine/control/control_law.h"

#include <cmath>

#include "test_support.h"

using namespace kjosim;

namespace {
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
    Controller c(p, ControlLawContext{h, FractionalMethod::Fast, {}, psi0, {}});
    const ControlOutput out = c.update(0.0, x, r);
    const double s = de + p.k * e;
    CHECK(out.surface_rad_s == Approx(s));
    CHECK(out.command_A == Approx(p.Mbar * (r.acceleration_rad_s2 + p.k * de + reach(s)) + y_psi));
    // Adaptive law: psi += h Gamma / Mbar * Y^T s.
    CHECK(c.state().psi_hat(1) == Approx(-1.0 + h * p.gamma / p.Mbar * y[1] * s));
  }
  SECTION("ITSMC: s = e' + k sig(e)^alpha") {
    p.type = ControllerType::Itsmc;
    Controller c(p, ControlLawContext{h, FractionalMethod::Fast, {}, psi0, {}});
    const ControlOutput out = c.update(0.0, x, r);
    const double s = de + p.k * sig(e, p.alpha);
    CHECK(out.surface_rad_s == Approx(s));
    const double feed = p.k * p.alpha * std::pow(e, p.alpha - 1) * de;
    CHECK(out.command_A == Approx(p.Mbar * (r.acceleration_rad_s2 + feed + reach(s)) + y_psi));
  }
  SECTION("FFOASMC at t = 0: the integral and the Caputo derivative of g are 0") {
    Controller c(p, ControlLawContext{h, FractionalMethod::Fast, {}, psi0, {}});
    const ControlOutput out = c.update(0.0, x, r);
    CHECK(out.surface_rad_s == Approx(de));
    CHECK(out.command_A == Approx(p.Mbar * (r.acceleration_rad_s2 + reach(de)) + y_psi));
  }
  SECTION("extended regressor: fifth column th_r'' = theta_d'' + k D^beta[g]") {
    p.type = ControllerType::Ismc;
    p.regressor = RegressorKind::Extended;
    Eigen::VectorXd psi5(5);
    psi5 << 0.1, -1.0, 0.05, 0.02, -2.0;
    Controller c(p, ControlLawContext{h, FractionalMethod::Fast, {}, psi5, {}});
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

TEST_CASE("The finite-time bound is the exact reaching time of the reaching law", "[controller]") {
  // Closed form of the reaching time of s' = -rho s - mu sig(s)^lambda (eta = 0), derived here
  // independently of the controller's formula. For s > 0 (s < 0 is symmetric) substitute
  // w = s^(1 - lambda):
  //   w' = (1 - lambda) s^(-lambda) s' = -(1 - lambda) (rho w + mu),
  // a linear ODE: w(t) + mu/rho = (w0 + mu/rho) exp(-rho (1 - lambda) t). w (hence s) is 0 at
  //   T = ln(1 + rho w0 / mu) / (rho (1 - lambda)),  w0 = |s0|^(1 - lambda).
  // Lemma 1 bounds T with Vs = s^2/2: Vs' = s s' = -2 rho Vs - 2^((1+lambda)/2) mu
  // Vs^((1+lambda)/2) holds with EQUALITY for this ODE, so the bound of Eq. 37,
  //   Ts = ln(1 + 2 rho Vs0^((1-lambda)/2) / (2^((1+lambda)/2) mu)) / (rho (1 - lambda)),
  // must equal T: 2 Vs0^((1-lambda)/2) / 2^((1+lambda)/2) = 2 |s0|^(1-lambda) 2^(-(1-lambda)/2)
  // / 2^((1+lambda)/2) = |s0|^(1-lambda). Any other formula (a factor off, a wrong power) fails.
  auto exactReachingTime = [](const ControllerParams& p, double s0) {
    const double w0 = std::pow(std::fabs(s0), 1.0 - p.lambda);
    return std::log(1.0 + p.rho * w0 / p.mu) / (p.rho * (1.0 - p.lambda));
  };
  // A second, numerical check of the closed form itself: integrate the smooth linear ODE in w by
  // RK4 until w changes sign (linear interpolation at the crossing).
  auto integratedReachingTime = [](const ControllerParams& p, double s0) {
    const double c = 1.0 - p.lambda, dt = 1e-4;
    auto f = [&](double w) { return -c * (p.rho * w + p.mu); };
    double w = std::pow(std::fabs(s0), c), t = 0.0;
    while (true) {
      const double k1 = f(w), k2 = f(w + 0.5 * dt * k1), k3 = f(w + 0.5 * dt * k2),
                   k4 = f(w + dt * k3);
      const double next = w + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      if (next <= 0.0) return t + dt * w / (w - next);
      w = next;
      t += dt;
    }
  };
  struct Gains {
    double rho, mu, lambda;
  };
  for (const Gains g : {Gains{3.0, 1.0, 0.9}, Gains{0.5, 4.0, 0.3}, Gains{10.0, 0.2, 0.6}}) {
    ControllerParams p;
    p.rho = g.rho;
    p.mu = g.mu;
    p.lambda = g.lambda;
    for (double s0 : {0.05, 0.5263789, 3.0, -1.7, 1e-6}) {
      const double bound = reachingTimeBound(p, s0);
      const double exact = exactReachingTime(p, s0);
      CAPTURE(g.rho, g.mu, g.lambda, s0, bound, exact);
      CHECK(bound == Approx(exact).epsilon(1e-9));
      CHECK(integratedReachingTime(p, s0) == Approx(exact).margin(1e-7));
    }
  }
  CHECK(reachingTimeBound(ControllerParams{}, 0.0) == 0.0);
}

TEST_CASE("Eq. 37 on the default scenario, computed by hand", "[controller]") {
  // rho = 3, mu = 1, lambda = 0.9. FFOASMC at t = 0: I^(1-beta)[g](0) = 0, so s(0) = e'(0) =
  // theta_d'(0) = (pi/6)(2 pi 0.16) = 0.5263789013914324 rad/s (theta'(0) = 0).
  //   Vs(0)           = 0.5 * 0.5263789013914324^2 = 0.1385373739150257
  //   Vs(0)^0.05      = 0.9058960115187245
  //   2^((1+0.9)/2)   = 2^0.95 = 1.931872657849691
  //   2 rho Vs^0.05 / (2^0.95 mu) = 6 * 0.9058960115187245 / 1.931872657849691 = 2.81352709611942
  //   ln(1 + 2.81352709611942) = 1.3385545079120886
  //   Ts = 1.3385545079120886 / (3 * 0.1) = 4.461848359706963 s
  const ControllerParams p;
  CHECK(reachingTimeBound(p, 0.5263789013914324) == Approx(4.461848359706963).epsilon(1e-12));
}

TEST_CASE("FFOASMC after t = 0: s and k D^beta[g] equal the exact fractional operators",
          "[controller]") {
  // Feed the controller an error whose g = sig(e)^alpha is affine in t: e(t) = (c + a t)^(1/alpha),
  // so g(t) = c + a t with g(0) = c != 0. Exact values (gamma = 1 - beta):
  //   I^gamma[g](t) = c t^gamma / Gamma(1 + gamma) + a t^(1 + gamma) / Gamma(2 + gamma)
  //   Caputo D^beta[g](t) = a t^(1 - beta) / Gamma(2 - beta)   (a constant has D^beta = 0)
  // Both schemes are exact for piecewise-linear g; the SOE path within its 1e-10 tolerance.
  // The same g is pushed into the library's reference operator as a second check.
  const double c = 0.2, a = 0.15, h = 1e-3;
  for (double beta : {0.99, 0.7}) {
    for (auto method : {FractionalMethod::Fast, FractionalMethod::Reference}) {
      ControllerParams p;
      p.beta = beta;
      p.eta = 0.0;  // keep the check on s and the feed term
      Eigen::VectorXd psi0(4);
      psi0 << 0.3, -1.2, 0.04, 0.1;
      Controller ctl(p, ControlLawContext{h, method, {1e-10, 10.0}, psi0, {}});
      ReferenceFractionalMemory ref(beta, h);
      const double gam = 1.0 - beta;
      double worst_s = 0.0, worst_feed = 0.0, worst_ref = 0.0;
      int checked = 0;
      for (int n = 0; n <= 3000; ++n) {
        const double t = n * h;
        const double g = c + a * t;
        const double e = std::pow(g, 1.0 / p.alpha);
        const double de = a / p.alpha * std::pow(g, 1.0 / p.alpha - 1.0);  // e'(t)
        const Reference r{0.9 + 0.1 * std::sin(t), 0.1 * std::cos(t), -0.1 * std::sin(t)};
        const PlantState x{r.angle_rad - e, r.velocity_rad_s - de};
        const ControlOutput out = ctl.update(t, x, r);
        ref.push(g);
        const double integral = c * std::pow(t, gam) / std::tgamma(1.0 + gam) +
                                a * std::pow(t, 1.0 + gam) / std::tgamma(2.0 + gam);
        const double derivative = a * std::pow(t, 1.0 - beta) / std::tgamma(2.0 - beta);
        if (n % 250 != 0 || n == 0) continue;  // later times: 0.25 s ... 3 s
        ++checked;
        worst_s = std::max(worst_s, std::fabs(out.surface_rad_s - (de + p.k * integral)));
        worst_feed = std::max(worst_feed, std::fabs(out.regressor_accel -
                                                    (r.acceleration_rad_s2 + p.k * derivative)));
        worst_ref = std::max(worst_ref, std::fabs(out.surface_rad_s - (de + p.k * ref.integral())) +
                                            std::fabs(out.regressor_accel - r.acceleration_rad_s2 -
                                                      p.k * ref.derivative()));
      }
      CAPTURE(beta, static_cast<int>(method), worst_s, worst_feed, worst_ref);
      CHECK(checked == 12);
      CHECK(worst_s < 1e-8);
      CHECK(worst_feed < 1e-8);
      CHECK(worst_ref < 1e-8);
    }
  }
}

TEST_CASE("FFOASMC approaches ITSMC as beta -> 1", "[controller]") {
  // I^(1-beta)[g] -> g and D^beta[g] -> g' as beta -> 1, so FFOASMC's s and u tend to ITSMC's
  // s = e' + k sig(e)^alpha and u = theta_d'' + k alpha |e|^(alpha-1) e' + reach(s). For g
  // away from 0 the gap is O(1 - beta): it must shrink about 10x per decade of 1 - beta.
  // e(t) = 0.3 + 0.1 sin(2t) > 0 with its exact derivative; compared from t = 1 s to 3 s.
  const double h = 1e-3;
  auto gap = [&](double beta, double* feed_gap) {
    ControllerParams p;
    p.beta = beta;
    ControllerParams pi = p;
    pi.type = ControllerType::Itsmc;
    Controller ff(
        p, ControlLawContext{h, FractionalMethod::Reference, {}, Eigen::VectorXd::Zero(4), {}});
    Controller it(
        pi, ControlLawContext{h, FractionalMethod::Reference, {}, Eigen::VectorXd::Zero(4), {}});
    double worst_s = 0.0, worst_feed = 0.0;
    for (int n = 0; n <= 3000; ++n) {
      const double t = n * h;
      const double e = 0.3 + 0.1 * std::sin(2 * t), de = 0.2 * std::cos(2 * t);
      const Reference r{1.0, 0.0, 0.0};
      const PlantState x{r.angle_rad - e, -de};
      const ControlOutput a = ff.update(t, x, r), b = it.update(t, x, r);
      if (t < 1.0) continue;
      worst_s = std::max(worst_s, std::fabs(a.surface_rad_s - b.surface_rad_s));
      worst_feed = std::max(worst_feed, std::fabs(a.regressor_accel - b.regressor_accel));
    }
    *feed_gap = worst_feed;
    return worst_s;
  };
  double f2 = 0, f3 = 0, f4 = 0;
  const double g2 = gap(0.99, &f2), g3 = gap(0.999, &f3), g4 = gap(0.9999, &f4);
  CAPTURE(g2, g3, g4, f2, f3, f4);
  // Measured: the s gap is (1 - beta) x 1.00 (0.0100, 0.00100, 0.000100); the feed gap falls
  // 0.0059 -> 0.00087 and then stops at the L1 scheme's own error at h = 1 ms (~4e-4).
  CHECK(g3 < 0.2 * g2);
  CHECK(g4 < 0.2 * g3);
  CHECK(g4 < 2e-4);  // against |k sig(e)^alpha| ~ 0.5
  CHECK(f3 < 0.3 * f2);
  CHECK(f4 < f3);
  CHECK(f4 < 1e-3);
}

TEST_CASE("ITSMC: negative errors and the |e| floor of k alpha |e|^(alpha-1) e'", "[controller]") {
  ControllerParams p;
  p.type = ControllerType::Itsmc;
  p.switching = SwitchingFunction::Sign;
  const double h = 1e-3;
  auto reach = [&](double s) {
    return p.rho * s + p.mu * sig(s, p.lambda) + p.eta * (s > 0 ? 1 : (s < 0 ? -1 : 0));
  };
  struct Case {
    double e, de;
    double floored_abs_e;  // max(|e|, 1e-4), written out
  };
  // e = -0.3: sig(e)^0.8 = -0.3^0.8 = -0.381678; |e|^-0.2 = 0.3^-0.2 = 1.272260.
  // e = 2e-5 and -2e-5: below the 1e-4 floor, so |e|^-0.2 is taken at 1e-4: 10^0.8 = 6.309573
  // (at 2e-5 itself it would be 8.705506). e = 0: no division by zero, the floor again.
  for (const Case c : {Case{-0.3, 0.1, 0.3}, Case{-0.3, -0.25, 0.3}, Case{2e-5, 0.4, 1e-4},
                       Case{-2e-5, -0.4, 1e-4}, Case{0.0, 0.4, 1e-4}}) {
    Controller ctl(p,
                   ControlLawContext{h, FractionalMethod::Fast, {}, Eigen::VectorXd::Zero(4), {}});
    const Reference r{0.5, 0.2, 0.3};
    const PlantState x{r.angle_rad - c.e, r.velocity_rad_s - c.de};
    const ControlOutput out = ctl.update(0.5, x, r);
    const double s = c.de + p.k * sig(c.e, p.alpha);
    const double feed = p.k * p.alpha * std::pow(c.floored_abs_e, p.alpha - 1.0) * c.de;
    CAPTURE(c.e, c.de, out.surface_rad_s, out.regressor_accel);
    REQUIRE(std::isfinite(out.command_A));
    CHECK(out.error_rad == Approx(c.e).margin(1e-15));
    CHECK(out.surface_rad_s == Approx(s).margin(1e-12));
    CHECK(out.regressor_accel == Approx(r.acceleration_rad_s2 + feed).margin(1e-12));
    CHECK(out.command_A == Approx(p.Mbar * (r.acceleration_rad_s2 + feed + reach(s))).margin(1e-9));
  }
  // The hand values above, as numbers (guards the test's own formulas).
  CHECK(sig(-0.3, 0.8) == Approx(-0.381678).epsilon(1e-5));
  CHECK(std::pow(1e-4, -0.2) == Approx(6.309573).epsilon(1e-6));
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
    const PlantParameters d = derivePlant(sc.profile);
    const Eigen::VectorXd psi = nominalEstimate(sc.controller, d, 0.0);
    double worst = 0.0, previous = -1.0;
    bool first = true;
    test::runWith(sc, [&](const Sample& row) {
      Eigen::VectorXd tilde(4);
      for (int j = 0; j < 4; ++j) tilde(j) = row.psi[j] - psi(j);
      const double v = 0.5 * row.surface_rad_s * row.surface_rad_s +
                       0.5 * tilde.squaredNorm() / sc.controller.gamma;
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
  Controller replay(p, ControlLawContext{h,
                                         FractionalMethod::Fast,
                                         {sc.run.soe_tolerance, sc.run.duration_s + 2 * h},
                                         Eigen::VectorXd::Zero(4),
                                         derivePlant(sc.profile)});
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
