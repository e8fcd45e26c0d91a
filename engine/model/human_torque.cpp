#include "engine/model/human_torque.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace kjosim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

void visitFields(FieldVisitor& v, HumanTorqueData& d) {
  visitChoice(v, "mode", kHumanTorqueModeNames, d.mode,
              "none | constant | sinusoid (tremor) | spasm (pulses) | spasticity (velocity-"
              "dependent resistance)");
  v.number({"constant_Nm", "N m", -50.0, 50.0, false, false,
            "constant: the patient's steady torque (+ flexes the knee)", "constant"},
           d.constant_Nm);
  v.number(
      {"amplitude_Nm", "N m", -50.0, 50.0, false, false, "sinusoid: torque amplitude", "sinusoid"},
      d.amplitude_Nm);
  v.number({"frequency_Hz", "Hz", 0.0, 50.0, true, false,
            "sinusoid: frequency (pathological tremor is 3-12 Hz)", "sinusoid"},
           d.frequency_Hz);
  v.number(
      {"phase_deg", "deg", -360.0, 360.0, false, false, "sinusoid: phase at t = 0", "sinusoid"},
      d.phase_deg);
  v.table({"spasm_onsets_s",
           {{"onset_s", "s", 0.0, 1e6, false, false, "Start time of a spasm"}},
           0,
           10000,
           "spasm: onset times [[t1], [t2], ...]; empty = random onsets at spasm_rate_per_min",
           "spasm"},
          d.spasm_onsets_s);
  v.number({"spasm_amplitude_Nm", "N m", -80.0, 80.0, false, false,
            "spasm: peak torque (+ flexor, - extensor spasm)", "spasm"},
           d.spasm_amplitude_Nm);
  v.number({"spasm_duration_s", "s", 0.01, 10.0, false, false, "spasm: duration of one sin^2 pulse",
            "spasm"},
           d.spasm_duration_s);
  v.number({"spasm_rate_per_min", "1/min", 0.0, 120.0, false, false,
            "spasm: mean rate of random onsets when none are listed", "spasm"},
           d.spasm_rate_per_min);
  v.integer(
      {"seed", 0, 4294967295LL, "spasm: seed of the random onsets (same seed, same run)", "spasm"},
      d.seed);
  v.number({"spastic_gain_Nms_per_rad", "N m s/rad", 0.0, 50.0, false, false,
            "spasticity: resistance per rad/s above the threshold, K_sp", "spasticity"},
           d.spastic_gain_Nms_per_rad);
  v.number({"spastic_threshold_deg_s", "deg/s", 0.0, 1000.0, false, false,
            "spasticity: knee speed at which the resistance starts, v_th", "spasticity"},
           d.spastic_threshold_deg_s);
}

double spasmPulse_Nm(double amplitude_Nm, double duration_s, double age_s) {
  const double x = std::sin(kPi * age_s / duration_s);
  return amplitude_Nm * x * x;
}

HumanTorque::HumanTorque(const HumanTorqueData& data, double horizon_s)
    : data_(data),
      omega_s_(2.0 * kPi * data.frequency_Hz),
      phase_rad_(data.phase_deg * kPi / 180.0),
      threshold_rad_s_(data.spastic_threshold_deg_s * kPi / 180.0) {
  if (data_.mode != HumanTorqueMode::Spasm) return;
  for (const auto& row : data_.spasm_onsets_s) {
    if (!row.empty()) onsets_s_.push_back(row[0]);
  }
  if (onsets_s_.empty() && data_.spasm_rate_per_min > 0.0) {
    // Poisson onsets. mt19937_64's sequence is fixed by the standard; the exponential draw is
    // written out because std::exponential_distribution differs between libraries.
    std::mt19937_64 rng(static_cast<std::uint64_t>(data_.seed));
    const double rate_per_s = data_.spasm_rate_per_min / 60.0;
    double t = 0.0;
    while (true) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
      t += -std::log1p(-u) / rate_per_s;
      if (t > horizon_s) break;
      onsets_s_.push_back(t);
    }
  }
  std::sort(onsets_s_.begin(), onsets_s_.end());
}

double HumanTorque::torque(double t, double /*theta_rad*/, double omega) const {
  switch (data_.mode) {
    case HumanTorqueMode::None:
      return 0.0;
    case HumanTorqueMode::Constant:
      return data_.constant_Nm;
    case HumanTorqueMode::Sinusoid:
      return data_.amplitude_Nm * std::sin(omega_s_ * t + phase_rad_);
    case HumanTorqueMode::Spasm: {
      // Pulses may overlap; sum those active at t (onsets sorted, so scan back from t).
      double tau = 0.0;
      auto it = std::upper_bound(onsets_s_.begin(), onsets_s_.end(), t);
      while (it != onsets_s_.begin()) {
        --it;
        const double age = t - *it;
        if (age >= data_.spasm_duration_s) break;
        tau += spasmPulse_Nm(data_.spasm_amplitude_Nm, data_.spasm_duration_s, age);
      }
      return tau;
    }
    case HumanTorqueMode::Spasticity:
      if (omega > threshold_rad_s_)
        return -data_.spastic_gain_Nms_per_rad * (omega - threshold_rad_s_);
      if (omega < -threshold_rad_s_)
        return -data_.spastic_gain_Nms_per_rad * (omega + threshold_rad_s_);
      return 0.0;
  }
  return 0.0;
}

double HumanTorque::constantPart() const {
  return data_.mode == HumanTorqueMode::Constant ? data_.constant_Nm : 0.0;
}

}  // namespace kjosim
