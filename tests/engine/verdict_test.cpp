// The run verdict (verdict.h) on hand-built runs whose breaches and their times are known, and
// the Lemma 1 bound evaluated from the surface the controller drives (simulator.h).
#include "engine/model/verdict.h"

#include <cmath>
#include <functional>

#include "../support/test_paths.h"
#include "engine/io/io.h"
#include "test_support.h"

using namespace kjosim;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kStep_s = 1e-3;
constexpr double kIMax_A = 8.0;

struct Row {
  double error_deg = 1.0;
  double current_A = 1.0;
  bool saturated = false;
  bool stop_contact = false;
  double theta_deg = 45.0;
};

/// Feeds rows t = 0, h, ..., duration_s (as the simulator does) from row(t) to a judge.
VerdictJudge run(double duration_s, const std::function<Row(double)>& row,
                 const ClinicalLimits& limits = {}) {
  VerdictJudge judge(limits, kIMax_A, kStep_s);
  const long long n = std::llround(duration_s / kStep_s);
  for (long long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / 1000.0;
    const Row r = row(t);
    judge.add(t, r.theta_deg * kDeg, r.error_deg * kDeg, r.current_A, r.saturated, r.stop_contact);
  }
  return judge;
}

const VerdictReason* reason(const Verdict& v, const std::string& what) {
  for (const auto& r : v.reasons)
    if (r.what == what) return &r;
  return nullptr;
}

/// The start every run of the paper's scenario has: 45 deg off, current at the limit.
Row startUp(double t) {
  Row r;
  if (t < 0.5) {
    r.error_deg = 45.0 * (1.0 - 2.0 * t);
    r.current_A = kIMax_A;
    r.saturated = true;
  }
  return r;
}
}  // namespace

TEST_CASE("A run within every limit after start-up is OK, its start-up transient not counted",
          "[verdict]") {
  const Verdict v = run(20.0, startUp).verdict(true);
  CHECK(v.level == VerdictLevel::Ok);
  CHECK(v.reasons.empty());
  CHECK(v.final);
  CHECK(verdictToken(v.level) == "ok");
  // The summary says what was measured, from when.
  CHECK_THAT(v.summary, Catch::StartsWith("After start-up (from 2.000 s)"));
  CHECK_THAT(v.summary, Catch::Contains("max |error| 1.0\xC2\xB0 (limit 5\xC2\xB0)"));
  CHECK_THAT(v.summary, Catch::Contains("peak current 1.00 A (limit 6.4 A)"));
}

TEST_CASE("Tracking error: slightly over the limit is caution, far over is not OK, with times",
          "[verdict]") {
  SECTION("6 deg from 5.0 s to 5.5 s: caution") {
    const Verdict v = run(20.0, [](double t) {
                        Row r = startUp(t);
                        if (t >= 5.0 && t < 5.5) r.error_deg = t < 5.2 ? 5.5 : 6.0;
                        return r;
                      }).verdict(true);
    CHECK(v.level == VerdictLevel::Caution);
    REQUIRE(v.reasons.size() == 1);
    const VerdictReason& r = v.reasons.front();
    CHECK(r.what == "error");
    CHECK(r.level == VerdictLevel::Caution);
    CHECK(r.t_s == Approx(5.0));
    CHECK_THAT(r.text, Catch::Contains("first at 5.000 s"));
    CHECK_THAT(r.text, Catch::Contains("up to 6.0\xC2\xB0 at 5.200 s"));
    CHECK_THAT(r.text, Catch::Contains("0.500 s above the limit in all"));
  }
  SECTION("10 deg at 7.25 s: not OK") {
    const Verdict v = run(20.0, [](double t) {
                        Row r = startUp(t);
                        if (t >= 7.25 && t < 7.3) r.error_deg = 10.0;
                        return r;
                      }).verdict(true);
    CHECK(v.level == VerdictLevel::NotOk);
    REQUIRE(reason(v, "error"));
    CHECK(reason(v, "error")->t_s == Approx(7.25));
    CHECK_THAT(reason(v, "error")->text, Catch::Contains("7.250 s"));
  }
  SECTION("the caution margin is a limit of the profile too") {
    ClinicalLimits strict;
    strict.caution_margin_percent = 0.0;
    const Verdict v = run(
                          10.0,
                          [](double t) {
                            Row r = startUp(t);
                            if (t >= 5.0 && t < 5.5) r.error_deg = 5.5;
                            return r;
                          },
                          strict)
                          .verdict(true);
    CHECK(v.level == VerdictLevel::NotOk);
  }
}

