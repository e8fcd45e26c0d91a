// Control laws behind one interface, and the one table of them (docs/model.md §2).
//
// A ControlLaw turns the measured state and the reference into the current command once per
// control period and owns what it remembers between periods (psi_hat, the fractional memory). The
// sliding-mode laws (FFOASMC, ITSMC, ISMC) differ only in their surface s and its feed-forward;
// they share the reaching law and the adaptive law (engine/control/sliding_mode_laws.cpp). A law
// without a sliding surface reports its own s (see ControlOutput::surface_rad_s and docs/engine.md
// "Control laws").
//
// The table controlLaws() is the only list of laws: the session file's `controller.type` tokens,
// the CLI's --controller help and message, the --set names, the GUI's controller rows and choice
// labels, Compare's choices, the overlay colours and the tuner's default box all read it. Adding
// a law: its class and factory in a new engine/control/control_law_<token>.cpp (built by the
// folder's glob), its row in engine/control/control_laws.cpp, its enum value and its own
// parameters in engine/control/controller.h.
//
// Thread: the table is immutable (any thread). A ControlLaw is owned and stepped by one thread.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/control/controller.h"
#include "engine/control/fractional.h"
#include "engine/model/profile.h"

namespace kjosim {

/// What a law may be built from besides its parameters.
struct ControlLawContext {
  double step_s = 1e-3;  // control period h, s
  FractionalMethod fractional = FractionalMethod::Fast;
  SoeSettings soe{};
  Eigen::VectorXd psi0;     // initial estimates psi_hat(0), regressorSize() entries
  PlantParameters plant{};  // the profile's nominal plant (tau_g, km, ...)
  /// The drive's current limit i_max, A: a command with |f| > i_max is clipped by the drive (the
  /// sliding-mode laws' adaptation_when_saturated = freeze reads it). Infinite: never clipped.
  double current_limit_A = std::numeric_limits<double>::infinity();
};

/// One control law. update() runs on the hot path (one virtual call per control step): it must
/// not allocate.
class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  /// Computes the command at t_s = n h from the measured state and the reference (cos_theta =
  /// cos(measured.theta_rad)), then advances the law's state by one period.
  virtual ControlOutput update(double t_s, const PlantState& measured, const Reference& reference,
                               double cos_theta) = 0;
  /// Replaces the live-changeable gains (the caller checked that type, beta, regressor and psi0
  /// are unchanged).
  virtual void setGains(const ControllerParams& params) = 0;
  /// The drive's current limit changed during the run (ControlLawContext::current_limit_A); a
  /// law that does not read it ignores it.
  virtual void setCurrentLimit(double /*i_max_A*/) {}
  /// psi_hat in force for the next update (always a fixed size for a law; its address is stable
  /// for the law's lifetime) and the fractional memory (FFOASMC only, else null).
  virtual const ControllerState& state() const = 0;
};

/// How the paper's Lemma 1 (Eq. 37) reaching-time bound applies to a law.
struct ReachingBoundUse {
  bool applies = true;  // false: the bound is "n/a" with `note` as the reason
  int after_steps = 0;  // evaluate it from s after this many control steps (0: s(0))
  std::string_view note =
      {};  // appended to the bound's note (applies), or the reason after "n/a: "
};

/// How the GUI draws a comparison run of this law: its colour names the law (an Okabe-Ito colour;
/// blue, bluish green, orange and grey are kept for the main run, markers and the tuning), the dash
/// names the switching function. The engine has no Qt: the colour is red, green, blue 0-255.
struct LawChartStyle {
  int red = 213, green = 94, blue = 0;
  std::string_view words = "vermillion";  // how the report names the colour
};

/// One gain's search range for the tuner (docs/tuning.md): [low, high] in the field's unit,
/// searched on a log scale or linearly.
struct GainBounds {
  std::string_view key;
  double low = 0.0, high = 0.0;
  bool log_scale = true;
};

/// One row of the table of laws.
struct ControlLawInfo {
  ControllerType type;            // its index in controlLaws()
  std::string_view token;         // "ffoasmc": controller.type in files, --controller
  std::string_view label;         // "FFOASMC": chart legends, Compare's columns
  std::string_view description;   // "fractional, the paper's": the schema's help, the CLI
  std::string_view choice_label;  // "FFOASMC  fractional (paper)": the GUI's choice lists
  /// Numbers a user tunes (--set, live changes) and the other ControllerParams fields it reads
  /// (choices, guards); keys as in visitFields(ControllerParams). "type" is always shown.
  std::vector<std::string_view> gains;
  std::vector<std::string_view> settings;
  ReachingBoundUse reaching_bound;
  std::unique_ptr<ControlLaw> (*make)(const ControllerParams& params,
                                      const ControlLawContext& context);
  /// The ControllerParams fields only this law reads, or null: visited after the shared ones by
  /// visitFields(ControllerParams), so a law brings its own fields (file, schema, forms, --set).
  void (*visit_own_fields)(FieldVisitor& v, ControllerParams& params) = nullptr;
  /// GUI labels of those own fields, {key, label}.
  std::vector<std::pair<std::string_view, std::string_view>> field_labels = {};
  LawChartStyle chart = {};
  /// The tuner's default box (defaultTuneBox): the gains it searches, in this order. Never empty.
  std::vector<GainBounds> tune_box = {};

  /// Whether the law reads the field `key` (a gain or a setting).
  bool uses(std::string_view key) const;
};

/// Every law, in ControllerType order.
const std::vector<ControlLawInfo>& controlLaws();
const ControlLawInfo& controlLaw(ControllerType type);
/// The law with this token, or null.
const ControlLawInfo* findControlLaw(std::string_view token);
/// "ffoasmc|itsmc|ismc" style list of the tokens.
std::string controlLawTokens(std::string_view separator);
/// Every law's gains, each once, in the order of visitFields(ControllerParams).
const std::vector<std::string>& controllerGainNames();

}  // namespace kjosim
