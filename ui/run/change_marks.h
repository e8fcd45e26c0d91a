// The marks a run's controller changes and emergency stop leave on every chart: one mark per
// change, or, past kMaxChangeMarks changes, one per stretch of 1/kMaxChangeMarks of their time
// span ("12 changes"), so the marks (one scene item per chart each, a label drawn in the PDF)
// stay few and readable; then one mark per push on the knee (the leg view's touch), grouped the
// same way; then the STOP mark.
//
// Plain function of its inputs, any thread.
#pragma once

#include <QList>
#include <cstddef>
#include <optional>
#include <vector>

#include "engine/control/controller_changes.h"
#include "engine/model/external_torque.h"
#include "ui/widgets/chart_events.h"

namespace kjosim::ui {

/// At most this many change marks on a chart.
inline constexpr std::size_t kMaxChangeMarks = 40;

/// One push on the knee in a run (a drag, a spasm, a held effort, a scheduled push): a stretch
/// of non-zero τext rows, from its first row to the row that ended it (0 N·m; absent while it
/// lasts), with its largest |τext|.
struct PushSpan {
  double start_s = 0.0;
  std::optional<double> end_s;
  double peak_Nm = 0.0;  // signed: the τext of largest magnitude
  bool operator==(const PushSpan& o) const {
    return start_s == o.start_s && end_s == o.end_s && peak_Nm == o.peak_Nm;
  }
};

/// Extends `spans` by rows[from], rows[from + 1], ... (a run's τext record, which only grows at
/// its end; `spans` made from rows[0, from)).
void extendPushSpans(std::vector<PushSpan>& spans, const std::vector<ExternalTorqueRow>& rows,
                     std::size_t from);

/// The change marks of `changes` (in time order), the push marks (one per push, "push 4.2 N·m",
/// grouped like the changes past kMaxChangeMarks), then the STOP mark at `stop_s` (s) if any.
QList<ChartEvent> runEventMarks(const std::vector<ControllerChange>& changes,
                                std::optional<double> stop_s,
                                const std::vector<PushSpan>& pushes = {});

}  // namespace kjosim::ui
