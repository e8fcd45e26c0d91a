// The gain tuner (engine/tune/tune.h) and its report file (engine/tune/tune_io.h): a problem whose
// optimum is known in closed form (the matched Mbar = J/km on a frictionless plant with exact
// compensation), the figures and constraints it judges by, fail-fast stages, cancellation, bad
// input, determinism at any thread count, and the report's round trip. Short runs and small
// budgets: seconds, also under ASan.
#include "engine/tune/tune.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <thread>

#include "engine/control/control_law.h"
#include "engine/tune/tune_io.h"
#include "engine/tune/tune_judge.h"
#include "test_support.h"

namespace kjosim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The default scenario cut to `duration_s`.
Scenario shortScenario(double duration_s = 4.0) {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = duration_s;
  return sc;
}

/// Options with only the nominal stage (no robust plants, no variations, no long session).
TuneOptions nominalOnly(std::vector<TuneParameter> box, long long budget) {
  TuneOptions o;
  o.box = std::move(box);
  o.budget = budget;
  o.mass_percent = 0.0;
  o.friction_percent = 0.0;
  o.dt_factor = 1.0;
  o.variations = "none";
  o.long_session_s = 0.0;
  o.jobs = 1;
  return o;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The figures tuneRunFigures() must give for `sc`, computed here from the samples: RMS and
/// maximum |error| in degrees and the current's total variation per second from `from_s` on,
/// the peak |current| from 0.5 s on (as tools/tune-check.sh computes them).
struct ExpectedFigures {
  double rms_error_deg = 0.0, max_error_deg = 0.0, peak_current_A = 0.0, chattering_A_per_s = 0.0;
  Simulation sim;
  explicit ExpectedFigures(const Scenario& sc, double from_s) : sim(sc) {
    double se2 = 0.0, variation = 0.0, last = 0.0, t0 = -1.0, t1 = 0.0;
    long long n = 0;
    while (sim.advance()) {
      const Sample& s = sim.sample();
      const double e = std::fabs(s.error_rad) * 180.0 / kPi;
      if (s.t_s >= from_s) {
        se2 += e * e;
        ++n;
        max_error_deg = std::max(max_error_deg, e);
        if (t0 >= 0.0) variation += std::fabs(s.current_A - last);
        if (t0 < 0.0) t0 = s.t_s;
        t1 = s.t_s;
        last = s.current_A;
      }
      if (s.t_s >= 0.5) peak_current_A = std::max(peak_current_A, std::fabs(s.current_A));
    }
    rms_error_deg = std::sqrt(se2 / static_cast<double>(n));
    chattering_A_per_s = variation / (t1 - t0);
  }
};

}  // namespace

TEST_CASE("tune: the matched Mbar = J/km is found on a frictionless, exactly compensated plant",
          "[tune]") {
  // No friction, psi_hat(0) = the true psi (gravity compensated exactly) and no adaptation:
  // f = Mbar u + Y psi gives M theta'' = Mbar u, so with Mbar = M the error obeys
  // s' = -reach(s) from s(0) = 0 (the run starts on the reference): e stays at 0 up to the
  // zero-order hold. Any other Mbar leaves (1 - Mbar/M) theta_d'' as a disturbance that the
  // reaching law only reduces. The optimum of the RMS error over Mbar is M = J/km.
  Scenario sc = shortScenario(4.0);
  sc.profile.overrides.viscous_Nms_per_rad = 0.0;
  sc.profile.overrides.coulomb_Nm = 0.0;
  sc.controller.psi0 = InitialEstimate::Nominal;
  sc.controller.gamma = 1e-9;
  sc.controller.eta = 0.001;
  sc.run.theta0_deg = 45.0;                       // theta_d(0)
  sc.run.omega0_deg_s = 30.0 * 2.0 * kPi * 0.16;  // theta_d'(0)
  const double M = derivePlant(sc.profile).normalised_inertia;
  TuneOptions o = nominalOnly({{"Mbar", M / 20.0, M * 20.0, true}}, 40);
  o.target_rms_deg = 1e-9;   // unreachable: the whole budget is searched
  sc.controller.Mbar = 5.0;  // the paper's value: far off
  const TuneResult r = tuneController(sc, o);
  INFO(r.message);
  REQUIRE_FALSE(r.invalid);
  CHECK(r.candidates == 40);
  CHECK(r.stopped_because == "budget");
  CHECK(r.after.Mbar == Approx(M).epsilon(0.01));
  // Either side of the optimum is worse (the cost is what the tuner said).
  for (double f : {0.8, 1.25}) {
    Scenario off = sc;
    off.controller = r.after;
    off.controller.Mbar = M * f;
    CHECK(tuneRunFigures(off, o).rms_error_deg > 2.0 * r.after_figures.rms_error_deg);
  }
  CHECK(r.after_figures.rms_error_deg < 0.01 * r.before_figures.rms_error_deg);
}

