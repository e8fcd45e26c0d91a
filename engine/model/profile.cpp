#include "engine/model/profile.h"

#include <cmath>

#include "engine/model/device.h"

namespace kjosim {

PlantParameters derivePlant(const Profile& p) {
  PlantParameters d{};
  const PatientData& pt = p.patient;
  d.shank_mass_kg = pt.shank_mass_kg.value_or(kShankMassRatio * pt.body_mass_kg);
  d.shank_length_m = pt.shank_length_m.value_or(kShankLengthRatio * pt.height_m);
  d.shank_com_ratio = pt.shank_com_ratio.value_or(kShankComRatio);
  const double gyration_m = kShankGyrationRatio * d.shank_length_m;
  d.shank_inertia_kgm2 = pt.shank_inertia_kgm2.value_or(d.shank_mass_kg * gyration_m * gyration_m);
  d.inertia_kgm2 =
      p.overrides.inertia_kgm2.value_or(d.shank_inertia_kgm2 + p.orthosis.inertia_kgm2);
  d.viscous_Nms_per_rad = p.overrides.viscous_Nms_per_rad.value_or(pt.knee_viscous_Nms_per_rad +
                                                                   p.orthosis.viscous_Nms_per_rad);
  d.coulomb_Nm = p.overrides.coulomb_Nm.value_or(pt.knee_coulomb_Nm + p.orthosis.coulomb_Nm);
  d.gravity_Nm = p.overrides.gravity_Nm.value_or(
      (d.shank_mass_kg * d.shank_com_ratio * d.shank_length_m +
       p.orthosis.mass_kg * p.orthosis.com_ratio * p.orthosis.length_m) *
      kGravity_m_s2);
  d.km_Nm_per_A = p.drive.km_Nm_per_A;
  d.normalised_inertia = d.inertia_kgm2 / d.km_Nm_per_A;
  d.stop_stiffness_Nm_per_rad = p.plant.stop_stiffness_Nm_per_rad;
  d.stop_damping_Nms_per_rad = p.plant.stop_damping_Nms_per_rad;
  d.friction_smoothing_rad_s = p.plant.friction_smoothing_rad_s;
  return d;
}

void visitFields(FieldVisitor& v, Profile& p) {
  v.require({"name", "patient", "orthosis", "drive"});
  v.text({"name", 80, "Name shown in the profile list"}, p.name);
  v.text({"description", 2000, "Who this profile represents and where its numbers come from"},
         p.description);
  if (v.beginObject("patient", "The patient (pseudonymous)")) {
    PatientData& pt = p.patient;
    v.require({"body_mass_kg", "height_m"});
    v.text({"id", 64, "Pseudonymous patient id (never a real name)"}, pt.id);
    v.number({"body_mass_kg", "kg", 10.0, 250.0, false, false, "Body mass"}, pt.body_mass_kg);
    v.number({"height_m", "m", 0.8, 2.3, false, false, "Standing height"}, pt.height_m);
    v.optionalNumber({"shank_mass_kg", "kg", 0.0, 25.0, true, false,
                      "Measured shank + foot mass (default 0.061 x body mass)"},
                     pt.shank_mass_kg);
    v.optionalNumber({"shank_length_m", "m", 0.15, 0.7, false, false,
                      "Measured knee-to-ankle length (default 0.246 x height)"},
                     pt.shank_length_m);
    v.optionalNumber({"shank_com_ratio", "", 0.3, 0.8, false, false,
                      "Centre of mass from the knee as a fraction of the length (default 0.606)"},
                     pt.shank_com_ratio);
    v.optionalNumber({"shank_inertia_kgm2", "kg m^2", 0.0, 3.0, true, false,
                      "Measured shank + foot inertia about the knee (default m1 (0.735 l1)^2)"},
                     pt.shank_inertia_kgm2);
    v.number({"knee_viscous_Nms_per_rad", "N m s/rad", 0.0, 20.0, false, false,
              "Viscous damping of the knee, fvk"},
             pt.knee_viscous_Nms_per_rad);
    v.number({"knee_coulomb_Nm", "N m", 0.0, 20.0, false, false,
              "Solid (Coulomb) friction of the knee, fsk"},
             pt.knee_coulomb_Nm);
    v.number({"rest_angle_deg", "deg", 0.0, 120.0, false, false,
              "Knee angle at rest, seated in the device before it moves (shank hanging: 90); "
              "where a run with start = approach begins"},
             pt.rest_angle_deg);
    v.endObject();
  }
  if (v.beginObject("orthosis", "The lower (moving) part of the orthosis")) {
    OrthosisData& o = p.orthosis;
    v.number({"mass_kg", "kg", 0.0, 10.0, false, false, "Mass of the lower part, m3"}, o.mass_kg);
    v.number({"length_m", "m", 0.05, 0.8, false, false, "Length of the lower part, l3"},
             o.length_m);
    v.number({"com_ratio", "", 0.0, 1.0, false, false,
              "Centre of mass from the knee as a fraction of l3, k2"},
             o.com_ratio);
    v.number({"inertia_kgm2", "kg m^2", 0.0, 2.0, false, false,
              "Inertia about the knee incl. the reflected motor inertia, Jeq_ex"},
             o.inertia_kgm2);
    v.number({"viscous_Nms_per_rad", "N m s/rad", 0.0, 20.0, false, false,
              "Viscous damping of the orthosis joint, fvex"},
             o.viscous_Nms_per_rad);
    v.number({"coulomb_Nm", "N m", 0.0, 20.0, false, false,
              "Solid friction of the orthosis joint, fsex"},
             o.coulomb_Nm);
    v.endObject();
  }
  if (v.beginObject("drive", "The BLDC drive")) {
    v.require({"km_Nm_per_A", "i_max_A"});
    v.number({"km_Nm_per_A", "N m/A", 0.0, 100.0, true, false,
              "Joint-side torque constant (motor constant x gear ratio x efficiency)"},
             p.drive.km_Nm_per_A);
    // Live: a session may change the drive's limit during a run (controller_changes "i_max").
    v.number(
        NumberSpec{"i_max_A", "A", 0.0, 100.0, true, false, "Current limit of the drive"}.asLive(),
        p.drive.i_max_A);
    v.number({"current_bandwidth_Hz", "Hz", 0.0, 1e5, false, false,
              "Bandwidth of the current loop, a first-order lag before the +-i_max clamp; "
              "0 = ideal (the command appears at once)"},
             p.drive.current_bandwidth_Hz);
    v.endObject();
  }
  if (v.beginObject("sensing",
                    "The joint sensor and velocity estimate the controller sees (all 0 = ideal)")) {
    visitFields(v, p.sensing);
    v.endObject();
  }
  if (v.beginObject("overrides", "Direct values that replace the derived plant parameters")) {
    DerivedOverrides& d = p.overrides;
    v.optionalNumber({"inertia_kgm2", "kg m^2", 0.0, 5.0, true, false, "Total inertia J"},
                     d.inertia_kgm2);
    v.optionalNumber(
        {"viscous_Nms_per_rad", "N m s/rad", 0.0, 40.0, false, false, "Total viscous damping B"},
        d.viscous_Nms_per_rad);
    v.optionalNumber({"coulomb_Nm", "N m", 0.0, 40.0, false, false, "Total solid friction A"},
                     d.coulomb_Nm);
    v.optionalNumber(
        {"gravity_Nm", "N m", 0.0, 100.0, false, false, "Gravity torque amplitude tau_g"},
        d.gravity_Nm);
    v.endObject();
  }
  if (v.beginObject("human_torque", "The patient's own knee torque, a disturbance")) {
    visitFields(v, p.human_torque);
    v.endObject();
  }
  if (v.beginObject("limits",
                    "Limits for this patient: what a trajectory may ask, and what a run is "
                    "judged against (verdict)")) {
    v.number({"max_velocity_deg_s", "deg/s", 0.0, 1000.0, true, false,
              "Largest allowed knee speed of a trajectory"},
             p.limits.max_velocity_deg_s);
    v.number({"max_acceleration_deg_s2", "deg/s^2", 0.0, 20000.0, true, false,
              "Largest allowed knee acceleration of a trajectory"},
             p.limits.max_acceleration_deg_s2);
    visitFields(v, p.clinical);
    v.endObject();
  }
  if (v.beginObject("plant", "Mechanical stops and friction model")) {
    v.number({"stop_stiffness_Nm_per_rad", "N m/rad", 0.0, 1e5, true, false,
              "Stiffness of the mechanical stops at 0 and 120 deg"},
             p.plant.stop_stiffness_Nm_per_rad);
    v.number({"stop_damping_Nms_per_rad", "N m s/rad", 0.0, 1e3, false, false,
              "Damping of the mechanical stops"},
             p.plant.stop_damping_Nms_per_rad);
    v.number({"friction_smoothing_rad_s", "rad/s", 1e-6, 1.0, false, false,
              "Width of the regularised sign tanh(w / width) of Coulomb friction"},
             p.plant.friction_smoothing_rad_s);
    v.endObject();
  }
}

FieldProblems checkConsistency(const Profile& p) {
  FieldProblems out;
  const PlantParameters d = derivePlant(p);
  if (d.shank_mass_kg > 0.15 * p.patient.body_mass_kg) {
    out.push_back(
        {"patient.shank_mass_kg", "must be at most 15 % of the body mass",
         formatNumber(d.shank_mass_kg) + " kg of " + formatNumber(p.patient.body_mass_kg) + " kg"});
  }
  if (d.shank_length_m > 0.35 * p.patient.height_m) {
    out.push_back(
        {"patient.shank_length_m", "must be at most 35 % of the height",
         formatNumber(d.shank_length_m) + " m of " + formatNumber(p.patient.height_m) + " m"});
  }
  if (!(d.inertia_kgm2 > 0.0)) {
    out.push_back({"overrides.inertia_kgm2", "the total inertia J must be > 0 kg m^2", ""});
  }
  return out;
}

}  // namespace kjosim
