// The device between the controller and the plant (docs/model.md §9): what the joint sensor
// reports (encoder quantisation, additive noise, the velocity a drive estimates from the encoder,
// an optional one-period computation delay) and how the drive's current loop follows its
// command (a first-order lag before the +-i_max clamp). Every part is off by default, and a run
// with every part off is bit-identical to the ideal loop (the simulator then bypasses Device).
//
// Sensor chain at a control instant t_n, true state (theta_n, omega_n):
//   theta_meas_n = q round((theta_n + sigma z_n) / q)        q = 2 pi / counts, z_n ~ N(0, 1)
//   omega_meas_n = omega_n                                   velocity_filter_Hz = 0 (exact)
//   omega_meas_n = a omega_meas_(n-1) + (1 - a) (theta_meas_n - theta_meas_(n-1)) / h
//                  a = exp(-2 pi f_c h), omega_meas_0 = omega_0 (filter settled before t = 0)
// The filter line is the exact solution at t_n of the continuous low-pass w' = 2 pi f_c (v - w)
// driven by the piecewise-constant velocity v = (theta_meas_n - theta_meas_(n-1)) / h on
// (t_(n-1), t_n] (the derivative of the measured angle interpolated linearly), so a velocity step
// gives w(t_n) = v (1 - exp(-2 pi f_c t_n)) exactly.
//
// Drive: the current follows its reference r (the controller's command, held over the period)
// as i' = 2 pi f_i (r - i). Over each RK4 substep of length d the state advances exactly,
// i <- r + (i - r) exp(-2 pi f_i d), and the plant receives the substep's mean current
// r + (i - r) (1 - exp(-2 pi f_i d)) / (2 pi f_i d), clamped to +-i_max (held per substep).
//
// Plain data and a small state machine; no allocation per step. One thread owns a Device.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "engine/model/plant.h"
#include "engine/model/profile.h"
#include "engine/schema/schema.h"

namespace kjosim {

/// Fields of the profile's "sensing" section (SensingData lives in profile.h).
void visitFields(FieldVisitor& v, SensingData& sensing);

/// True when the sensor reports the exact state at once (every sensing part off).
bool sensingIsIdeal(const SensingData& s);
/// True when the drive delivers the clamped command at once (current_bandwidth_Hz = 0).
bool driveIsIdeal(const DriveData& d);

/// Standard normal draws from std::mt19937_64 by our own transform (Marsaglia's polar method:
/// std::normal_distribution differs between standard libraries). Uniforms u = ((x >> 11) + 0.5)
/// 2^-53 as in study.h; the spare of each accepted pair is used by the next call. Uses std::log
/// and std::sqrt (sqrt is correctly rounded; log is the C library's: same bits on glibc).
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : rng_(seed) {}
  double next();

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// The joint sensor and the drive's velocity estimate. measure() is called once per control
/// instant, in time order, from the first one on.
class Sensor {
 public:
  Sensor(const SensingData& data, double period_s, const PlantState& initial);
  PlantState measure(const PlantState& truth);
  /// The encoder's reading of an angle (no noise): the nearest whole count, |error| <= q / 2.
  double quantise(double theta_rad) const;
  double countSize_rad() const { return q_rad_; }

 private:
  double q_rad_;       // one count, 0 = no quantisation
  double inv_q_;       // counts per rad
  double sigma_rad_;   // noise standard deviation
  double a_;           // exp(-2 pi f_c h); unused when the filter is off
  double inv_h_;       // 1 / period
  bool filter_;        // velocity_filter_Hz > 0
  bool first_ = true;  // the next measure() is the first one
  double last_theta_rad_ = 0.0;
  double omega_est_rad_s_;
  NormalSource noise_;
};

/// The drive's current loop over one control period: startPeriod() takes the reference and
/// returns the current at the period's start; substepCurrents() then holds what the plant gets.
class CurrentLoop {
 public:
  CurrentLoop(double bandwidth_Hz, double period_s, long long substeps);
  /// Returns the clamped current at the period's start (before this reference acts) and fills
  /// substepCurrents() for [t_n, t_(n+1)).
  double startPeriod(double reference_A, double i_max_A);
  const double* substepCurrents() const { return substep_A_.data(); }
  double state_A() const { return i_A_; }  // unclamped loop state

 private:
  double decay_;      // exp(-2 pi f_i d)
  double mean_gain_;  // (1 - decay) / (2 pi f_i d): the mean of the transient over a substep
  double i_A_ = 0.0;  // drive enabled at 0 A at t = 0
  std::vector<double> substep_A_;
};

/// The whole device of a run: sensor, optional delay of the command, current loop.
class Device {
 public:
  Device(const SensingData& sensing, const DriveData& drive, double period_s, long long substeps,
         const PlantState& initial);
  bool sensingIdeal() const { return sensing_ideal_; }
  bool driveIdeal() const { return !loop_; }
  bool delayed() const { return delayed_; }
  PlantState measure(const PlantState& truth) { return sensor_.measure(truth); }
  /// The encoder's reading of an angle without a noise draw (a peek that leaves the noise
  /// sequence of the run as it is).
  double quantise(double theta_rad) const { return sensor_.quantise(theta_rad); }
  /// The reference the drive acts on over [t_n, t_(n+1)) given the controller's command at t_n:
  /// the command itself, or with delay_periods = 1 the command of t_(n-1) (0 A at t_0).
  double driveReference(double command_A) {
    if (!delayed_) return command_A;
    const double r = pending_A_;
    pending_A_ = command_A;
    return r;
  }
  /// Current at t_n and (with the lag) substepCurrents() for the period; ideal: clamp(reference).
  double startPeriod(double reference_A, double i_max_A);
  /// Per-substep currents of the period, or null when the drive is ideal (one held current).
  const double* substepCurrents() const { return loop_ ? loop_->substepCurrents() : nullptr; }

 private:
  Sensor sensor_;
  std::optional<CurrentLoop> loop_;
  bool sensing_ideal_;
  bool delayed_;
  double pending_A_ = 0.0;
};

}  // namespace kjosim
