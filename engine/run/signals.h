// The one table of the signals a run produces. Each row names a signal once: its CSV column and
// SI unit (the recording, docs/model.md §5 in this order), its symbol, label, on-screen unit and
// readout digits (the GUI's chart channels are the rows flagged kChart), and how to read it from
// a Sample. The recorder writes its header and rows from it (recorder.h), the GUI's channels
// come from it (ui/run/channels.h), a run's CSV read back as a trajectory and the simulator's
// fault names read its column names.
//
// Adding a signal: one enumerator in Signal and one row in kSignals, in the same position
// (checked at compile time), plus its computation: a Sample member filled in
// Simulation::computeRow() (engine/run/simulator.cpp) unless the row reads it from what a Sample
// already holds. A new CSV column takes the next csv_generation, so recordings made before it
// still read as run recordings (isRunCsvHeader).
//
// Plain constant data: any thread may read it.
#pragma once

#include <cstddef>
#include <iterator>

#include "engine/run/simulator.h"

namespace kjosim {

/// The key of a signal: its row in kSignals.
enum class Signal : int {
  Time,
  AngleRef,
  Angle,
  VelocityRef,
  Velocity,
  Error,
  Surface,
  Current,
  CurrentCommand,
  Psi1,
  Psi2,
  Psi3,
  Psi4,
  Psi5,
  HumanTorque,
  Saturated,
  StopContact,
  EmergencyStop,
  AngleMeasured,
  VelocityMeasured,
  ExternalTorque,
};

/// What a row takes part in (SignalSpec::flags).
enum SignalFlag : unsigned {
  kCsv = 1u << 0,      // a column of the run CSV
  kChart = 1u << 1,    // a channel the GUI's charts can draw (RunHistory keeps it as a float)
  kBoolean = 1u << 2,  // 0 or 1: the CSV writes one digit
};

struct SignalSpec {
  Signal key;
  const char* column;             // ASCII CSV column, its SI unit in the name: "theta_d_rad"
  const char* unit;               // UTF-8 SI unit of read() and of the column; "" for none
  const char* symbol;             // UTF-8, what a readout prints before the value: "θd"
  const char* label;              // UTF-8, the legend entry of the main run: "θd desired"
  const char* display_unit;       // UTF-8 unit on screen: "°"; "" for none
  double display_per_unit;        // the on-screen value is read() × this (rad → °), else 1
  double (*read)(const Sample&);  // the value in its SI unit; a kBoolean row gives 0 or 1
  unsigned flags;                 // SignalFlag bits
  int decimals;                   // digits after the point on screen (the CSV: round-trip)
  /// -1, or the psi column this signal is: in the CSV, and drawn, only when the run's regressor
  /// has it.
  int regressor_column;
  /// The CSV header generation the column came with: 0 the first header, 1 the measured signals
  /// (docs/model.md §9), 2 the external torque (§10). A header without the columns of later
  /// generations is an older recording, still accepted.
  int csv_generation;
};

namespace signals_detail {
inline constexpr double kRadToDeg = 57.295779513082320876798;
inline constexpr unsigned kCsvChart = kCsv | kChart;
inline constexpr unsigned kCsvFlag = kCsv | kBoolean;
}  // namespace signals_detail

// clang-format off
inline constexpr SignalSpec kSignals[] = {
    {Signal::Time, "t_s", "s", "t", "t", "s", 1.0,
     [](const Sample& r) { return r.t_s; }, kCsv, 3, -1, 0},
    {Signal::AngleRef, "theta_d_rad", "rad", "θd", "θd desired", "°", signals_detail::kRadToDeg,
     [](const Sample& r) { return r.theta_d_rad; }, signals_detail::kCsvChart, 1, -1, 0},
    {Signal::Angle, "theta_rad", "rad", "θ", "θ knee", "°", signals_detail::kRadToDeg,
     [](const Sample& r) { return r.theta_rad; }, signals_detail::kCsvChart, 1, -1, 0},
    {Signal::VelocityRef, "omega_d_rad_s", "rad/s", "θ̇d", "θ̇d desired", "°/s", signals_detail::kRadToDeg,
     [](const Sample& r) { return r.omega_d_rad_s; }, kCsv, 1, -1, 0},
    {Signal::Velocity, "omega_rad_s", "rad/s", "θ̇", "θ̇ knee", "°/s", signals_detail::kRadToDeg,
     [](const Sample& r) { return r.omega_rad_s; }, kCsv, 1, -1, 0},
    // Always the true error θd − θ, also when the controller reads a noisy angle.
    {Signal::Error, "error_rad", "rad", "e", "e", "°", signals_detail::kRadToDeg,
     [](const Sample& r) { return r.error_rad; }, signals_detail::kCsvChart, 2, -1, 0},
    {Signal::Surface, "s", "rad/s", "s", "s", "rad/s", 1.0,
     [](const Sample& r) { return r.surface_rad_s; }, signals_detail::kCsvChart, 3, -1, 0},
    {Signal::Current, "current_A", "A", "i", "i", "A", 1.0,
     [](const Sample& r) { return r.current_A; }, signals_detail::kCsvChart, 2, -1, 0},
    {Signal::CurrentCommand, "current_cmd_A", "A", "f", "f commanded", "A", 1.0,
     [](const Sample& r) { return r.current_cmd_A; }, kCsv, 2, -1, 0},
    // What each estimate converges to (docs/model.md §2); the units are on the chart's axis.
    {Signal::Psi1, "psi_1", "A·s/rad", "ψ̂₁", "ψ̂₁ B/km", "", 1.0,
     [](const Sample& r) { return r.psi[0]; }, signals_detail::kCsvChart, 3, 0, 0},
    {Signal::Psi2, "psi_2", "A", "ψ̂₂", "ψ̂₂ −τg/km", "", 1.0,
     [](const Sample& r) { return r.psi[1]; }, signals_detail::kCsvChart, 3, 1, 0},
    {Signal::Psi3, "psi_3", "A", "ψ̂₃", "ψ̂₃ A/km", "", 1.0,
     [](const Sample& r) { return r.psi[2]; }, signals_detail::kCsvChart, 3, 2, 0},
    {Signal::Psi4, "psi_4", "A", "ψ̂₄", "ψ̂₄ −τk/km", "", 1.0,
     [](const Sample& r) { return r.psi[3]; }, signals_detail::kCsvChart, 3, 3, 0},
    {Signal::Psi5, "psi_5", "A·s²/rad", "ψ̂₅", "ψ̂₅ M − M̄", "", 1.0,
     [](const Sample& r) { return r.psi[4]; }, signals_detail::kCsvChart, 3, 4, 0},
    {Signal::HumanTorque, "tau_k_Nm", "N·m", "τk", "τk", "N·m", 1.0,
     [](const Sample& r) { return r.human_torque_Nm; }, signals_detail::kCsvChart, 2, -1, 0},
    {Signal::Saturated, "saturated", "", "sat", "saturated", "", 1.0,
     [](const Sample& r) { return r.saturated ? 1.0 : 0.0; }, signals_detail::kCsvFlag, 0, -1, 0},
    {Signal::StopContact, "stop_contact", "", "stop", "at a stop", "", 1.0,
     [](const Sample& r) { return r.stop_contact ? 1.0 : 0.0; }, signals_detail::kCsvFlag, 0, -1, 0},
    {Signal::EmergencyStop, "emergency_stop", "", "E-stop", "emergency stop", "", 1.0,
     [](const Sample& r) { return r.emergency_stop ? 1.0 : 0.0; }, signals_detail::kCsvFlag, 0, -1, 0},
    // What the controller read (docs/model.md §9): the true state when sensing is ideal.
    {Signal::AngleMeasured, "theta_meas_rad", "rad", "θm", "θm measured", "°", signals_detail::kRadToDeg,
     [](const Sample& r) { return r.theta_meas_rad; }, signals_detail::kCsvChart, 2, -1, 1},
    {Signal::VelocityMeasured, "omega_meas_rad_s", "rad/s", "θ̇m", "θ̇m measured", "°/s", signals_detail::kRadToDeg,
     [](const Sample& r) { return r.omega_meas_rad_s; }, signals_detail::kCsvChart, 1, -1, 1},
    // The push on the knee beside τk (docs/model.md §10): a session's schedule and the live inputs.
    {Signal::ExternalTorque, "tau_ext_Nm", "N·m", "τext", "τext push", "N·m", 1.0,
     [](const Sample& r) { return r.external_torque_Nm; }, signals_detail::kCsvChart, 2, -1, 2},
};
// clang-format on

inline constexpr int kSignalCount = static_cast<int>(std::size(kSignals));

namespace signals_detail {
constexpr bool keysInOrder() {
  for (int k = 0; k < kSignalCount; ++k) {
    if (static_cast<int>(kSignals[k].key) != k) return false;
  }
  return true;
}
}  // namespace signals_detail
static_assert(signals_detail::keysInOrder(), "kSignals rows must follow the Signal order");

constexpr const SignalSpec& signalSpec(Signal s) {
  return kSignals[static_cast<int>(s)];
}

/// The row of psi column j (0-based) of the regressor.
constexpr const SignalSpec& psiSignal(std::size_t j) {
  return kSignals[static_cast<int>(Signal::Psi1) + static_cast<int>(j)];
}

}  // namespace kjosim
