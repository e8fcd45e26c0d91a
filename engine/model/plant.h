// Shank + orthosis plant (docs/model.md §1, paper Eq. 7-10):
//
//   J theta'' + B theta' - tau_g cos(theta) = km i + tau_k + tau_ext - A sgn(theta') + tau_stop
//
// tau_ext is the external torque of docs/model.md §10 (external_torque.h), held over a control
// period; the integrators without it are the plant with tau_ext = 0, bit for bit as before it.
//
// theta = 0 full extension, pi/2 hanging, 2pi/3 maximum flexion. sgn is regularised as
// tanh(omega / friction_smoothing). Outside [theta_min, theta_max] a unilateral spring-damper
// (the mechanical stop) pushes back; it never pulls the shank into the stop.
//
// Plant integrates the PlantParameters of profile.h (made by derivePlant(), the one place that
// turns a profile into plant numbers). A Plant is immutable; any thread may call its const
// methods.
#pragma once

#include <cmath>

#include "engine/model/human_torque.h"
#include "engine/model/profile.h"

namespace kjosim {

struct PlantState {
  double theta_rad = 0.0;
  double omega_rad_s = 0.0;
};

/// Torque of the mechanical stops in N m (0 inside the range).
double stopTorque(const PlantParameters& p, double theta_rad, double omega_rad_s);

/// tanh(u), skipping the call where it rounds to exactly +-1 (|u| >= 19.07): same bits.
inline double saturatingTanh(double u) {
  return u > 20.0 ? 1.0 : u < -20.0 ? -1.0 : std::tanh(u);
}

/// Regularised sign tanh(x / width), used by the plant's Coulomb friction and the regressor.
inline double smoothSign(double x, double width) {
  return saturatingTanh(x / width);
}

class Plant {
 public:
  Plant(PlantParameters params, const HumanTorque* human_torque);
  const PlantParameters& params() const { return params_; }

  /// d/dt [theta, omega] for a held current i_A (and external torque, N m) at time t_s.
  PlantState derivatives(double t_s, const PlantState& x, double current_A,
                         double external_torque_Nm = 0.0) const;

  /// One classical RK4 step of length dt_s with the current held (zero-order hold).
  PlantState rk4Step(double t_s, const PlantState& x, double current_A, double dt_s) const;

  /// `substeps` RK4 steps of dt_s each from t_s, the current held: the classical scheme of
  /// rk4Step, arranged for a short chain of dependent operations (the plant is most of a control
  /// step). theta'' is affine in omega, so a stage waits on one multiply-add of the previous one;
  /// the stage cosines come from one sincos() per call, anchors along the predicted angle and a
  /// quartic shift by the small remainder (errors below 1e-17). Equal to a textbook RK4 over
  /// derivatives() to rounding (tests/engine/plant_test.cpp).
  PlantState integrate(double t_s, const PlantState& x, double current_A, double dt_s,
                       long long substeps) const {
    return integrate(t_s, x, current_A, dt_s, substeps, std::cos(x.theta_rad),
                     std::sin(x.theta_rad));
  }
  /// The same with cos and sin of x.theta_rad given (shared with the controller's regressor).
  PlantState integrate(double t_s, const PlantState& x, double current_A, double dt_s,
                       long long substeps, double cos_theta, double sin_theta) const;

  /// The same with a current of its own held over each substep (current_A[k] over substep k, k <
  /// substeps): the drive's current loop of docs/model.md §9.
  PlantState integrate(double t_s, const PlantState& x, const double* current_A, double dt_s,
                       long long substeps, double cos_theta, double sin_theta) const;

  /// The two integrators above with an external torque tau_ext (N m) held over every substep
  /// beside km i: the motor's term becomes (km i + tau_ext) / J. Called only with tau_ext != 0;
  /// with 0 the simulation calls the ones above, so a run without a push keeps its bits.
  PlantState integrate(double t_s, const PlantState& x, double current_A, double external_torque_Nm,
                       double dt_s, long long substeps, double cos_theta, double sin_theta) const;
  PlantState integrate(double t_s, const PlantState& x, const double* current_A,
                       double external_torque_Nm, double dt_s, long long substeps, double cos_theta,
                       double sin_theta) const;

  /// True when the state touches a stop (theta outside the free range).
  bool inContactWithStop(const PlantState& x) const;

  double humanTorque(double t_s, const PlantState& x) const;

 private:
  /// theta'' at state (theta, omega) with cos(theta) given (derivatives(), the reference form).
  double acceleration(double t_s, double theta, double omega, double cos_theta, double current_A,
                      double external_torque_Nm) const {
    const PlantParameters& p = params_;
    double torque = p.km_Nm_per_A * current_A - p.coulomb_Nm * smoothSign(omega) -
                    p.viscous_Nms_per_rad * omega + p.gravity_Nm * cos_theta;
    torque += extraTorque(t_s, theta, omega);
    torque += external_torque_Nm;
    return torque * inv_inertia_;
  }
  /// tanh(omega / width) with the reciprocal precomputed (a division sat on the critical path).
  double smoothSign(double omega) const { return saturatingTanh(omega * inv_smoothing_); }
  /// Stop and human torque, N m: 0 (two predicted branches) in free motion without a human.
  double extraTorque(double t_s, double theta, double omega) const {
    double torque = 0.0;
    if (theta < params_.theta_min_rad || theta > params_.theta_max_rad)
      torque += stopTorque(params_, theta, omega);
    if (human_) torque += human_->torque(t_s, theta, omega);
    return torque;
  }

  /// integrate() with motor(k) = km i_k / J, the motor's acceleration over substep k.
  template <class Motor>
  PlantState integrateWith(double t_s, const PlantState& x, Motor motor, double dt_s,
                           long long substeps, double cos_theta, double sin_theta) const;

  PlantParameters params_;
  const HumanTorque* human_;  // null when there is no human torque
  double inv_inertia_;
  double inv_smoothing_;  // 1 / friction_smoothing_rad_s
};

}  // namespace kjosim
