// A study's nominal run as the fan charts draw it: one Simulation of the scenario given (member 0
// at a grid point) to its end or its fault, decimated to min and max per chunk of steps (about
// 1500 chunks: two points per pixel column of a wide chart; the extremes kept exactly), in time
// order, in display units (° and A). The Rehearse tab runs it on a BackgroundJob, the report's
// study section where it paints.
//
// simulateNominal() is plain C++ (no Qt), for any thread; chartPoints() is for the UI thread.
#pragma once

#include <QList>
#include <QPointF>
#include <atomic>
#include <vector>

#include "engine/run/simulator.h"

namespace kjosim::ui {

struct NominalPoint {
  double t_s = 0.0, value = 0.0;
};

struct NominalLines {
  bool ran = false;  // false: the scenario cannot run (the charts show the band only)
  std::vector<NominalPoint> error_deg, current_A;
};

/// The run, stopped early (with the lines so far) once `stop` is set.
NominalLines simulateNominal(const Scenario& scenario, const std::atomic<bool>* stop = nullptr);

/// The points of one line for StudyFanChart::showNominal().
QList<QPointF> chartPoints(const std::vector<NominalPoint>& line);

}  // namespace kjosim::ui
