#include "ui/widgets/labels.h"

#include <QCoreApplication>
#include <QHash>
#include <QLocale>

#include "engine/control/control_law.h"

namespace kjosim::ui {

namespace {

/// A text of the "kjosim::field" context in the language installed (language.h).
QString fieldWord(const char* text) {
  return QCoreApplication::translate("kjosim::field", text);
}

const QHash<QString, const char*>& labels() {
  static const QHash<QString, const char*> map = {
      // Profile
      {"name", QT_TRANSLATE_NOOP("kjosim::field", "Name")},
      {"profile.name", QT_TRANSLATE_NOOP("kjosim::field", "Profile name")},
      {"trajectory.name", QT_TRANSLATE_NOOP("kjosim::field", "Exercise name")},
      {"trajectory.type", QT_TRANSLATE_NOOP("kjosim::field", "Exercise type")},
      {"patient.id", QT_TRANSLATE_NOOP("kjosim::field", "Patient ID")},
      {"patient.body_mass_kg", QT_TRANSLATE_NOOP("kjosim::field", "Body mass")},
      {"patient.height_m", QT_TRANSLATE_NOOP("kjosim::field", "Height")},
      {"patient.shank_mass_kg", QT_TRANSLATE_NOOP("kjosim::field", "Shank + foot mass m₁")},
      {"patient.shank_length_m", QT_TRANSLATE_NOOP("kjosim::field", "Shank length l₁")},
      {"patient.shank_com_ratio", QT_TRANSLATE_NOOP("kjosim::field", "Shank centre of mass k₁")},
      {"patient.shank_inertia_kgm2", QT_TRANSLATE_NOOP("kjosim::field", "Shank inertia Jk")},
      {"patient.knee_viscous_Nms_per_rad",
       QT_TRANSLATE_NOOP("kjosim::field", "Knee viscous friction fvk")},
      {"patient.knee_coulomb_Nm", QT_TRANSLATE_NOOP("kjosim::field", "Knee solid friction fsk")},
      {"orthosis.mass_kg", QT_TRANSLATE_NOOP("kjosim::field", "Lower-part mass m₃")},
      {"orthosis.length_m", QT_TRANSLATE_NOOP("kjosim::field", "Lower-part length l₃")},
      {"orthosis.com_ratio", QT_TRANSLATE_NOOP("kjosim::field", "Centre of mass k₂")},
      {"orthosis.inertia_kgm2", QT_TRANSLATE_NOOP("kjosim::field", "Inertia Jeq_ex")},
      {"orthosis.viscous_Nms_per_rad", QT_TRANSLATE_NOOP("kjosim::field", "Viscous friction fvex")},
      {"orthosis.coulomb_Nm", QT_TRANSLATE_NOOP("kjosim::field", "Solid friction fsex")},
      {"drive.km_Nm_per_A", QT_TRANSLATE_NOOP("kjosim::field", "Torque constant km")},
      {"drive.i_max_A", QT_TRANSLATE_NOOP("kjosim::field", "Current limit i_max")},
      {"drive.current_bandwidth_Hz", QT_TRANSLATE_NOOP("kjosim::field", "Current-loop bandwidth")},
      {"sensing.encoder_counts_per_rev", QT_TRANSLATE_NOOP("kjosim::field", "Encoder resolution")},
      {"sensing.angle_noise_deg", QT_TRANSLATE_NOOP("kjosim::field", "Angle noise (std. dev.)")},
      {"sensing.noise_seed", QT_TRANSLATE_NOOP("kjosim::field", "Noise seed")},
      {"sensing.velocity_filter_Hz", QT_TRANSLATE_NOOP("kjosim::field", "Velocity filter cutoff")},
      {"sensing.delay_periods", QT_TRANSLATE_NOOP("kjosim::field", "Computation delay (periods)")},
      {"overrides.inertia_kgm2", QT_TRANSLATE_NOOP("kjosim::field", "Total inertia J")},
      {"overrides.viscous_Nms_per_rad",
       QT_TRANSLATE_NOOP("kjosim::field", "Total viscous friction B")},
      {"overrides.coulomb_Nm", QT_TRANSLATE_NOOP("kjosim::field", "Total solid friction A")},
      {"overrides.gravity_Nm", QT_TRANSLATE_NOOP("kjosim::field", "Gravity torque τg")},
      {"human_torque.mode", QT_TRANSLATE_NOOP("kjosim::field", "Patient torque τk")},
      {"human_torque.constant_Nm", QT_TRANSLATE_NOOP("kjosim::field", "Constant torque")},
      {"human_torque.amplitude_Nm", QT_TRANSLATE_NOOP("kjosim::field", "Tremor amplitude")},
      {"human_torque.frequency_Hz", QT_TRANSLATE_NOOP("kjosim::field", "Tremor frequency")},
      {"human_torque.phase_deg", QT_TRANSLATE_NOOP("kjosim::field", "Tremor phase")},
      {"human_torque.spasm_onsets_s", QT_TRANSLATE_NOOP("kjosim::field", "Spasm onsets")},
      {"human_torque.spasm_amplitude_Nm", QT_TRANSLATE_NOOP("kjosim::field", "Spasm peak torque")},
      {"human_torque.spasm_duration_s", QT_TRANSLATE_NOOP("kjosim::field", "Spasm duration")},
      {"human_torque.spasm_rate_per_min", QT_TRANSLATE_NOOP("kjosim::field", "Random spasm rate")},
      {"human_torque.seed", QT_TRANSLATE_NOOP("kjosim::field", "Random seed")},
      {"human_torque.spastic_gain_Nms_per_rad",
       QT_TRANSLATE_NOOP("kjosim::field", "Spastic resistance K_sp")},
      {"human_torque.spastic_threshold_deg_s",
       QT_TRANSLATE_NOOP("kjosim::field", "Spastic threshold v_th")},
      {"patient.rest_angle_deg",
       QT_TRANSLATE_NOOP("kjosim::field", "Rest angle (seated, device off)")},
      {"limits.max_velocity_deg_s", QT_TRANSLATE_NOOP("kjosim::field", "Max. exercise speed")},
      {"limits.max_acceleration_deg_s2",
       QT_TRANSLATE_NOOP("kjosim::field", "Max. exercise acceleration")},
      {"limits.startup_s", QT_TRANSLATE_NOOP("kjosim::field", "Start-up (not judged)")},
      // A protocol block (the Protocol tab, context "protocol.")
      {"protocol.name", QT_TRANSLATE_NOOP("kjosim::field", "Block name")},
      {"protocol.sets", QT_TRANSLATE_NOOP("kjosim::field", "Sets")},
      {"protocol.reps", QT_TRANSLATE_NOOP("kjosim::field", "Reps a set")},
      {"protocol.rest_s", QT_TRANSLATE_NOOP("kjosim::field", "Rest")},
      {"protocol.rest", QT_TRANSLATE_NOOP("kjosim::field", "At rest")},
      {"protocol.speed_first_percent", QT_TRANSLATE_NOOP("kjosim::field", "Speed set 1")},
      {"protocol.speed_last_percent", QT_TRANSLATE_NOOP("kjosim::field", "Speed last")},
      {"protocol.range_step_deg", QT_TRANSLATE_NOOP("kjosim::field", "Range step")},
      {"protocol.range_max_deg", QT_TRANSLATE_NOOP("kjosim::field", "Range limit")},
      {"limits.max_error_deg", QT_TRANSLATE_NOOP("kjosim::field", "Verdict: max. tracking error")},
      {"limits.max_current_percent",
       QT_TRANSLATE_NOOP("kjosim::field", "Verdict: max. current (% of i_max)")},
      {"limits.max_current_limit_time_s",
       QT_TRANSLATE_NOOP("kjosim::field", "Verdict: time at the current limit")},
      {"limits.max_chattering_A_per_s",
       QT_TRANSLATE_NOOP("kjosim::field", "Verdict: max. chattering")},
      {"limits.max_stop_contact_s", QT_TRANSLATE_NOOP("kjosim::field", "Verdict: time at a stop")},
      {"limits.caution_margin_percent",
       QT_TRANSLATE_NOOP("kjosim::field", "Verdict: caution margin")},
      {"plant.stop_stiffness_Nm_per_rad", QT_TRANSLATE_NOOP("kjosim::field", "Stop stiffness")},
      {"plant.stop_damping_Nms_per_rad", QT_TRANSLATE_NOOP("kjosim::field", "Stop damping")},
      {"plant.friction_smoothing_rad_s",
       QT_TRANSLATE_NOOP("kjosim::field", "Friction sign smoothing")},
      // Controller
      {"type", QT_TRANSLATE_NOOP("kjosim::field", "Controller")},
      {"rho", QT_TRANSLATE_NOOP("kjosim::field", "ρ  linear reaching gain")},
      {"k", QT_TRANSLATE_NOOP("kjosim::field", "k  surface gain")},
      {"alpha", QT_TRANSLATE_NOOP("kjosim::field", "α  error power")},
      {"Mbar", QT_TRANSLATE_NOOP("kjosim::field", "Nominal inertia M̄")},
      {"lambda", QT_TRANSLATE_NOOP("kjosim::field", "λ  reaching power")},
      {"beta", QT_TRANSLATE_NOOP("kjosim::field", "β  fractional order")},
      {"eta", QT_TRANSLATE_NOOP("kjosim::field", "η  switching gain")},
      {"mu", QT_TRANSLATE_NOOP("kjosim::field", "μ  finite-time gain")},
      {"gamma", QT_TRANSLATE_NOOP("kjosim::field", "γ  adaptation gain (Γ = γI)")},
      {"chi_n", QT_TRANSLATE_NOOP("kjosim::field", "n  of χ(t) = 1/(1+tⁿ)")},
      {"chi_min", QT_TRANSLATE_NOOP("kjosim::field", "χ floor  (beyond the paper)")},
      {"switching", QT_TRANSLATE_NOOP("kjosim::field", "Switching function")},
      {"phi", QT_TRANSLATE_NOOP("kjosim::field", "φ  boundary layer")},
      {"regressor", QT_TRANSLATE_NOOP("kjosim::field", "What the controller learns")},
      {"psi0", QT_TRANSLATE_NOOP("kjosim::field", "Starting estimates")},
      {"adaptation_when_saturated",
       QT_TRANSLATE_NOOP("kjosim::field", "Adaptation while saturated")},
      {"itsmc_error_floor_rad", QT_TRANSLATE_NOOP("kjosim::field", "ITSMC |e| floor")},
      {"sign_smoothing_rad_s", QT_TRANSLATE_NOOP("kjosim::field", "sgn(θ̇) smoothing")},
      // Run settings
      {"duration_s", QT_TRANSLATE_NOOP("kjosim::field", "Duration")},
      {"continuous", QT_TRANSLATE_NOOP("kjosim::field", "Run until stopped")},
      {"dt_s", QT_TRANSLATE_NOOP("kjosim::field", "Control period h")},
      {"substeps", QT_TRANSLATE_NOOP("kjosim::field", "RK4 substeps per period")},
      {"theta0_deg", QT_TRANSLATE_NOOP("kjosim::field", "Initial angle θ(0)")},
      {"omega0_deg_s", QT_TRANSLATE_NOOP("kjosim::field", "Initial velocity θ̇(0)")},
      {"start", QT_TRANSLATE_NOOP("kjosim::field", "Start")},
      {"approach_s", QT_TRANSLATE_NOOP("kjosim::field", "Approach duration")},
      {"fractional", QT_TRANSLATE_NOOP("kjosim::field", "Fractional operator")},
      {"soe_tolerance", QT_TRANSLATE_NOOP("kjosim::field", "Fractional memory accuracy")},
      {"reach_tolerance", QT_TRANSLATE_NOOP("kjosim::field", "Reached when |s| ≤")},
      {"reach_hold_s", QT_TRANSLATE_NOOP("kjosim::field", "… and stays so for")},
      // Trajectory
      {"offset_deg", QT_TRANSLATE_NOOP("kjosim::field", "Mean angle")},
      {"amplitude_deg", QT_TRANSLATE_NOOP("kjosim::field", "Amplitude")},
      {"frequency_Hz", QT_TRANSLATE_NOOP("kjosim::field", "Frequency")},
      {"phase_deg", QT_TRANSLATE_NOOP("kjosim::field", "Phase")},
      {"repeat", QT_TRANSLATE_NOOP("kjosim::field", "Repeat the sequence")},
      {"start_deg", QT_TRANSLATE_NOOP("kjosim::field", "Rest angle")},
      {"target_deg", QT_TRANSLATE_NOOP("kjosim::field", "Target angle")},
      {"ramp_s", QT_TRANSLATE_NOOP("kjosim::field", "Ramp time")},
      {"hold_s", QT_TRANSLATE_NOOP("kjosim::field", "Hold time")},
      {"rest_s", QT_TRANSLATE_NOOP("kjosim::field", "Rest time")},
      {"repetitions", QT_TRANSLATE_NOOP("kjosim::field", "Repetitions (0 = endless)")},
      {"waypoints", QT_TRANSLATE_NOOP("kjosim::field", "Waypoints")},
      // A recorded exercise (a CSV or an OpenSim motion file; the report lists its fields).
      {"csv_file", QT_TRANSLATE_NOOP("kjosim::field", "Recording file (CSV)")},
      {"samples", QT_TRANSLATE_NOOP("kjosim::field", "Recorded samples")},
      {"motion_file", QT_TRANSLATE_NOOP("kjosim::field", "Motion file (OpenSim)")},
      {"column", QT_TRANSLATE_NOOP("kjosim::field", "Knee angle column")},
      {"clip", QT_TRANSLATE_NOOP("kjosim::field", "Clip to 0–120°")},
      {"description", QT_TRANSLATE_NOOP("kjosim::field", "Description")},
  };
  return map;
}

}  // namespace

QString fieldText(std::string_view text) {
  const std::string zero_terminated(text);
  return fieldWord(zero_terminated.c_str());
}

QString fieldLabel(const QString& path, const QString& context) {
  const auto& map = labels();
  if (!context.isEmpty()) {
    if (auto it = map.find(context + path); it != map.end()) return fieldWord(*it);
  }
  if (auto it = map.find(path); it != map.end()) return fieldWord(*it);
  const QString key = path.section('.', -1);
  if (auto it = map.find(key); it != map.end()) return fieldWord(*it);
  // A field a control law brings with it (its row of the table of laws names it).
  for (const ControlLawInfo& law : controlLaws()) {
    for (const auto& [field, label] : law.field_labels) {
      if (key.toStdString() == field) return fieldText(label);
    }
  }
  QString text = key;
  text.replace('_', ' ');
  if (!text.isEmpty()) text[0] = text[0].toUpper();
  return text;
}

QString groupTitle(const QString& key) {
  static const QHash<QString, const char*> map = {
      {"patient", QT_TRANSLATE_NOOP("kjosim::field", "Patient")},
      {"orthosis", QT_TRANSLATE_NOOP("kjosim::field", "Orthosis (lower part)")},
      {"drive", QT_TRANSLATE_NOOP("kjosim::field", "Drive")},
      {"sensing", QT_TRANSLATE_NOOP("kjosim::field", "Sensing (what the controller reads)")},
      {"overrides",
       QT_TRANSLATE_NOOP("kjosim::field", "Direct plant values (override the estimates)")},
      {"human_torque", QT_TRANSLATE_NOOP("kjosim::field", "Patient's own knee torque")},
      {"limits", QT_TRANSLATE_NOOP("kjosim::field", "Exercise and verdict limits")},
      {"plant", QT_TRANSLATE_NOOP("kjosim::field", "Mechanical stops and friction model")},
  };
  if (auto it = map.find(key); it != map.end()) return fieldWord(*it);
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

QString localNumber(double value, char format, int precision) {
  QLocale locale;
  locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator);
  return locale.toString(value, format, precision);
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
  static const QHash<QString, const char*> map = {
      {"switching.pseudo",
       QT_TRANSLATE_NOOP("kjosim::field", "Pseudo-sign s/(|s|+χ(t))  (chattering avoidance)")},
      {"switching.sign", QT_TRANSLATE_NOOP("kjosim::field", "sign(s)  (chatters)")},
      {"switching.sat", QT_TRANSLATE_NOOP("kjosim::field", "sat(s/φ)  boundary layer")},
      {"switching.tanh", QT_TRANSLATE_NOOP("kjosim::field", "tanh(s/φ)  boundary layer")},
      {"regressor.paper", QT_TRANSLATE_NOOP("kjosim::field", "Paper: [θ̇, cos θ, sgn θ̇, 1]")},
      {"regressor.extended",
       QT_TRANSLATE_NOOP("kjosim::field", "Extended: + θ̈r  (beyond the paper)")},
      {"psi0.zero", QT_TRANSLATE_NOOP("kjosim::field", "Zero (paper)")},
      {"psi0.nominal", QT_TRANSLATE_NOOP("kjosim::field", "Nominal (from the profile)")},
      {"adaptation_when_saturated.continue",
       QT_TRANSLATE_NOOP("kjosim::field", "Continue (paper)")},
      {"adaptation_when_saturated.freeze",
       QT_TRANSLATE_NOOP("kjosim::field", "Freeze while clipped  (beyond the paper)")},
      {"fractional.fast", QT_TRANSLATE_NOOP("kjosim::field", "Fast (sum of exponentials)")},
      {"fractional.reference", QT_TRANSLATE_NOOP("kjosim::field", "Reference (full memory)")},
      {"start.paper", QT_TRANSLATE_NOOP("kjosim::field", "Paper: θ(0), exercise from t = 0")},
      {"start.approach",
       QT_TRANSLATE_NOOP("kjosim::field", "Approach from the rest angle (device)")},
      {"mode.none", QT_TRANSLATE_NOOP("kjosim::field", "None (relaxed)")},
      {"mode.constant", QT_TRANSLATE_NOOP("kjosim::field", "Constant")},
      {"mode.sinusoid", QT_TRANSLATE_NOOP("kjosim::field", "Tremor (sinusoid)")},
      {"mode.spasm", QT_TRANSLATE_NOOP("kjosim::field", "Spasm pulses")},
      {"mode.spasticity", QT_TRANSLATE_NOOP("kjosim::field", "Spasticity (speed-dependent)")},
      {"type.sinusoid", QT_TRANSLATE_NOOP("kjosim::field", "Sinusoid")},
      {"type.waypoints", QT_TRANSLATE_NOOP("kjosim::field", "Waypoints (min. jerk)")},
      {"type.ramp_hold", QT_TRANSLATE_NOOP("kjosim::field", "Ramp and hold")},
      {"type.csv", QT_TRANSLATE_NOOP("kjosim::field", "Recorded (CSV)")},
      {"type.motion", QT_TRANSLATE_NOOP("kjosim::field", "Gait-lab motion (OpenSim .mot/.sto)")},
      {"rest.hold", QT_TRANSLATE_NOOP("kjosim::field", "hold the angle")},
      {"rest.return_to_rest", QT_TRANSLATE_NOOP("kjosim::field", "return to rest")},
      {"rest.hold", QT_TRANSLATE_NOOP("kjosim::field", "Hold the last angle")},
      {"rest.return_to_rest", QT_TRANSLATE_NOOP("kjosim::field", "Return to rest and hold")},
  };
  const QString last = key.section('.', -1);
  // The controller's type: the choice labels of the table of laws.
  if (last == "type" && key.section('.', 0, 0) != "trajectory") {
    if (const ControlLawInfo* law = findControlLaw(token.toStdString()))
      return fieldText(law->choice_label);
  }
  if (auto it = map.find(last + "." + token); it != map.end()) return fieldWord(*it);
  return token;
}

QStringList twoLines(const QString& text, const QFontMetrics& fm, int width_px) {
  const QStringList words = text.split(' ', Qt::SkipEmptyParts);
  QString first;
  int i = 0;
  for (; i < words.size(); ++i) {
    const QString candidate = first.isEmpty() ? words[i] : first + ' ' + words[i];
    if (!first.isEmpty() && fm.horizontalAdvance(candidate) > width_px) break;
    first = candidate;
  }
  const QString rest = words.mid(i).join(' ');
  QStringList lines{fm.elidedText(first, Qt::ElideRight, width_px)};
  if (!rest.isEmpty()) lines << fm.elidedText(rest, Qt::ElideRight, width_px);
  return lines;
}

}  // namespace kjosim::ui
