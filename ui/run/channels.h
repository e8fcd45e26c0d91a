// The signals the charts can draw ("channels"), as one table: each row names a channel, says
// what it is called on screen and in which unit, and reads its value, in that display unit, from
// an engine Sample. RunHistory stores one float per row of this table; the chart table
// (charts_panel.h) picks channels by their key; the cursor readout prints them from here.
//
// Adding a signal: one enumerator in Channel and one row in kChannels, in the same position
// (checked at compile time). Nothing else indexes channels by number.
//
// Plain constant data: any thread may read it.
#pragma once

#include <array>
#include <cstddef>

#include "engine/run/simulator.h"

namespace kjosim::ui {

/// The key of a channel: its row in kChannels.
enum class Channel : int {
  AngleRef_deg,
  Angle_deg,
  Error_deg,
  Surface_rad_s,
  Current_A,
  Psi1,
  Psi2,
  Psi3,
  Psi4,
  Psi5,
  HumanTorque_Nm,
  AngleMeas_deg,
  VelocityMeas_deg_s,
};

struct ChannelSpec {
  Channel key;
  const char* name;               // stable ASCII name (tests, docs), e.g. "current_A"
  const char* symbol;             // UTF-8, what the readout prints before the value, e.g. "θd"
  const char* legend;             // UTF-8, the main run's legend entry, e.g. "θd desired"
  const char* unit;               // UTF-8 display unit, e.g. "°"; "" for none
  double (*read)(const Sample&);  // the value in the display unit
  int readout_decimals;           // digits after the point in the cursor readout
  /// -1, or the psi column this channel is: it is drawn only when the run's regressor has it.
  int regressor_column;
};

namespace channels_detail {
inline constexpr double kRadToDeg = 57.295779513082320876798;
}

// clang-format off
inline constexpr ChannelSpec kChannels[] = {
    {Channel::AngleRef_deg, "theta_d_deg", "θd", "θd desired", "°",
     [](const Sample& r) { return r.theta_d_rad * channels_detail::kRadToDeg; }, 1, -1},
    {Channel::Angle_deg, "theta_deg", "θ", "θ knee", "°",
     [](const Sample& r) { return r.theta_rad * channels_detail::kRadToDeg; }, 1, -1},
    {Channel::Error_deg, "error_deg", "e", "e", "°",
     [](const Sample& r) { return r.error_rad * channels_detail::kRadToDeg; }, 2, -1},
    {Channel::Surface_rad_s, "surface_rad_s", "s", "s", "rad/s",
     [](const Sample& r) { return r.surface_rad_s; }, 3, -1},
    {Channel::Current_A, "current_A", "i", "i", "A",
     [](const Sample& r) { return r.current_A; }, 2, -1},
    // What each estimate converges to (docs/model.md §2); the units are on the axis.
    {Channel::Psi1, "psi_1", "ψ̂₁", "ψ̂₁ B/km", "",
     [](const Sample& r) { return r.psi[0]; }, 3, 0},
    {Channel::Psi2, "psi_2", "ψ̂₂", "ψ̂₂ −τg/km", "",
     [](const Sample& r) { return r.psi[1]; }, 3, 1},
    {Channel::Psi3, "psi_3", "ψ̂₃", "ψ̂₃ A/km", "",
     [](const Sample& r) { return r.psi[2]; }, 3, 2},
    {Channel::Psi4, "psi_4", "ψ̂₄", "ψ̂₄ −τk/km", "",
     [](const Sample& r) { return r.psi[3]; }, 3, 3},
    {Channel::Psi5, "psi_5", "ψ̂₅", "ψ̂₅ M − M̄", "",
     [](const Sample& r) { return r.psi[4]; }, 3, 4},
    {Channel::HumanTorque_Nm, "human_torque_Nm", "τk", "τk", "N·m",
     [](const Sample& r) { return r.human_torque_Nm; }, 2, -1},
    // What the controller read (docs/model.md §9): the true state when sensing is ideal.
    {Channel::AngleMeas_deg, "theta_meas_deg", "θm", "θm measured", "°",
     [](const Sample& r) { return r.theta_meas_rad * channels_detail::kRadToDeg; }, 2, -1},
    {Channel::VelocityMeas_deg_s, "omega_meas_deg_s", "θ̇m", "θ̇m measured", "°/s",
     [](const Sample& r) { return r.omega_meas_rad_s * channels_detail::kRadToDeg; }, 1, -1},
};
// clang-format on

inline constexpr int kChannelCount = static_cast<int>(std::size(kChannels));
static_assert(kChannelCount <= 32, "RunHistory selects channels with a 32-bit mask");

namespace channels_detail {
constexpr bool keysInOrder() {
  for (int c = 0; c < kChannelCount; ++c) {
    if (static_cast<int>(kChannels[c].key) != c) return false;
  }
  return true;
}
}  // namespace channels_detail
static_assert(channels_detail::keysInOrder(), "kChannels rows must follow the Channel order");

constexpr const ChannelSpec& channelSpec(Channel c) {
  return kChannels[static_cast<int>(c)];
}
constexpr int channelIndex(Channel c) {
  return static_cast<int>(c);
}
constexpr unsigned channelBit(Channel c) {
  return 1u << static_cast<unsigned>(c);
}

/// One float per channel, indexed by channelIndex(): plenty for pixels, half the RAM of double.
using ChannelValues = std::array<float, kChannelCount>;

/// Every channel of a row, in display units (the table's accessors, unrolled at compile time).
ChannelValues toChannels(const Sample& row);

}  // namespace kjosim::ui
