#include "engine/model/plant.h"

#include <algorithm>
#include <cmath>

namespace kjosim {

double stopTorque(const PlantParameters& p, double theta, double omega) {
  // Unilateral: the stop can push back but never pulls (no sticking when leaving it).
  if (theta < p.theta_min_rad) {
    return std::max(0.0, p.stop_stiffness_Nm_per_rad * (p.theta_min_rad - theta) -
                             p.stop_damping_Nms_per_rad * omega);
  }
  if (theta > p.theta_max_rad) {
    return std::min(0.0, -p.stop_stiffness_Nm_per_rad * (theta - p.theta_max_rad) -
                             p.stop_damping_Nms_per_rad * omega);
  }
  return 0.0;
}

Plant::Plant(PlantParameters params, const HumanTorque* human_torque)
    : params_(params),
      human_(human_torque && human_torque->active() ? human_torque : nullptr),
      inv_inertia_(1.0 / params.inertia_kgm2),
      inv_smoothing_(1.0 / params.friction_smoothing_rad_s) {}

double Plant::humanTorque(double t, const PlantState& x) const {
  return human_ ? human_->torque(t, x.theta_rad, x.omega_rad_s) : 0.0;
}

PlantState Plant::derivatives(double t, const PlantState& x, double current_A,
                              double external_torque_Nm) const {
  return {x.omega_rad_s, acceleration(t, x.theta_rad, x.omega_rad_s, std::cos(x.theta_rad),
                                      current_A, external_torque_Nm)};
}

PlantState Plant::rk4Step(double t, const PlantState& x, double i, double dt) const {
  return integrate(t, x, i, dt, 1);
}

namespace {
// cos and sin of a small angle d by their Taylor series, in Estrin form (short latency).
inline void smallSinCos(double d, double& s, double& c) {
  // Reciprocals as constants: a division costs ~4x a multiplication.
  constexpr double k2 = 1.0 / 2, k24 = 1.0 / 24, k720 = 1.0 / 720;
  constexpr double k6 = 1.0 / 6, k120 = 1.0 / 120, k5040 = 1.0 / 5040;
  const double d2 = d * d, d4 = d2 * d2;
  c = (1.0 - d2 * k2) + d4 * (k24 - d2 * k720);
  s = d * ((1.0 - d2 * k6) + d4 * (k120 - d2 * k5040));
}

// Below this the truncated series err by less than 0.02^8 / 8! = 6.4e-19.
constexpr double kSmallAngle_rad = 0.02;
// A shift by e from an anchor uses the quartic of cos(e), sin(e): error < e^5 / 120 = 8.4e-18.
constexpr double kSmallShift_rad = 1e-3;

// g cos and g sin of theta0 + y, y measured from the angle at the start of integrate().
struct Gravity {
  double G, H;  // g cos, g sin, rad/s^2
};

class GravityTable {
 public:
  GravityTable(double g, double theta0, double cos0, double sin0)
      : g_(g), theta0_(theta0), gc_(g * cos0), gs_(g * sin0) {}
  Gravity at(double y) const {
    if (std::fabs(y) > kSmallAngle_rad) {
      return {g_ * std::cos(theta0_ + y), g_ * std::sin(theta0_ + y)};
    }
    double sy, cy;
    smallSinCos(y, sy, cy);
    return {gc_ * cy - gs_ * sy, gs_ * cy + gc_ * sy};
  }
  /// g cos(theta0 + y + e) from the anchor a = at(y): a few flops after e is known.
  double shifted(const Gravity& a, double y, double e) const {
    if (std::fabs(e) > kSmallShift_rad) return at(y + e).G;
    constexpr double k6 = 1.0 / 6, k24 = 1.0 / 24;
    const double e2 = e * e;
    return (a.G - a.H * e) - e2 * ((a.G * 0.5 - a.H * k6 * e) - a.G * k24 * e2);
  }
  Gravity start() const { return {gc_, gs_}; }

