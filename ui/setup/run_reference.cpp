#include "ui/setup/run_reference.h"

#include <cmath>
#include <stdexcept>

namespace kjosim::ui {

namespace {
constexpr double kDegToRad = 0.017453292519943295769;
constexpr double kRadToDeg = 57.295779513082320876798;
}  // namespace

std::unique_ptr<Trajectory> runReference(const Scenario& scenario) {
  try {
    return makeRunTrajectory(scenario, scenario.profile.patient.rest_angle_deg * kDegToRad);
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
}

std::optional<double> approachEnd_s(const RunSettings& run) {
  if (run.start != StartMode::Approach) return std::nullopt;
  return exerciseStart_s(run);
}

QList<QPointF> runReferencePoints(const Scenario& scenario, double end_s, int points) {
  QList<QPointF> out;
  const auto tr = runReference(scenario);
  if (!tr || !(end_s > 0.0) || points < 1) return out;
  out.reserve(points + 1);
  for (int i = 0; i <= points; ++i) {
    const double t = end_s * i / points;
    const double a = tr->sample(t).angle_rad * kRadToDeg;
    if (std::isfinite(a)) out.append(QPointF(t, a));
  }
  return out;
}

}  // namespace kjosim::ui
