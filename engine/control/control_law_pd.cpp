// PD + gravity compensation: the baseline many commercial orthoses run (docs/engine.md
// "Control laws"; the plant and its gravity term: docs/model.md §1).
//
//   i = (Kp e + Kd e' - tau_g cos(theta)) / km,   e = theta_d - theta
//
// with the profile's nominal tau_g and km (derivePlant). The gravity torque enters the plant as
// +tau_g cos(theta) (docs/model.md §1), so compensating it takes -tau_g cos(theta): the issue's
// "+ tau_hat_g cos(theta)" with tau_hat_g the compensating torque, -tau_g. No feed-forward of
// theta_d'', no adaptation, no sliding surface:
//  - s: the law reports its filtered tracking error s = e' + (Kp/Kd) e (= PD torque / Kd), which
//    is 0 exactly when the error decays as e' = -(Kp/Kd) e; the measured "reaching time" of a PD
//    run is the time this filtered error settles within the tolerance.
//  - psi_hat: the fixed estimate the law uses, [0, -tau_g/km, 0, 0] (Y psi_hat is then its
//    gravity term); never adapted.
//  - The Lemma 1 reaching-time bound does not apply (its row in control_laws.cpp says so).
#include <stdexcept>

#include "engine/control/control_law.h"

namespace kjosim {

namespace {
class PdGravityLaw final : public ControlLaw {
 public:
  PdGravityLaw(const ControllerParams& p, const ControlLawContext& c)
      : kp_(p.Kp), kd_(p.Kd), gravity_Nm_(c.plant.gravity_Nm), km_(c.plant.km_Nm_per_A) {
    if (!(km_ > 0.0)) throw std::invalid_argument("PD + gravity comp. needs the drive's km > 0");
    state_.psi_hat = Eigen::VectorXd::Zero(4);
    state_.psi_hat(1) = -gravity_Nm_ / km_;
  }

  ControlOutput update(double, const PlantState& x, const Reference& r, double cos_theta) final {
    const double e = r.angle_rad - x.theta_rad;
    const double de = r.velocity_rad_s - x.omega_rad_s;
    const double command_A = (kp_ * e + kd_ * de - gravity_Nm_ * cos_theta) / km_;
    return {command_A, de + kp_ / kd_ * e, e, r.acceleration_rad_s2};
  }

  void setGains(const ControllerParams& p) final {
    kp_ = p.Kp;
    kd_ = p.Kd;
  }
  const ControllerState& state() const final { return state_; }

 private:
  double kp_;          // N m/rad
  double kd_;          // N m s/rad
  double gravity_Nm_;  // nominal tau_g
  double km_;          // nominal km, N m/A
  ControllerState state_;
};
}  // namespace

namespace laws {
std::unique_ptr<ControlLaw> makePdGravity(const ControllerParams& p, const ControlLawContext& c) {
  return std::make_unique<PdGravityLaw>(p, c);
}

void visitPdGravityFields(FieldVisitor& v, ControllerParams& p) {
  v.number(NumberSpec{"Kp", "N m/rad", 0.0, 1000.0, true, false,
                      "Proportional gain of PD + gravity comp.: joint torque per rad of error"}
               .asLive(),
           p.Kp);
  v.number(NumberSpec{"Kd", "N m s/rad", 0.0, 100.0, true, false,
                      "Derivative gain of PD + gravity comp.: joint torque per rad/s of error rate"}
               .asLive(),
           p.Kd);
}
}  // namespace laws

}  // namespace kjosim
