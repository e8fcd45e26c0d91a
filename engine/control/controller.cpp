#include "engine/control/controller.h"

#include <cmath>
#include <string>

#include "engine/control/control_law.h"

namespace kjosim {

namespace {
/// "ffoasmc (fractional, the paper's) | itsmc (integer terminal) | ..." from the table.
const std::string& typeHelp() {
  static const std::string help = [] {
    std::string h;
    for (const ControlLawInfo& law : controlLaws()) {
      h += (h.empty() ? "" : " | ") + std::string(law.token) + " (" + std::string(law.description) +
           ")";
    }
    return h;
  }();
  return help;
}

void visitType(FieldVisitor& v, ControllerType& type) {
  static const std::vector<std::string_view> tokens = [] {
    std::vector<std::string_view> t;
    for (const ControlLawInfo& law : controlLaws()) t.push_back(law.token);
    return t;
  }();
  std::string token(controlLaw(type).token);
  v.choice(ChoiceSpec{"type",
                      tokens,
                      typeHelp(),
                      {},
                      FieldTraits{false, "the controller type can only change between runs"}},
           token);
  if (const ControlLawInfo* law = findControlLaw(token)) type = law->type;
}
}  // namespace

// Live: every number but beta and the switching choice may change during a run. The tuner's
// default bounds are each law's row of the table of laws (control_laws.cpp).
void visitFields(FieldVisitor& v, ControllerParams& p) {
  visitType(v, p.type);
  v.number(NumberSpec{"rho", "1/s", 0.0, 1000.0, true, false,
                      "Linear reaching gain: pulls s to 0 at rate rho"}
               .asLive(),
           p.rho);
  v.number(NumberSpec{"k", "", 0.0, 100.0, true, false,
                      "Surface gain: how hard the error term shapes the sliding surface"}
               .asLive(),
           p.k);
  v.number(NumberSpec{"alpha", "", 0.0, 1.0, true, false,
                      "Power of the error in g = sig(e)^alpha (< 1: finite-time convergence)"}
               .asLive(),
           p.alpha);
  v.number(NumberSpec{"Mbar", "A s^2/rad", 0.0, 1000.0, true, false,
                      "Nominal normalised inertia M = J/km assumed by the controller"}
               .asLive(),
           p.Mbar);
  v.number(NumberSpec{"lambda", "", 0.0, 1.0, true, true,
                      "Power of the finite-time reaching term mu sig(s)^lambda"}
               .asLive(),
           p.lambda);
  v.number(NumberSpec{"beta", "", 0.0, 1.0, true, true,
                      "Fractional order: u uses D^beta, the surface I^(1-beta); 1 = integer order"}
               .asFixed("beta can only change between runs (the fractional memory depends on it)"),
           p.beta);
  v.number(
      NumberSpec{"eta", "", 0.0, 100.0, false, false, "Switching gain: robustness margin"}.asLive(),
      p.eta);
  v.number(NumberSpec{"mu", "", 0.0, 1000.0, true, false,
                      "Finite-time reaching gain (the paper gives none; our default 1)"}
               .asLive(),
           p.mu);
  v.number(NumberSpec{"gamma", "", 0.0, 1e4, false, false,
                      "Adaptation gain, Gamma = gamma I: how fast the estimates move"}
               .asLive(),
           p.gamma);
  v.number(NumberSpec{"chi_n", "", 2.0, 20.0, false, false,
                      "Exponent n of chi(t) = 1/(1 + t^n) in the pseudo-sign (paper Remark 1)"}
               .asLive(),
           p.chi_n);
  v.number(
      NumberSpec{"chi_min", "rad/s", 0.0, 1.0, false, false,
                 "Floor of chi(t) in the pseudo-sign, chi = max(chi_min, 1/(1 + t^n)): keeps a "
                 "boundary layer in long sessions (beyond the paper; 0 = the paper)"}
          .asLive(),
      p.chi_min);
  visitChoice(
      v, "switching", kSwitchingNames, p.switching,
      "pseudo (paper Remark 1; becomes sign as chi(t) decays in long runs) | sign (chatters) | "
      "sat | tanh (boundary layers that stay, for long sessions)",
      FieldTraits{true});
  v.number(
      NumberSpec{"phi", "rad/s", 0.0, 10.0, true, false, "Boundary layer width of sat and tanh"}
          .asLive(),
      p.phi);
  visitChoice(v, "regressor", kRegressorNames, p.regressor,
              "paper (4 columns) | extended (adds th_r'' to estimate M - Mbar; beyond the paper)",
              FieldTraits{false, "the regressor can only change between runs"});
  visitChoice(v, "psi0", kInitialEstimateNames, p.psi0,
              "Initial estimates: zero (the paper) or the profile's nominal values",
              FieldTraits{false, "the initial estimate only matters at the start of a run"});
  visitChoice(v, "adaptation_when_saturated", kSaturatedAdaptationNames,
              p.adaptation_when_saturated,
              "continue (the paper: adapt also on a command the drive clipped) | freeze (beyond "
              "the paper: psi_hat held on every period with |f| > i_max)",
              FieldTraits{false, "the adaptation while saturated can only change between runs"});
  v.number(NumberSpec{"itsmc_error_floor_rad", "rad", 0.0, 0.1, true, false,
                      "ITSMC: |e| floor in k alpha |e|^(alpha-1) e' (guards the singularity)"}
               .asLive(),
           p.itsmc_error_floor_rad);
  v.number(NumberSpec{"sign_smoothing_rad_s", "rad/s", 1e-6, 1.0, false, false,
                      "Width of tanh(w / width), the sgn(w) column of the regressor"}
               .asLive(),
           p.sign_smoothing_rad_s);
  // The fields a single law brings with it (its row of the table).
  for (const ControlLawInfo& law : controlLaws()) {
    if (law.visit_own_fields) law.visit_own_fields(v, p);
  }
}

double reachingTimeBound(const ControllerParams& p, double s0) {
  const double vs0 = 0.5 * s0 * s0;
  if (vs0 == 0.0) return 0.0;
  const double l = p.lambda;
  return 1.0 / (p.rho * (1.0 - l)) *
         std::log(1.0 + 2.0 * p.rho * std::pow(vs0, 0.5 * (1.0 - l)) /
                            (std::pow(2.0, 0.5 * (1.0 + l)) * p.mu));
}

// switchingValue(): with the sliding-mode laws (sliding_mode_laws.cpp).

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

Controller::Controller(const ControllerParams& params, const ControlLawContext& context)
    : params_(params),
      law_(controlLaw(params.type).make(params, context)),
      state_(&law_->state()) {}

Controller::~Controller() = default;

void Controller::setGains(const ControllerParams& params) {
  params_ = params;
  law_->setGains(params_);
}

void Controller::setCurrentLimit(double i_max_A) {
  law_->setCurrentLimit(i_max_A);
}

ControlOutput Controller::update(double t, const PlantState& x, const Reference& r,
                                 double cos_theta) {
  return law_->update(t, x, r, cos_theta);
}

}  // namespace kjosim
