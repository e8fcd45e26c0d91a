#include "engine/model/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "engine/schema/units.h"

namespace kjosim {

namespace {

constexpr double kMaxAngleDeg = 120.0;

class SinusoidTrajectory final : public Trajectory {
 public:
  explicit SinusoidTrajectory(const TrajectorySpec& s)
      : offset_(s.offset_deg * kRadPerDeg),
        amplitude_(s.amplitude_deg * kRadPerDeg),
        omega_(2.0 * kPi * s.frequency_Hz),
        phase_(s.phase_deg * kRadPerDeg),
        period_(1.0 / s.frequency_Hz) {}
  Reference sample(double t) const override {
    const double x = omega_ * t + phase_;
    return {offset_ + amplitude_ * std::sin(x), amplitude_ * omega_ * std::cos(x),
            -amplitude_ * omega_ * omega_ * std::sin(x)};
  }
  double span_s() const override { return period_; }
  bool periodic() const override { return true; }
  void criticalTimes(double window, std::vector<double>& out) const override {
    // Peaks of sin and cos: omega t + phase = k pi / 2.
    const double quarter = period_ / 4.0;
    double t0 = std::fmod(-phase_ / omega_, quarter);
    if (t0 < 0) t0 += quarter;
    for (double t = t0; t <= window; t += quarter) out.push_back(t);
  }

 private:
  double offset_, amplitude_, omega_, phase_, period_;
};

/// Minimum-jerk segments between waypoints (rest at each), optionally periodic.
class MinimumJerkPath final : public Trajectory {
 public:
  MinimumJerkPath(std::vector<double> t_s, std::vector<double> angle_rad, bool periodic)
      : t_(std::move(t_s)), a_(std::move(angle_rad)), periodic_(periodic) {}
  Reference sample(double t) const override {
    const double end = t_.back();
    if (periodic_ && end > 0.0) t = std::fmod(std::max(t, 0.0), end);
    if (t <= t_.front()) return {a_.front(), 0.0, 0.0};
    if (t >= end) return {a_.back(), 0.0, 0.0};
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    const double T = t_[i + 1] - t_[i];
    const double x = (t - t_[i]) / T;
    const double d = a_[i + 1] - a_[i];
    const double x2 = x * x, x3 = x2 * x;
    return {a_[i] + d * x3 * (10.0 - 15.0 * x + 6.0 * x2),
            d / T * x2 * (30.0 - 60.0 * x + 30.0 * x2),
            d / (T * T) * x * (60.0 - 180.0 * x + 120.0 * x2)};
  }
  double span_s() const override { return t_.back(); }
  bool periodic() const override { return periodic_; }
  void criticalTimes(double window, std::vector<double>& out) const override {
    // On a minimum-jerk segment the speed peaks at mid-time and the acceleration at
    // x = 1/2 -+ sqrt(3)/6; the angle is monotone between waypoints.
    const double r = std::sqrt(3.0) / 6.0;
    for (std::size_t i = 0; i + 1 < t_.size() && t_[i] <= window; ++i) {
      const double T = t_[i + 1] - t_[i];
      for (double x : {0.0, 0.5 - r, 0.5, 0.5 + r}) out.push_back(t_[i] + x * T);
    }
  }