TEST_CASE("tune: the figures are the run's, after start-up, as tools/tune-check.sh computes them",
          "[tune]") {
  const Scenario sc = shortScenario(6.0);
  TuneOptions o;
  const TuneRunFigures f = tuneRunFigures(sc, o);
  const ExpectedFigures x(sc, 2.0);
  CHECK(f.ran);
  CHECK_FALSE(f.aborted);
  CHECK(f.rms_error_deg == Approx(x.rms_error_deg).epsilon(1e-12));
  CHECK(f.max_error_deg == Approx(x.max_error_deg).epsilon(1e-12));
  CHECK(f.peak_current_A == Approx(x.peak_current_A).epsilon(1e-12));
  CHECK(f.chattering_A_per_s == Approx(x.chattering_A_per_s).epsilon(1e-12));
  CHECK(f.verdict == x.sim.metrics().verdict.level);
  // The paper's gains on the reference adult: 1.5-2.5 deg RMS after start-up (issue 13).
  CHECK(f.rms_error_deg > 1.0);
  CHECK(f.rms_error_deg < 3.0);
}

TEST_CASE("tune: with start = approach the figures count from the end of the approach", "[tune]") {
  // As the verdict (docs/model.md §9.2): the approach is the start-up, so a device's session is
  // judged on the exercise, not on the last second of its approach from the rest angle.
  Scenario sc = shortScenario(7.0);
  sc.run.start = StartMode::Approach;
  sc.run.approach_s = 3.0;
  const TuneRunFigures f = tuneRunFigures(sc, TuneOptions{});
  const ExpectedFigures x(sc, 3.0);
  REQUIRE(f.ran);
  CHECK(x.sim.metrics().verdict.startup_end_s == 3.0);
  CHECK(f.rms_error_deg == Approx(x.rms_error_deg).epsilon(1e-12));
  CHECK(f.max_error_deg == Approx(x.max_error_deg).epsilon(1e-12));
  CHECK(f.chattering_A_per_s == Approx(x.chattering_A_per_s).epsilon(1e-12));
}

TEST_CASE("tune: plant variants scale J and tau_g with the mass, B and A with the friction",
          "[tune]") {
  const Scenario sc = shortScenario();
  const PlantParameters p = derivePlant(sc.profile);
  const PlantParameters v = derivePlant(scaledPlantScenario(sc, 1.2, 0.8).profile);
  CHECK(v.inertia_kgm2 == Approx(1.2 * p.inertia_kgm2).epsilon(1e-12));
  CHECK(v.gravity_Nm == Approx(1.2 * p.gravity_Nm).epsilon(1e-12));
  CHECK(v.viscous_Nms_per_rad == Approx(0.8 * p.viscous_Nms_per_rad).epsilon(1e-12));
  CHECK(v.coulomb_Nm == Approx(0.8 * p.coulomb_Nm).epsilon(1e-12));
  CHECK(v.km_Nm_per_A == p.km_Nm_per_A);
  // tools/tune-check.sh scales the profile's own fields instead (body mass, orthosis mass and
  // inertia; knee and orthosis friction): the same plant for a profile without overrides.
  Profile q = sc.profile;
  q.patient.body_mass_kg *= 1.2;
  q.orthosis.mass_kg *= 1.2;
  q.orthosis.inertia_kgm2 *= 1.2;
  q.patient.knee_viscous_Nms_per_rad *= 0.8;
  q.patient.knee_coulomb_Nm *= 0.8;
  q.orthosis.viscous_Nms_per_rad *= 0.8;
  q.orthosis.coulomb_Nm *= 0.8;
  const PlantParameters w = derivePlant(q);
  CHECK(w.inertia_kgm2 == Approx(v.inertia_kgm2).epsilon(1e-12));
  CHECK(w.gravity_Nm == Approx(v.gravity_Nm).epsilon(1e-12));
  CHECK(w.viscous_Nms_per_rad == Approx(v.viscous_Nms_per_rad).epsilon(1e-12));
  CHECK(w.coulomb_Nm == Approx(v.coulomb_Nm).epsilon(1e-12));
}

