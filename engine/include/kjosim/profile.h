// Patient profile: what a therapist knows (body mass, height) plus the orthosis and its drive,
// and the plant parameters derived from them (SPEC §1.1, Winter's anthropometric table).
//
// Plain data; any thread may use a copy.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kjosim/human_torque.h"
#include "kjosim/schema.h"
#include "kjosim/verdict.h"

namespace kjosim {

struct PatientData {
  std::string id = "reference-adult";  // pseudonymous; never a real name
  double body_mass_kg = 70.0;
  double height_m = 1.70;
  // Direct measurements, when the therapist has them, replace the anthropometric estimates.
  std::optional<double> shank_mass_kg;
  std::optional<double> shank_length_m;
  std::optional<double> shank_com_ratio;     // centre of mass from the knee / shank length
  std::optional<double> shank_inertia_kgm2;  // about the knee axis
  double knee_viscous_Nms_per_rad = 0.5;     // fvk
  double knee_coulomb_Nm = 0.3;              // fsk
};

struct OrthosisData {
  double mass_kg = 0.8;              // m3, lower (moving) part
  double length_m = 0.35;            // l3
  double com_ratio = 0.5;            // k2
  double inertia_kgm2 = 0.05;        // Jeq_ex, including the reflected motor inertia
  double viscous_Nms_per_rad = 0.3;  // fvex
  double coulomb_Nm = 0.2;           // fsex
};

struct DriveData {
  double km_Nm_per_A = 8.0;  // joint-side torque constant
  double i_max_A = 8.0;      // current limit of the drive
};

/// Overrides of the derived plant values (SPEC §1.1: "lets any of them be overridden").
struct DerivedOverrides {
  std::optional<double> inertia_kgm2;         // J
  std::optional<double> viscous_Nms_per_rad;  // B
  std::optional<double> coulomb_Nm;           // A
  std::optional<double> gravity_Nm;           // tau_g
};

/// Limits the trajectory must respect for this patient (SPEC §4).
struct MotionLimits {
  double max_velocity_deg_s = 180.0;
  double max_acceleration_deg_s2 = 1000.0;
};

/// Mechanical stops and the regularised sign of the plant (SPEC §1).
struct StopFrictionData {
  double stop_stiffness_Nm_per_rad = 500.0;
  double stop_damping_Nms_per_rad = 5.0;
  double friction_smoothing_rad_s = 1e-3;  // sgn(w) ~ tanh(w / this)
};

struct Profile {
  std::string name = "Reference adult";
  std::string description;
  PatientData patient;
  OrthosisData orthosis;
  DriveData drive;
  DerivedOverrides overrides;
  HumanTorqueData human_torque;
  MotionLimits limits;
  StopFrictionData plant;
  ClinicalLimits clinical;  // the run's verdict limits; in the file's "limits" object too
};

/// The plant parameters of SPEC §1, in SI units.
struct PlantParameters {
  double shank_mass_kg;
  double shank_length_m;
  double shank_com_ratio;
  double shank_inertia_kgm2;   // Jk
  double inertia_kgm2;         // J = Jk + Jeq_ex
  double viscous_Nms_per_rad;  // B
  double coulomb_Nm;           // A
  double gravity_Nm;           // tau_g = (m1 k1 l1 + m3 k2 l3) g
  double km_Nm_per_A;
  double normalised_inertia;  // M = J / km, A s^2 / rad
};

constexpr double kGravity_m_s2 = 9.81;
// Winter, Biomechanics and Motor Control of Human Movement, Table 4.1 (shank + foot).
constexpr double kShankMassRatio = 0.061;
constexpr double kShankLengthRatio = 0.246;
constexpr double kShankComRatio = 0.606;
constexpr double kShankGyrationRatio = 0.735;

PlantParameters derivePlant(const Profile& profile);

/// The field list of a profile (see schema.h).
void visitFields(FieldVisitor& v, Profile& profile);

/// Cross-field checks that a single field's range cannot express (e.g. a shank longer than the
/// patient's height allows). Each entry is "field: rule (got value)".
std::vector<std::string> checkConsistency(const Profile& profile);

}  // namespace kjosim