TEST_CASE("Motor current: above 80 % of i_max, and time at the limit", "[verdict]") {
  SECTION("7 A (88 %) from 3.1 s: caution") {
    // Held from then on: one step of 6 A, not a chattering burst.
    const Verdict v = run(10.0, [](double t) {
                        Row r = startUp(t);
                        if (t >= 3.1) r.current_A = 7.0;
                        return r;
                      }).verdict(true);
    CHECK(v.level == VerdictLevel::Caution);
    REQUIRE(v.reasons.size() == 1);
    CHECK(v.reasons[0].what == "current");
    CHECK(v.reasons[0].t_s == Approx(3.1));
    CHECK_THAT(v.reasons[0].text, Catch::Contains("above 80 % of its 8 A limit (6.4 A)"));
    CHECK_THAT(v.reasons[0].text, Catch::Contains("up to 7.00 A at 3.100 s"));
  }
  SECTION("at the 8 A limit for 0.34 s from 2.41 s: not OK, said as the issue asks") {
    const Verdict v = run(10.0, [](double t) {
                        Row r = startUp(t);
                        if (t >= 2.41 - 1e-9 && t < 2.75 - 1e-9) {
                          r.current_A = 8.0;
                          r.saturated = true;
                        }
                        return r;
                      }).verdict(true);
    CHECK(v.level == VerdictLevel::NotOk);
    const VerdictReason* r = reason(v, "current_limit");
    REQUIRE(r);
    CHECK(r->level == VerdictLevel::NotOk);
    CHECK(r->t_s == Approx(2.41));
    CHECK_THAT(r->text, Catch::StartsWith("Motor current at its 8 A limit for 0.340 s after "
                                          "start-up (2 s) (first at 2.410 s, once"));
    // The peak at the limit is 125 % of the 6.4 A limit: within the 50 % margin, caution.
    REQUIRE(reason(v, "current"));
    CHECK(reason(v, "current")->level == VerdictLevel::Caution);
    // Not OK reasons come first.
    CHECK(v.reasons.front().level == VerdictLevel::NotOk);
  }
  SECTION("a brush of 20 ms at the limit, three times: caution") {
    const Verdict v = run(10.0, [](double t) {
                        Row r = startUp(t);
                        for (double start : {4.0, 5.0, 6.0})
                          if (t >= start - 1e-9 && t < start + 0.007 - 1e-9) {
                            r.current_A = -8.0;
                            r.saturated = true;
                          }
                        return r;
                      }).verdict(true);
    CHECK(v.level == VerdictLevel::Caution);
    REQUIRE(reason(v, "current_limit"));
    CHECK(reason(v, "current_limit")->t_s == Approx(4.0));
    CHECK_THAT(reason(v, "current_limit")->text, Catch::Contains("for 0.021 s"));
    CHECK_THAT(reason(v, "current_limit")->text, Catch::Contains("3 times"));
  }
}

TEST_CASE("Chattering: the issue's +-5 A switching for 1.5 s is not OK, with the second it began",
          "[verdict]") {
  const Verdict v = run(20.0, [](double t) {
                      Row r = startUp(t);
                      if (t >= 3.2 && t < 4.7) r.current_A = (std::llround(t * 1000) % 2) ? 5 : -5;
                      return r;
                    }).verdict(true);
  CHECK(v.level == VerdictLevel::NotOk);
  REQUIRE(v.reasons.size() == 1);  // 5 A is 62 % of i_max: no current reason
  const VerdictReason& r = v.reasons[0];
  CHECK(r.what == "chattering");
  // 1500 switches of 10 A (plus the steps in and out) over the 18 s after start-up.
  CHECK_THAT(r.text, Catch::StartsWith("Current chattering 833 A/s after start-up"));
  CHECK(r.t_s == Approx(3.0));  // the whole second [3 s, 4 s) after start-up at 2 s
  CHECK_THAT(r.text, Catch::Contains("first above it in the second from 3.000 s"));
  // [3 s, 4 s): the step in (6 A) and 800 switches of 10 A.
  CHECK_THAT(r.text, Catch::Contains("worst 8006 A/s in the second from 3.000 s"));
}

