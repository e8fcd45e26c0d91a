// The external torque tau_ext on the knee (docs/model.md §10): a push the patient or the
// therapist gives during a run, beside the patient's own tau_k. A session carries it as a
// schedule of rows, `"external_torque": [[t_s, torque_Nm], ...]`, zero-order hold: a row holds
// from the first control instant t_n = n h >= t_s until the next row's (a row with 0 ends a
// push). The GUI's live inputs (a drag of the shank, Spasm now, Patient resists / helps) are
// torques of the state, computed here; the simulation records what they gave as rows, so the
// record replays the run bit for bit.
//
// Sign: + turns the knee towards flexion (theta grows), as tau_k (docs/model.md §7).
// Pure functions of plain data; any thread.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/model/human_torque.h"
#include "engine/model/leg_geometry.h"
#include "engine/schema/problem.h"

namespace kjosim {

/// One row of a session's external_torque.
struct ExternalTorqueRow {
  double t_s = 0.0;        // simulated time it holds from (the first t_n >= t_s), s
  double torque_Nm = 0.0;  // tau_ext from then on, N m; 0 ends a push
  bool operator==(const ExternalTorqueRow& o) const {
    return t_s == o.t_s && torque_Nm == o.torque_Nm;
  }
};

/// The largest |tau_ext| of a row and of the live sum, N m. A hand on the ankle or a spasm gives
/// the knee tens of N m (a spasm's peak is at most 80 N m in a profile, human_torque.h); 150 N m
/// is far above that. A held torque does not change RK4's stability (it is a constant in the
/// step); what it does is press the shank into a stop's spring, tau / k_stop: 0.3 rad (17 deg)
/// at 150 N m with the bundled 500 N m/rad, the first overshoot about twice that, under 100 rad/s.
/// The plant reaches the divergence limit (10 rad) only near 4000 N m. A push of 150 N m into
/// either stop for a whole run stays finite (tests/engine/external_torque_test.cpp).
constexpr double kMaxExternalTorque_Nm = 150.0;

/// The most rows a run (and so a session) may hold. A drag records a row per control period
/// while its torque changes, 1000 rows a second at the default step. A session's rows must fit
/// the readers' 10 MiB file limit: written one row a line, a row takes at most about 46 bytes
/// ("    [86399.999000000005,-123.45678901234567],"), so 200 000 rows are at most 9.2 MB beside
/// the rest of the session: 200 s (3 min 20 s) of continuous dragging at 1 kHz, 3.2 MB in
/// memory. A drag lasts seconds; the live inputs are released when a run's record would pass
/// the cap (Simulation::externalTorqueRecordFull()). A session with more is refused at load.
constexpr std::size_t kMaxExternalTorqueRows = 200000;

/// "3000000 rows; a session holds at most 200000 (...)", or "" when `count` is within the cap.
std::string externalTorqueCountProblem(std::size_t count);

/// Checks a schedule against the run it belongs to: finite times and torques, |torque| <=
/// kMaxExternalTorque_Nm, 0 <= t_s <= duration_s (any t_s >= 0 when continuous), times strictly
/// increasing. One FieldProblem per problem, path "external_torque[i]"; more than
/// kMaxExternalTorqueRows is one problem at "external_torque" and nothing else is checked.
FieldProblems checkExternalTorque(const std::vector<ExternalTorqueRow>& rows, double duration_s,
                                  bool continuous);

/// The drag of the shank: MuJoCo's perturbation for a knee. A spring-damper from the pointer p
/// to the ankle a(theta) = l1 (cos theta, -sin theta) (leg_geometry.h) pulls the ankle with
///   F = k (p - a) - c da/dt,   da/dt = (da/dtheta) omega,   da/dtheta = l1 (-sin theta, -cos
///   theta)
/// and its generalised force on the knee is tau = F . da/dtheta, clipped to +-cap_Nm. So a pointer
/// ahead of the ankle in the flexion direction flexes (tau > 0), the damper gives -c l1^2 omega
/// (it opposes motion), and a pointer on the knee-ankle line gives no torque.
struct DragSpring {
  /// A therapist's hand, not a fixture: 100 N/m pulls 10 N at a 10 cm drag, 4.2 N m on the
  /// reference adult's 0.418 m shank ("a few N m"), so a drag steers the leg without throwing it.
  double stiffness_N_per_m = 100.0;
  /// 20 N s/m, -c l1^2 = -3.5 N m s/rad on the reference adult's 0.418 m shank: with the
  /// spring's k l1^2 = 17.5 N m/rad and its 0.45 kg m^2 that is 0.6 of critical damping, so the
  /// dragged leg follows the pointer with little ringing. Evaluated once a period (held), it is
  /// far inside the explicit limit: c l1^2 h / J = 0.008 << 2.
  double damping_Ns_per_m = 20.0;
  /// 30 N m: more than the gravity torque of every bundled adult's shank, foot and orthosis
  /// (tau_g 8-21 N m), so a drag can lift any of them, yet less than their drives give (km i_max
  /// 48-100 N m), so the controller can still win against a drag, which is what a therapist
  /// tries; a pointer thrown far off the leg gives no more than that.
  double cap_Nm = 30.0;
};

/// The drag spring's torque on the knee, N m (see DragSpring): the pointer in the sagittal frame
/// of leg_geometry.h, the knee at theta_rad moving at omega_rad_s. 0 for a pointer or state that
/// is not finite.
double dragTorque_Nm(const DragSpring& spring, const LegGeometry& leg, SagittalPoint pointer_m,
                     double theta_rad, double omega_rad_s);

/// A spasm pressed now: the profile's pulse (human_torque.h, spasmPulse_Nm: sin^2 of
/// |spasm_amplitude_Nm| lasting spasm_duration_s), + for a flexor spasm, - for an extensor one,
/// age_s after its start; 0 outside [0, spasm_duration_s).
double spasmPulseTorque_Nm(const HumanTorqueData& shape, double age_s, bool flexor);

/// The patient's effort: Resists pushes against the way the exercise moves, Helps with it.
enum class Effort { None, Resists, Helps };

/// Below this |theta_d'| the exercise counts as holding still, rad/s (0.57 deg/s: the paper's
/// sinusoid turns through it in a few ms, a hold stays below it).
constexpr double kEffortHoldSpeed_rad_s = 0.01;

/// The effort's torque, N m: |size_Nm| against (Resists: -) or with (Helps: +) direction, the
/// sign of the exercise's velocity omega_d_rad_s. `direction` (+1 or -1, the caller keeps it
/// between rows; start it at +1, flexion) takes sgn(omega_d) whenever |omega_d| >=
/// kEffortHoldSpeed_rad_s and holds its last value during a hold, so the patient keeps pushing
/// the same way. It is updated for Effort::None too (which gives 0).
double effortTorque_Nm(Effort effort, double size_Nm, double omega_d_rad_s, double& direction);

}  // namespace kjosim
