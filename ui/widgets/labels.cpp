#include "ui/widgets/labels.h"

#include <QHash>

#include "engine/control/control_law.h"

namespace kjosim::ui {

namespace {

const QHash<QString, QString>& labels() {
  static const QHash<QString, QString> map = {
      // Profile
      {"name", "Name"},
      {"profile.name", "Profile name"},
      {"trajectory.name", "Exercise name"},
      {"trajectory.type", "Exercise type"},
      {"patient.id", "Patient ID"},
      {"patient.body_mass_kg", "Body mass"},
      {"patient.height_m", "Height"},
      {"patient.shank_mass_kg", "Shank + foot mass m₁"},
      {"patient.shank_length_m", "Shank length l₁"},
      {"patient.shank_com_ratio", "Shank centre of mass k₁"},
      {"patient.shank_inertia_kgm2", "Shank inertia Jk"},
      {"patient.knee_viscous_Nms_per_rad", "Knee viscous friction fvk"},
      {"patient.knee_coulomb_Nm", "Knee solid friction fsk"},
      {"orthosis.mass_kg", "Lower-part mass m₃"},
      {"orthosis.length_m", "Lower-part length l₃"},
      {"orthosis.com_ratio", "Centre of mass k₂"},
      {"orthosis.inertia_kgm2", "Inertia Jeq_ex"},
      {"orthosis.viscous_Nms_per_rad", "Viscous friction fvex"},
      {"orthosis.coulomb_Nm", "Solid friction fsex"},
      {"drive.km_Nm_per_A", "Torque constant km"},
      {"drive.i_max_A", "Current limit i_max"},
      {"drive.current_bandwidth_Hz", "Current-loop bandwidth"},
      {"sensing.encoder_counts_per_rev", "Encoder resolution"},
      {"sensing.angle_noise_deg", "Angle noise (std. dev.)"},
      {"sensing.noise_seed", "Noise seed"},
      {"sensing.velocity_filter_Hz", "Velocity filter cutoff"},
      {"sensing.delay_periods", "Computation delay (periods)"},
      {"overrides.inertia_kgm2", "Total inertia J"},
      {"overrides.viscous_Nms_per_rad", "Total viscous friction B"},
      {"overrides.coulomb_Nm", "Total solid friction A"},
      {"overrides.gravity_Nm", "Gravity torque τg"},
      {"human_torque.mode", "Patient torque τk"},
      {"human_torque.constant_Nm", "Constant torque"},
      {"human_torque.amplitude_Nm", "Tremor amplitude"},
      {"human_torque.frequency_Hz", "Tremor frequency"},
      {"human_torque.phase_deg", "Tremor phase"},
      {"human_torque.spasm_onsets_s", "Spasm onsets"},
      {"human_torque.spasm_amplitude_Nm", "Spasm peak torque"},
      {"human_torque.spasm_duration_s", "Spasm duration"},
      {"human_torque.spasm_rate_per_min", "Random spasm rate"},
      {"human_torque.seed", "Random seed"},
      {"human_torque.spastic_gain_Nms_per_rad", "Spastic resistance K_sp"},
      {"human_torque.spastic_threshold_deg_s", "Spastic threshold v_th"},
      {"patient.rest_angle_deg", "Rest angle (seated, device off)"},
      {"limits.max_velocity_deg_s", "Max. exercise speed"},
      {"limits.max_acceleration_deg_s2", "Max. exercise acceleration"},
      {"limits.startup_s", "Start-up (not judged)"},
      // A protocol block (the Protocol tab, context "protocol.")
      {"protocol.name", "Block name"},
      {"protocol.sets", "Sets"},
      {"protocol.reps", "Reps a set"},
      {"protocol.rest_s", "Rest"},
      {"protocol.rest", "At rest"},
      {"protocol.speed_first_percent", "Speed set 1"},
      {"protocol.speed_last_percent", "Speed last"},
      {"protocol.range_step_deg", "Range step"},
      {"protocol.range_max_deg", "Range limit"},
      {"limits.max_error_deg", "Verdict: max. tracking error"},
      {"limits.max_current_percent", "Verdict: max. current (% of i_max)"},
      {"limits.max_current_limit_time_s", "Verdict: time at the current limit"},
      {"limits.max_chattering_A_per_s", "Verdict: max. chattering"},
      {"limits.max_stop_contact_s", "Verdict: time at a stop"},
      {"limits.caution_margin_percent", "Verdict: caution margin"},
      {"plant.stop_stiffness_Nm_per_rad", "Stop stiffness"},
      {"plant.stop_damping_Nms_per_rad", "Stop damping"},
      {"plant.friction_smoothing_rad_s", "Friction sign smoothing"},
      // Controller
      {"type", "Controller"},
      {"rho", "ρ  linear reaching gain"},
      {"k", "k  surface gain"},
      {"alpha", "α  error power"},
      {"Mbar", "Nominal inertia M̄"},
      {"lambda", "λ  reaching power"},
      {"beta", "β  fractional order"},
      {"eta", "η  switching gain"},
      {"mu", "μ  finite-time gain"},
      {"gamma", "γ  adaptation gain (Γ = γI)"},
      {"chi_n", "n  of χ(t) = 1/(1+tⁿ)"},
      {"chi_min", "χ floor  (beyond the paper)"},
      {"switching", "Switching function"},
      {"phi", "φ  boundary layer"},
      {"regressor", "What the controller learns"},
      {"psi0", "Starting estimates"},
      {"adaptation_when_saturated", "Adaptation while saturated"},
      {"itsmc_error_floor_rad", "ITSMC |e| floor"},
      {"sign_smoothing_rad_s", "sgn(θ̇) smoothing"},
      // Run settings
      {"duration_s", "Duration"},
      {"continuous", "Run until stopped"},
      {"dt_s", "Control period h"},
      {"substeps", "RK4 substeps per period"},
      {"theta0_deg", "Initial angle θ(0)"},
      {"omega0_deg_s", "Initial velocity θ̇(0)"},
      {"start", "Start"},
      {"approach_s", "Approach duration"},
      {"fractional", "Fractional operator"},
      {"soe_tolerance", "Fractional memory accuracy"},
      {"reach_tolerance", "Reached when |s| ≤"},
      {"reach_hold_s", "… and stays so for"},
      // Trajectory
      {"offset_deg", "Mean angle"},
      {"amplitude_deg", "Amplitude"},
      {"frequency_Hz", "Frequency"},
      {"phase_deg", "Phase"},
      {"repeat", "Repeat the sequence"},
      {"start_deg", "Rest angle"},
      {"target_deg", "Target angle"},
      {"ramp_s", "Ramp time"},
      {"hold_s", "Hold time"},
      {"rest_s", "Rest time"},
      {"repetitions", "Repetitions (0 = endless)"},
  };
  return map;
}

}  // namespace

QString fieldLabel(const QString& path, const QString& context) {
  const auto& map = labels();
  if (!context.isEmpty()) {
    if (auto it = map.find(context + path); it != map.end()) return *it;
  }
  if (auto it = map.find(path); it != map.end()) return *it;
  const QString key = path.section('.', -1);
  if (auto it = map.find(key); it != map.end()) return *it;
  // A field a control law brings with it (its row of the table of laws names it).
  for (const ControlLawInfo& law : controlLaws()) {
    for (const auto& [field, label] : law.field_labels) {
      if (key.toStdString() == field)
        return QString::fromUtf8(label.data(), static_cast<int>(label.size()));
    }
  }
  QString text = key;
  text.replace('_', ' ');
  if (!text.isEmpty()) text[0] = text[0].toUpper();
  return text;
}

QString groupTitle(const QString& key) {
  static const QHash<QString, QString> map = {
      {"patient", "Patient"},
      {"orthosis", "Orthosis (lower part)"},
      {"drive", "Drive"},
      {"sensing", "Sensing (what the controller reads)"},
      {"overrides", "Direct plant values (override the estimates)"},
      {"human_torque", "Patient's own knee torque"},
      {"limits", "Exercise and verdict limits"},
      {"plant", "Mechanical stops and friction model"},
  };
  if (auto it = map.find(key); it != map.end()) return *it;
  return fieldLabel(key);
}

QString prettyUnit(std::string_view unit) {
  QString u = QString::fromUtf8(unit.data(), static_cast<int>(unit.size()));
  if (u == "deg") return "°";
  u.replace("deg/s^2", "°/s²");
  u.replace("deg/s", "°/s");
  u.replace("^2", "²");
  u.replace(" ", "·");
  return u;
}

QString prettyMessage(const QString& message) {
  QString m = message;
  m.replace("deg/s^2", QString::fromUtf8("°/s²"));
  m.replace("deg/s", QString::fromUtf8("°/s"));
  m.replace(" deg", QString::fromUtf8("°"));
  m.replace(" -> ", QString::fromUtf8(" → "));
  return m;
}

QString choiceLabel(const QString& key, const QString& token) {
  static const QHash<QString, QString> map = {
      {"switching.pseudo", "Pseudo-sign s/(|s|+χ(t))  (chattering avoidance)"},
      {"switching.sign", "sign(s)  (chatters)"},
      {"switching.sat", "sat(s/φ)  boundary layer"},
      {"switching.tanh", "tanh(s/φ)  boundary layer"},
      {"regressor.paper", "Paper: [θ̇, cos θ, sgn θ̇, 1]"},
      {"regressor.extended", "Extended: + θ̈r  (beyond the paper)"},
      {"psi0.zero", "Zero (paper)"},
      {"psi0.nominal", "Nominal (from the profile)"},
      {"adaptation_when_saturated.continue", "Continue (paper)"},
      {"adaptation_when_saturated.freeze", "Freeze while clipped  (beyond the paper)"},
      {"fractional.fast", "Fast (sum of exponentials)"},
      {"fractional.reference", "Reference (full memory)"},
      {"start.paper", "Paper: θ(0), exercise from t = 0"},
      {"start.approach", "Approach from the rest angle (device)"},
      {"mode.none", "None (relaxed)"},
      {"mode.constant", "Constant"},
      {"mode.sinusoid", "Tremor (sinusoid)"},
      {"mode.spasm", "Spasm pulses"},
      {"mode.spasticity", "Spasticity (speed-dependent)"},
      {"type.sinusoid", "Sinusoid"},
      {"type.waypoints", "Waypoints (min. jerk)"},
      {"type.ramp_hold", "Ramp and hold"},
      {"type.csv", "Recorded (CSV)"},
      {"rest.hold", "hold the angle"},
      {"rest.return_to_rest", "return to rest"},
      {"rest.hold", "Hold the last angle"},
      {"rest.return_to_rest", "Return to rest and hold"},
  };
  const QString last = key.section('.', -1);
  // The controller's type: the choice labels of the table of laws.
  if (last == "type" && key.section('.', 0, 0) != "trajectory") {
    if (const ControlLawInfo* law = findControlLaw(token.toStdString()))
      return QString::fromUtf8(law->choice_label.data(),
                               static_cast<int>(law->choice_label.size()));
  }
  if (auto it = map.find(last + "." + token); it != map.end()) return *it;
  return token;
}

}  // namespace kjosim::ui
