// Start-up as a device does it (docs/model.md §9.2): the minimum-jerk approach against its
// closed form and an independent linear solve, the C2 junction with the exercise, the run from
// the rest angle (the issue's acceptance figure), the verdict judged from the end of the
// approach, the checks and the files.
#include "engine/model/approach.h"

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>

#include "../support/test_paths.h"
#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "test_support.h"

using namespace kjosim;
using Catch::Matchers::Contains;

namespace {
constexpr double kDeg = M_PI / 180.0;

Scenario approachScenario() {
  Scenario sc = test::defaultScenario();
  sc.run.start = StartMode::Approach;
  return sc;
}

std::string problemsText(const FieldProblems& problems) {
  std::string text;
  for (const auto& p : problems) text += p.str() + "\n";
  return text;
}
}  // namespace

TEST_CASE("Rest to rest: the classic minimum-jerk closed form", "[approach]") {
  // q = a + d (10 x^3 - 15 x^4 + 6 x^5), x = t / T (Flash & Hogan 1985), and its derivatives.
  const double a = 90.0 * kDeg, b = 30.0 * kDeg, T = 2.5, d = b - a;
  const MinimumJerkApproach q(a, Reference{b, 0.0, 0.0}, T);
  for (double x : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
    const Reference r = q.sample(x * T);
    const double x2 = x * x, x3 = x2 * x;
    // Tolerances: a few ulps of the values (|q| < 2 rad, |q'| < 1 rad/s, |q''| < 2 rad/s^2).
    CHECK(r.angle_rad == Approx(a + d * x3 * (10.0 - 15.0 * x + 6.0 * x2)).margin(1e-14));
    CHECK(r.velocity_rad_s ==
          Approx(d / T * (30.0 * x2 - 60.0 * x3 + 30.0 * x2 * x2)).margin(1e-14));
    CHECK(r.acceleration_rad_s2 ==
          Approx(d / (T * T) * (60.0 * x - 180.0 * x2 + 120.0 * x3)).margin(1e-14));
  }
  // The peak speed 1.875 |d| / T at mid-time, the peak acceleration 10/sqrt(3) |d| / T^2 at
  // x = 1/2 -+ sqrt(3)/6: both are among the critical times.
  std::vector<double> times;
  q.criticalTimes(times);
  double vmax = 0.0, amax = 0.0;
  for (double t : times) {
    vmax = std::max(vmax, std::fabs(q.sample(t).velocity_rad_s));
    amax = std::max(amax, std::fabs(q.sample(t).acceleration_rad_s2));
  }
  CHECK(vmax == Approx(1.875 * std::fabs(d) / T).epsilon(1e-12));
  CHECK(amax == Approx(10.0 / std::sqrt(3.0) * std::fabs(d) / (T * T)).epsilon(1e-12));
}

TEST_CASE("Moving end: the quintic meets the exercise's angle, velocity and acceleration",
          "[approach]") {
  // Independent expectation: the quintic through the six end conditions, solved as a 6x6
  // linear system in t (not the normalised closed form of approach.cpp).
  const double from = 90.0 * kDeg, T = 3.0;
  const Reference to{45.0 * kDeg, 30.0 * kDeg, -40.0 * kDeg};
  const MinimumJerkApproach q(from, to, T);
  Eigen::Matrix<double, 6, 6> M;
  Eigen::Matrix<double, 6, 1> rhs;
  for (int k = 0; k < 6; ++k) {
    M(0, k) = k == 0 ? 1.0 : 0.0;
    M(1, k) = k == 1 ? 1.0 : 0.0;
    M(2, k) = k == 2 ? 2.0 : 0.0;
    M(3, k) = std::pow(T, k);
    M(4, k) = k >= 1 ? k * std::pow(T, k - 1) : 0.0;
    M(5, k) = k >= 2 ? k * (k - 1) * std::pow(T, k - 2) : 0.0;
  }
  rhs << from, 0.0, 0.0, to.angle_rad, to.velocity_rad_s, to.acceleration_rad_s2;
  const Eigen::Matrix<double, 6, 1> c = M.fullPivLu().solve(rhs);
  for (double t : {0.0, 0.4, 1.1, 1.5, 2.2, 2.9, 3.0}) {
    double p = 0.0, v = 0.0, acc = 0.0;
    for (int k = 0; k < 6; ++k) {
      p += c(k) * std::pow(t, k);
      if (k >= 1) v += k * c(k) * std::pow(t, k - 1);
      if (k >= 2) acc += k * (k - 1) * c(k) * std::pow(t, k - 2);
    }
    const Reference r = q.sample(t);
    // The LU solve loses a few digits on a matrix with entries up to T^5 = 243: 1e-11.
    CHECK(r.angle_rad == Approx(p).margin(1e-11));
    CHECK(r.velocity_rad_s == Approx(v).margin(1e-11));
    CHECK(r.acceleration_rad_s2 == Approx(acc).margin(1e-11));
  }
  // Its extremes are among the critical times: none of 30001 uniform samples exceeds them.
  std::vector<double> times;
  q.criticalTimes(times);
  double vmax = 0.0, amax = 0.0, vscan = 0.0, ascan = 0.0;
  for (double t : times) {
    vmax = std::max(vmax, std::fabs(q.sample(t).velocity_rad_s));
    amax = std::max(amax, std::fabs(q.sample(t).acceleration_rad_s2));
  }
  for (int i = 0; i <= 30000; ++i) {
    const Reference r = q.sample(T * i / 30000.0);
    vscan = std::max(vscan, std::fabs(r.velocity_rad_s));
    ascan = std::max(ascan, std::fabs(r.acceleration_rad_s2));
  }
  CHECK(vmax >= vscan * (1.0 - 1e-12));
  CHECK(amax >= ascan * (1.0 - 1e-12));
}

