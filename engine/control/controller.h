// Controllers of docs/model.md §2: the parameters, what one step outputs, and Controller, the
// owner of one control law (engine/control/control_law.h: the interface, the table of laws and how
// to add one). The sliding-mode laws FFOASMC (fractional surface) and the integer-order baselines
// ITSMC (terminal surface) and ISMC (linear surface) share the reaching and the adaptive law:
//
//   e = theta_d - theta,  g = sig(e)^alpha
//   FFOASMC: s = e' + k I^(1-beta)[g],  u = theta_d'' + k D^beta[g] + reach(s)       (15), (18)
//   ITSMC:   s = e' + k sig(e)^alpha,   u = theta_d'' + k alpha |e|^(alpha-1) e' + reach(s)
//   ISMC:    s = e' + k e,              u = theta_d'' + k e' + reach(s)
//   reach(s) = rho s + mu sig(s)^lambda + eta sw(s)
//   f = Mbar u + Y psi_hat,  psi_hat' = (1/Mbar) Gamma Y^T s,  Y = [w, cos th, sgn w, 1 (, th_r'')]
//
// D^beta is Caputo (no start-up spike since g(0) != 0). The current command f is clipped to
// +-i_max by the simulator. The controller runs at a fixed period h; psi_hat is integrated by
// explicit Euler at that rate.
//
// Parameters (ControllerParams) are configuration: they change only through setGains(), between
// two steps; the mutable state (ControllerState) belongs to the law. One thread owns a Controller.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string_view>

#include "engine/control/fractional.h"
#include "engine/model/plant.h"
#include "engine/model/trajectory.h"
#include "engine/schema/schema.h"

