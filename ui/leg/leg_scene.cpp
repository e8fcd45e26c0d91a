#include "ui/leg/leg_scene.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "engine/model/plant.h"
#include "ui/setup/run_reference.h"

namespace kjosim::ui {

namespace {
constexpr double kDegToRad = 0.017453292519943295769;

double channel(const RunHistory::ValueAt& v, Signal s) {
  return static_cast<double>(v.values[static_cast<std::size_t>(channelIndex(s))]);
}
}  // namespace

LegScene legScene(const Scenario& scenario) {
  const PlantParameters plant = derivePlant(scenario.profile);
  LegScene scene;
  scene.leg = legGeometry(scenario.profile);
  scene.theta_min_rad = plant.theta_min_rad;
  scene.theta_max_rad = plant.theta_max_rad;
  scene.i_max_A = scenario.profile.drive.i_max_A;
  scene.km_Nm_per_A = plant.km_Nm_per_A;
  const std::unique_ptr<Trajectory> reference = runReference(scenario);
  if (reference) {
    // Every 10 ms of the exercise (after the approach): a turning point is missed by at most
    // ω 5 ms, far under a pixel of the arc.
    constexpr double kStep_s = 0.01;
    const double t0 = exerciseStart_s(scenario.run);
    const double t1 = std::max(t0, scenario.run.duration_s);
    const long long n = static_cast<long long>(std::ceil((t1 - t0) / kStep_s));
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (long long k = 0; k <= n; ++k) {
      const double a = reference->sample(std::min(t1, t0 + kStep_s * k)).angle_rad;
      if (!std::isfinite(a)) continue;
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    if (lo <= hi) {
      scene.exercise_min_rad = lo;
      scene.exercise_max_rad = hi;
    }
  }
  return scene;
}

LegPose legPose(const Sample& row) {
  LegPose pose;
  pose.t_s = row.t_s;
  pose.theta_rad = row.theta_rad;
  pose.theta_d_rad = row.theta_d_rad;
  pose.current_A = row.current_A;
  pose.human_torque_Nm = row.human_torque_Nm;
  if (const SignalSpec* ext = externalTorqueSignal()) pose.external_torque_Nm = ext->read(row);
  pose.stop_contact = row.stop_contact;
  pose.drive_off = row.emergency_stop;
  return pose;
}

LegPose legPose(const RunHistory::ValueAt& value, const LegScene& scene,
                std::optional<double> stop_s) {
  LegPose pose;
  pose.t_s = value.t_s;
  pose.theta_rad = channel(value, Signal::Angle) * kDegToRad;
  pose.theta_d_rad = channel(value, Signal::AngleRef) * kDegToRad;
  pose.current_A = channel(value, Signal::Current);
  pose.human_torque_Nm = channel(value, Signal::HumanTorque);
  if (const SignalSpec* ext = externalTorqueSignal(); ext && isChannel(ext->key))
    pose.external_torque_Nm = channel(value, ext->key) / ext->display_per_unit;
  pose.stop_contact = pose.theta_rad < scene.theta_min_rad || pose.theta_rad > scene.theta_max_rad;
  pose.drive_off = stop_s && value.t_s >= *stop_s;
  return pose;
}

}  // namespace kjosim::ui
