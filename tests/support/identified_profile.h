// A profile as `kjosim-cli identify` leaves it, for tests that need one without a recording and
// the estimator: the estimates as its overrides, the fit's record (its 95 % intervals) as its
// identification. Plain function, any thread.
#pragma once

#include <string>

#include "engine/model/profile.h"

namespace kjosim::test_profiles {

/// `base` with J 0.41 [0.40, 0.42] kg m^2, B 0.80 [0.74, 0.86] N m s/rad, A 0.50 [0.42, 0.58] N m
/// and tau_g 11.9 [11.8, 12.0] N m identified from "identification.csv".
inline Profile withIdentification(Profile base) {
  IdentificationRecord r;
  r.recording = "identification.csv";
  r.recording_sha256 = std::string(64, '0');
  r.date = "2026-12-24";
  r.to_s = 60.0;
  r.km_Nm_per_A = base.drive.km_Nm_per_A;
  r.inertia_kgm2 = {0.41, 0.40, 0.42};
  r.viscous_Nms_per_rad = {0.80, 0.74, 0.86};
  r.coulomb_Nm = {0.50, 0.42, 0.58};
  r.gravity_Nm = {11.9, 11.8, 12.0};
  base.overrides = {r.inertia_kgm2.value, r.viscous_Nms_per_rad.value, r.coulomb_Nm.value,
                    r.gravity_Nm.value};
  base.identification = r;
  return base;
}

}  // namespace kjosim::test_profiles