namespace kjosim {

/// The control laws, in the order of the table controlLaws() (engine/control/control_law.h), which
/// holds their tokens, labels and parameters.
enum class ControllerType { Ffoasmc, Itsmc, Ismc, Pd, Sta };
enum class SwitchingFunction { PseudoSign, Sign, Sat, Tanh };
inline constexpr std::array<std::string_view, 4> kSwitchingNames = {"pseudo", "sign", "sat",
                                                                    "tanh"};
enum class RegressorKind { Paper, Extended };
inline constexpr std::array<std::string_view, 2> kRegressorNames = {"paper", "extended"};
enum class InitialEstimate { Zero, Nominal };
inline constexpr std::array<std::string_view, 2> kInitialEstimateNames = {"zero", "nominal"};
/// What the adaptive law does on a control period whose command the drive clipped (|f| > i_max):
/// Continue adapting on the surface it did not get (the paper), or Freeze psi_hat for that period
/// (beyond the paper: no adaptation on a command the motor did not deliver). docs/model.md §9.
enum class SaturatedAdaptation { Continue, Freeze };
inline constexpr std::array<std::string_view, 2> kSaturatedAdaptationNames = {"continue", "freeze"};

struct ControllerParams {
  ControllerType type = ControllerType::Ffoasmc;
  double rho = 3.0;     // linear reaching gain, 1/s
  double k = 1.5;       // surface gain
  double alpha = 0.8;   // power of the error in g = sig(e)^alpha
  double Mbar = 5.0;    // nominal normalised inertia, A s^2/rad
  double lambda = 0.9;  // power of the finite-time reaching term
  double beta = 0.99;   // fractional order of D^beta (surface uses I^(1-beta))
  double eta = 0.1;     // switching gain
  double mu = 1.0;      // finite-time reaching gain (not given in the paper: our choice)
  double gamma = 3.0;   // adaptation gain, Gamma = gamma I
  double chi_n = 2.0;   // exponent n of chi(t) = 1/(1 + t^n) in the pseudo-sign
  // Floor of chi(t), rad/s: chi = max(chi_min, 1/(1 + t^n)), so the pseudo-sign keeps a boundary
  // layer in long sessions (beyond the paper; 0 = the paper's decaying chi, bit for bit).
  double chi_min = 0.0;
  SwitchingFunction switching = SwitchingFunction::PseudoSign;
  double phi = 0.01;  // boundary layer width of sat and tanh, rad/s
  RegressorKind regressor = RegressorKind::Paper;
  InitialEstimate psi0 = InitialEstimate::Zero;
  SaturatedAdaptation adaptation_when_saturated = SaturatedAdaptation::Continue;
  double itsmc_error_floor_rad = 1e-4;  // |e| floor in k alpha |e|^(alpha-1) e' (ITSMC)
  double sign_smoothing_rad_s = 1e-3;   // sgn(w) in the regressor ~ tanh(w / this)
  // PD + gravity comp. (engine/control/control_law_pd.cpp); defaults measured in docs/engine.md.
  double Kp = 60.0;  // proportional gain, N m/rad
  double Kd = 6.0;   // derivative gain, N m s/rad
  // STA, super-twisting (engine/control/control_law_sta.cpp); defaults chosen in docs/model.md
  // §2.1.
  double sta_k1 = 1.0;   // gain of k1 sig(s)^(1/2), A/(rad/s)^0.5
  double sta_k2 = 20.0;  // gain of the integral v' = k2 sgn(s), A/s
};

void visitFields(FieldVisitor& v, ControllerParams& params);

/// Finite-time bound on the reaching time (paper Lemma 1, Eq. 37), in s, for s(0).
double reachingTimeBound(const ControllerParams& p, double s0);

/// sgn replacement chosen by the parameters, at time t_s.
double switchingValue(const ControllerParams& p, double s, double t_s);

/// The true parameter vector psi for the regressor (docs/model.md §2), from the plant.
Eigen::VectorXd nominalEstimate(const ControllerParams& p, const PlantParameters& plant,
                                double constant_human_torque_Nm);

struct ControlOutput {
  double command_A;  // f before saturation
  /// Sliding surface, rad/s (a law without one reports its own: see its class).
  double surface_rad_s;
  double error_rad;
  double regressor_accel;  // th_r'' = theta_d'' + k D^beta[g] (the 5th regressor column)
};

struct ControllerState {
  Eigen::VectorXd psi_hat;                   // 4 or 5 entries
  std::unique_ptr<FractionalMemory> memory;  // FFOASMC only
};

class ControlLaw;
struct ControlLawContext;

class Controller {
 public:
  /// Builds the law of params.type (controlLaws()) from the control period, the fractional
  /// settings, psi_hat(0) and the nominal plant in `context`.
  Controller(const ControllerParams& params, const ControlLawContext& context);
  ~Controller();
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  const ControllerParams& params() const { return params_; }
  /// Replaces the gains (the caller checks that type, beta and regressor are unchanged).
  void setGains(const ControllerParams& params);
  /// The drive's current limit i_max changed (A): the law's test "the drive clipped this
  /// command" follows it from the next update on.
  void setCurrentLimit(double i_max_A);
  const ControllerState& state() const { return *state_; }
  /// Entries of psi_hat (the psi columns of a recording).
  std::size_t regressorSize() const { return static_cast<std::size_t>(state_->psi_hat.size()); }

  /// Computes the command at t_s from the measured state and the reference, then advances
  /// psi_hat by one period. Call exactly once per control period, t_s = n h.
  ControlOutput update(double t_s, const PlantState& measured, const Reference& reference) {
    return update(t_s, measured, reference, std::cos(measured.theta_rad));
  }
  /// The same with cos(measured.theta_rad) given (the simulation shares one sincos with the plant).
  ControlOutput update(double t_s, const PlantState& measured, const Reference& reference,
                       double cos_theta);

 private:
  ControllerParams params_;
  std::unique_ptr<ControlLaw> law_;
  const ControllerState* state_;  // the law's, stable for its lifetime
};

}  // namespace kjosim
