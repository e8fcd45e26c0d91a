// The reference θd of a setup's run on the run's own clock: the exercise itself with a paper
// start; with start = approach the device's minimum-jerk approach from the patient's rest angle
// first and the exercise shifted by its duration (the engine's makeRunTrajectory). Wherever the
// window draws the exercise a run would follow (the designer's preview, θd before Start), it
// draws this, with [0, approachEnd_s] shaded as the approach.
//
// Plain functions; any thread.
#pragma once

#include <QList>
#include <QPointF>
#include <memory>
#include <optional>

#include "engine/run/simulator.h"

namespace kjosim::ui {

/// The run's reference of `scenario` (from the rest angle, as the approach starts at rest);
/// nullptr for an invalid exercise.
std::unique_ptr<Trajectory> runReference(const Scenario& scenario);
/// End of the approach in run time (the exercise's t = 0), or nullopt with a paper start.
std::optional<double> approachEnd_s(const RunSettings& run);
/// θd [°] of the run over [0, end_s] at `points` + 1 evenly spaced times; empty for an invalid
/// exercise.
QList<QPointF> runReferencePoints(const Scenario& scenario, double end_s, int points = 1500);

}  // namespace kjosim::ui
