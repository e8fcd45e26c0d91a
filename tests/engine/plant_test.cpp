// Plant: gravity equilibrium, mechanical stops, energy balance (docs/model.md §1).
#include "engine/model/plant.h"

#include <cmath>

#include "test_support.h"

using namespace kjosim;

namespace {
constexpr double kDeg = M_PI / 180.0;

PlantState simulate(const Plant& plant, PlantState x, double current_A, double duration_s,
                    double dt_s, double* max_theta = nullptr, double* min_theta = nullptr) {
  const long long n = std::llround(duration_s / dt_s);
  for (long long k = 0; k < n; ++k) {
    x = plant.rk4Step(k * dt_s, x, current_A, dt_s);
    if (max_theta) *max_theta = std::max(*max_theta, x.theta_rad);
    if (min_theta) *min_theta = std::min(*min_theta, x.theta_rad);
  }
  return x;
}
}  // namespace

TEST_CASE("At rest with zero current the shank settles at 90 deg", "[plant]") {
  Profile profile = test::referenceAdult();
  SECTION("viscous damping only: exactly at 90 deg") {
    profile.overrides.coulomb_Nm = 0.0;
    const Plant plant(derivePlant(profile), nullptr);
    for (double start_deg : {10.0, 60.0, 115.0}) {
      const PlantState end = simulate(plant, {start_deg * kDeg, 0.0}, 0.0, 60.0, 1e-3);
      CHECK(end.theta_rad / kDeg == Approx(90.0).margin(1e-3));
      CHECK(std::fabs(end.omega_rad_s) < 1e-5);
    }
  }
  SECTION("with Coulomb friction: at rest within the stiction band A / tau_g of 90 deg") {
    const PlantParameters p = derivePlant(profile);
    const Plant plant(p, nullptr);
    const double band_deg = std::asin(p.coulomb_Nm / p.gravity_Nm) / kDeg;  // ~2.4 deg
    for (double start_deg : {10.0, 60.0, 115.0}) {
      const PlantState end = simulate(plant, {start_deg * kDeg, 0.0}, 0.0, 60.0, 1e-3);
      CHECK(std::fabs(end.theta_rad / kDeg - 90.0) < band_deg);
      CHECK(std::fabs(end.omega_rad_s) < 1e-2);
    }
  }
}

TEST_CASE("Mechanical stops hold the shank at the ends of [0, 120] deg", "[plant]") {
  // The stops are a spring-damper (defaults of docs/model.md §6: 500 N m/rad, 5 N m s/rad): they
  // hold the shank at the range end up to their deflection. Driven at full current from 20 deg
  // inside the range, the overshoot is bounded by energy, 1/2 k d^2 <= T (20 deg + d), and the
  // shank comes to rest at the static deflection T / k (less the gravity and friction that help it
  // back).
  const Profile profile = test::referenceAdult();
  const PlantParameters p = derivePlant(profile);
  const Plant plant(p, nullptr);
  const double i_max = profile.drive.i_max_A;
  const double drive_Nm = p.km_Nm_per_A * i_max;
  const double k = p.stop_stiffness_Nm_per_rad, run_in = 20 * kDeg;
  const double energy_bound =
      (drive_Nm + std::sqrt(drive_Nm * drive_Nm + 2 * k * drive_Nm * run_in)) / k;
  const double static_deflection = drive_Nm / k;
  double max_theta = 0.0, min_theta = 10.0;
  const PlantState flexed = simulate(plant, {100 * kDeg, 0.0}, +i_max, 5.0, 1e-4, &max_theta);
  CAPTURE(max_theta / kDeg, energy_bound / kDeg, flexed.theta_rad / kDeg);
  CHECK(max_theta <= p.theta_max_rad + energy_bound);
  CHECK(flexed.theta_rad > p.theta_max_rad);
  CHECK(flexed.theta_rad <= p.theta_max_rad + static_deflection);
  CHECK(std::fabs(flexed.omega_rad_s) < 1e-3);
  const PlantState extended =
      simulate(plant, {20 * kDeg, 0.0}, -i_max, 5.0, 1e-4, nullptr, &min_theta);
  CHECK(min_theta >= p.theta_min_rad - energy_bound);
  CHECK(extended.theta_rad < p.theta_min_rad);
  CHECK(extended.theta_rad >= p.theta_min_rad - static_deflection - 1e-9);
  CHECK(std::fabs(extended.omega_rad_s) < 1e-3);
  SECTION("released, the shank returns inside the range") {
    const PlantState back = simulate(plant, flexed, 0.0, 10.0, 1e-4);
    CHECK(back.theta_rad < p.theta_max_rad);
    CHECK(back.theta_rad > p.theta_min_rad);
  }
  SECTION("a passive swing into the stop penetrates at most sqrt(2 E_kin / k)") {
    const PlantState start{110 * kDeg, 2.0};  // 115 deg/s toward the upper stop
    double peak = 0.0;
    simulate(plant, start, 0.0, 2.0, 1e-4, &peak);
    const double bound = std::sqrt(p.inertia_kgm2 * 2.0 * 2.0 / k);
    CHECK(peak <= p.theta_max_rad + bound);
  }
  SECTION("unilateral: the stop pushes back but never pulls") {
    CHECK(stopTorque(p, -0.01, 10.0) == 0.0);  // leaving the lower stop fast: no sticking
    CHECK(stopTorque(p, -0.01, -1.0) > 0.0);
    CHECK(stopTorque(p, 2.2, -20.0) == 0.0);
    CHECK(stopTorque(p, 2.2, 1.0) < 0.0);
    CHECK(stopTorque(p, 1.0, 5.0) == 0.0);
  }
}