TEST_CASE("Chattering: the first whole second above the limit is the one with rate > the limit",
          "[verdict]") {
  // Limit 5 A/s (the default), start-up 2 s, rows every 1 ms to 10 s: the windows are the
  // seconds [2 + w, 3 + w), each holding the pairs whose first row lies in it, and a window's
  // rate is its sum |di| over the 1.000 s its pairs cover. The current is 1 A but for one-row
  // spikes (up and back: twice the spike's height of variation, both pairs in the spike's
  // window), so each window's rate is exact in binary: no rounding at any comparison.
  auto spikes = [](long long first_ms, int count, double height_A) {
    return [=](long long k) {
      return k >= first_ms && k < first_ms + 10 * count && (k - first_ms) % 10 == 5 ? height_A
                                                                                    : 0.0;
    };
  };
  auto judged = [](const std::vector<std::function<double(long long)>>& parts) {
    return run(10.0,
               [&](double t) {
                 Row r = startUp(t);
                 const long long k = std::llround(t * 1000);
                 for (const auto& part : parts) r.current_A += part(k);
                 return r;
               })
        .verdict(true);
  };
  SECTION("6 A/s in [3 s, 4 s) is the first, though far below the worst second's 90 A/s") {
    // [3, 4): 3 spikes of 1 A = 6 A/s, above 5 but under twice it; [5, 6): 45 spikes = 90 A/s.
    // Whole run: (6 + 90) A over the 8 s after start-up = 12.0 A/s, above the limit.
    const Verdict v = judged({spikes(3000, 3, 1.0), spikes(5000, 45, 1.0)});
    REQUIRE(v.reasons.size() == 1);
    const VerdictReason& r = v.reasons[0];
    CHECK(r.what == "chattering");
    CHECK(r.level == VerdictLevel::NotOk);  // 12 A/s is beyond 5 A/s x 1.5
    CHECK(r.t_s == 3.0);
    CHECK_THAT(r.text, Catch::StartsWith("Current chattering 12.0 A/s after start-up"));
    CHECK_THAT(r.text, Catch::Contains("(first above it in the second from 3.000 s; worst "
                                       "90.0 A/s in the second from 5.000 s)"));
  }
  SECTION("a second at exactly the limit is not above it: the next one, at 6 A/s, is first") {
    // [3, 4): 5 spikes of 0.5 A = 5 A/s exactly; [4, 5): 6 A/s; [5, 6): 90 A/s.
    const Verdict v = judged({spikes(3000, 5, 0.5), spikes(4000, 3, 1.0), spikes(5000, 45, 1.0)});
    REQUIRE(v.reasons.size() == 1);
    CHECK(v.reasons[0].what == "chattering");
    CHECK(v.reasons[0].t_s == 4.0);
    CHECK_THAT(v.reasons[0].text, Catch::Contains("first above it in the second from 4.000 s"));
  }
}