TEST_CASE("tune: a run whose only broken limit is the chattering fails the judgement", "[tune]") {
  // The default profile's limits: 5 deg, 80 % of 8 A, 5 A/s.
  const tune_detail::Limits limits = tune_detail::limitsOf(shortScenario());
  CHECK(limits.max_error_deg == 5.0);
  CHECK(limits.max_current_A == Approx(6.4));
  CHECK(limits.max_chattering_A_per_s == 5.0);
  // Hand-built figures: error and current at half their limits, the verdict OK, so that the
  // chattering figure alone decides (in a real run a chattering that breaks its limit makes the
  // verdict say so too, and hides the figure's own check).
  TuneRunFigures f;
  f.ran = true;
  f.max_error_deg = 2.5;
  f.peak_current_A = 3.2;
  f.verdict = VerdictLevel::Ok;
  const double margin = 0.1;
  SECTION("7.5 A/s, 1.5 times the limit: fails, by 0.5") {
    f.chattering_A_per_s = 7.5;
    const tune_detail::Judgement j = tune_detail::judge(f, limits, margin);
    CHECK_FALSE(j.pass);
    CHECK_FALSE(j.with_margin);
    CHECK(j.violation == Approx(0.5));
  }
  SECTION("4.75 A/s, 95 % of the limit: passes, without the 10 % headroom") {
    f.chattering_A_per_s = 4.75;
    const tune_detail::Judgement j = tune_detail::judge(f, limits, margin);
    CHECK(j.pass);
    CHECK_FALSE(j.with_margin);
    CHECK(j.violation == 0.0);
  }
  SECTION("2.5 A/s: passes with the headroom") {
    f.chattering_A_per_s = 2.5;
    const tune_detail::Judgement j = tune_detail::judge(f, limits, margin);
    CHECK(j.pass);
    CHECK(j.with_margin);
    CHECK(j.violation == 0.0);
  }
}

