// Patient profile: what a therapist knows (body mass, height) plus the orthosis and its drive,
// and the plant parameters derived from them (docs/model.md §1.1, Winter's anthropometric table).
//
// Plain data; any thread may use a copy.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/model/human_torque.h"
#include "engine/model/identification.h"
#include "engine/model/verdict.h"
#include "engine/schema/schema.h"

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
  // Knee angle at which this patient sits in the device before it moves (seated, shank
  // hanging: 90 deg); where a run with start = approach begins (docs/model.md §9.2).
  double rest_angle_deg = 90.0;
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
  // Current loop as a first-order lag before the clamp (docs/model.md §9); 0 = ideal.
  double current_bandwidth_Hz = 0.0;
};

/// The joint sensor as the controller sees it (docs/model.md §9, device.h); all off = ideal.
struct SensingData {
  double encoder_counts_per_rev = 0.0;  // counts per joint revolution, 0 = no quantisation
  double angle_noise_deg = 0.0;         // standard deviation of additive noise, 0 = none
  long long noise_seed = 1;             // std::mt19937_64 seed of the noise
  double velocity_filter_Hz = 0.0;      // cutoff of the velocity estimate, 0 = exact velocity
  long long delay_periods = 0;          // 0, or 1: the command acts one control period late
};

/// Direct values that replace the derived plant values (docs/model.md §1.1).
struct DerivedOverrides {
  std::optional<double> inertia_kgm2;         // J
  std::optional<double> viscous_Nms_per_rad;  // B
  std::optional<double> coulomb_Nm;           // A
  std::optional<double> gravity_Nm;           // tau_g
};

/// Limits the trajectory must respect for this patient (docs/model.md §4).
struct MotionLimits {
  double max_velocity_deg_s = 180.0;
  double max_acceleration_deg_s2 = 1000.0;
};

/// The file's "plant" object: the stops and the friction's regularised sign (docs/model.md §1).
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
  SensingData sensing;
  DerivedOverrides overrides;
  HumanTorqueData human_torque;
  MotionLimits limits;
  StopFrictionData plant;   // the file's "plant" object (key kept)
  ClinicalLimits clinical;  // the run's verdict limits; in the file's "limits" object too
  // Where the overrides came from, when a recording was identified (identification.h); outside
  // visitFields(Profile): the file's "identification" object, read and written by engine/io.
  std::optional<IdentificationRecord> identification;
};

/// Everything the plant of docs/model.md §1 integrates, in SI units, and the anthropometric
/// values it was derived from (shown by the GUI next to the inputs). Made by derivePlant() only;
/// Plant (plant.h) integrates it, the controller's nominal estimate reads it.
struct PlantParameters {
  double shank_mass_kg;        // m1
  double shank_length_m;       // l1
  double shank_com_ratio;      // k1
  double shank_inertia_kgm2;   // Jk
  double inertia_kgm2;         // J = Jk + Jeq_ex
  double viscous_Nms_per_rad;  // B
  double coulomb_Nm;           // A
  double gravity_Nm;           // tau_g = (m1 k1 l1 + m3 k2 l3) g
  double km_Nm_per_A;
  double normalised_inertia;  // M = J / km, A s^2 / rad
  // The mechanical stops and the regularised sign (the profile's "plant" object).
  double stop_stiffness_Nm_per_rad;
  double stop_damping_Nms_per_rad;
  double friction_smoothing_rad_s;            // sgn(w) ~ tanh(w / this)
  double theta_min_rad = 0.0;                 // full extension
  double theta_max_rad = 2.0943951023931953;  // 120 deg, maximum flexion
};

constexpr double kGravity_m_s2 = 9.81;
// Winter, Biomechanics and Motor Control of Human Movement, Table 4.1 (shank + foot).
constexpr double kShankMassRatio = 0.061;
constexpr double kShankLengthRatio = 0.246;
constexpr double kShankComRatio = 0.606;
constexpr double kShankGyrationRatio = 0.735;

/// The plant of a profile: Winter's estimates, replaced by any measured value or override.
PlantParameters derivePlant(const Profile& profile);

/// The field list of a profile (see schema.h).
void visitFields(FieldVisitor& v, Profile& profile);

/// Cross-field checks that a single field's range cannot express (e.g. a shank longer than the
/// patient's height allows): one FieldProblem per broken rule, paths from the profile's root.
FieldProblems checkConsistency(const Profile& profile);

}  // namespace kjosim
