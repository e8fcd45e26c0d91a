// Trajectories (docs/model.md §4): analytic derivatives, minimum-jerk waypoints, ramp-and-hold, CSV
// spline, and the limit checks with their messages.
#include "engine/model/trajectory.h"

#include <cmath>

#include "test_support.h"

using namespace kjosim;

namespace {
constexpr double kDeg = M_PI / 180.0;

// Central differences of angle and velocity agree with the analytic derivatives.
void checkDerivatives(const Trajectory& tr, double t0, double t1) {
  const double d = 1e-5;
  for (double t = t0; t <= t1; t += (t1 - t0) / 97.0) {
    const Reference r = tr.sample(t), a = tr.sample(t - d), b = tr.sample(t + d);
    CAPTURE(t);
    CHECK(r.velocity_rad_s == Approx((b.angle_rad - a.angle_rad) / (2 * d)).margin(1e-5));
    CHECK(r.acceleration_rad_s2 ==
          Approx((b.velocity_rad_s - a.velocity_rad_s) / (2 * d)).margin(1e-3));
  }
}
}  // namespace

TEST_CASE("Paper sinusoid", "[trajectory]") {
  const auto tr = makeTrajectory(TrajectorySpec{});
  for (double t : {0.0, 1.3, 4.7}) {
    CHECK(tr->sample(t).angle_rad == Approx(M_PI / 6 * std::sin(2 * M_PI * 0.16 * t) + M_PI / 4));
  }
  CHECK(tr->periodic());
  CHECK(tr->span_s() == Approx(6.25));
  checkDerivatives(*tr, 0.0, 6.25);
}

TEST_CASE("Minimum-jerk waypoints", "[trajectory]") {
  TrajectorySpec s;
  s.type = TrajectoryType::Waypoints;
  s.waypoints = {{0, 90}, {2, 20}, {3, 20}, {5, 90}};
  const auto tr = makeTrajectory(s);
  for (const auto& w : s.waypoints) {
    const Reference r = tr->sample(w[0]);
    CHECK(r.angle_rad == Approx(w[1] * kDeg));
    CHECK(r.velocity_rad_s == Approx(0).margin(1e-12));  // at rest at every waypoint
    CHECK(r.acceleration_rad_s2 == Approx(0).margin(1e-12));
  }
  CHECK(tr->sample(1.0).angle_rad == Approx(55 * kDeg));  // symmetric: midpoint at mid-time
  CHECK(tr->sample(1.0).velocity_rad_s ==
        Approx(-70 * kDeg / 2 * 1.875));                  // peak 15/8 of mean speed
  CHECK(tr->sample(9.0).angle_rad == Approx(90 * kDeg));  // holds after the end
  checkDerivatives(*tr, 0.01, 4.99);
  s.repeat = true;
  const auto rep = makeTrajectory(s);
  CHECK(rep->sample(6.0).angle_rad == Approx(rep->sample(1.0).angle_rad));
  s.waypoints.back()[1] = 80;
  CHECK_THROWS_WITH(makeTrajectory(s), Catch::Contains("last waypoint angle equal to the first"));
}

TEST_CASE("Ramp and hold", "[trajectory]") {
  TrajectorySpec s;
  s.type = TrajectoryType::RampHold;
  s.start_deg = 60;
  s.target_deg = 110;
  s.ramp_s = 4;
  s.hold_s = 5;
  s.rest_s = 3;
  s.repetitions = 2;
  const auto tr = makeTrajectory(s);
  CHECK(tr->sample(0).angle_rad == Approx(60 * kDeg));
  CHECK(tr->sample(6.5).angle_rad == Approx(110 * kDeg));   // holding
  CHECK(tr->sample(14).angle_rad == Approx(60 * kDeg));     // resting
  CHECK(tr->sample(22.5).angle_rad == Approx(110 * kDeg));  // second repetition
  CHECK(tr->sample(100).angle_rad == Approx(60 * kDeg));    // done: at rest
  CHECK_FALSE(tr->periodic());
  CHECK(tr->span_s() == Approx(32));
  s.repetitions = 0;
  s.hold_s = 0;  // zero hold: no duplicate waypoint
  const auto forever = makeTrajectory(s);
  CHECK(forever->periodic());
  CHECK(forever->span_s() == Approx(11));
  CHECK(forever->sample(11 + 4).angle_rad == Approx(110 * kDeg));
}