TEST_CASE("tune: a candidate that fails the nominal run is not checked further (fail fast)",
          "[tune]") {
  // rho near 1000 1/s with k = 100 is far past the 1 kHz loop's sampling limit: the nominal run
  // chatters (or aborts) for every candidate in this box.
  Scenario sc = shortScenario(4.0);
  TuneOptions o;
  o.box = {{"rho", 900.0, 1000.0, true}, {"k", 90.0, 100.0, true}};
  o.budget = 3;
  o.variations = "none";
  o.long_session_s = 0.0;
  o.jobs = 2;
  // Runs per candidate, from the progress reports: 1 (the nominal run only), or 0 for a point
  // the optimiser asked for again (answered from the cache).
  long long last_runs = -1, last_candidates = 0;
  std::vector<long long> runs_per_candidate;
  o.progress = [&](const TuneProgress& p) {
    if (p.candidates > last_candidates) {
      runs_per_candidate.push_back(p.runs - last_runs);
      last_candidates = p.candidates;
    }
    last_runs = p.runs;
  };
  const TuneResult r = tuneController(sc, o);
  INFO(r.message);
  REQUIRE_FALSE(r.invalid);
  CHECK(r.candidates == 3);
  CHECK_FALSE(r.passes);
  CHECK_FALSE(r.target_met);
  REQUIRE(runs_per_candidate.size() == 3);
  long long evaluated = 0;
  for (long long n : runs_per_candidate) {
    CHECK(n <= 1);
    evaluated += n;
  }
  CHECK(evaluated >= 1);
  // before (2 runs) + 1 nominal run per evaluated candidate + the kept set's full check (nominal
  // and the 5 robust runs) + its metrics run.
  CHECK(r.runs == 2 + evaluated + 6 + 1);
  CHECK(contains(r.message, "No set found that passes every check"));
  bool nominal_failed = false;
  for (const TuneConstraint& c : r.constraints) {
    CHECK((c.stage == "nominal" || c.stage == "robust"));
    CHECK(c.ok == (c.value <= c.limit));
    if (c.stage == "nominal" && !c.ok) nominal_failed = true;
  }
  CHECK(nominal_failed);
  CHECK(r.constraints.size() == 10);  // 5 limits x 2 stages
  // What failed most often, where, and what to do next (issue 23 item 13): every evaluated
  // candidate failed on the nominal patient.
  CHECK(r.evaluated == evaluated);
  REQUIRE_FALSE(r.failures.empty());
  const TuneFailureCount& most = r.failures.front();
  CHECK(most.stage == "nominal");
  CHECK(most.candidates == evaluated);
  for (const TuneFailureCount& f : r.failures) CHECK(f.candidates <= most.candidates);
  CHECK(contains(r.message, "Most often (" + std::to_string(most.candidates) + " of " +
                                std::to_string(evaluated) + " sets tried) the " + most.check +
                                " check failed on the nominal patient: "));
  if (most.check == "chattering after start-up")
    CHECK(contains(r.message,
                   "set a \xCF\x87 floor (chi_min, e.g. 0.01 rad/s) or the sat "
                   "switching function, then tune again."));
  else
    CHECK(most.check == "aborted runs");
}

TEST_CASE("tune: no set found says which check failed most often and the next step", "[tune]") {
  // High k and rho at a 5 ms control period: the loop samples too slowly for the switching, so
  // every candidate of this narrow box chatters (and peaks) on the nominal run, and the words
  // say to smooth the switching.
  Scenario sc = shortScenario(4.0);
  sc.run.dt_s = 5e-3;
  TuneOptions o = nominalOnly({{"k", 90.0, 100.0, true}, {"rho", 200.0, 300.0, true}}, 4);
  const TuneResult r = tuneController(sc, o);
  INFO(r.message);
  REQUIRE_FALSE(r.passes);
  REQUIRE_FALSE(r.failures.empty());
  CHECK(r.failures.front().stage == "nominal");
  CHECK(r.failures.front().candidates == r.evaluated);
  CHECK(contains(r.message, "No set found that passes every check"));
  CHECK(contains(r.message, " sets tried) the " + r.failures.front().check +
                                " check failed on the nominal patient: "));
  // The chattering and the peak current break in every candidate (a tie: by the check's name).
  CHECK(r.failures.front().check == "chattering after start-up");
  CHECK(contains(r.message,
                 "set a \xCF\x87 floor (chi_min, e.g. 0.01 rad/s) or the sat "
                 "switching function, then tune again."));
  // With a χ floor already set (the typical device has one), the next step is a boundary layer.
  Scenario floored = sc;
  floored.controller.chi_min = 0.01;
  const TuneResult f = tuneController(floored, o);
  INFO(f.message);
  if (!f.passes && !f.failures.empty() && f.failures.front().check == "chattering after start-up")
    CHECK(contains(f.message, "choose the sat switching function (boundary layer phi"));
  CHECK_FALSE(contains(f.message, "set a \xCF\x87 floor"));
  // A law without a switching function is not told to change it.
  sc.controller.type = ControllerType::Pd;
  o.box = {{"Kp", 900.0, 1000.0, true}, {"Kd", 90.0, 100.0, true}};
  const TuneResult pd = tuneController(sc, o);
  INFO(pd.message);
  REQUIRE_FALSE(pd.invalid);
  if (!pd.passes) {
    CHECK(contains(pd.message, "Most often ("));
    CHECK_FALSE(contains(pd.message, "switching function"));
  }
}

