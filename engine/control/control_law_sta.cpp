// The super-twisting algorithm (STA, Levant's second-order sliding mode), the chattering-free
// baseline against which the fractional surface is judged (docs/model.md §2.1):
//
//   s = e' + k e                                      (ISMC's linear surface), e = theta_d - theta
//   f = Mbar (theta_d'' + k e') + k1 sig(s)^(1/2) + v,  v' = k2 sgn(s),  v(0) = 0
//
// k1 in A/(rad/s)^(1/2), k2 in A/s. The current enters s' with -1/M (e = theta_d - theta), so the
// textbook form "u = -k1 |s|^(1/2) sgn(s) + v, v' = -k2 sgn(s)" appears here with both signs
// turned. The only discontinuity, sgn(s), is inside the integral v: the command is continuous.
//  - v is advanced by explicit Euler at the control rate, v(n+1) = v(n) + h k2 sgn(s(n)), as
//    psi_hat is for the sliding-mode laws; it keeps integrating while the drive clips.
//  - psi_hat: STA has no parameter estimate; it reports four zeros, never adapted.
//  - The Lemma 1 reaching-time bound does not apply (its row in control_laws.cpp says so).
#include <cmath>

#include "engine/control/control_law.h"

namespace kjosim {

namespace {
double sgn(double x) {
  return static_cast<double>((x > 0.0) - (x < 0.0));
}

class SuperTwistingLaw final : public ControlLaw {
 public:
  SuperTwistingLaw(const ControllerParams& p, const ControlLawContext& c) : p_(p), h_s_(c.step_s) {
    state_.psi_hat = Eigen::VectorXd::Zero(4);
  }

  ControlOutput update(double, const PlantState& x, const Reference& r, double) final {
    const double e = r.angle_rad - x.theta_rad;
    const double de = r.velocity_rad_s - x.omega_rad_s;
    const double s = de + p_.k * e;
    const double accel_r = r.acceleration_rad_s2 + p_.k * de;
    const double command_A =
        p_.Mbar * accel_r + p_.sta_k1 * std::sqrt(std::fabs(s)) * sgn(s) + integral_A_;
    integral_A_ += h_s_ * p_.sta_k2 * sgn(s);
    return {command_A, s, e, accel_r};
  }

  // The integral v is kept: a live gain change bends the current, it does not step it.
  void setGains(const ControllerParams& p) final { p_ = p; }
  const ControllerState& state() const final { return state_; }

 private:
  ControllerParams p_;
  double h_s_;               // control period h
  double integral_A_ = 0.0;  // v
  ControllerState state_;
};
}  // namespace

namespace laws {
std::unique_ptr<ControlLaw> makeSuperTwisting(const ControllerParams& p,
                                              const ControlLawContext& c) {
  return std::make_unique<SuperTwistingLaw>(p, c);
}

void visitSuperTwistingFields(FieldVisitor& v, ControllerParams& p) {
  v.number(NumberSpec{"sta_k1", "A/(rad/s)^0.5", 0.0, 100.0, true, false,
                      "STA: gain of the continuous term k1 sig(s)^(1/2)"}
               .asLive(),
           p.sta_k1);
  v.number(NumberSpec{"sta_k2", "A/s", 0.0, 1000.0, true, false,
                      "STA: gain of the integral v' = k2 sgn(s); must exceed how fast the "
                      "unmodelled current changes"}
               .asLive(),
           p.sta_k2);
}
}  // namespace laws

}  // namespace kjosim
