#include "engine/model/external_torque.h"

#include <algorithm>
#include <cmath>

#include "engine/schema/schema.h"

namespace kjosim {

std::string externalTorqueCountProblem(std::size_t count) {
  if (count <= kMaxExternalTorqueRows) return {};
  return std::to_string(count) + " rows; a session holds at most " +
         std::to_string(kMaxExternalTorqueRows) + " (200 s of a drag recorded at 1 kHz)";
}

FieldProblems checkExternalTorque(const std::vector<ExternalTorqueRow>& rows, double duration_s,
                                  bool continuous) {
  FieldProblems out;
  if (std::string too_many = externalTorqueCountProblem(rows.size()); !too_many.empty()) {
    out.push_back({"external_torque", std::move(too_many), ""});
    return out;  // a hostile file: refused whole, no need to look at the rows
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ExternalTorqueRow& r = rows[i];
    const std::string where = "external_torque[" + std::to_string(i) + "]";
    const bool in_run = checkRunTime(out, where, r.t_s, duration_s, continuous);
    if (in_run && i > 0 && std::isfinite(rows[i - 1].t_s) && r.t_s <= rows[i - 1].t_s) {
      out.push_back({where,
                     "t_s must be later than the previous row's (each row holds until the next)",
                     formatNumber(r.t_s) + " s after " + formatNumber(rows[i - 1].t_s) + " s"});
    }
    if (!std::isfinite(r.torque_Nm) || std::fabs(r.torque_Nm) > kMaxExternalTorque_Nm) {
      out.push_back({where,
                     "torque_Nm must be a finite number from -" +
                         formatNumber(kMaxExternalTorque_Nm) + " to " +
                         formatNumber(kMaxExternalTorque_Nm) + " N m",
                     formatNumber(r.torque_Nm) + " N m"});
    }
  }
  return out;
}

double dragTorque_Nm(const DragSpring& spring, const LegGeometry& leg, SagittalPoint pointer_m,
                     double theta_rad, double omega_rad_s) {
  const SagittalPoint ankle = anklePoint(leg, theta_rad);
  // da/dtheta: the way the ankle moves when the knee flexes.
  const double ax = -leg.shank_m * std::sin(theta_rad), ay = -leg.shank_m * std::cos(theta_rad);
  const double fx = spring.stiffness_N_per_m * (pointer_m.x_m - ankle.x_m) -
                    spring.damping_Ns_per_m * ax * omega_rad_s;
  const double fy = spring.stiffness_N_per_m * (pointer_m.y_m - ankle.y_m) -
                    spring.damping_Ns_per_m * ay * omega_rad_s;
  const double tau = fx * ax + fy * ay;
  if (!std::isfinite(tau)) return 0.0;
  const double cap = std::fabs(spring.cap_Nm);
  return std::clamp(tau, -cap, cap);
}

double spasmPulseTorque_Nm(const HumanTorqueData& shape, double age_s, bool flexor) {
  if (!(age_s >= 0.0 && age_s < shape.spasm_duration_s)) return 0.0;
  const double amplitude = std::fabs(shape.spasm_amplitude_Nm);
  return spasmPulse_Nm(flexor ? amplitude : -amplitude, shape.spasm_duration_s, age_s);
}

double effortTorque_Nm(Effort effort, double size_Nm, double omega_d_rad_s, double& direction) {
  if (std::fabs(omega_d_rad_s) >= kEffortHoldSpeed_rad_s)
    direction = omega_d_rad_s > 0.0 ? 1.0 : -1.0;
  const double size = std::fabs(size_Nm);
  switch (effort) {
    case Effort::None:
      return 0.0;
    case Effort::Resists:
      return -size * direction;
    case Effort::Helps:
      return size * direction;
  }
  return 0.0;
}

}  // namespace kjosim
