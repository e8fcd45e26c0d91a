#include "engine/model/leg_geometry.h"

#include <cmath>

namespace kjosim {

LegGeometry legGeometry(const Profile& profile) {
  const double height_m = profile.patient.height_m;
  LegGeometry leg;
  leg.thigh_m = kThighLengthRatio * height_m;
  leg.shank_m = derivePlant(profile).shank_length_m;
  leg.foot_m = kFootLengthRatio * height_m;
  leg.ankle_height_m = kAnkleHeightRatio * height_m;
  leg.orthosis_m = profile.orthosis.length_m;
  leg.thigh_bar_m = profile.orthosis.length_m;
  return leg;
}

SagittalPoint shankDirection(double theta_rad) {
  return {std::cos(theta_rad), -std::sin(theta_rad)};
}

SagittalPoint anklePoint(const LegGeometry& leg, double theta_rad) {
  const SagittalPoint d = shankDirection(theta_rad);
  return {leg.shank_m * d.x_m, leg.shank_m * d.y_m};
}

SagittalPoint toePoint(const LegGeometry& leg, double theta_rad) {
  // The sole lies ankle_height below the ankle along the shank; the foot points along the
  // shank's normal that is "forward" when hanging ((1, 0) at theta = pi/2): (sin, cos).
  const SagittalPoint d = shankDirection(theta_rad);
  const SagittalPoint forward{std::sin(theta_rad), std::cos(theta_rad)};
  const double sole_m = leg.shank_m + leg.ankle_height_m;
  // Heel a quarter of the foot behind the ankle, toe three quarters ahead (Winter's ankle).
  return {sole_m * d.x_m + 0.75 * leg.foot_m * forward.x_m,
          sole_m * d.y_m + 0.75 * leg.foot_m * forward.y_m};
}

double angleOfPoint(SagittalPoint p) {
  return std::atan2(-p.y_m, p.x_m);
}

}  // namespace kjosim
