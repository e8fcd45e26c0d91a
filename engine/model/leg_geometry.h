// The seated leg in the sagittal plane, drawn and pushed (docs/model.md §10): the one place that
// turns a profile into segment lengths and a knee angle into points. The GUI's leg view draws
// from it, the report's pose strip too, and the engine's drag spring (external_torque.h) finds
// the foot with it, so what is drawn is what is pushed.
//
// Frame: the knee axis at the origin, x forward (where the foot points at full extension), y up,
// metres. The thigh lies along -x (the patient sits, hip behind the knee). theta = 0 is full
// extension (shank straight forward), pi/2 hanging, 2pi/3 flexed under the seat; a positive
// torque turns towards flexion (theta grows), the sign convention of docs/model.md §7.
//
// Pure functions of plain data; any thread.
#pragma once

#include "engine/model/profile.h"

namespace kjosim {

struct SagittalPoint {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct LegGeometry {
  double thigh_m = 0.0;         // hip to knee: 0.245 H (Winter, Table 4.1)
  double shank_m = 0.0;         // knee to ankle: the plant's l1 (measured, or 0.246 H)
  double foot_m = 0.0;          // heel to toe: 0.152 H
  double ankle_height_m = 0.0;  // ankle above the sole: 0.039 H
  double orthosis_m = 0.0;      // the orthosis's lower bar, from the knee: l3
  double thigh_bar_m = 0.0;     // its upper bar along the thigh: as long as the lower one
};

/// Winter's thigh and foot ratios of height (Table 4.1).
constexpr double kThighLengthRatio = 0.245;
constexpr double kFootLengthRatio = 0.152;
constexpr double kAnkleHeightRatio = 0.039;

/// The proportions of a profile: the shank of derivePlant() (so the drawn shank is the one the
/// plant integrates), the thigh and foot from the height, the orthosis's bars from l3.
LegGeometry legGeometry(const Profile& profile);

/// The unit vector from the knee along the shank at knee angle theta: (cos theta, -sin theta).
SagittalPoint shankDirection(double theta_rad);

/// The ankle (the end of the shank, where a push acts) at theta.
SagittalPoint anklePoint(const LegGeometry& leg, double theta_rad);

/// The toe: the foot at right angles to the shank, forward, from the sole under the ankle.
SagittalPoint toePoint(const LegGeometry& leg, double theta_rad);

/// The knee angle whose shank points at p (p away from the knee): atan2(-y, x), in (-pi, pi].
double angleOfPoint(SagittalPoint p);

}  // namespace kjosim
