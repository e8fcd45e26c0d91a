// The three sliding-mode laws of docs/model.md §2 and §2.1: FFOASMC, ITSMC and ISMC. They share
// the reaching law, the regressor and the adaptive law (SlidingModeLaw); each supplies only its
// surface s and the feed-forward term of u (its surface() is inlined into the shared update, so
// a step costs one virtual call, as the switch it replaces did).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/control/control_law.h"

namespace kjosim {

namespace {
double sig(double x, double a) {
  return std::copysign(std::pow(std::fabs(x), a), x);
}
double sgn(double x) {
  return static_cast<double>((x > 0.0) - (x < 0.0));
}

/// The surface value and the feed-forward of u (u = theta_d'' + feed + reach(s)).
struct Surface {
  double s;     // rad/s
  double feed;  // rad/s^2
};

/// Reaching law, regressor and adaptive law around the surface of `Law` (CRTP: Law::surface(e,
/// e') is called directly, not through a second virtual call).
template <class Law>
class SlidingModeLaw : public ControlLaw {
 public:
  SlidingModeLaw(const ControllerParams& params, const ControlLawContext& context)
      : p_(params), h_(context.step_s), i_max_A_(context.current_limit_A) {
    const std::size_t size = params.regressor == RegressorKind::Extended ? 5 : 4;
    if (static_cast<std::size_t>(context.psi0.size()) != size) {
      throw std::invalid_argument("initial estimate has the wrong size for the regressor");
    }
    state_.psi_hat = context.psi0;
  }

  ControlOutput update(double t, const PlantState& x, const Reference& r, double cos_theta) final {
    const ControllerParams& p = p_;
    const double e = r.angle_rad - x.theta_rad;
    const double de = r.velocity_rad_s - x.omega_rad_s;
    const Surface surface = static_cast<Law*>(this)->surface(e, de);
    const double s = surface.s;
    const double accel_r = r.acceleration_rad_s2 + surface.feed;
    const double u =
        accel_r + p.rho * s + p.mu * sig(s, p.lambda) + p.eta * switchingValue(p, s, t);
    Eigen::Matrix<double, 5, 1> y;
    y << x.omega_rad_s, cos_theta, smoothSign(x.omega_rad_s, p.sign_smoothing_rad_s), 1.0, accel_r;
    const Eigen::Index m = state_.psi_hat.size();
    const double command = p.Mbar * u + y.head(m).dot(state_.psi_hat);
    // Adaptive law (19), explicit Euler at the control rate; with `freeze` not on a period whose
    // command the drive clips (the same |f| > i_max test as the recorded `saturated`, §9).
    const bool frozen =
        p.adaptation_when_saturated == SaturatedAdaptation::Freeze && std::fabs(command) > i_max_A_;
    if (!frozen) state_.psi_hat += (h_ * p.gamma / p.Mbar * s) * y.head(m);
    return {command, s, e, accel_r};
  }

  void setGains(const ControllerParams& params) final { p_ = params; }
  void setCurrentLimit(double i_max_A) final { i_max_A_ = i_max_A; }
  const ControllerState& state() const final { return state_; }

 protected:
  ControllerParams p_;
  double h_;
  double i_max_A_;  // the drive's limit: |command| above it is clipped
  ControllerState state_;
};

/// FFOASMC: s = e' + k I^(1-beta)[g], feed = k D^beta[g], g = sig(e)^alpha (Caputo D^beta).
class FfoasmcLaw final : public SlidingModeLaw<FfoasmcLaw> {
 public:
  FfoasmcLaw(const ControllerParams& params, const ControlLawContext& context)
      : SlidingModeLaw(params, context) {
    state_.memory =
        makeFractionalMemory(context.fractional, params.beta, context.step_s, context.soe);
  }
  Surface surface(double e, double de) {
    state_.memory->push(sig(e, p_.alpha));
    return {de + p_.k * state_.memory->integral(), p_.k * state_.memory->derivative()};
  }
};

/// ITSMC: s = e' + k sig(e)^alpha, feed = k alpha |e|^(alpha-1) e' with |e| floored.
class ItsmcLaw final : public SlidingModeLaw<ItsmcLaw> {
 public:
  using SlidingModeLaw::SlidingModeLaw;
  Surface surface(double e, double de) const {
    const ControllerParams& p = p_;
    return {de + p.k * sig(e, p.alpha),
            p.k * p.alpha *
                std::pow(std::max(std::fabs(e), p.itsmc_error_floor_rad), p.alpha - 1.0) * de};
  }
};

/// ISMC: s = e' + k e, feed = k e'.
class IsmcLaw final : public SlidingModeLaw<IsmcLaw> {
 public:
  using SlidingModeLaw::SlidingModeLaw;
  Surface surface(double e, double de) const { return {de + p_.k * e, p_.k * de}; }
};
}  // namespace

double switchingValue(const ControllerParams& p, double s, double t) {
  switch (p.switching) {
    case SwitchingFunction::PseudoSign: {
      // chi(t) = 1/(1 + t^n); n = 2 (the default) without a pow() call.
      const double tn = p.chi_n == 2.0 ? t * t : std::pow(t, p.chi_n);
      // The floor chi_min (beyond the paper) keeps a boundary layer; 0 leaves the paper's chi.
      const double chi = std::max(p.chi_min, 1.0 / (1.0 + tn));
      return s / (std::fabs(s) + chi);
    }
    case SwitchingFunction::Sign:
      return sgn(s);
    case SwitchingFunction::Sat:
      return std::clamp(s / p.phi, -1.0, 1.0);
    case SwitchingFunction::Tanh:
      return std::tanh(s / p.phi);
  }
  return sgn(s);
}

namespace laws {
std::unique_ptr<ControlLaw> makeFfoasmc(const ControllerParams& p, const ControlLawContext& c) {
  return std::make_unique<FfoasmcLaw>(p, c);
}
std::unique_ptr<ControlLaw> makeItsmc(const ControllerParams& p, const ControlLawContext& c) {
  return std::make_unique<ItsmcLaw>(p, c);
}
std::unique_ptr<ControlLaw> makeIsmc(const ControllerParams& p, const ControlLawContext& c) {
  return std::make_unique<IsmcLaw>(p, c);
}
}  // namespace laws

}  // namespace kjosim
