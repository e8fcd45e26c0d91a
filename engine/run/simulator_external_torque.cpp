// Simulation's external torque (docs/model.md §10): the schedule, the live inputs and the record
// of what each row used.
#include <algorithm>
#include <cmath>

#include "engine/run/simulator.h"

namespace kjosim {

namespace {
bool finitePoint(const SagittalPoint& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m);
}
bool usableSpring(const DragSpring& s) {
  for (double v : {s.stiffness_N_per_m, s.damping_Ns_per_m, s.cap_Nm}) {
    if (!std::isfinite(v) || v < 0.0) return false;
  }
  return true;
}
}  // namespace

void Simulation::setDragPointer(std::optional<SagittalPoint> pointer_m) {
  if (live_refused_ || (pointer_m && !finitePoint(*pointer_m))) pointer_m.reset();
  drag_pointer_ = pointer_m;
}

void Simulation::startSpasm(bool flexor) {
  if (live_refused_ || spasm_starts_.size() >= kMaxLiveSpasms) return;
  spasm_starts_.push_back({time_s(), flexor});
}

void Simulation::setEffort(Effort effort, double size_Nm) {
  if (live_refused_ || !std::isfinite(size_Nm)) effort = Effort::None;
  effort_ = effort;
  effort_size_Nm_ = effort == Effort::None ? 0.0 : std::fabs(size_Nm);
}

void Simulation::setDragSpring(const DragSpring& spring) {
  if (usableSpring(spring)) drag_spring_ = spring;
}

double Simulation::externalTorqueAt(double t, const Reference& ref) {
  const std::vector<ExternalTorqueRow>& schedule = scenario_.external_torque;
  while (next_torque_row_ < schedule.size() && schedule[next_torque_row_].t_s <= t)
    scheduled_torque_Nm_ = schedule[next_torque_row_++].torque_Nm;
  // Every row, so that an effort started during a hold pushes the way the exercise last moved.
  const double live_effort =
      effortTorque_Nm(effort_, effort_size_Nm_, ref.velocity_rad_s, effort_direction_);
  double tau = scheduled_torque_Nm_;
  if (liveInputActive()) {
    const HumanTorqueData& shape = scenario_.profile.human_torque;
    spasm_starts_.erase(
        std::remove_if(spasm_starts_.begin(), spasm_starts_.end(),
                       [&](const LiveSpasm& s) { return t - s.start_s >= shape.spasm_duration_s; }),
        spasm_starts_.end());
    double live = live_effort;
    if (drag_pointer_) {
      live +=
          dragTorque_Nm(drag_spring_, leg_, *drag_pointer_, state_.theta_rad, state_.omega_rad_s);
    }
    for (const LiveSpasm& s : spasm_starts_)
      live += spasmPulseTorque_Nm(shape, t - s.start_s, s.flexor);
    tau = std::clamp(tau + live, -kMaxExternalTorque_Nm, kMaxExternalTorque_Nm);
    // Room for this row, the release's and one for each scheduled row still to come: past it the
    // live inputs are let go, and the schedule alone can no longer pass the cap.
    const std::size_t scheduled_left = schedule.size() - next_torque_row_;
    if (tau != recorded_torque_Nm_ &&
        applied_torque_.size() + scheduled_left + 2 > kMaxExternalTorqueRows) {
      live_refused_ = true;
      drag_pointer_.reset();
      spasm_starts_.clear();
      effort_ = Effort::None;
      tau = scheduled_torque_Nm_;
    }
  }
  if (tau == 0.0) tau = 0.0;  // no -0: the record skips it, and its CSV would print "-0"
  if (tau != recorded_torque_Nm_) {
    applied_torque_.push_back({t, tau});
    recorded_torque_Nm_ = tau;
  }
  return tau;
}

}  // namespace kjosim
