// The words of one undo step: what changed between two setups, in the forms' words ("Body mass
// 70 → 85 kg", "Waypoint 2 angle 60 → 40°"), found by walking both setups' fields with the
// schema (visitFields), so every field of every form is named without a list of its own.
//
// Plain functions; any thread.
#pragma once

#include <QString>
#include <QStringList>

#include "engine/run/simulator.h"

namespace kjosim::ui {

struct SetupChange {
  /// The changed fields, dotted: "profile.patient.body_mass_kg", "controller.k",
  /// "trajectory.waypoints.1" (a waypoint row), "trajectory.waypoints" (rows added or removed).
  QStringList paths;
  /// What the user did, in the forms' words; "" when nothing changed.
  QString words;
};

/// The change from `before` to `after` (profile, exercise, controller and run settings).
SetupChange describeSetupChange(const Scenario& before, const Scenario& after);

}  // namespace kjosim::ui