TEST_CASE("The junction with the paper sinusoid is C2", "[approach]") {
  const Scenario sc = approachScenario();
  const double T = sc.run.approach_s;
  const auto run = makeRunTrajectory(sc, 90.0 * kDeg);
  const auto exercise = makeTrajectory(sc.trajectory);
  // The exercise starts moving: 30 deg amplitude x 2 pi 0.16 Hz = 30.2 deg/s at 45 deg.
  const Reference start = exercise->sample(0.0);
  REQUIRE(start.velocity_rad_s == Approx(30.0 * kDeg * 2.0 * M_PI * 0.16));
  CHECK(run->sample(0.0).angle_rad == Approx(90.0 * kDeg));
  CHECK(run->sample(0.0).velocity_rad_s == 0.0);
  CHECK(run->sample(0.0).acceleration_rad_s2 == 0.0);
  // Left and right limits at T: equal within the change over eps of a C2 function with a
  // bounded jerk (|jerk| < 10 rad/s^3 here, so eps * 10 = 1e-8 at eps = 1e-9 s).
  const double eps = 1e-9;
  const Reference left = run->sample(T - eps), right = run->sample(T), later = run->sample(T + eps);
  CHECK(left.angle_rad == Approx(start.angle_rad).margin(1e-8));
  CHECK(left.velocity_rad_s == Approx(start.velocity_rad_s).margin(1e-8));
  CHECK(left.acceleration_rad_s2 == Approx(start.acceleration_rad_s2).margin(1e-8));
  CHECK(right.angle_rad == start.angle_rad);
  CHECK(later.velocity_rad_s == Approx(right.velocity_rad_s).margin(1e-8));
  // After the junction: the exercise shifted by T.
  CHECK(run->sample(T + 1.234).angle_rad == exercise->sample(1.234).angle_rad);
  CHECK_FALSE(run->periodic());
  CHECK(run->span_s() == Approx(T + 1.0 / 0.16));
}

TEST_CASE("Acceptance: the default exercise from rest, no saturation, |i| <= 0.5 i_max in 3 s",
          "[approach]") {
  const Scenario sc = approachScenario();
  const double i_max = sc.profile.drive.i_max_A;
  double peak_A = 0.0, first_theta = -1.0;
  long long saturated = 0;
  const RunMetrics m = test::runWith(sc, [&](const Sample& s) {
    if (first_theta < 0.0) first_theta = s.theta_rad;
    if (s.t_s <= 3.0) {
      peak_A = std::max(peak_A, std::fabs(s.current_A));
      saturated += s.saturated ? 1 : 0;
    }
  });
  CHECK(first_theta == Approx(90.0 * kDeg));  // the knee starts at the rest angle
  CHECK(saturated == 0);
  CHECK(peak_A <= 0.5 * i_max);
  INFO("peak |current| in the first 3 s: " << peak_A << " A of " << i_max << " A");
  CHECK(m.saturation_time_s == 0.0);
  // The paper's start saturates (e(0) = 45 deg): the approach is what removes it.
  Scenario paper = test::defaultScenario();
  paper.run.duration_s = 3.0;
  CHECK(runToEnd(paper).saturation_time_s > 0.0);
}