TEST_CASE("Stop contact anywhere in the run and an abort are not OK", "[verdict]") {
  SECTION("the knee at the 0 deg stop at 1.2 s (inside start-up: still counted)") {
    const Verdict v = run(10.0, [](double t) {
                        Row r = startUp(t);
                        if (t >= 1.2 && t < 1.25) {
                          r.stop_contact = true;
                          r.theta_deg = -0.5;
                        }
                        return r;
                      }).verdict(true);
    CHECK(v.level == VerdictLevel::NotOk);
    REQUIRE(v.reasons.size() == 1);
    CHECK(v.reasons[0].t_s == Approx(1.2));
    CHECK(v.reasons[0].text ==
          "Knee against the full-extension stop (0\xC2\xB0) at 1.200 s (once, 0.050 s at a stop "
          "in all)");
  }
  SECTION("the flexion stop, allowed for 0.1 s: 0.05 s is fine") {
    ClinicalLimits limits;
    limits.max_stop_contact_s = 0.1;
    const auto row = [](double t) {
      Row r = startUp(t);
      if (t >= 6.0 && t < 6.05) {
        r.stop_contact = true;
        r.theta_deg = 121.0;
      }
      return r;
    };
    CHECK(run(10.0, row, limits).verdict(true).level == VerdictLevel::Ok);
    CHECK_THAT(run(10.0, row).verdict(true).reasons.at(0).text,
               Catch::Contains("flexion stop (120\xC2\xB0) at 6.000 s"));
  }
  SECTION("abort") {
    VerdictJudge judge = run(3.5, startUp);
    judge.abort(3.5, {"the simulation diverged (%1 = %2, beyond +-%3)",
                      {textArg("theta_rad"), numberArg(11.0, NumberStyle::Shortest, 0),
                       numberArg(10.0, NumberStyle::Shortest, 0)}});
    const Verdict v = judge.verdict(true);
    CHECK(v.level == VerdictLevel::NotOk);
    CHECK(v.reasons.at(0).text ==
          "Run aborted at 3.500 s: the simulation diverged (theta_rad = 11, beyond +-10)");
  }
  SECTION("emergency stop: not OK for a fixed run, caution for a continuous session") {
    const Verdict ok = run(5.0, startUp).verdict(true);
    const Verdict fixed = withEmergencyStop(ok, 4.25, false);
    CHECK(fixed.level == VerdictLevel::NotOk);
    CHECK(fixed.reasons.at(0).t_s == 4.25);
    CHECK(fixed.reasons.at(0).text ==
          "Emergency stop at 4.250 s: the motor current was cut to 0 A before the run's end");
    CHECK(withEmergencyStop(ok, 4.25, true).level == VerdictLevel::Caution);
  }
}

TEST_CASE("Live: the verdict so far; a run that ends inside start-up is not judged", "[verdict]") {
  const VerdictJudge judge = run(1.5, startUp);
  const Verdict live = judge.verdict(false);
  CHECK_FALSE(live.final);
  CHECK(live.level == VerdictLevel::Ok);
  CHECK(live.judged_until_s == Approx(1.5));
  CHECK_THAT(live.summary, Catch::Contains("Start-up"));
  const Verdict ended = judge.verdict(true);
  CHECK(ended.level == VerdictLevel::Caution);
  CHECK(ended.reasons.at(0).text ==
        "The run ended at 1.500 s, within the 2 s start-up: the tracking was not judged");
  // Live, a breach shows as soon as it happens.
  VerdictJudge during = run(6.0, [](double t) {
    Row r = startUp(t);
    if (t >= 5.0) r.error_deg = 12.0;
    return r;
  });
  const Verdict so_far = during.verdict(false);
  CHECK(so_far.level == VerdictLevel::NotOk);
  CHECK(so_far.reasons.at(0).t_s == Approx(5.0));
  CHECK_THAT(so_far.summary, Catch::StartsWith("So far"));
}

TEST_CASE("The limits are profile fields: defaults for old files, validated, editable",
          "[verdict]") {
  const Profile bundled = test::referenceAdult();  // a file without the new fields
  CHECK(bundled.clinical.max_error_deg == 5.0);
  CHECK(bundled.clinical.max_current_percent == 80.0);
  CHECK(bundled.clinical.startup_s == 2.0);
  Profile p = bundled;
  CHECK(setNumberField(p, "max_error_deg", 8.0).empty());
  CHECK(p.clinical.max_error_deg == 8.0);
  CHECK(setNumberField(p, "max_current_percent", 120.0) == "must be > 0 and <= 100 % (got 120)");
  p.clinical.startup_s = -1.0;
  const auto problems = checkFields(p);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].str() == "limits.startup_s: must be >= 0 and <= 600 s (got -1)");
  // Written and read back under "limits".
  p.clinical.startup_s = 3.5;
  const std::string text = profileToJson(p);
  CHECK_THAT(text, Catch::Contains("\"startup_s\": 3.5"));
  Problems read_problems;
  const auto back = parseProfile(text, "p.json", read_problems);
  INFO(text);
  REQUIRE(back);
  CHECK(back->clinical.startup_s == 3.5);
  CHECK(back->clinical.max_error_deg == 8.0);
}