TEST_CASE("Energy balance with friction off", "[plant]") {
  Profile profile = test::referenceAdult();
  profile.overrides.coulomb_Nm = 0.0;
  profile.overrides.viscous_Nms_per_rad = 0.0;
  const PlantParameters p = derivePlant(profile);
  const Plant plant(p, nullptr);
  const double current = -0.3;  // constant motor torque -2.4 N m: equilibrium near 78.5 deg
  // E = kinetic + gravity potential - work of the constant motor torque.
  auto energy = [&](const PlantState& x) {
    return 0.5 * p.inertia_kgm2 * x.omega_rad_s * x.omega_rad_s -
           p.gravity_Nm * std::sin(x.theta_rad) - p.km_Nm_per_A * current * x.theta_rad;
  };
  PlantState x{70 * kDeg, 0.0};
  const double e0 = energy(x);
  double worst = 0.0, min_theta = 10.0, max_theta = 0.0;
  for (int k = 0; k < 100000; ++k) {  // 10 s at 0.1 ms
    x = plant.rk4Step(k * 1e-4, x, current, 1e-4);
    worst = std::max(worst, std::fabs(energy(x) - e0));
    min_theta = std::min(min_theta, x.theta_rad);
    max_theta = std::max(max_theta, x.theta_rad);
  }
  CAPTURE(worst, min_theta / kDeg, max_theta / kDeg);
  CHECK(max_theta - min_theta > 10 * kDeg);  // it really swings, away from the stops
  CHECK(worst < 1e-9 * p.gravity_Nm);        // RK4 at 0.1 ms: error O(dt^4)
  SECTION("with friction the energy only decreases") {
    Profile damped = test::referenceAdult();
    const PlantParameters q = derivePlant(damped);
    const Plant lossy(q, nullptr);
    auto energy_q = [&](const PlantState& s) {
      return 0.5 * q.inertia_kgm2 * s.omega_rad_s * s.omega_rad_s -
             q.gravity_Nm * std::sin(s.theta_rad);
    };
    PlantState s{30 * kDeg, 0.0};
    double previous = energy_q(s);
    for (int k = 0; k < 20000; ++k) {
      s = lossy.rk4Step(k * 1e-4, s, 0.0, 1e-4);
      const double e = energy_q(s);
      REQUIRE(e <= previous + 1e-12);
      previous = e;
    }
  }
}

TEST_CASE("Derivatives follow the plant equation term by term", "[plant]") {
  const Profile profile = test::referenceAdult();
  const PlantParameters p = derivePlant(profile);
  HumanTorqueData constant;
  constant.mode = HumanTorqueMode::Constant;
  constant.constant_Nm = 1.5;
  const HumanTorque human(constant, 10.0);
  const Plant plant(p, &human);
  const PlantState x{0.7, 0.4};
  const PlantState d = plant.derivatives(0.0, x, 2.0);
  const double expected = (p.km_Nm_per_A * 2.0 + 1.5 - p.coulomb_Nm * std::tanh(0.4 / 1e-3) -
                           p.viscous_Nms_per_rad * 0.4 + p.gravity_Nm * std::cos(0.7)) /
                          p.inertia_kgm2;
  CHECK(d.theta_rad == 0.4);
  CHECK(d.omega_rad_s == Approx(expected).epsilon(1e-14));
}

