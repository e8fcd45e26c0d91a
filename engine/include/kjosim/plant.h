// Shank + orthosis plant (SPEC §1, paper Eq. 7-10):
//
//   J theta'' + B theta' - tau_g cos(theta) = km i + tau_k - A sgn(theta') + tau_stop
//
// theta = 0 full extension, pi/2 hanging, 2pi/3 maximum flexion. sgn is regularised as
// tanh(omega / friction_smoothing). Outside [theta_min, theta_max] a unilateral spring-damper
// (the mechanical stop) pushes back; it never pulls the shank into the stop.
//
// A Plant is immutable; any thread may call its const methods.
#pragma once

#include "kjosim/human_torque.h"
#include "kjosim/profile.h"

namespace kjosim {

struct PlantState {
  double theta_rad = 0.0;
  double omega_rad_s = 0.0;
};

struct PlantParams {
  double inertia_kgm2;
  double viscous_Nms_per_rad;
  double coulomb_Nm;
  double gravity_Nm;
  double km_Nm_per_A;
  double stop_stiffness_Nm_per_rad;
  double stop_damping_Nms_per_rad;
  double friction_smoothing_rad_s;
  double theta_min_rad = 0.0;
  double theta_max_rad = 2.0943951023931953;  // 120 deg
};

PlantParams makePlantParams(const Profile& profile);

/// Torque of the mechanical stops in N m (0 inside the range).
double stopTorque(const PlantParams& p, double theta_rad, double omega_rad_s);

/// Regularised sign used by the plant's Coulomb friction (and by the controller's regressor).
double smoothSign(double x, double width);

class Plant {
 public:
  Plant(PlantParams params, const HumanTorque* human_torque);
  const PlantParams& params() const { return params_; }

  /// d/dt [theta, omega] for a held current i_A at time t_s.
  PlantState derivatives(double t_s, const PlantState& x, double current_A) const;

  /// One classical RK4 step of length dt_s with the current held (zero-order hold).
  PlantState rk4Step(double t_s, const PlantState& x, double current_A, double dt_s) const;

  /// True when the state touches a stop (theta outside the free range).
  bool inContactWithStop(const PlantState& x) const;

  double humanTorque(double t_s, const PlantState& x) const;

 private:
  PlantParams params_;
  const HumanTorque* human_;  // may be null: no human torque
};

}  // namespace kjosim
