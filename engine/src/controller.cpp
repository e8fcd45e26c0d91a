#include "kjosim/controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kjosim {

namespace {
double sig(double x, double a) {
  return std::copysign(std::pow(std::fabs(x), a), x);
}
double sgn(double x) {
  return static_cast<double>((x > 0.0) - (x < 0.0));
}
}  // namespace

void visitFields(FieldVisitor& v, ControllerParams& p) {
  visitChoice(v, "type", kControllerTypeNames, p.type,
              "ffoasmc (fractional, the paper's) | itsmc (integer terminal) | ismc (linear)");
  v.number(
      {"rho", "1/s", 0.0, 1000.0, true, false, "Linear reaching gain: pulls s to 0 at rate rho"},
      p.rho);
  v.number({"k", "", 0.0, 100.0, true, false,
            "Surface gain: how hard the error term shapes the sliding surface"},
           p.k);
  v.number({"alpha", "", 0.0, 1.0, true, false,
            "Power of the error in g = sig(e)^alpha (< 1: finite-time convergence)"},
           p.alpha);
  v.number({"Mbar", "A s^2/rad", 0.0, 1000.0, true, false,
            "Nominal normalised inertia M = J/km assumed by the controller"},
           p.Mbar);
  v.number({"lambda", "", 0.0, 1.0, true, true,
            "Power of the finite-time reaching term mu sig(s)^lambda"},
           p.lambda);
  v.number({"beta", "", 0.0, 1.0, true, true,
            "Fractional order: u uses D^beta, the surface I^(1-beta); 1 = integer order"},
           p.beta);
  v.number({"eta", "", 0.0, 100.0, false, false, "Switching gain: robustness margin"}, p.eta);
  v.number({"mu", "", 0.0, 1000.0, true, false,
            "Finite-time reaching gain (the paper gives none; our default 1)"},
           p.mu);
  v.number({"gamma", "", 0.0, 1e4, false, false,
            "Adaptation gain, Gamma = gamma I: how fast the estimates move"},
           p.gamma);
  v.number({"chi_n", "", 2.0, 20.0, false, false,
            "Exponent n of chi(t) = 1/(1 + t^n) in the pseudo-sign (paper Remark 1)"},
           p.chi_n);
  visitChoice(
      v, "switching", kSwitchingNames, p.switching,
      "pseudo (paper Remark 1; becomes sign as chi(t) decays in long runs) | sign (chatters) | "
      "sat | tanh (boundary layers that stay, for long sessions)");
  v.number({"phi", "rad/s", 0.0, 10.0, true, false, "Boundary layer width of sat and tanh"}, p.phi);
  visitChoice(v, "regressor", kRegressorNames, p.regressor,
              "paper (4 columns) | extended (adds th_r'' to estimate M - Mbar; beyond the paper)");
  visitChoice(v, "psi0", kInitialEstimateNames, p.psi0,
              "Initial estimates: zero (the paper) or the profile's nominal values");
  v.number({"itsmc_error_floor_rad", "rad", 0.0, 0.1, true, false,
            "ITSMC: |e| floor in k alpha |e|^(alpha-1) e' (guards the singularity)"},
           p.itsmc_error_floor_rad);
  v.number({"sign_smoothing_rad_s", "rad/s", 1e-6, 1.0, false, false,
            "Width of tanh(w / width), the sgn(w) column of the regressor"},
           p.sign_smoothing_rad_s);
}

double reachingTimeBound(const ControllerParams& p, double s0) {
  const double vs0 = 0.5 * s0 * s0;
  if (vs0 == 0.0) return 0.0;
  const double l = p.lambda;
  return 1.0 / (p.rho * (1.0 - l)) *
         std::log(1.0 + 2.0 * p.rho * std::pow(vs0, 0.5 * (1.0 - l)) /
                            (std::pow(2.0, 0.5 * (1.0 + l)) * p.mu));
}

double switchingValue(const ControllerParams& p, double s, double t) {
  switch (p.switching) {
    case SwitchingFunction::PseudoSign: {
      // chi(t) = 1/(1 + t^n); n = 2 (the default) without a pow() call.
      const double tn = p.chi_n == 2.0 ? t * t : std::pow(t, p.chi_n);
      const double chi = 1.0 / (1.0 + tn);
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

Eigen::VectorXd nominalEstimate(const ControllerParams& p, const PlantParameters& d,
                                double constant_human_torque_Nm) {
  const bool extended = p.regressor == RegressorKind::Extended;
  Eigen::VectorXd psi(extended ? 5 : 4);
  psi(0) = d.viscous_Nms_per_rad / d.km_Nm_per_A;
  psi(1) = -d.gravity_Nm / d.km_Nm_per_A;
  psi(2) = d.coulomb_Nm / d.km_Nm_per_A;
  psi(3) = -constant_human_torque_Nm / d.km_Nm_per_A;
  if (extended) psi(4) = d.normalised_inertia - p.Mbar;
  return psi;
}

Controller::Controller(const ControllerParams& params, double step_s, FractionalMethod method,
                       SoeSettings soe, Eigen::VectorXd psi0)
    : params_(params), h_(step_s) {
  if (static_cast<std::size_t>(psi0.size()) != regressorSize()) {
    throw std::invalid_argument("initial estimate has the wrong size for the regressor");
  }
  state_.psi_hat = std::move(psi0);
  if (params_.type == ControllerType::Ffoasmc) {
    state_.memory = makeFractionalMemory(method, params_.beta, step_s, soe);
  }
}

std::size_t Controller::regressorSize() const {
  return params_.regressor == RegressorKind::Extended ? 5 : 4;
}

ControlOutput Controller::update(double t, const PlantState& x, const Reference& r,
                                 double cos_theta) {
  const ControllerParams& p = params_;
  const double e = r.angle_rad - x.theta_rad;
  const double de = r.velocity_rad_s - x.omega_rad_s;
  double s = 0.0, feed = 0.0;
  switch (p.type) {
    case ControllerType::Ffoasmc: {
      state_.memory->push(sig(e, p.alpha));
      s = de + p.k * state_.memory->integral();
      feed = p.k * state_.memory->derivative();
      break;
    }
    case ControllerType::Itsmc:
      s = de + p.k * sig(e, p.alpha);
      feed = p.k * p.alpha *
             std::pow(std::max(std::fabs(e), p.itsmc_error_floor_rad), p.alpha - 1.0) * de;
      break;
    case ControllerType::Ismc:
      s = de + p.k * e;
      feed = p.k * de;
      break;
  }
  const double accel_r = r.acceleration_rad_s2 + feed;
  const double u = accel_r + p.rho * s + p.mu * sig(s, p.lambda) + p.eta * switchingValue(p, s, t);
  Eigen::Matrix<double, 5, 1> y;
  y << x.omega_rad_s, cos_theta, smoothSign(x.omega_rad_s, p.sign_smoothing_rad_s), 1.0, accel_r;
  const Eigen::Index m = state_.psi_hat.size();
  const double command = p.Mbar * u + y.head(m).dot(state_.psi_hat);
  // Adaptive law (19), explicit Euler at the control rate.
  state_.psi_hat += (h_ * p.gamma / p.Mbar * s) * y.head(m);
  return {command, s, e, accel_r};
}

}  // namespace kjosim
