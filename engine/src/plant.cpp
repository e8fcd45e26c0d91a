#include "kjosim/plant.h"

#include <algorithm>
#include <cmath>

namespace kjosim {

PlantParams makePlantParams(const Profile& profile) {
  const DerivedPlant d = derivePlant(profile);
  PlantParams p{};
  p.inertia_kgm2 = d.inertia_kgm2;
  p.viscous_Nms_per_rad = d.viscous_Nms_per_rad;
  p.coulomb_Nm = d.coulomb_Nm;
  p.gravity_Nm = d.gravity_Nm;
  p.km_Nm_per_A = d.km_Nm_per_A;
  p.stop_stiffness_Nm_per_rad = profile.plant.stop_stiffness_Nm_per_rad;
  p.stop_damping_Nms_per_rad = profile.plant.stop_damping_Nms_per_rad;
  p.friction_smoothing_rad_s = profile.plant.friction_smoothing_rad_s;
  return p;
}

double stopTorque(const PlantParams& p, double theta, double omega) {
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

Plant::Plant(PlantParams params, const HumanTorque* human_torque)
    : params_(params),
      human_(human_torque && human_torque->active() ? human_torque : nullptr),
      inv_inertia_(1.0 / params.inertia_kgm2),
      inv_smoothing_(1.0 / params.friction_smoothing_rad_s) {}

double Plant::humanTorque(double t, const PlantState& x) const {
  return human_ ? human_->torque(t, x.theta_rad, x.omega_rad_s) : 0.0;
}

PlantState Plant::derivatives(double t, const PlantState& x, double current_A) const {
  return {x.omega_rad_s,
          acceleration(t, x.theta_rad, x.omega_rad_s, std::cos(x.theta_rad), current_A)};
}

PlantState Plant::rk4Step(double t, const PlantState& x, double i, double dt) const {
  return integrate(t, x, i, dt, 1);
}

namespace {
// cos and sin of a small angle d by their Taylor series.
inline void smallSinCos(double d, double& s, double& c) {
  // Reciprocals as constants: a division costs ~4x a multiplication.
  constexpr double k2 = 1.0 / 2, k24 = 1.0 / 24, k720 = 1.0 / 720;
  constexpr double k6 = 1.0 / 6, k120 = 1.0 / 120, k5040 = 1.0 / 5040;
  const double d2 = d * d;
  c = 1.0 - d2 * (k2 - d2 * (k24 - d2 * k720));
  s = d * (1.0 - d2 * (k6 - d2 * (k120 - d2 * k5040)));
}

// Below this the truncated series errs by less than 0.01^8 / 8! = 2.5e-21.
constexpr double kSmallAngle_rad = 0.01;

// cos(theta0 + d) = c - s d - c d^2/2 + s d^3/6 + c d^4/24 - s d^5/120 for |d| <= 0.01
// (error < 0.01^6/720 = 1.4e-15), evaluated in Estrin form to keep the latency short.
struct CosShift {
  double c, p1, p2, p3, p4, p5, theta0, sin0;
  CosShift(double cos0, double s0, double th0)
      : c(cos0),
        p1(-s0),
        p2(-0.5 * cos0),
        p3(s0 / 6.0),
        p4(cos0 / 24.0),
        p5(-s0 / 120.0),
        theta0(th0),
        sin0(s0) {}
  double operator()(double d) const {
    if (std::fabs(d) > kSmallAngle_rad) return std::cos(theta0 + d);
    const double d2 = d * d;
    return (c + d * p1) + d2 * ((p2 + d * p3) + d2 * (p4 + d * p5));
  }
};
}  // namespace

PlantState Plant::integrate(double t, const PlantState& x0, double i, double dt,
                            long long substeps) const {
  double theta = x0.theta_rad, omega = x0.omega_rad_s;
  double c = std::cos(theta), s = std::sin(theta);
  const double half = 0.5 * dt, sixth = dt / 6.0;
  for (long long k = 0; k < substeps; ++k) {
    const double tk = t + static_cast<double>(k) * dt;
    const CosShift cos_at(c, s, theta);
    const double a1 = acceleration(tk, theta, omega, c, i);
    const double w1 = omega;
    const double d2 = half * w1, w2 = omega + half * a1;
    const double a2 = acceleration(tk + half, theta + d2, w2, cos_at(d2), i);
    const double d3 = half * w2, w3 = omega + half * a2;
    const double a3 = acceleration(tk + half, theta + d3, w3, cos_at(d3), i);
    const double d4 = dt * w3, w4 = omega + dt * a3;
    const double a4 = acceleration(tk + dt, theta + d4, w4, cos_at(d4), i);
    const double dtheta = sixth * (w1 + 2.0 * w2 + 2.0 * w3 + w4);
    // Rotate (c, s) by the increment; re-anchored exactly at every call (one control period).
    if (std::fabs(dtheta) <= kSmallAngle_rad) {
      double sd, cd;
      smallSinCos(dtheta, sd, cd);
      const double c_next = c * cd - s * sd;
      s = s * cd + c * sd;
      c = c_next;
    } else {
      c = std::cos(theta + dtheta);
      s = std::sin(theta + dtheta);
    }
    theta += dtheta;
    omega += sixth * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  return {theta, omega};
}

bool Plant::inContactWithStop(const PlantState& x) const {
  return x.theta_rad < params_.theta_min_rad || x.theta_rad > params_.theta_max_rad;
}

}  // namespace kjosim