TEST_CASE("The verdict judges from the end of the approach, and says so", "[approach]") {
  Scenario sc = approachScenario();
  sc.run.duration_s = 6.0;
  sc.run.approach_s = 2.5;
  sc.profile.clinical.startup_s = 0.5;       // unused with the approach
  sc.profile.clinical.max_error_deg = 0.01;  // low enough to be broken: its time is the first
  double first_above_s = -1.0, max_before_s = 0.0;
  const RunMetrics m = test::runWith(sc, [&](const Sample& s) {
    if (s.t_s < 2.5) max_before_s = std::max(max_before_s, std::fabs(s.error_rad));
    if (s.t_s >= 2.5 && first_above_s < 0.0 && std::fabs(s.error_rad) > 0.01 * kDeg)
      first_above_s = s.t_s;
  });
  REQUIRE(max_before_s > 0.01 * kDeg);  // the approach broke the limit too, and is not judged
  CHECK(m.verdict.startup_end_s == 2.5);
  CHECK(m.verdict.startup_is_approach);
  const auto error = std::find_if(m.verdict.reasons.begin(), m.verdict.reasons.end(),
                                  [](const VerdictReason& r) { return r.what == "error"; });
  REQUIRE(error != m.verdict.reasons.end());
  CHECK(error->t_s == Approx(first_above_s).margin(1e-12));
  CHECK_THAT(error->text, Contains("after the approach (2.5 s)"));
  CHECK_THAT(m.verdict.summary, Contains("After the approach (from 2.500 s)"));
  const std::string json = metricsToJson(m, 0.0);
  CHECK_THAT(json, Contains("\"start\":\"approach\",\"judged_from_s\":2.5"));
  // A paper start keeps the profile's start-up and prints no start-up keys.
  Scenario paper = test::defaultScenario();
  paper.run.duration_s = 3.0;
  const RunMetrics pm = runToEnd(paper);
  CHECK(pm.verdict.startup_end_s == paper.profile.clinical.startup_s);
  CHECK_FALSE(pm.verdict.startup_is_approach);
  CHECK_THAT(metricsToJson(pm, 0.0), !Contains("judged_from_s"));
  // A run that ends inside the approach is not judged, in the approach's words.
  sc.run.duration_s = 1.0;
  CHECK_THAT(runToEnd(sc).verdict.summary, Contains("Ended within the approach (2.5 s)"));
}

TEST_CASE("Bad start-up values are refused with the field and the rule", "[approach]") {
  Scenario sc = approachScenario();
  sc.profile.patient.rest_angle_deg = 130.0;
  CHECK_THAT(problemsText(checkScenario(sc)),
             Contains("profile.patient.rest_angle_deg: must be >= 0 and <= 120 deg (got 130)"));
  sc = approachScenario();
  sc.run.approach_s = 0.0;
  CHECK_THAT(problemsText(checkScenario(sc)),
             Contains("run.approach_s: must be > 0 and <= 600 s (got 0)"));
  // Too short for the profile's limits: 45 deg in 0.2 s asks ~450 deg/s of a 180 deg/s limit.
  sc.run.approach_s = 0.2;
  const std::string text = problemsText(checkScenario(sc));
  CHECK_THAT(text, Contains("run.approach_s: the approach from the 90 deg rest angle breaks a "
                            "limit (lengthen it): velocity"));
  CHECK_THAT(text, Contains("deg/s limit"));
  CHECK_THAT(text, Contains("(got 0.2)"));
  CHECK_THROWS_AS(Simulation(sc), std::invalid_argument);
  // A paper start does not look at the approach (nor the rest angle's use).
  sc.run.start = StartMode::Paper;
  CHECK(checkScenario(sc).empty());
  // In a file: a misspelt start and a misspelt key are named.
  Problems problems;
  const std::string session = R"({"kind": "session", "version": 1, "profile": "reference-adult",
    "trajectory": {"type": "sinusoid"}, "run": {"start": "aproach"}})";
  CHECK_FALSE(parseSession(session, "s.json", ProfileDirs{kjosim::test::bundledProfilesDir(), ""},
                           problems));
  REQUIRE_FALSE(problems.empty());
  CHECK_THAT(problems.front().str(), Contains("run.start"));
  CHECK_THAT(problems.front().str(), Contains("approach"));
  problems.clear();
  const std::string typo = R"({"kind": "session", "version": 1, "profile": "reference-adult",
    "trajectory": {"type": "sinusoid"}, "run": {"aproach_s": 4}})";
  CHECK_FALSE(
      parseSession(typo, "s.json", ProfileDirs{kjosim::test::bundledProfilesDir(), ""}, problems));
  REQUIRE_FALSE(problems.empty());
  CHECK_THAT(problems.front().str(), Contains("did you mean \"approach_s\""));
  // --set style: the numeric setter finds the run's and the profile's fields by key.
  RunSettings run;
  CHECK(setNumberField(run, "approach_s", 4.5).empty());
  CHECK(run.approach_s == 4.5);
  Profile profile = test::referenceAdult();
  CHECK(setNumberField(profile, "rest_angle_deg", 200.0) ==
        "must be >= 0 and <= 120 deg (got 200)");
}

