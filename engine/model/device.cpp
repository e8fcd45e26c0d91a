#include "engine/model/device.h"

#include <algorithm>
#include <cmath>

#include "engine/schema/units.h"

namespace kjosim {

void visitFields(FieldVisitor& v, SensingData& s) {
  v.number({"encoder_counts_per_rev", "counts/rev", 0.0, 1e9, false, false,
            "Joint encoder resolution, counts per joint revolution (a motor encoder: its counts x "
            "the gear ratio); 0 = ideal, no quantisation"},
           s.encoder_counts_per_rev);
  v.number({"angle_noise_deg", "deg", 0.0, 5.0, false, false,
            "Standard deviation of additive angle noise before the encoder; 0 = none"},
           s.angle_noise_deg);
  v.integer({"noise_seed", 0, 4294967295LL, "Seed of the angle noise (same seed, same run)"},
            s.noise_seed);
  v.number({"velocity_filter_Hz", "Hz", 0.0, 1e5, false, false,
            "Cutoff of the first-order low-pass on the encoder's backward difference that "
            "estimates the velocity; 0 = the exact velocity"},
           s.velocity_filter_Hz);
  v.integer({"delay_periods", 0, 1,
             "Computation delay: 1 = the command computed at t_n acts from t_(n+1) for one "
             "period; 0 = at once"},
            s.delay_periods);
}

bool sensingIsIdeal(const SensingData& s) {
  return s.encoder_counts_per_rev == 0.0 && s.angle_noise_deg == 0.0 &&
         s.velocity_filter_Hz == 0.0 && s.delay_periods == 0;
}

bool driveIsIdeal(const DriveData& d) {
  return d.current_bandwidth_Hz == 0.0;
}

double NormalSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Marsaglia polar: (u, v) uniform in the unit disc, then u sqrt(-2 ln r / r), v sqrt(...).
  while (true) {
    const double u = 2.0 * ((static_cast<double>(rng_() >> 11) + 0.5) * 0x1.0p-53) - 1.0;
    const double v = 2.0 * ((static_cast<double>(rng_() >> 11) + 0.5) * 0x1.0p-53) - 1.0;
    const double r = u * u + v * v;
    if (r >= 1.0 || r == 0.0) continue;
    const double f = std::sqrt(-2.0 * std::log(r) / r);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }
}

Sensor::Sensor(const SensingData& d, double period_s, const PlantState& initial)
    : q_rad_(d.encoder_counts_per_rev > 0.0 ? 2.0 * kPi / d.encoder_counts_per_rev : 0.0),
      inv_q_(d.encoder_counts_per_rev > 0.0 ? d.encoder_counts_per_rev / (2.0 * kPi) : 0.0),
      sigma_rad_(d.angle_noise_deg * kRadPerDeg),
      a_(std::exp(-2.0 * kPi * d.velocity_filter_Hz * period_s)),
      inv_h_(1.0 / period_s),
      filter_(d.velocity_filter_Hz > 0.0),
      omega_est_rad_s_(initial.omega_rad_s),
      noise_(static_cast<std::uint64_t>(d.noise_seed)) {}

double Sensor::quantise(double theta) const {
  return q_rad_ > 0.0 ? q_rad_ * std::round(theta * inv_q_) : theta;
}

PlantState Sensor::measure(const PlantState& x) {
  const double noisy = sigma_rad_ > 0.0 ? x.theta_rad + sigma_rad_ * noise_.next() : x.theta_rad;
  const double theta = quantise(noisy);
  double omega = x.omega_rad_s;
  if (filter_) {
    // The first instant has no previous reading: the estimate starts settled at omega_0.
    if (!first_)
      omega_est_rad_s_ = a_ * omega_est_rad_s_ + (1.0 - a_) * ((theta - last_theta_rad_) * inv_h_);
    omega = omega_est_rad_s_;
  }
  first_ = false;
  last_theta_rad_ = theta;
  return {theta, omega};
}

CurrentLoop::CurrentLoop(double bandwidth_Hz, double period_s, long long substeps)
    : substep_A_(static_cast<std::size_t>(substeps)) {
  const double x = 2.0 * kPi * bandwidth_Hz * period_s / static_cast<double>(substeps);
  decay_ = std::exp(-x);
  mean_gain_ = -std::expm1(-x) / x;
}

double CurrentLoop::startPeriod(double r, double i_max) {
  const double at_start = std::clamp(i_A_, -i_max, i_max);
  for (double& out : substep_A_) {
    const double dev = i_A_ - r;
    out = std::clamp(r + dev * mean_gain_, -i_max, i_max);
    i_A_ = r + dev * decay_;
  }
  return at_start;
}

Device::Device(const SensingData& s, const DriveData& d, double period_s, long long substeps,
               const PlantState& initial)
    : sensor_(s, period_s, initial),
      sensing_ideal_(sensingIsIdeal(s)),
      delayed_(s.delay_periods > 0) {
  if (!driveIsIdeal(d)) loop_.emplace(d.current_bandwidth_Hz, period_s, substeps);
}

double Device::startPeriod(double reference_A, double i_max_A) {
  if (loop_) return loop_->startPeriod(reference_A, i_max_A);
  return std::clamp(reference_A, -i_max_A, i_max_A);
}

}  // namespace kjosim
