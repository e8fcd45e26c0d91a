// The signals the charts can draw ("channels"): the rows of the engine's signal table
// (engine/run/signals.h) flagged kChart, in the table's order. The table row is the channel's
// whole description -- its symbol and legend label, its unit on screen, the readout's digits,
// its regressor column -- so nothing here lists a name. RunHistory stores one float per channel
// in its display unit; the chart table (chart_table.h) picks channels by their Signal key and
// adds the presentation (colour, line style, which chart).
//
// Plain constant data: any thread may read it.
#pragma once

#include <array>
#include <cstddef>

#include "engine/run/signals.h"

namespace kjosim::ui {

namespace channels_detail {
constexpr int countChannels() {
  int n = 0;
  for (const SignalSpec& s : kSignals) n += (s.flags & kChart) != 0;
  return n;
}
}  // namespace channels_detail

inline constexpr int kChannelCount = channels_detail::countChannels();
static_assert(kChannelCount <= 32, "RunHistory selects channels with a 32-bit mask");

namespace channels_detail {
constexpr std::array<Signal, kChannelCount> listChannels() {
  std::array<Signal, kChannelCount> list{};
  std::size_t n = 0;
  for (const SignalSpec& s : kSignals) {
    if (s.flags & kChart) list[n++] = s.key;
  }
  return list;
}
}  // namespace channels_detail

/// The signal of each channel, by channel index.
inline constexpr std::array<Signal, kChannelCount> kChannels = channels_detail::listChannels();

constexpr bool isChannel(Signal s) {
  return (signalSpec(s).flags & kChart) != 0;
}
/// The channel's index in ChannelValues (its place among the kChart rows); -1 for a signal the
/// charts cannot draw.
constexpr int channelIndex(Signal s) {
  for (int c = 0; c < kChannelCount; ++c) {
    if (kChannels[static_cast<std::size_t>(c)] == s) return c;
  }
  return -1;
}
constexpr unsigned channelBit(Signal s) {
  return 1u << static_cast<unsigned>(channelIndex(s));
}

/// A signal's value in its display unit (degrees for angles).
constexpr double displayValue(const SignalSpec& s, const Sample& r) {
  return s.read(r) * s.display_per_unit;
}

/// One float per channel, indexed by channelIndex(): plenty for pixels, half the RAM of double.
using ChannelValues = std::array<float, kChannelCount>;

/// Every channel of a row, in display units (the table's accessors, unrolled at compile time).
ChannelValues toChannels(const Sample& row);

}  // namespace kjosim::ui