TEST_CASE("Session files keep start, approach_s and the rest angle", "[approach]") {
  Scenario sc = approachScenario();
  sc.run.approach_s = 4.25;
  sc.profile.patient.rest_angle_deg = 80.0;
  const std::string text = sessionToJson(sc);
  CHECK_THAT(text, Contains("\"start\": \"approach\""));
  Problems problems;
  const auto back =
      parseSession(text, "s.json", ProfileDirs{kjosim::test::bundledProfilesDir(), ""}, problems);
  REQUIRE(problems.empty());
  REQUIRE(back);
  CHECK(back->run.start == StartMode::Approach);
  CHECK(back->run.approach_s == 4.25);
  CHECK(back->profile.patient.rest_angle_deg == 80.0);
  CHECK(sessionToJson(*back) == text);
  // A file without the fields (every file written before them) starts the paper's way at 90 deg.
  const auto old =
      parseSession(R"({"kind": "session", "version": 1, "profile": "reference-adult",
                                "trajectory": {"type": "sinusoid"}})",
                   "s.json", ProfileDirs{kjosim::test::bundledProfilesDir(), ""}, problems);
  REQUIRE(old);
  CHECK(old->run.start == StartMode::Paper);
  CHECK(old->profile.patient.rest_angle_deg == 90.0);
}

TEST_CASE("Every bundled exercise on every bundled profile: no saturation in the approach",
          "[approach]") {
  namespace fs = std::filesystem;
  const std::string dir = kjosim::test::bundledProfilesDir();
  int pairs = 0;
  for (const auto& pf : fs::directory_iterator(dir)) {
    if (pf.path().extension() != ".json") continue;
    Problems problems;
    const auto profile = loadProfile(pf.path().string(), problems);
    REQUIRE(profile);
    for (const auto& tf : fs::directory_iterator(dir + "/trajectories")) {
      if (tf.path().extension() != ".json") continue;
      const auto spec = loadTrajectory(tf.path().string(), problems);
      REQUIRE(spec);
      Scenario sc;
      sc.profile = *profile;
      sc.trajectory = *spec;
      sc.run.start = StartMode::Approach;
      sc.run.duration_s = sc.run.approach_s + 1.0;
      INFO(pf.path().filename().string() << " x " << tf.path().filename().string());
      REQUIRE(problemsText(checkScenario(sc)).empty());
      long long saturated = 0;
      test::runWith(sc, [&](const Sample& s) {
        if (s.t_s < sc.run.approach_s) saturated += s.saturated ? 1 : 0;
      });
      ++pairs;
      const double distance_deg = makeTrajectory(sc.trajectory)->sample(0.0).angle_rad / kDeg -
                                  profile->patient.rest_angle_deg;
      if (pf.path().stem() != "paediatric" || std::fabs(distance_deg) > 1e-9) {
        CHECK(saturated == 0);
        continue;
      }
      // The one exception: the paediatric plant under the paper's law, held still at 90 deg (the
      // seated extension starts at the rest angle, so its approach is a 3 s hold). The law's
      // own limit cycle at standstill, not the approach: a paper start holding the same angle
      // saturates as much.
      CHECK(saturated > 0);
      Scenario hold = sc;
      hold.run.start = StartMode::Paper;
      hold.run.theta0_deg = 90.0;
      hold.trajectory.waypoints = {{0.0, 90.0}, {5.0, 90.0}};
      hold.trajectory.repeat = false;
      hold.run.duration_s = sc.run.approach_s;
      long long hold_saturated = 0;
      test::runWith(hold, [&](const Sample& s) {
        if (s.t_s < sc.run.approach_s) hold_saturated += s.saturated ? 1 : 0;
      });
      CHECK(hold_saturated == saturated);
    }
  }
  CHECK(pairs == 6 * 6);
}
