// What simulator.cpp and simulator_protocol.cpp share; not for other rooms.
#pragma once

#include <memory>

#include "engine/run/simulator.h"

namespace kjosim {

/// The run's reference over a shared exercise (a protocol's plan): with start = approach the
/// approach from from_rad first, as makeRunTrajectory does for an exercise.
std::unique_ptr<Trajectory> runTrajectoryOver(const RunSettings& run,
                                              std::shared_ptr<const Trajectory> reference,
                                              double from_rad);

/// The clinical limits a run's verdict applies: with start = approach the start-up is the
/// approach (judged from its end, docs/model.md §9.2), else the profile's limits.startup_s.
ClinicalLimits startupLimits(const Scenario& scenario);

/// The protocol's problems in a scenario (paths under "protocol."), the run's length against
/// the plan; sets *plan when the protocol expands.
/// The Ts bound's note of a block or set of a protocol run (one of boundTemplates()).
inline constexpr const char* kBoundOfPart = "n/a (a part of a protocol run)";

FieldProblems checkProtocolScenario(const Scenario& scenario,
                                    std::shared_ptr<const ProtocolPlan>* plan);

}  // namespace kjosim