TEST_CASE("Ramp and hold: derivatives of the minimum-jerk ramps, zero while holding",
          "[trajectory]") {
  // Ramp of T = 4 s from 60 to 110 deg (D = 50 deg), tau = (t - t0)/T:
  //   theta = start + D (10 tau^3 - 15 tau^4 + 6 tau^5)
  //   theta' = D/T (30 tau^2 - 60 tau^3 + 30 tau^4),  theta'' = D/T^2 (60 tau - 180 tau^2 + 120
  //   tau^3)
  // Cycle: up [0, 4], hold [4, 9], down [9, 13], rest [13, 16]; repeated once (to 32 s).
  TrajectorySpec s;
  s.type = TrajectoryType::RampHold;
  s.start_deg = 60;
  s.target_deg = 110;
  s.ramp_s = 4;
  s.hold_s = 5;
  s.rest_s = 3;
  s.repetitions = 2;
  const auto tr = makeTrajectory(s);
  const double T = 4.0, D = 50 * kDeg;
  auto expect = [&](double t, double from_rad, double sign, double t0) {
    const double u = (t - t0) / T;
    const Reference r = tr->sample(t);
    CAPTURE(t);
    CHECK(r.angle_rad ==
          Approx(from_rad +
                 sign * D * (10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5)))
              .margin(1e-12));
    CHECK(r.velocity_rad_s ==
          Approx(sign * D / T * (30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)))
              .margin(1e-12));
    CHECK(r.acceleration_rad_s2 ==
          Approx(sign * D / (T * T) * (60 * u - 180 * u * u + 120 * std::pow(u, 3))).margin(1e-12));
  };
  for (double cycle : {0.0, 16.0}) {
    for (double t : {0.3, 1.0, 2.0, 3.1, 3.9}) expect(cycle + t, 60 * kDeg, 1.0, cycle);
    for (double t : {9.2, 10.0, 11.0, 12.7}) expect(cycle + t, 110 * kDeg, -1.0, cycle + 9.0);
    for (double t : {4.5, 6.0, 8.9, 13.5, 15.0}) {  // holding or resting: at rest
      CAPTURE(cycle + t);
      CHECK(tr->sample(cycle + t).velocity_rad_s == Approx(0).margin(1e-12));
      CHECK(tr->sample(cycle + t).acceleration_rad_s2 == Approx(0).margin(1e-12));
    }
  }
  // Peak speed 15/8 D/T at mid-ramp, peak acceleration 10/sqrt(3) D/T^2 at tau = 1/2 -+ sqrt(3)/6.
  CHECK(tr->sample(2.0).velocity_rad_s == Approx(1.875 * D / T));
  CHECK(tr->sample(T * (0.5 - std::sqrt(3.0) / 6)).acceleration_rad_s2 ==
        Approx(10 / std::sqrt(3.0) * D / (T * T)));
  // Differences agree with the derivatives across every phase boundary (0, 4, 9, 13, 16 s).
  checkDerivatives(*tr, 0.01, 31.9);
}

TEST_CASE("CSV samples: clamped cubic spline", "[trajectory]") {
  TrajectorySpec s;
  s.type = TrajectoryType::Csv;
  for (int i = 0; i <= 50; ++i) {
    const double t = i * 0.1;
    s.samples.push_back({t, (60 + 20 * std::sin(t)) * kDeg});
  }
  const auto tr = makeTrajectory(s);
  for (const auto& row : s.samples)
    CHECK(tr->sample(row[0]).angle_rad == Approx(row[1]).margin(1e-12));
  // Between samples the spline is close to the underlying smooth signal.
  CHECK(tr->sample(2.35).angle_rad == Approx((60 + 20 * std::sin(2.35)) * kDeg).margin(2e-4));
  CHECK(tr->sample(0).velocity_rad_s == Approx(0).margin(1e-12));  // clamped ends
  CHECK(tr->sample(5).velocity_rad_s == Approx(0).margin(1e-12));
  CHECK(tr->sample(7).angle_rad == Approx(s.samples.back()[1]));  // at rest after the data
  checkDerivatives(*tr, 0.05, 4.95);
  s.samples = {{0.0, 0.5}, {1.0, 1.0}};
  const auto two = makeTrajectory(s);
  CHECK(two->sample(0.5).angle_rad == Approx(0.75));
  checkDerivatives(*two, 0.01, 0.99);
}

