// The report's strip of poses (issue 25): the leg at the moments of the run that matter, each
// drawn by the leg view's own painter (paintLeg, ui/leg/leg_painter.h) as vectors, with its time
// and the reason under it. The moments, in time order: the start, the end of the approach (with
// start = approach), the largest error after the start-up, the peak current, the first stop
// contact and the emergency stop (when the run has them). Found in the run's chart store.
//
// UI thread only (it draws through the report's painter).
#pragma once

#include <QString>
#include <vector>

#include "engine/run/simulator.h"
#include "ui/report/report.h"

namespace kjosim::ui {

class ReportPainter;

struct PoseMoment {
  enum class Kind { Start, ApproachEnd, LargestError, PeakCurrent, StopContact, EmergencyStop };
  Kind kind;
  double t_s;      // a row of the run's history
  QString reason;  // under the drawing: "Largest error after the start-up: 4.21°"
};

/// The moments of `run` (its history must hold rows), in time order.
std::vector<PoseMoment> poseMoments(const Scenario& scenario, const ReportRun& run);

/// The section's text and drawings at the page's cursor (its heading is the caller's), three to
/// a row, a row kept on one page.
void drawPoseStrip(ReportPainter& page, const Scenario& scenario, const ReportRun& run);

}  // namespace kjosim::ui
