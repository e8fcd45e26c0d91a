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

double smoothSign(double x, double width) {
  return std::tanh(x / width);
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
    : params_(params), human_(human_torque) {}

double Plant::humanTorque(double t, const PlantState& x) const {
  return human_ ? human_->torque(t, x.theta_rad, x.omega_rad_s) : 0.0;
}

PlantState Plant::derivatives(double t, const PlantState& x, double current_A) const {
  const PlantParams& p = params_;
  const double torque = p.km_Nm_per_A * current_A + humanTorque(t, x) -
                        p.coulomb_Nm * smoothSign(x.omega_rad_s, p.friction_smoothing_rad_s) -
                        p.viscous_Nms_per_rad * x.omega_rad_s +
                        p.gravity_Nm * std::cos(x.theta_rad) +
                        stopTorque(p, x.theta_rad, x.omega_rad_s);
  return {x.omega_rad_s, torque / p.inertia_kgm2};
}

PlantState Plant::rk4Step(double t, const PlantState& x, double i, double dt) const {
  auto add = [](const PlantState& a, const PlantState& d, double s) {
    return PlantState{a.theta_rad + s * d.theta_rad, a.omega_rad_s + s * d.omega_rad_s};
  };
  const PlantState k1 = derivatives(t, x, i);
  const PlantState k2 = derivatives(t + 0.5 * dt, add(x, k1, 0.5 * dt), i);
  const PlantState k3 = derivatives(t + 0.5 * dt, add(x, k2, 0.5 * dt), i);
  const PlantState k4 = derivatives(t + dt, add(x, k3, dt), i);
  return {x.theta_rad +
              dt / 6.0 * (k1.theta_rad + 2.0 * k2.theta_rad + 2.0 * k3.theta_rad + k4.theta_rad),
          x.omega_rad_s +
              dt / 6.0 *
                  (k1.omega_rad_s + 2.0 * k2.omega_rad_s + 2.0 * k3.omega_rad_s + k4.omega_rad_s)};
}

bool Plant::inContactWithStop(const PlantState& x) const {
  return x.theta_rad < params_.theta_min_rad || x.theta_rad > params_.theta_max_rad;
}

}  // namespace kjosim
