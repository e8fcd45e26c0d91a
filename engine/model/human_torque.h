// Human knee torque tau_k(t, theta, omega): the patient's own effort or resistance, seen by the
// controller as a disturbance (docs/model.md §1.2). Deterministic: spasm onsets come from a seeded
// generator whose sequence is fixed by the C++ standard (mt19937_64).
//
// A HumanTorque is immutable after construction; any thread may call torque().
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "engine/schema/schema.h"

namespace kjosim {

enum class HumanTorqueMode { None, Constant, Sinusoid, Spasm, Spasticity };
inline constexpr std::array<std::string_view, 5> kHumanTorqueModeNames = {
    "none", "constant", "sinusoid", "spasm", "spasticity"};

struct HumanTorqueData {
  HumanTorqueMode mode = HumanTorqueMode::None;
  double constant_Nm = 0.0;
  // Tremor-like sinusoid.
  double amplitude_Nm = 0.0;
  double frequency_Hz = 5.0;
  double phase_deg = 0.0;
  // Spasm pulses, each a smooth sin^2 bump of spasm_amplitude_Nm lasting spasm_duration_s.
  // Onsets are the listed times, or (if none are listed) a Poisson process of the given rate.
  std::vector<std::vector<double>> spasm_onsets_s;  // rows of one column: [[2.0], [7.5]]
  double spasm_amplitude_Nm = 5.0;
  double spasm_duration_s = 0.4;
  double spasm_rate_per_min = 6.0;
  long long seed = 1;
  // Velocity-dependent resistance (spasticity): tau = -K (w - w_th) for w > w_th, symmetric.
  double spastic_gain_Nms_per_rad = 0.0;
  double spastic_threshold_deg_s = 30.0;
};

void visitFields(FieldVisitor& v, HumanTorqueData& data);

/// One spasm pulse age_s after its onset: amplitude_Nm sin^2(pi age_s / duration_s), N m, for age_s
/// in [0, duration_s) (the caller checks the range). The one formula of the profile's pulses and
/// of a spasm pressed during a run (external_torque.h).
double spasmPulse_Nm(double amplitude_Nm, double duration_s, double age_s);

class HumanTorque {
 public:
  /// horizon_s: how far ahead random spasm onsets are generated.
  HumanTorque(const HumanTorqueData& data, double horizon_s);
  /// Torque in N m at time t_s for knee angle theta_rad and velocity omega_rad_s.
  double torque(double t_s, double theta_rad, double omega_rad_s) const;
  /// False for mode none (the plant then skips it).
  bool active() const { return data_.mode != HumanTorqueMode::None; }
  /// The constant part of the torque (used for the nominal estimate psi_4 = -tau_k/km).
  double constantPart() const;
  const std::vector<double>& spasmOnsets() const { return onsets_s_; }

 private:
  HumanTorqueData data_;
  std::vector<double> onsets_s_;  // sorted
  double omega_s_;                // 2 pi f
  double phase_rad_;
  double threshold_rad_s_;
};

}  // namespace kjosim
