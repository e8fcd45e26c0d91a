// What the leg view draws, as plain data: the scene (what a setup fixes: the leg's proportions,
// the stops, the exercise's range, the drive's limit) and a pose (one instant of a run: the
// angles, the current, the torques on the knee, a stop contact, the drive off). A pose is made
// from an engine row (Sample) or from the charts' store (RunHistory::valueAt, display units), so
// the live view, the replay and the report's pose strip draw the same numbers.
//
// The external torque τext (issue 25: drags, spasms, pushes) is read through the signal table by
// its column name "tau_ext_Nm" (externalTorqueSignal()): until the engine has that row a pose
// carries 0 N·m, and from the commit that adds it on, the builders fill it with no edit here.
//
// Plain data and pure functions; any thread.
#pragma once

#include <optional>

#include "engine/model/leg_geometry.h"
#include "engine/run/signals.h"
#include "engine/run/simulator.h"
#include "ui/run/run_history.h"

namespace kjosim::ui {

/// What does not change during a run: drawn the same at every pose.
struct LegScene {
  LegGeometry leg;
  double theta_min_rad = 0.0;  // the stops: derivePlant()'s theta_min_rad, theta_max_rad
  double theta_max_rad = 2.0943951023931953;
  /// The exercise's range of θd over the run after the approach (min, max), rad; absent for an
  /// exercise that cannot be sampled.
  std::optional<double> exercise_min_rad;
  std::optional<double> exercise_max_rad;
  double i_max_A = 8.0;      // the drive's current limit
  double km_Nm_per_A = 8.0;  // the motor's torque at the knee per ampere
  /// The motor's largest torque at the knee, km i_max, N·m: the scale of every torque arrow.
  double maxMotorTorque_Nm() const { return km_Nm_per_A * i_max_A; }
};

/// The scene of a setup: its leg (legGeometry), its stops (derivePlant), the range of the run's
/// reference after the approach (sampled every 10 ms), the drive's limit and km.
LegScene legScene(const Scenario& scenario);

/// One instant of a run. Torques in N·m at the knee, positive towards flexion (θ grows).
struct LegPose {
  double t_s = 0.0;
  double theta_rad = 1.5707963267948966;  // hanging
  std::optional<double> theta_d_rad;      // absent: no exercise to show (no ghost)
  double current_A = 0.0;                 // delivered; the motor's torque is km × this
  double human_torque_Nm = 0.0;           // τk
  double external_torque_Nm = 0.0;        // τext: a push, a drag, a spasm (0 without one)
  bool stop_contact = false;              // θ is outside [theta_min, theta_max]
  bool drive_off = false;                 // after an emergency stop: the drive disabled, 0 A
};

/// The signal table's row whose CSV column is `column`, or nullptr.
constexpr const SignalSpec* signalByColumn(const char* column) {
  for (const SignalSpec& s : kSignals) {
    std::size_t i = 0;
    while (s.column[i] != '\0' && s.column[i] == column[i]) ++i;
    if (s.column[i] == '\0' && column[i] == '\0') return &s;
  }
  return nullptr;
}

/// τext's row (column "tau_ext_Nm"), or nullptr while the engine has none.
constexpr const SignalSpec* externalTorqueSignal() {
  return signalByColumn("tau_ext_Nm");
}

/// The pose of an engine row: every value as the row has it (drive_off = emergency_stop).
LegPose legPose(const Sample& row);

/// The pose of the charts' store at a time (display units: degrees back to radians). The store
/// has no stop or emergency-stop channel: stop_contact is θ outside the scene's stops, drive_off
/// is t >= stop_s (the emergency stop's time, when the run had one). θd is always present.
LegPose legPose(const RunHistory::ValueAt& value, const LegScene& scene,
                std::optional<double> stop_s);

}  // namespace kjosim::ui