TEST_CASE("tune: the default check passes a tuned set on every stage, with each margin", "[tune]") {
  // The default stages (nominal, robust, 4 table-uncertainty members, an 8 s long session on a
  // 6 s tuning window), on a budget that reaches the target.
  Scenario sc = shortScenario(6.0);
  TuneOptions o;
  o.box = defaultTuneBox(ControllerType::Ffoasmc);
  o.budget = 60;
  o.long_session_s = 8.0;
  o.jobs = 2;
  const TuneResult r = tuneController(sc, o);
  INFO(r.message);
  REQUIRE(r.target_met);
  CHECK(r.passes);
  CHECK(r.stopped_because == "target");
  CHECK(r.after_figures.rms_error_deg <= 0.25);
  CHECK_FALSE(r.switching_note.empty());
  CHECK_FALSE(r.variation_fields.empty());
  std::vector<std::string> stages;
  for (const TuneConstraint& c : r.constraints) {
    CHECK(c.ok);
    CHECK(c.margin == Approx(c.limit != 0.0 ? (c.limit - c.value) / c.limit : 0.0));
    if (stages.empty() || stages.back() != c.stage) stages.push_back(c.stage);
  }
  CHECK(stages == std::vector<std::string>{"nominal", "robust", "variations", "long session"});
}

TEST_CASE("tune: cancel stops the search and returns the best set so far", "[tune]") {
  Scenario sc = shortScenario(4.0);
  TuneOptions o;
  o.box = defaultTuneBox(ControllerType::Ffoasmc);
  o.budget = 1000;
  o.target_rms_deg = 1e-9;
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  long long calls = 0;
  std::thread::id progress_thread;
  o.progress = [&](const TuneProgress& p) {
    ++calls;
    progress_thread = std::this_thread::get_id();
    if (p.candidates >= 3) cancel = true;
  };
  const TuneResult r = tuneController(sc, o);
  CHECK(r.cancelled);
  CHECK(r.stopped_because == "cancelled");
  CHECK(r.candidates == 3);
  CHECK(calls >= 3);
  CHECK(progress_thread == std::this_thread::get_id());  // on the calling thread
  CHECK(contains(r.message, "Cancelled after 3 candidates"));

  // From another thread, during a run.
  std::atomic<bool> cancel2{false};
  o.cancel = &cancel2;
  o.progress = nullptr;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    cancel2 = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const TuneResult r2 = tuneController(sc, o);
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stopper.join();
  CHECK(r2.cancelled);
  CHECK(r2.candidates < 1000);
  CHECK(took_s < 10.0);
}

