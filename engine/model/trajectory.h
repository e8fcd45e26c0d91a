// Desired knee trajectories designed by the therapist (docs/model.md §4): sinusoid, minimum-jerk
// waypoints, ramp-and-hold exercises and CSV import. Every type supplies theta_d and its first
// two derivatives analytically (CSV: a clamped cubic spline, C2 inside the data, at rest after).
//
// Files use degrees (keys end in _deg); sample() returns radians. A Trajectory is immutable
// after construction; any thread may call sample().
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/profile.h"
#include "engine/schema/schema.h"

namespace kjosim {

struct Reference {
  double angle_rad = 0.0;
  double velocity_rad_s = 0.0;
  double acceleration_rad_s2 = 0.0;
};

enum class TrajectoryType { Sinusoid, Waypoints, RampHold, Csv, Motion };
inline constexpr std::array<std::string_view, 5> kTrajectoryTypeNames = {
    "sinusoid", "waypoints", "ramp_hold", "csv", "motion"};

/// The name a trajectory inside a session or protocol gets when its JSON names none (a file's
/// own trajectory is named after the file); the report writes it in its language.
inline constexpr const char* kUnnamedTrajectory = "unnamed trajectory";

struct TrajectorySpec {
  std::string name = "Paper sinusoid";
  std::string description;
  TrajectoryType type = TrajectoryType::Sinusoid;
  // sinusoid: offset + amplitude sin(2 pi f t + phase); default is the paper's
  // pi/6 sin(2 pi 0.16 t) + pi/4.
  double offset_deg = 45.0;
  double amplitude_deg = 30.0;
  double frequency_Hz = 0.16;
  double phase_deg = 0.0;
  // waypoints: rows [t_s, angle_deg], first t = 0, strictly increasing; minimum-jerk segments
  // (at rest at each waypoint). With repeat the sequence restarts after the last point, which
  // must then equal the first angle.
  std::vector<std::vector<double>> waypoints = {{0.0, 30.0}, {2.0, 90.0}, {4.0, 30.0}};
  bool repeat = false;
  // ramp_hold: start -> target (minimum-jerk ramp), hold, back to start, rest; repeated.
  double start_deg = 20.0;
  double target_deg = 90.0;
  double ramp_s = 2.0;
  double hold_s = 3.0;
  double rest_s = 2.0;
  long long repetitions = 0;  // 0 = repeat for ever
  // csv: rows [t_s, angle_rad] (read from a CSV file or given inline).
  std::string csv_file;  // relative to the JSON file that names it
  std::vector<std::vector<double>> samples;
  // motion: a knee column of an OpenSim .mot/.sto file (engine/io/motion_io.h), relative to the
  // JSON file that names it; its samples (flexion = -knee angle) are loaded into `samples` and
  // the trajectory is then the csv type's spline.
  std::string motion_file;
  std::string motion_column = "knee_angle_r";
  bool motion_clip = false;  // clip samples outside 0-120 deg instead of refusing the file
};

void visitFields(FieldVisitor& v, TrajectorySpec& spec);

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual Reference sample(double t_s) const = 0;
  /// Time after which the trajectory repeats (periodic) or stays at rest (finite), in s.
  virtual double span_s() const = 0;
  virtual bool periodic() const = 0;
  /// Times in [0, window_s] where the angle, velocity or acceleration can peak (segment
  /// midpoints, spline knots and turning points, sinusoid quarter periods). The limit check
  /// samples these exactly, so a coarse uniform grid cannot miss an extreme.
  virtual void criticalTimes(double window_s, std::vector<double>& out) const = 0;
};

/// Builds a trajectory from a spec that has passed validation (throws std::invalid_argument
/// otherwise, with the rule broken).
std::unique_ptr<Trajectory> makeTrajectory(const TrajectorySpec& spec);

/// A trajectory limit broken at some time.
struct LimitViolation {
  double t_s;
  std::string message;  // e.g. "angle 125.0 deg is above the 120 deg stop at t = 3.200 s"
};

/// Checks range [0, 120] deg, |velocity| and |acceleration| against the profile's limits over
/// [0, min(duration, span)] at min(step, 1 ms) (at most 2e6 uniform samples; the trajectory's
/// critical times are always included). One entry per kind of breach: t_s is the first
/// breach, the message names the worst value and its time, e.g. "angle 130.00 deg is above the
/// 120 deg limit at t = 1.563 s (first broken at t = 0.726 s)".
std::vector<LimitViolation> checkLimits(const Trajectory& trajectory, const MotionLimits& limits,
                                        double duration_s, double step_s);

/// Every violation time over the checked window, for the GUI preview (capped at max_marks).
std::vector<LimitViolation> findViolations(const Trajectory& trajectory, const MotionLimits& limits,
                                           double duration_s, double step_s, std::size_t max_marks);

}  // namespace kjosim
