// Start-up as a device does it (docs/model.md §9.2): the knee starts at the patient's rest angle
// and the device first moves it, along a minimum-jerk approach of set duration, from the angle
// it measures at t = 0 to the exercise's first point; the exercise then follows, shifted in time
// to begin at the end of the approach.
//
// The approach is the quintic that minimises the integral of the squared jerk between the
// start (measured angle, at rest: zero velocity and acceleration) and the exercise's first
// point with the exercise's own velocity and acceleration there (Flash & Hogan 1985: with
// position, velocity and acceleration fixed at both ends the minimum-jerk path is this quintic).
// So the reference is C2 at the junction even when the exercise starts moving (the paper's
// sinusoid starts at 30 deg/s).
//
// Plain data and an immutable Trajectory; any thread may use them.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string_view>

#include "engine/model/trajectory.h"

namespace kjosim {

/// How a run starts (RunSettings::start).
enum class StartMode { Paper, Approach };
inline constexpr std::array<std::string_view, 2> kStartModeNames = {"paper", "approach"};

/// The quintic q(t) on [0, T] with q(0) = from, q'(0) = q''(0) = 0 and q(T), q'(T), q''(T) =
/// the given end reference (radians). Outside [0, T] it is held at its end values.
class MinimumJerkApproach {
 public:
  MinimumJerkApproach(double from_rad, const Reference& to, double duration_s);
  /// The general quintic: q(0), q'(0), q''(0) = `from` (a move between two parts of a protocol
  /// that may both be moving, protocol.h).
  MinimumJerkApproach(const Reference& from, const Reference& to, double duration_s);
  Reference sample(double t_s) const;
  double duration_s() const { return T_; }
  /// Times in [0, T] where the angle, |velocity| or |acceleration| can peak: the ends and the
  /// zeros of the velocity, the acceleration and the jerk (exact from rest; else bracketed on a
  /// fine grid and bisected).
  void criticalTimes(std::vector<double>& out) const;

 private:
  double T_;
  std::array<double, 6> c_{};  // q(t) = sum c_k (t / T)^k
  // The general quintic returns its end state exactly from T on (a protocol's junctions).
  std::optional<Reference> end_;
};

/// The approach followed by the exercise shifted by the approach's duration: sample(t) is the
/// approach for t < T and exercise.sample(t - T) from T on. Not periodic (the approach happens
/// once); span_s() = T + the exercise's span, so a limit check over it sees the approach and
/// one whole period (or the whole finite exercise).
class ApproachTrajectory final : public Trajectory {
 public:
  ApproachTrajectory(std::unique_ptr<Trajectory> exercise, double from_rad, double duration_s);
  Reference sample(double t_s) const override;
  double span_s() const override { return approach_.duration_s() + exercise_->span_s(); }
  bool periodic() const override { return false; }
  void criticalTimes(double window_s, std::vector<double>& out) const override;
  const MinimumJerkApproach& approach() const { return approach_; }
  const Trajectory& exercise() const { return *exercise_; }

 private:
  std::unique_ptr<Trajectory> exercise_;
  MinimumJerkApproach approach_;
};

}  // namespace kjosim