TEST_CASE("tune: bad options are refused with a clear message", "[tune]") {
  const Scenario sc = shortScenario();
  auto problemsOf = [&](const TuneOptions& o) {
    const auto p = checkTuneOptions(sc, o);
    std::string all;
    for (const auto& x : p) all += x + "\n";
    const TuneResult r = tuneController(sc, o);
    CHECK(r.invalid == !p.empty());
    if (!p.empty()) {
      CHECK(r.candidates == 0);
      CHECK(r.runs == 0);
      CHECK(contains(r.message, "Cannot tune: "));
    }
    return all;
  };
  TuneOptions o;
  o.box = {};
  CHECK(contains(problemsOf(o), "nothing to tune"));
  o.box = {{"rho", 1.0, 10.0, true}};
  o.budget = 0;
  CHECK(contains(problemsOf(o), "budget must be at least 1"));
  o.budget = 5;
  o.box = {{"rho", 10.0, 1.0, true}};
  CHECK(contains(problemsOf(o), "low bound must be below the high bound"));
  o.box = {{"rho", 5.0, 5.0, true}};
  CHECK(contains(problemsOf(o), "low bound must be below the high bound"));
  o.box = {{"rhoo", 1.0, 10.0, true}};
  CHECK(contains(problemsOf(o), "parameter \"rhoo\": unknown (did you mean \"rho\"?)"));
  o.box = {{"Kp", 1.0, 10.0, true}};
  CHECK(contains(problemsOf(o), "not a gain of FFOASMC"));
  o.box = {{"eta", 0.0, 1.0, true}};
  CHECK(contains(problemsOf(o), "log-scaled bound must be > 0"));
  o.box = {{"beta", 0.5, 1.5, false}};
  CHECK(contains(problemsOf(o), "bound 1.5 must be"));
  o.box = {{"rho", 1.0, 10.0, true}, {"rho", 2.0, 3.0, true}};
  CHECK(contains(problemsOf(o), "given twice"));
  o.box = {{"rho", 1.0, 10.0, true}};
  o.variations = "yesterday";
  CHECK(contains(problemsOf(o), "unknown variation set \"yesterday\""));
  o.variations = "table-uncertainty";
  o.target_rms_deg = 0.0;
  CHECK(contains(problemsOf(o), "target RMS error must be > 0"));
}

TEST_CASE("tune: an impossible target ends on the budget with the best set and says so", "[tune]") {
  Scenario sc = shortScenario(4.0);
  TuneOptions o = nominalOnly(defaultTuneBox(ControllerType::Ffoasmc), 6);
  o.target_rms_deg = 1e-6;
  const TuneResult r = tuneController(sc, o);
  INFO(r.message);
  REQUIRE_FALSE(r.invalid);
  CHECK_FALSE(r.target_met);
  CHECK(r.stopped_because == "budget");
  CHECK(r.candidates == 6);
  CHECK((contains(r.message, "Target not met") || contains(r.message, "No set found")));
  // The best set found is the result, and it is no worse than the session's own gains.
  CHECK(r.after_figures.rms_error_deg <= r.before_figures.rms_error_deg);
  Scenario tuned = sc;
  tuned.controller = r.after;
  CHECK(tuneRunFigures(tuned, o).rms_error_deg == r.after_figures.rms_error_deg);
}

TEST_CASE(
    "tune: same inputs and seed give the same result at 1 and 2 threads; another seed "
    "searches elsewhere",
    "[tune]") {
  Scenario sc = shortScenario(4.0);
  TuneOptions o;
  o.box = defaultTuneBox(ControllerType::Ffoasmc);
  o.budget = 12;
  o.target_rms_deg = 1e-6;
  o.long_session_s = 0.0;
  o.jobs = 1;
  TuneResult a = tuneController(sc, o);
  o.jobs = 2;
  TuneResult b = tuneController(sc, o);
  a.wall_s = b.wall_s = 0.0;
  CHECK(tuneReportJson(a, sc, "t.json") == tuneReportJson(b, sc, "t.json"));
  o.seed = 2;
  TuneResult c = tuneController(sc, o);
  c.wall_s = 0.0;
  CHECK(tuneReportJson(a, sc, "t.json") != tuneReportJson(c, sc, "t.json"));
}

TEST_CASE("tune: two tunings at once on two threads give what each gives alone", "[tune]") {
  // NLopt's random numbers are per thread (seeded on the tuning thread), so concurrent tunings
  // (the GUI's worker next to a CLI test, two patients) do not disturb each other.
  Scenario sc = shortScenario(3.0);
  TuneOptions o;
  o.box = defaultTuneBox(ControllerType::Ffoasmc);
  o.budget = 8;
  o.target_rms_deg = 1e-6;
  o.long_session_s = 0.0;
  o.variations = "none";
  o.jobs = 1;
  TuneOptions o2 = o;
  o2.seed = 5;
  TuneResult alone1 = tuneController(sc, o), alone2 = tuneController(sc, o2);
  TuneResult both1, both2;
  std::thread t1([&] { both1 = tuneController(sc, o); });
  std::thread t2([&] { both2 = tuneController(sc, o2); });
  t1.join();
  t2.join();
  for (TuneResult* r : {&alone1, &alone2, &both1, &both2}) r->wall_s = 0.0;
  CHECK(tuneReportJson(alone1, sc, "t.json") == tuneReportJson(both1, sc, "t.json"));
  CHECK(tuneReportJson(alone2, sc, "t.json") == tuneReportJson(both2, sc, "t.json"));
}