 private:
  std::vector<double> t_, a_;
  bool periodic_;
};

/// Clamped cubic spline (zero slope at both ends) through CSV samples; at rest outside them.
class SplineTrajectory final : public Trajectory {
 public:
  SplineTrajectory(std::vector<double> t_s, std::vector<double> y_rad)
      : t_(std::move(t_s)), y_(std::move(y_rad)), m_(t_.size(), 0.0) {
    const std::size_t n = t_.size();
    if (n < 3) return;  // two points: a straight cubic with zero end slopes is still C1
    // Tridiagonal system for the second derivatives m_i, clamped ends (Numerical Recipes).
    std::vector<double> u(n, 0.0);
    m_[0] = -0.5;
    u[0] = 3.0 / (t_[1] - t_[0]) * ((y_[1] - y_[0]) / (t_[1] - t_[0]));
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double sig = (t_[i] - t_[i - 1]) / (t_[i + 1] - t_[i - 1]);
      const double p = sig * m_[i - 1] + 2.0;
      m_[i] = (sig - 1.0) / p;
      const double du =
          (y_[i + 1] - y_[i]) / (t_[i + 1] - t_[i]) - (y_[i] - y_[i - 1]) / (t_[i] - t_[i - 1]);
      u[i] = (6.0 * du / (t_[i + 1] - t_[i - 1]) - sig * u[i - 1]) / p;
    }
    const double hn = t_[n - 1] - t_[n - 2];
    const double qn = 0.5;
    const double un = 3.0 / hn * (0.0 - (y_[n - 1] - y_[n - 2]) / hn);
    m_[n - 1] = (un - qn * u[n - 2]) / (qn * m_[n - 2] + 1.0);
    for (std::size_t k = n - 1; k-- > 0;) m_[k] = m_[k] * m_[k + 1] + u[k];
  }
  Reference sample(double t) const override {
    if (t <= t_.front()) return {y_.front(), 0.0, 0.0};
    if (t >= t_.back()) return {y_.back(), 0.0, 0.0};
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    const double h = t_[i + 1] - t_[i];
    if (t_.size() == 2) {  // cubic Hermite with zero end slopes
      const double x = (t - t_[0]) / h, d = y_[1] - y_[0];
      return {y_[0] + d * x * x * (3.0 - 2.0 * x), d / h * 6.0 * x * (1.0 - x),
              d / (h * h) * (6.0 - 12.0 * x)};
    }
    const double A = (t_[i + 1] - t) / h, B = 1.0 - A;
    const double y = A * y_[i] + B * y_[i + 1] +
                     ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * h * h / 6.0;
    const double dy = (y_[i + 1] - y_[i]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m_[i] +
                      (3.0 * B * B - 1.0) / 6.0 * h * m_[i + 1];
    return {y, dy, A * m_[i] + B * m_[i + 1]};
  }
  double span_s() const override { return t_.back(); }
  bool periodic() const override { return false; }
  void criticalTimes(double window, std::vector<double>& out) const override {
    // Knots (acceleration is linear between them, so it peaks there), the zero of the
    // acceleration (a velocity extreme) and the zeros of the velocity (angle extremes).
    for (std::size_t i = 0; i + 1 < t_.size() && t_[i] <= window; ++i) {
      const double h = t_[i + 1] - t_[i];
      out.push_back(t_[i]);
      if (t_.size() == 2) {
        out.push_back(t_[i] + 0.5 * h);
        continue;
      }
      if (m_[i] != m_[i + 1]) {
        const double x = m_[i] / (m_[i] - m_[i + 1]);  // B where A m_i + B m_(i+1) = 0
        if (x > 0.0 && x < 1.0) out.push_back(t_[i] + x * h);
      }
      // y'(B) = c0 + c1 B + c2 B^2 with A = 1 - B.
      const double c0 = (y_[i + 1] - y_[i]) / h - h * (2.0 * m_[i] + m_[i + 1]) / 6.0;
      const double c1 = h * m_[i];
      const double c2 = h * (m_[i + 1] - m_[i]) / 2.0;
      if (c2 != 0.0) {
        const double disc = c1 * c1 - 4.0 * c2 * c0;
        if (disc >= 0.0) {
          for (double sgn : {-1.0, 1.0}) {
            const double x = (-c1 + sgn * std::sqrt(disc)) / (2.0 * c2);
            if (x > 0.0 && x < 1.0) out.push_back(t_[i] + x * h);
          }
        }
      } else if (c1 != 0.0) {
        const double x = -c0 / c1;
        if (x > 0.0 && x < 1.0) out.push_back(t_[i] + x * h);
      }
    }
    if (t_.back() <= window) out.push_back(t_.back());
  }

 private:
  std::vector<double> t_, y_, m_;
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

void visitFields(FieldVisitor& v, TrajectorySpec& s) {
  v.require({"type"});
  v.text({"name", 80, "Name shown in the trajectory list"}, s.name);
  v.text({"description", 2000, "What the exercise is for"}, s.description);
  visitChoice(v, "type", kTrajectoryTypeNames, s.type,
              "sinusoid | waypoints (minimum-jerk) | ramp_hold | csv | motion (an OpenSim "
              "motion file's knee column)");
  v.number({"offset_deg", "deg", 0.0, 120.0, false, false, "sinusoid: mean knee angle", "sinusoid"},
           s.offset_deg);
  v.number({"amplitude_deg", "deg", 0.0, 60.0, false, false, "sinusoid: amplitude", "sinusoid"},
           s.amplitude_deg);
  v.number({"frequency_Hz", "Hz", 0.0, 5.0, true, false, "sinusoid: frequency", "sinusoid"},
           s.frequency_Hz);
  v.number(
      {"phase_deg", "deg", -360.0, 360.0, false, false, "sinusoid: phase at t = 0", "sinusoid"},
      s.phase_deg);
  v.table({"waypoints",
           {{"t_s", "s", 0.0, 1e6, false, false, "Time of the waypoint"},
            {"angle_deg", "deg", 0.0, 120.0, false, false, "Knee angle at the waypoint"}},
           2,
           100000,
           "waypoints: [[t_s, angle_deg], ...], first t = 0, strictly increasing",
           "waypoints"},
          s.waypoints);
  v.flag({"repeat", "waypoints: restart after the last point (last angle = first)", "waypoints"},
         s.repeat);
  v.number({"start_deg", "deg", 0.0, 120.0, false, false, "ramp_hold: resting angle", "ramp_hold"},
           s.start_deg);
  v.number({"target_deg", "deg", 0.0, 120.0, false, false, "ramp_hold: angle to hold", "ramp_hold"},
           s.target_deg);
  v.number(
      {"ramp_s", "s", 0.0, 600.0, true, false, "ramp_hold: duration of each ramp", "ramp_hold"},
      s.ramp_s);
  v.number(
      {"hold_s", "s", 0.0, 3600.0, false, false, "ramp_hold: time held at the target", "ramp_hold"},
      s.hold_s);
  v.number({"rest_s", "s", 0.0, 3600.0, false, false, "ramp_hold: time resting at the start",
            "ramp_hold"},
           s.rest_s);
  v.integer({"repetitions", 0, 10000, "ramp_hold: number of cycles, 0 = for ever", "ramp_hold"},
            s.repetitions);
  v.text({"csv_file", 4096, "csv: file with columns t_s and theta_deg or theta_rad", "csv"},
         s.csv_file);
  v.table(
      {"samples",
       {{"t_s", "s", 0.0, 1e6, false, false, "Time"},
        {"angle_rad", "rad", 0.0, 2.0943951023931953, false, false, "Knee angle (0 to 120 deg)"}},
       0,
       2000000,
       "csv: inline samples [[t_s, angle_rad], ...] (instead of csv_file)",
       "csv"},
      s.samples);
  v.text(
      {"motion_file", 4096, "motion: OpenSim .mot or .sto file (flexion = -knee angle)", "motion"},
      s.motion_file);
  v.text({"column", 80, "motion: the knee column (knee_angle_r or knee_angle_l)", "motion"},
         s.motion_column);
  v.flag({"clip", "motion: clip samples outside 0-120 deg instead of refusing the file", "motion"},
         s.motion_clip);
}

std::unique_ptr<Trajectory> makeTrajectory(const TrajectorySpec& s) {
  auto increasing = [](const std::vector<std::vector<double>>& rows, const char* what) {
    if (rows.size() < 2) throw std::invalid_argument(std::string(what) + " needs at least 2 rows");
    for (const auto& r : rows) {
      if (r.size() != 2) throw std::invalid_argument(std::string(what) + " rows need 2 numbers");
    }
    if (rows.front()[0] != 0.0)
      throw std::invalid_argument(std::string(what) + " must start at t = 0 s");
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (!(rows[i][0] > rows[i - 1][0])) {
        throw std::invalid_argument(std::string(what) + " times must increase strictly");
      }
    }
  };
  switch (s.type) {
    case TrajectoryType::Sinusoid:
      if (!(s.frequency_Hz > 0.0)) throw std::invalid_argument("sinusoid frequency must be > 0");
      return std::make_unique<SinusoidTrajectory>(s);
    case TrajectoryType::Waypoints: {
      increasing(s.waypoints, "waypoints");
      if (s.repeat && s.waypoints.back()[1] != s.waypoints.front()[1]) {
        throw std::invalid_argument("repeat needs the last waypoint angle equal to the first");
      }
      std::vector<double> t, a;
      for (const auto& r : s.waypoints) {
        t.push_back(r[0]);
        a.push_back(r[1] * kRadPerDeg);
      }
      return std::make_unique<MinimumJerkPath>(std::move(t), std::move(a), s.repeat);
    }
    case TrajectoryType::RampHold: {
      if (!(s.ramp_s > 0.0)) throw std::invalid_argument("ramp_s must be > 0");
      const double cycle[][2] = {{0.0, s.start_deg},
                                 {s.ramp_s, s.target_deg},
                                 {s.ramp_s + s.hold_s, s.target_deg},
                                 {2.0 * s.ramp_s + s.hold_s, s.start_deg},
                                 {2.0 * s.ramp_s + s.hold_s + s.rest_s, s.start_deg}};
      const double period = cycle[4][0];
      const long long cycles = s.repetitions == 0 ? 1 : s.repetitions;
      std::vector<double> t, a;
      for (long long c = 0; c < cycles; ++c) {
        for (const auto& p : cycle) {
          const double tp = static_cast<double>(c) * period + p[0];
          if (!t.empty() && tp <= t.back()) continue;  // zero hold or rest: no duplicate point
          t.push_back(tp);
          a.push_back(p[1] * kRadPerDeg);
        }
      }
      return std::make_unique<MinimumJerkPath>(std::move(t), std::move(a), s.repetitions == 0);
    }
    case TrajectoryType::Csv:
    case TrajectoryType::Motion: {  // a motion file's samples, loaded by its reader
      increasing(s.samples, "samples");
      std::vector<double> t, y;
      for (const auto& r : s.samples) {
        t.push_back(r[0]);
        y.push_back(r[1]);
      }
      return std::make_unique<SplineTrajectory>(std::move(t), std::move(y));
    }
  }
  throw std::invalid_argument("unknown trajectory type");
}

namespace {

constexpr double kAngleRounding_deg = 1e-9;

enum Breach { kBelow, kAbove, kSpeed, kAccel, kNotFinite, kBreachKinds };

// Samples the trajectory and calls on(kind, t, value, limit) for every breach; stops when on()
// returns false. Values in deg, deg/s, deg/s^2.
template <class OnBreach>
void scanLimits(const Trajectory& tr, const MotionLimits& lim, double duration_s, double step_s,
                OnBreach&& on) {
  double window = tr.span_s();
  if (std::isfinite(duration_s)) window = std::min(window, duration_s);
  window = std::max(window, 0.0);
  // Uniform grid (at most kMaxUniformSamples points) merged with the critical times.
  constexpr double kMaxUniformSamples = 2e6;
  const double step = std::max(std::min(step_s, 1e-3), window / kMaxUniformSamples);
  const long long n = static_cast<long long>(std::ceil(window / step));
  std::vector<double> times;
  tr.criticalTimes(window, times);
  times.erase(std::remove_if(times.begin(), times.end(),
                             [&](double t) { return !(t >= 0.0 && t <= window); }),
              times.end());
  std::sort(times.begin(), times.end());
  const double vmax = lim.max_velocity_deg_s, amax = lim.max_acceleration_deg_s2;
  std::size_t next_critical = 0;
  for (long long i = 0; i <= n || next_critical < times.size();) {
    const double grid_t = i <= n ? std::min(static_cast<double>(i) * step, window)
                                 : std::numeric_limits<double>::infinity();
    double t;
    if (next_critical < times.size() && times[next_critical] < grid_t) {
      t = times[next_critical++];
    } else {
      t = grid_t;
      ++i;
    }
    const Reference r = tr.sample(t);
    const double a = r.angle_rad / kRadPerDeg, v = r.velocity_rad_s / kRadPerDeg,
                 acc = r.acceleration_rad_s2 / kRadPerDeg;
    bool go = true;
    if (!std::isfinite(a) || !std::isfinite(v) || !std::isfinite(acc)) {
      go = on(kNotFinite, t, a, 0.0);
    } else {
      // Rounding is not a breach: a sinusoid that touches 0 deg (offset = amplitude) computes
      // -4e-15 deg at its lowest point, and "-0.00 deg is below 0" helps nobody.
      if (a < -kAngleRounding_deg) go = go && on(kBelow, t, a, 0.0);
      if (a > kMaxAngleDeg + kAngleRounding_deg) go = go && on(kAbove, t, a, kMaxAngleDeg);
      if (std::fabs(v) > vmax) go = go && on(kSpeed, t, v, vmax);
      if (std::fabs(acc) > amax) go = go && on(kAccel, t, acc, amax);
    }
    if (!go) return;
  }
}

std::string breachText(int kind, double value, double limit) {
  switch (kind) {
    case kBelow:
      return "angle " + fixed(value, 2) + " deg is below the 0 deg limit";
    case kAbove:
      return "angle " + fixed(value, 2) + " deg is above the " + fixed(limit, 0) + " deg limit";
    case kSpeed:
      return "velocity " + fixed(value, 1) + " deg/s exceeds the " + fixed(limit, 0) +
             " deg/s limit";
    case kAccel:
      return "acceleration " + fixed(value, 0) + " deg/s^2 exceeds the " + fixed(limit, 0) +
             " deg/s^2 limit";
    default:
      return "trajectory is not a finite number";
  }
}

}  // namespace

std::vector<LimitViolation> checkLimits(const Trajectory& tr, const MotionLimits& lim,
                                        double duration_s, double step_s) {
  // First breach of each kind, and the worst value of that kind (what the therapist must fix).
  struct Worst {
    bool seen = false;
    double first_t = 0, worst = 0, worst_t = 0, limit = 0;
  } w[kBreachKinds];
  scanLimits(tr, lim, duration_s, step_s, [&](int kind, double t, double value, double limit) {
    Worst& k = w[kind];
    if (!k.seen) k = {true, t, value, t, limit};
    if (std::fabs(value) > std::fabs(k.worst)) {
      k.worst = value;
      k.worst_t = t;
    }
    return true;
  });
  std::vector<LimitViolation> out;
  for (int kind = 0; kind < kBreachKinds; ++kind) {
    const Worst& k = w[kind];
    if (!k.seen) continue;
    std::string msg = breachText(kind, k.worst, k.limit) + " at t = " + fixed(k.worst_t, 3) + " s";
    if (kind != kNotFinite && k.first_t != k.worst_t)
      msg += " (first broken at t = " + fixed(k.first_t, 3) + " s)";
    out.push_back({k.first_t, std::move(msg)});
  }
  return out;
}

std::vector<LimitViolation> findViolations(const Trajectory& tr, const MotionLimits& lim,
                                           double duration_s, double step_s,
                                           std::size_t max_marks) {
  std::vector<LimitViolation> out;
  scanLimits(tr, lim, duration_s, step_s, [&](int kind, double t, double value, double limit) {
    out.push_back({t, breachText(kind, value, limit) + " at t = " + fixed(t, 3) + " s"});
    return out.size() < max_marks;
  });
  return out;
}

}  // namespace kjosim