TEST_CASE("integrate() equals a textbook RK4 over derivatives() to rounding", "[plant]") {
  // integrate() rearranges the stages for speed (affine in omega, cos by a Taylor shift): it must
  // still be the classical scheme. Reference: RK4 written out over derivatives() (std::cos).
  auto textbook = [](const Plant& plant, double t, PlantState x, double i, double dt, int n) {
    for (int k = 0; k < n; ++k, t += dt) {
      auto f = [&](double tt, const PlantState& y) { return plant.derivatives(tt, y, i); };
      const PlantState k1 = f(t, x);
      const PlantState k2 = f(t + dt / 2, {x.theta_rad + dt / 2 * k1.theta_rad,
                                           x.omega_rad_s + dt / 2 * k1.omega_rad_s});
      const PlantState k3 = f(t + dt / 2, {x.theta_rad + dt / 2 * k2.theta_rad,
                                           x.omega_rad_s + dt / 2 * k2.omega_rad_s});
      const PlantState k4 =
          f(t + dt, {x.theta_rad + dt * k3.theta_rad, x.omega_rad_s + dt * k3.omega_rad_s});
      x.theta_rad += dt / 6 * (k1.theta_rad + 2 * k2.theta_rad + 2 * k3.theta_rad + k4.theta_rad);
      x.omega_rad_s +=
          dt / 6 * (k1.omega_rad_s + 2 * k2.omega_rad_s + 2 * k3.omega_rad_s + k4.omega_rad_s);
    }
    return x;
  };
  Profile profile = test::referenceAdult();
  HumanTorqueData spasm;
  spasm.mode = HumanTorqueMode::Constant;
  spasm.constant_Nm = 1.5;
  const HumanTorque human(spasm, 100.0);
  const PlantParameters p = derivePlant(profile);
  const Plant bare(p, nullptr), with_human(p, &human);
  struct Case {
    const char* what;
    const Plant* plant;
    PlantState x;
    double current_A, dt_s;
    int substeps;
  };
  const Case cases[] = {
      {"free swing, default substep", &bare, {0.7, 2.0}, 1.5, 1e-4, 10},
      {"slow: tanh friction region", &bare, {1.2, 1e-4}, 0.0, 1e-4, 10},
      {"driven into the 120 deg stop", &bare, {2.08, 3.0}, 5.0, 1e-4, 10},
      {"into the 0 deg stop", &bare, {0.01, -3.0}, -5.0, 1e-4, 10},
      {"with human torque", &with_human, {0.5, -1.0}, 0.8, 1e-4, 10},
      {"one coarse substep (large angle increments)", &bare, {0.4, 8.0}, 2.0, 5e-3, 1},
      // Large stage accelerations: shifts beyond kSmallShift take the exact fallback.
      {"one coarse substep driven into the stop", &bare, {2.0, 4.0}, 8.0, 5e-3, 1},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    PlantState fast = c.x, ref = c.x;
    double t = 0.0, worst_theta = 0.0, worst_omega = 0.0;
    for (int step = 0; step < 2000; ++step) {  // 2000 control periods from the same state
      fast = c.plant->integrate(t, fast, c.current_A, c.dt_s, c.substeps);
      ref = textbook(*c.plant, t, ref, c.current_A, c.dt_s, c.substeps);
      t += c.dt_s * c.substeps;
      worst_theta = std::max(worst_theta, std::fabs(fast.theta_rad - ref.theta_rad));
      worst_omega = std::max(worst_omega, std::fabs(fast.omega_rad_s - ref.omega_rad_s) /
                                              std::max(1.0, std::fabs(ref.omega_rad_s)));
      ref = fast;  // compare one control period at a time: no drift of a chaotic-free swing
    }
    CAPTURE(worst_theta, worst_omega);
    CHECK(worst_theta < 1e-14);  // measured 0 (one period from the same state)
    CHECK(worst_omega < 1e-14);  // measured 1.8e-16 to 4.4e-16
  }
}