TEST_CASE("tune: a law without a switching function keeps it out of the long-session note",
          "[tune]") {
  Scenario sc = shortScenario(4.0);
  sc.controller.type = ControllerType::Pd;
  TuneOptions o;
  o.box = defaultTuneBox(ControllerType::Pd);
  o.budget = 30;
  o.long_session_s = 8.0;
  o.variations = "none";
  const TuneResult r = tuneController(sc, o);
  INFO(r.message);
  CHECK_FALSE(r.switching_note.empty());
  CHECK_FALSE(contains(r.switching_note, "switching"));
  CHECK(r.after.switching == sc.controller.switching);
}

TEST_CASE("tune: the default box of every law is its gains, and valid", "[tune]") {
  for (const ControlLawInfo& law : controlLaws()) {
    const auto box = defaultTuneBox(law.type);
    CHECK_FALSE(box.empty());
    Scenario sc = shortScenario();
    sc.controller.type = law.type;
    TuneOptions o;
    o.box = box;
    CHECK(checkTuneOptions(sc, o).empty());
    for (const auto& p : box) CHECK(law.uses(p.key));
  }
  const auto box = defaultTuneBox(ControllerType::Ffoasmc);
  std::vector<std::string> keys;
  for (const auto& p : box) keys.push_back(p.key);
  CHECK(keys ==
        std::vector<std::string>{"Mbar", "rho", "k", "gamma", "eta", "mu", "lambda", "beta"});
}

TEST_CASE("tune report: written and read back exactly; a bad file is refused", "[tune]") {
  Scenario sc = shortScenario(4.0);
  TuneOptions o = nominalOnly(defaultTuneBox(ControllerType::Ffoasmc), 3);
  o.mass_percent = 20.0;  // a robust stage too
  const TuneResult r = tuneController(sc, o);
  const std::string text = tuneReportJson(r, sc, "t.json");
  Problems problems;
  const auto rep = parseTuneReport(text, "t.report.json", problems);
  INFO((problems.empty() ? "" : problems.front().str()));
  REQUIRE(rep);
  CHECK(rep->session_file == "t.json");
  CHECK(rep->controller == "ffoasmc");
  CHECK(rep->profile_name == sc.profile.name);
  CHECK(rep->result.after.rho == r.after.rho);
  CHECK(rep->result.after.Mbar == r.after.Mbar);
  CHECK(rep->result.before.Mbar == r.before.Mbar);
  CHECK(rep->result.after_figures.rms_error_deg == r.after_figures.rms_error_deg);
  CHECK(rep->result.constraints.size() == r.constraints.size());
  CHECK(rep->result.box.size() == r.box.size());
  CHECK(rep->result.candidates == r.candidates);
  CHECK(rep->result.runs == r.runs);
  CHECK(rep->result.seed == r.seed);
  CHECK(rep->result.message == r.message);
  CHECK(tuneReportJson(rep->result, sc, "t.json") == text);
  CHECK(tuneReportPathFor("out/tuned.json") == "out/tuned.report.json");
  CHECK(tuneReportPathFor("tuned") == "tuned.report.json");

  Problems bad;
  CHECK_FALSE(parseTuneReport(R"({"kind": "session"})", "x.json", bad));
  REQUIRE_FALSE(bad.empty());
  bad.clear();
  std::string broken = text;
  broken.replace(broken.find("\"candidates\""), 12, "\"candidatez\"");
  CHECK_FALSE(parseTuneReport(broken, "x.json", bad));
  REQUIRE_FALSE(bad.empty());
  CHECK(bad.front().str() == "x.json: candidates: is missing (required)");
}

}  // namespace kjosim