TEST_CASE("A chattering burst within the average limit is a caution, with its second",
          "[verdict]") {
  const Verdict v = run(20.0, [](double t) {
                      Row r = startUp(t);
                      // 1000 steps of 0.02 A in [10 s, 11 s): 20 A/s there, 1.1 A/s on average.
                      if (t >= 10.0 - 1e-9 && t < 11.0 - 1e-9)
                        r.current_A = (std::llround(t * 1000) % 2) ? 1.02 : 1.0;
                      return r;
                    }).verdict(true);
  CHECK(v.level == VerdictLevel::Caution);
  REQUIRE(v.reasons.size() == 1);
  CHECK(v.reasons[0].what == "chattering_burst");
  CHECK(v.reasons[0].t_s == Approx(10.0));
  CHECK_THAT(v.reasons[0].text, Catch::Contains("20.0 A/s in the second from 10.00 s"));
  CHECK_THAT(v.reasons[0].text, Catch::Contains("1.1 A/s over the whole run after start-up"));
}

TEST_CASE("Simulation: the verdict is in the metrics, live and final", "[verdict]") {
  Scenario sc = test::defaultScenario();
  // The paper's default: within every limit on average, but chi(t) = 1/(1 + t^2) has decayed
  // by 19 s and the pseudo-sign chatters like the sign (35 A/s in the last second).
  const RunMetrics paper = runToEnd(sc);
  CHECK(paper.verdict.final);
  CHECK(paper.verdict.level == VerdictLevel::Caution);
  REQUIRE(paper.verdict.reasons.size() == 1);
  CHECK(paper.verdict.reasons[0].what == "chattering_burst");
  CHECK(paper.verdict.reasons[0].t_s == Approx(19.0));
  // A boundary layer that stays (sat) keeps the same run OK.
  sc.controller.switching = SwitchingFunction::Sat;
  const RunMetrics ok = runToEnd(sc);
  CHECK(ok.verdict.level == VerdictLevel::Ok);
  CHECK(ok.verdict.reasons.empty());
  sc.controller.switching = SwitchingFunction::Sign;  // paper Fig. 7: 82 A/s of chattering
  Simulation sim(sc);
  for (int n = 0; n < 1000; ++n) REQUIRE(sim.advance());
  CHECK_FALSE(sim.metrics().verdict.final);
  while (sim.advance()) {
  }
  const RunMetrics chatter = sim.metrics();
  CHECK(chatter.verdict.final);
  CHECK(chatter.verdict.level == VerdictLevel::NotOk);
  REQUIRE(reason(chatter.verdict, "chattering"));
  CHECK(reason(chatter.verdict, "chattering")->t_s >= 2.0);
  // Stricter limits in the profile turn the OK run to caution.
  Scenario strict = test::defaultScenario();
  strict.controller.switching = SwitchingFunction::Sat;
  strict.profile.clinical.max_error_deg = 3.0;
  const RunMetrics m = runToEnd(strict);
  CHECK(m.verdict.level == VerdictLevel::Caution);
  REQUIRE(reason(m.verdict, "error"));
  CHECK(reason(m.verdict, "error")->t_s >= 2.0);
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("Ts bound from the surface FFOASMC drives: s(h), checked against the closed form",
          "[verdict][ts_bound]") {
  const Scenario sc = test::defaultScenario();
  const ReachingTimeBound b = reachingTimeBound(sc);
  REQUIRE(b.bound_s);
  CHECK(b.t_start_s == kStep_s);
  // s(h) = e'(h) + k I^(1-beta)[g](h), g linear between g0 and g1 over [0, h]:
  //   I^(1-beta)[g](h) = g0 h^(1-beta)/Gamma(2-beta) + (g1 - g0) h^(1-beta)/Gamma(3-beta).
  Simulation sim(sc);
  REQUIRE(sim.advance());
  const Sample row0 = sim.sample();
  REQUIRE(sim.advance());
  const Sample row1 = sim.sample();
  const ControllerParams& cp = sc.controller;
  auto g = [&](double e) { return std::copysign(std::pow(std::fabs(e), cp.alpha), e); };
  const double gamma = 1.0 - cp.beta, hg = std::pow(kStep_s, gamma);
  const double integral = g(row0.error_rad) * hg / std::tgamma(2.0 - cp.beta) +
                          (g(row1.error_rad) - g(row0.error_rad)) * hg / std::tgamma(3.0 - cp.beta);
  const double s_h = (row1.omega_d_rad_s - row1.omega_rad_s) + cp.k * integral;
  CHECK(b.s_start == Approx(s_h).epsilon(1e-9));
  CHECK(b.s_start == Approx(1.521).margin(1e-3));  // docs/engine.md
  CHECK(*b.bound_s == Approx(kStep_s + reachingTimeBound(cp, s_h)).epsilon(1e-12));
  CHECK(*b.bound_s == Approx(4.7274).margin(1e-3));
  // s(0) = e'(0) alone would have promised less time than the controller needs to be given.
  CHECK(*b.bound_s > reachingTimeBound(cp, row0.surface_rad_s) + 0.2);
  CHECK_THAT(b.note, Catch::Contains("after the first control step"));
  CHECK_THAT(b.note, Catch::Contains("matched model"));
  // The metrics carry the same value and words.
  const RunMetrics m = sim.metrics();
  REQUIRE(m.ts_bound_s);
  CHECK(*m.ts_bound_s == *b.bound_s);
  CHECK(m.ts_bound_note == b.note);
}

TEST_CASE("Ts bound: an exercise that starts at rest from 90 deg off is no longer 0 s",
          "[verdict][ts_bound]") {
  Scenario sc = test::defaultScenario();
  Problems problems;
  auto tr = loadTrajectory(
      kjosim::test::bundledProfilesDir() + "/trajectories/seated-extension.json", problems);
  REQUIRE(tr);
  sc.trajectory = *tr;
  sc.run.theta0_deg = 0.0;  // s(0) = e'(0) = 0: the old bound read "0.000 s"
  Simulation sim(sc);
  REQUIRE(sim.advance());
  CHECK(sim.sample().surface_rad_s == 0.0);
  CHECK(reachingTimeBound(sc.controller, sim.sample().surface_rad_s) ==
        0.0);  // the closed form's answer
  const ReachingTimeBound b = reachingTimeBound(sc);
  REQUIRE(b.bound_s);
  CHECK(*b.bound_s > 1.0);
  CHECK(b.s_start > 1.0);  // k I^(1-beta)[g](h) with e = 90 deg

  SECTION("starting on the reference at rest: n/a with the reason, never 0") {
    sc.run.theta0_deg = 90.0;
    const ReachingTimeBound on = reachingTimeBound(sc);
    CHECK_FALSE(on.bound_s);
    CHECK_THAT(on.note, Catch::StartsWith("n/a: the run starts on the sliding surface"));
    CHECK_THAT(on.note, Catch::Contains("measured reaching time"));
    const RunMetrics m = runToEnd(sc);
    CHECK_FALSE(m.ts_bound_s);
    CHECK_THAT(metricsToJson(m, 0.0), Catch::Contains("\"ts_bound_s\":null"));
  }
}

TEST_CASE("Ts bound: ITSMC and ISMC from s(0); an invalid scenario is n/a", "[verdict][ts_bound]") {
  Scenario sc = test::defaultScenario();
  sc.controller.type = ControllerType::Itsmc;
  const ReachingTimeBound b = reachingTimeBound(sc);
  REQUIRE(b.bound_s);
  CHECK(b.t_start_s == 0.0);
  const double e0 = 45 * kDeg, de0 = 3.14159265358979323846 / 6 * 2 * 3.14159265358979323846 * 0.16;
  const double s0 = de0 + sc.controller.k * std::pow(e0, sc.controller.alpha);
  CHECK(b.s_start == Approx(s0).epsilon(1e-12));
  CHECK(*b.bound_s == Approx(reachingTimeBound(sc.controller, s0)).epsilon(1e-12));
  CHECK_THAT(b.note, !Catch::Contains("first control step"));

  sc.profile.patient.body_mass_kg = 5.0;
  const ReachingTimeBound bad = reachingTimeBound(sc);
  CHECK_FALSE(bad.bound_s);
  CHECK_THAT(bad.note,
             Catch::StartsWith("n/a: the scenario cannot run (profile.patient.body_mass_kg"));
}
