// The marks a run's controller changes and emergency stop leave on every chart: one mark per
// change, or, past kMaxChangeMarks changes, one per stretch of 1/kMaxChangeMarks of their time
// span ("12 changes"), so the marks (one scene item per chart each, a label drawn in the PDF)
// stay few and readable; then the STOP mark.
//
// Plain function of its inputs, any thread.
#pragma once

#include <QList>
#include <cstddef>
#include <optional>
#include <vector>

#include "engine/control/controller_changes.h"
#include "ui/widgets/chart_events.h"

namespace kjosim::ui {

/// At most this many change marks on a chart.
inline constexpr std::size_t kMaxChangeMarks = 40;

/// The change marks of `changes` (in time order), then the STOP mark at `stop_s` (s) if any.
QList<ChartEvent> runEventMarks(const std::vector<ControllerChange>& changes,
                                std::optional<double> stop_s);

}  // namespace kjosim::ui
