#include "engine/model/approach.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace kjosim {

namespace {
/// Real roots of a + b x + c x^2 in (0, 1), appended to out.
void rootsInUnit(double a, double b, double c, std::vector<double>& out) {
  auto keep = [&](double x) {
    if (x > 0.0 && x < 1.0) out.push_back(x);
  };
  const double scale = std::max({std::fabs(a), std::fabs(b), std::fabs(c)});
  if (scale == 0.0) return;
  if (std::fabs(c) <= 1e-14 * scale) {
    if (std::fabs(b) > 1e-14 * scale) keep(-a / b);
    return;
  }
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return;
  // The stable form (no cancellation between -b and the root of the discriminant).
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  keep(q / c);
  if (q != 0.0) keep(a / q);
}

/// Real roots in (0, 1) of the polynomial sum p[k] x^k (degree <= 4), appended to out: sign
/// changes on a grid of 256 intervals, each bisected to 1e-15. A double root between two grid
/// points is missed; it is an extreme of the next derivative, which the caller also checks.
void rootsInUnitBracketed(const std::array<double, 5>& p, std::vector<double>& out) {
  auto f = [&](double x) { return p[0] + x * (p[1] + x * (p[2] + x * (p[3] + x * p[4]))); };
  constexpr int kIntervals = 256;
  double a = 0.0, fa = f(a);
  for (int i = 1; i <= kIntervals; ++i) {
    const double b = static_cast<double>(i) / kIntervals, fb = f(b);
    if (fb == 0.0 && b < 1.0) out.push_back(b);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      double lo = a, hi = b, flo = fa;
      while (hi - lo > 1e-15) {
        const double mid = 0.5 * (lo + hi), fm = f(mid);
        if ((fm < 0.0) == (flo < 0.0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      out.push_back(0.5 * (lo + hi));
    }
    a = b;
    fa = fb;
  }
}
}  // namespace

MinimumJerkApproach::MinimumJerkApproach(double from_rad, const Reference& to, double duration_s)
    : T_(duration_s) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("the approach needs a duration > 0 s");
  // In normalised time x = t / T the end conditions are d = q(1) - q(0), V = T q'(T) and
  // A = T^2 q''(T); with q'(0) = q''(0) = 0 the three remaining coefficients solve
  //   c3 + c4 + c5 = d,  3 c3 + 4 c4 + 5 c5 = V,  6 c3 + 12 c4 + 20 c5 = A.
  const double d = to.angle_rad - from_rad;
  const double V = T_ * to.velocity_rad_s;
  const double A = T_ * T_ * to.acceleration_rad_s2;
  c_ = {from_rad,
        0.0,
        0.0,
        10.0 * d - 4.0 * V + 0.5 * A,
        -15.0 * d + 7.0 * V - A,
        6.0 * d - 3.0 * V + 0.5 * A};
}

MinimumJerkApproach::MinimumJerkApproach(const Reference& from, const Reference& to,
                                         double duration_s)
    : T_(duration_s), end_(to) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("a move needs a duration > 0 s");
  // In x = t / T: q(0) = c0, T q'(0) = c1, T^2 q''(0) = 2 c2; the end conditions then give
  //   c3 + c4 + c5 = d,  3 c3 + 4 c4 + 5 c5 = V,  6 c3 + 12 c4 + 20 c5 = A
  // with d, V, A the end's angle, scaled velocity and acceleration less what c0..c2 give.
  const double c0 = from.angle_rad, c1 = T_ * from.velocity_rad_s;
  const double c2 = 0.5 * T_ * T_ * from.acceleration_rad_s2;
  const double d = to.angle_rad - c0 - c1 - c2;
  const double V = T_ * to.velocity_rad_s - c1 - 2.0 * c2;
  const double A = T_ * T_ * to.acceleration_rad_s2 - 2.0 * c2;
  c_ = {c0,
        c1,
        c2,
        10.0 * d - 4.0 * V + 0.5 * A,
        -15.0 * d + 7.0 * V - A,
        6.0 * d - 3.0 * V + 0.5 * A};
}

Reference MinimumJerkApproach::sample(double t_s) const {
  if (end_ && t_s >= T_) return *end_;
  const double x = std::clamp(t_s / T_, 0.0, 1.0);
  const double x2 = x * x;
  const double c3 = c_[3], c4 = c_[4], c5 = c_[5];
  if (c_[1] == 0.0 && c_[2] == 0.0) {  // from rest: the start-up approach, bit for bit as before
    return {c_[0] + x2 * x * (c3 + x * (c4 + x * c5)),
            x2 * (3.0 * c3 + x * (4.0 * c4 + x * 5.0 * c5)) / T_,
            x * (6.0 * c3 + x * (12.0 * c4 + x * 20.0 * c5)) / (T_ * T_)};
  }
  const double c1 = c_[1], c2 = c_[2];
  return {c_[0] + x * (c1 + x * (c2 + x * (c3 + x * (c4 + x * c5)))),
          (c1 + x * (2.0 * c2 + x * (3.0 * c3 + x * (4.0 * c4 + x * 5.0 * c5)))) / T_,
          (2.0 * c2 + x * (6.0 * c3 + x * (12.0 * c4 + x * 20.0 * c5))) / (T_ * T_)};
}

void MinimumJerkApproach::criticalTimes(std::vector<double>& out) const {
  std::vector<double> x = {0.0, 1.0};
  const double c3 = c_[3], c4 = c_[4], c5 = c_[5];
  if (c_[1] != 0.0 || c_[2] != 0.0) {
    const double c1 = c_[1], c2 = c_[2];
    rootsInUnitBracketed({c1, 2.0 * c2, 3.0 * c3, 4.0 * c4, 5.0 * c5}, x);     // angle extremes
    rootsInUnitBracketed({2.0 * c2, 6.0 * c3, 12.0 * c4, 20.0 * c5, 0.0}, x);  // velocity
    rootsInUnit(6.0 * c3, 24.0 * c4, 60.0 * c5, x);  // acceleration extremes
    for (double xi : x) out.push_back(xi * T_);
    return;
  }
  rootsInUnit(3.0 * c3, 4.0 * c4, 5.0 * c5, x);    // q' = x^2 (..): angle extremes
  rootsInUnit(6.0 * c3, 12.0 * c4, 20.0 * c5, x);  // q'' = x (..): velocity extremes
  rootsInUnit(6.0 * c3, 24.0 * c4, 60.0 * c5, x);  // q''': acceleration extremes
  for (double xi : x) out.push_back(xi * T_);
}

ApproachTrajectory::ApproachTrajectory(std::unique_ptr<Trajectory> exercise, double from_rad,
                                       double duration_s)
    : exercise_(std::move(exercise)), approach_(from_rad, exercise_->sample(0.0), duration_s) {}

Reference ApproachTrajectory::sample(double t_s) const {
  const double T = approach_.duration_s();
  return t_s < T ? approach_.sample(t_s) : exercise_->sample(t_s - T);
}

void ApproachTrajectory::criticalTimes(double window_s, std::vector<double>& out) const {
  const double T = approach_.duration_s();
  approach_.criticalTimes(out);
  if (window_s <= T) return;
  const std::size_t first = out.size();
  exercise_->criticalTimes(window_s - T, out);
  for (std::size_t i = first; i < out.size(); ++i) out[i] += T;
}

}  // namespace kjosim