 private:
  double g_, theta0_, gc_, gs_;
};
}  // namespace

template <class Motor>
PlantState Plant::integrateWith(double t, const PlantState& x0, Motor motor_of, double dt,
                                long long substeps, double cos0, double sin0) const {
  const PlantParameters& p = params_;
  // theta'' = motor + g cos(theta) - kc sgn(omega) - kv omega + extra / J, all per J.
  const double kc = p.coulomb_Nm * inv_inertia_;
  const double kv = p.viscous_Nms_per_rad * inv_inertia_;
  const double half = 0.5 * dt, sixth = dt / 6.0;
  const double kv_half = kv * half, kv_dt = kv * dt;
  const double h2_4 = half * half, h2_2 = dt * half, h2_6 = dt * sixth;
  const bool human = human_ != nullptr;  // stops are checked per stage, they are rare
  const GravityTable gravity(p.gravity_Nm * inv_inertia_, x0.theta_rad, cos0, sin0);

  // Classical RK4. Two rearrangements keep the chain of dependent operations short (the plant
  // is most of a control step):
  //  - theta'' is affine in omega: a stage is the part fixed by the substep's start minus
  //    kv h a_prev, so it waits on one multiply-add of the previous stage;
  //  - g cos of a stage angle comes from anchors on the line theta0 + m h omega0 / 2 (stage 1 of
  //    substep j at m = 2j, stages 2-3 at 2j+1, stage 4 at 2j+2), which depend on nothing
  //    computed in the loop, shifted by the stage's small distance e from its anchor; e is
  //    carried by recurrences, so it is known a few operations after the stage values.
  const double theta0 = x0.theta_rad, omega0 = x0.omega_rad_s;
  const double grid = half * omega0;  // anchor spacing, rad
  double theta = theta0, omega = omega0;
  double e1 = 0.0;                   // theta - (theta0 + 2j grid) at the start of substep j
  double W = 0.0;                    // omega - omega0
  Gravity g_even = gravity.start();  // anchor m = 2j
  auto stage = [&](double tt, double th, double w, double fixed, double gcos) {
    double x = (fixed - kc * smoothSign(w)) + gcos;
    if (human || th < p.theta_min_rad || th > p.theta_max_rad)
      x += extraTorque(tt, th, w) * inv_inertia_;
    return x;
  };
  for (long long k = 0; k < substeps; ++k) {
    const double tk = t + static_cast<double>(k) * dt;
    const double y_even = static_cast<double>(2 * k) * grid;
    const double y_odd = y_even + grid, y_next = y_even + 2.0 * grid;
    const Gravity g_odd = gravity.at(y_odd), g_next = gravity.at(y_next);
    const double fixed = motor_of(k) - kv * omega;
    const double e_mid = e1 + half * W, e_end = e1 + dt * W;

    const double w1 = omega;
    const double a1 = stage(tk, theta, w1, fixed, gravity.shifted(g_even, y_even, e1));
    const double d2 = half * w1, w2 = omega + half * a1;
    const double a2 =
        stage(tk + half, theta + d2, w2, fixed, gravity.shifted(g_odd, y_odd, e_mid)) -
        kv_half * a1;
    const double d3 = half * w2, w3 = omega + half * a2;
    const double e3 = e_mid + h2_4 * a1;
    const double a3 =
        stage(tk + half, theta + d3, w3, fixed, gravity.shifted(g_odd, y_odd, e3)) - kv_half * a2;
    const double d4 = dt * w3, w4 = omega + dt * a3;
    const double e4 = e_end + h2_2 * a2;
    const double a4 =
        stage(tk + dt, theta + d4, w4, fixed, gravity.shifted(g_next, y_next, e4)) - kv_dt * a3;

    const double dtheta = sixth * (w1 + 2.0 * w2 + 2.0 * w3 + w4);
    const double domega = sixth * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    theta += dtheta;
    omega += domega;
    // dtheta - h omega0 = h (omega - omega0) + h^2/6 (a1 + a2 + a3).
    e1 = e_end + h2_6 * ((a1 + a2) + a3);
    W += domega;
    g_even = g_next;
  }
  return {theta, omega};
}

PlantState Plant::integrate(double t, const PlantState& x0, double i, double dt, long long substeps,
                            double cos0, double sin0) const {
  const double motor = params_.km_Nm_per_A * i * inv_inertia_;
  return integrateWith(
      t, x0, [motor](long long) { return motor; }, dt, substeps, cos0, sin0);
}

PlantState Plant::integrate(double t, const PlantState& x0, const double* i, double dt,
                            long long substeps, double cos0, double sin0) const {
  const double km = params_.km_Nm_per_A;
  const double inv_j = inv_inertia_;
  // The same rounding as the held-current path: km i / J evaluated as (km i) / J.
  return integrateWith(
      t, x0, [i, km, inv_j](long long k) { return km * i[k] * inv_j; }, dt, substeps, cos0, sin0);
}

PlantState Plant::integrate(double t, const PlantState& x0, double i, double tau_ext, double dt,
                            long long substeps, double cos0, double sin0) const {
  const double motor = (params_.km_Nm_per_A * i + tau_ext) * inv_inertia_;
  return integrateWith(
      t, x0, [motor](long long) { return motor; }, dt, substeps, cos0, sin0);
}

PlantState Plant::integrate(double t, const PlantState& x0, const double* i, double tau_ext,
                            double dt, long long substeps, double cos0, double sin0) const {
  const double km = params_.km_Nm_per_A;
  const double inv_j = inv_inertia_;
  return integrateWith(
      t, x0, [i, km, tau_ext, inv_j](long long k) { return (km * i[k] + tau_ext) * inv_j; }, dt,
      substeps, cos0, sin0);
}

bool Plant::inContactWithStop(const PlantState& x) const {
  return x.theta_rad < params_.theta_min_rad || x.theta_rad > params_.theta_max_rad;
}

}  // namespace kjosim