TEST_CASE("Limit checks name the time and the bound", "[trajectory]") {
  const MotionLimits limits;  // 180 deg/s, 1000 deg/s^2
  CHECK(checkLimits(*makeTrajectory(TrajectorySpec{}), limits, 20, 1e-3).empty());

  TrajectorySpec fast;
  fast.frequency_Hz = 1.5;  // 30 deg x 2 pi 1.5 = 283 deg/s
  auto v = checkLimits(*makeTrajectory(fast), limits, 20, 1e-3);
  REQUIRE(v.size() == 2);
  CHECK_THAT(v[0].message,
             Catch::StartsWith("velocity 282.7 deg/s exceeds the 180 deg/s limit at t = 0.000 s"));
  CHECK(v[0].t_s == 0.0);
  CHECK_THAT(v[1].message,
             Catch::Contains("acceleration") && Catch::Contains("exceeds the 1000 deg/s^2 limit"));

  TrajectorySpec high;
  high.offset_deg = 100;  // 70 to 130 deg
  v = checkLimits(*makeTrajectory(high), limits, 20, 1e-3);
  REQUIRE(v.size() == 1);
  // First crossing: 100 + 30 sin(2 pi 0.16 t) = 120 at t = asin(2/3) / (2 pi 0.16) = 0.7258 s.
  CHECK(v[0].message ==
        "angle 130.00 deg is above the 120 deg limit at t = 1.562 s (first broken at t = 0.726 s)");
  CHECK(v[0].t_s == Approx(std::asin(2.0 / 3.0) / (2 * M_PI * 0.16)).margin(1e-3));
  // findViolations marks every offending sample for the designer's preview.
  const auto marks = findViolations(*makeTrajectory(high), limits, 20, 1e-3, 100000);
  CHECK(marks.size() > 100);
  for (const auto& m : marks) {
    const double a = makeTrajectory(high)->sample(m.t_s).angle_rad / kDeg;
    REQUIRE(a > 120.0);
  }
  // Limits of the profile apply (small-elderly: 90 deg/s).
  MotionLimits strict{20.0, 1000.0};
  v = checkLimits(*makeTrajectory(TrajectorySpec{}), strict, 20, 1e-3);
  REQUIRE(v.size() == 1);
  CHECK_THAT(v[0].message, Catch::Contains("exceeds the 20 deg/s limit"));
}

TEST_CASE("Limit checks cannot miss a peak between grid samples", "[trajectory]") {
  // A 0.4 ms jump of 1 deg after 5000 s of rest: the uniform grid (capped at 2e6 samples, here
  // every 2.5 ms) steps over it; the minimum-jerk peak times are checked exactly.
  TrajectorySpec s;
  s.type = TrajectoryType::Waypoints;
  s.waypoints = {{0, 60}, {5000, 60}, {5000.0004, 61}, {5001, 61}};
  const auto v = checkLimits(*makeTrajectory(s), MotionLimits{}, 1e9, 1e-3);
  REQUIRE(v.size() == 2);
  CHECK_THAT(
      v[0].message,
      Catch::StartsWith("velocity 4687.5 deg/s exceeds the 180 deg/s limit at t = 5000.000 s"));
  CHECK_THAT(v[1].message, Catch::Contains("acceleration"));
  // A recorded CSV with a narrow spike between long gaps: the C2 spline rings far outside the
  // data between the samples (its turning points are checked), so the file is refused.
  TrajectorySpec c;
  c.type = TrajectoryType::Csv;
  c.samples = {{0, 1.0}, {1000, 1.0}, {1000.01, 2.1}, {1000.02, 1.0}, {2000, 1.0}};
  const auto w = checkLimits(*makeTrajectory(c), MotionLimits{}, 1e9, 1e-3);
  REQUIRE(w.size() >= 2);
  CHECK_THAT(w[0].message,
             Catch::StartsWith("angle -") && Catch::Contains("is below the 0 deg limit"));
  CHECK_THAT(w[1].message, Catch::Contains("is above the 120 deg limit"));
}
