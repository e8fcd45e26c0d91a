// Population studies (engine/study/study.h, study_io.h): sampling, dotted field paths, the runner's
// determinism at any thread count, shards, the envelope's exact merge, cancellation, faults as
// results, and study files refused with clear messages.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <set>
#include <thread>

#include "../support/test_paths.h"
#include "engine/control/fractional.h"
#include "engine/study/study.h"
#include "engine/study/study_io.h"
#include "test_support.h"

using namespace kjosim;

namespace {

/// A short study: the reference adult, 0.5 s runs, three varied fields.
Study smallStudy(long long members = 9) {
  Study st;
  st.base = test::defaultScenario();
  st.base.run.duration_s = 0.5;
  st.members = members;
  st.seed = 42;
  st.envelope_bin_s = 0.05;
  auto vary = [&](const char* field, double percent, StudyDistribution d) {
    StudyVariation v;
    v.field = field;
    v.relative = true;
    v.percent = percent;
    v.distribution = d;
    v.nominal = findProfileField(st.base.profile, field).value;
    v.low = v.nominal * (1 - percent / 100);
    v.high = v.nominal * (1 + percent / 100);
    st.variations.push_back(v);
  };
  vary("patient.body_mass_kg", 15, StudyDistribution::Normal);
  vary("patient.knee_coulomb_Nm", 30, StudyDistribution::Uniform);
  vary("drive.km_Nm_per_A", 5, StudyDistribution::Uniform);
  return st;
}

std::string parseErrors(const std::string& text) {
  Problems problems;
  ProfileDirs dirs{kjosim::test::bundledProfilesDir(), "/nonexistent"};
  const auto st =
      parseStudy(text, kjosim::test::bundledProfilesDir() + "/studies/t.json", dirs, problems);
  std::string all;
  for (const auto& p : problems) all += p.str() + "\n";
  if (st) CHECK(problems.empty());
  return all;
}

const char* kBase =
    R"("base": {"profile": "reference-adult", "trajectory": "../trajectories/seated-extension.json",
                "run": {"duration_s": 0.5, "theta0_deg": 90}})";

std::string studyText(const std::string& rest) {
  return std::string(R"({"kind": "study", "members": 5, )") + kBase +
         (rest.empty() ? "" : ", " + rest) + "}";
}

}  // namespace

TEST_CASE("Dotted profile paths walk visitFields: get, set, list", "[study]") {
  Profile p = test::referenceAdult();
  const FieldRef mass = findProfileField(p, "patient.body_mass_kg");
  REQUIRE(mass.found);
  CHECK(mass.value == 70.0);
  CHECK(mass.spec.unit == "kg");
  CHECK_FALSE(findProfileField(p, "body_mass_kg").found);  // the whole path, not the key
  CHECK_FALSE(findProfileField(p, "patient.height").found);
  const FieldRef shank = findProfileField(p, "patient.shank_mass_kg");
  CHECK((shank.found && shank.optional && !shank.has_value));
  REQUIRE(setProfileField(p, "orthosis.coulomb_Nm", 0.25));
  CHECK(p.orthosis.coulomb_Nm == 0.25);
  REQUIRE(setProfileField(p, "patient.shank_mass_kg", 4.0));
  CHECK(p.patient.shank_mass_kg == 4.0);
  const auto paths = profileFieldPaths();
  const std::set<std::string> set(paths.begin(), paths.end());
  CHECK(set.count("human_torque.spastic_gain_Nms_per_rad") == 1);
  CHECK(set.count("limits.max_error_deg") == 1);
  CHECK(set.count("human_torque.seed") == 0);  // seeds vary through spasm_seeds
  CHECK(findControllerField("rho").found);
  CHECK(findControllerField("switching").choice);
  CHECK_FALSE(findControllerField("nonsense").found);
}

TEST_CASE("Sampling: reproducible, in range, member 0 nominal, LHS one per stratum", "[study]") {
  Study st = smallStudy(101);
  const StudySamples a = sampleStudy(st), b = sampleStudy(st);
  CHECK(a.values == b.values);
  for (std::size_t d = 0; d < st.variations.size(); ++d)
    CHECK(a.values[0][d] == st.variations[d].nominal);
  for (std::size_t m = 1; m < a.values.size(); ++m) {
    for (std::size_t d = 0; d < st.variations.size(); ++d) {
      CHECK(a.values[m][d] >= st.variations[d].low);
      CHECK(a.values[m][d] <= st.variations[d].high);
    }
  }
  // Uniform variations: each of the 100 strata holds exactly one member.
  for (std::size_t d : {1u, 2u}) {
    const StudyVariation& v = st.variations[d];
    std::set<long long> strata;
    for (std::size_t m = 1; m < a.values.size(); ++m)
      strata.insert(
          static_cast<long long>(std::floor((a.values[m][d] - v.low) / (v.high - v.low) * 100.0)));
    CHECK(strata.size() == 100);
  }
  // The truncated normal (+-2 sigma): about 68 % of members within one sigma.
  const StudyVariation& mass = st.variations[0];
  const double sigma = (mass.high - mass.low) / 4.0;
  int within = 0;
  for (std::size_t m = 1; m < a.values.size(); ++m)
    within += std::fabs(a.values[m][0] - mass.nominal) <= sigma;
  CHECK(within >= 68);
  CHECK(within <= 76);  // truncation at 2 sigma: 68.3 / 95.4 = 71.6 %
  st.seed = 43;
  CHECK(sampleStudy(st).values != a.values);
  st.seed = 42;
  st.sampling = StudySampling::Random;
  CHECK(sampleStudy(st).values != a.values);
}

TEST_CASE("Spasm seeds: one per member, member 0 keeps the profile's", "[study]") {
  Study st = smallStudy(20);
  st.base.profile.human_torque.mode = HumanTorqueMode::Spasm;
  st.base.profile.human_torque.seed = 7;
  st.spasm_seeds = true;
  const StudySamples s = sampleStudy(st);
  CHECK(s.seeds[0] == 7);
  CHECK(std::set<long long>(s.seeds.begin(), s.seeds.end()).size() == 20);
  CHECK(memberScenario(st, s, 3).profile.human_torque.seed == s.seeds[3]);
}

TEST_CASE("A study member is bit-identical to the same scenario run alone", "[study]") {
  const Study st = smallStudy();
  const StudySamples s = sampleStudy(st);
  for (long long run : {0LL, 4LL}) {
    const Scenario sc = memberScenario(st, s, run);
    if (run == 0) CHECK(sessionToJson(sc) == sessionToJson(st.base));
    std::optional<Fault> fault;
    const MemberResult alone = resultOf(run, runToEnd(sc, &fault), fault);
    const MemberResult in_study = runStudyMember(st, s, run, nullptr);
    for (std::size_t k = 0; k < alone.metrics.size(); ++k) {
      INFO(kStudyMetricNames[k]);
      CHECK((std::memcmp(&alone.metrics[k], &in_study.metrics[k], sizeof(double)) == 0));
    }
    CHECK(alone.reasons == in_study.reasons);
  }
}

TEST_CASE("Results do not depend on the thread count; shards merge exactly", "[study]") {
  Study st = smallStudy(7);
  StudyGridAxis rho;
  rho.name = "rho";
  rho.values = {2.0, 4.0};
  st.grid.push_back(rho);
  const StudySamples s = sampleStudy(st);
  StudyRunOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  const StudyRunResult a = runStudy(st, one), b = runStudy(st, two);
  REQUIRE_FALSE(a.cancelled);
  CHECK(a.runs_done == 14);
  CHECK(membersCsv(st, s, a.results) == membersCsv(st, s, b.results));
  CHECK(envelopeStateCsv(a.envelope) == envelopeStateCsv(b.envelope));
  CHECK(envelopeCsv(st, a.envelope) == envelopeCsv(st, b.envelope));
  CHECK(summaryJson(st, s, a.results, "") == summaryJson(st, s, b.results, ""));

  // Three shards, merged in reverse order, read back from their own files.
  std::vector<MemberResult> merged(static_cast<std::size_t>(st.runs()));
  StudyEnvelope env(st.gridPoints(), st.envelopeBins());
  for (long long k = 3; k >= 1; --k) {
    StudyRunOptions o;
    o.jobs = 2;
    o.shard = {k, 3};
    const StudyRunResult part = runStudy(st, o);
    CHECK(part.runs_done == (k == 3 ? 4 : 5));
    Problems problems;
    StudyEnvelope back(st.gridPoints(), st.envelopeBins());
    REQUIRE(parseMembersCsv(membersCsv(st, s, part.results), "m.csv", st, merged, problems));
    REQUIRE(parseEnvelopeState(envelopeStateCsv(part.envelope), "e.csv", back, problems));
    CHECK(problems.empty());
    env.merge(back);
  }
  CHECK(membersCsv(st, s, merged) == membersCsv(st, s, a.results));
  CHECK(envelopeStateCsv(env) == envelopeStateCsv(a.envelope));
  CHECK(summaryJson(st, s, merged, "") == summaryJson(st, s, a.results, ""));
}

TEST_CASE("Envelope cells: exact boundaries, quantiles within a cell, merge = one pass",
          "[study]") {
  CHECK(EnvelopeStats::cellOf(0.0) == EnvelopeStats::kCellsPerSign);
  CHECK(EnvelopeStats::cellOf(1e-9) == EnvelopeStats::kCellsPerSign);
  CHECK(EnvelopeStats::cellOf(-0.3) < EnvelopeStats::kCellsPerSign);
  CHECK(EnvelopeStats::cellOf(1e9) == EnvelopeStats::kCells - 1);
  for (double x : {1e-5, 0.004, -0.07, 0.5, 1.0, 7.99, -8.0, 300.0}) {
    const double rep = EnvelopeStats::cellValue(EnvelopeStats::cellOf(x));
    CHECK(EnvelopeStats::cellOf(rep) == EnvelopeStats::cellOf(x));
    CHECK(std::fabs(rep - x) <= 0.2 * std::fabs(x));
  }
  EnvelopeStats all, a, b;
  for (int i = 1; i <= 1000; ++i) {
    const double x = std::sin(i * 0.37) * 3.0;
    all.add(x);
    (i % 3 ? a : b).add(x);
  }
  b.merge(a);
  CHECK(b.count() == all.count());
  CHECK(b.min() == all.min());
  CHECK(b.max() == all.max());
  CHECK(b.cells() == all.cells());
  CHECK(all.quantile(0.5) == Approx(0.0).margin(0.05));
  CHECK(all.quantile(0.95) == Approx(2.85).epsilon(0.2));
  CHECK(all.quantile(1.0) == all.max());
}

TEST_CASE("Cancellation stops a study within 100 ms", "[study]") {
  Study st = smallStudy(4);
  st.base.run.duration_s = 2000.0;  // 2e6 steps a run: far longer than the test
  std::atomic<bool> cancel{false};
  StudyRunOptions o;
  o.jobs = 2;
  o.cancel = &cancel;
  StudyRunResult result;
  std::chrono::steady_clock::time_point returned;
  std::thread runner([&] {
    result = runStudy(st, o);
    returned = std::chrono::steady_clock::now();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto asked = std::chrono::steady_clock::now();
  cancel = true;
  runner.join();
  const double latency_ms = std::chrono::duration<double, std::milli>(returned - asked).count();
  INFO("latency " << latency_ms << " ms");
  CHECK(result.cancelled);
  CHECK(result.runs_done == 0);
  CHECK(latency_ms < 100.0);
}

TEST_CASE("A faulting run is a result: not OK, aborted at its time; the others run", "[study]") {
  Study st = smallStudy(2);
  st.base.run.duration_s = 1.0;
  st.base.controller.Mbar = 0.001;
  st.base.profile.drive.i_max_A = 100;
  StudyGridAxis gamma;
  gamma.name = "gamma";
  gamma.values = {3.0, 1e4};
  st.grid.push_back(gamma);
  StudyRunOptions o;
  o.jobs = 2;
  const StudyRunResult r = runStudy(st, o);
  REQUIRE(r.runs_done == 4);
  const MemberResult& bad = r.results[2];  // member 0 at gamma = 1e4
  CHECK(bad.level == VerdictLevel::NotOk);
  CHECK_FALSE(std::isnan(bad.metrics.back()));
  CHECK(bad.metrics.back() < 1.0);
  CHECK_THAT(bad.reasons, Catch::Contains("aborted") || Catch::Contains("diverged"));
  CHECK(std::isnan(r.results[0].metrics.back()));  // gamma = 3 runs to its end
  CHECK(worstRun(r.results) >= 2);
  const StudySamples s = sampleStudy(st);
  CHECK_THAT(summaryJson(st, s, r.results, ""), Catch::Contains("\"not_ok\": 2"));
}

TEST_CASE("Study files: a valid one reads, studyToJson reads back the same", "[study]") {
  const std::string text = studyText(
      R"("seed": 3, "variations": [{"field": "patient.body_mass_kg", "percent": 15,
          "distribution": "normal", "sigmas": 2}, {"field": "orthosis.coulomb_Nm",
          "range": [0.1, 0.3]}], "grid": [{"name": "rho", "values": [2, 3]},
          {"name": "switching", "values": ["pseudo", "sat"]}])");
  CHECK(parseErrors(text).empty());
  Problems problems;
  ProfileDirs dirs{kjosim::test::bundledProfilesDir(), "/nonexistent"};
  const auto st =
      parseStudy(text, kjosim::test::bundledProfilesDir() + "/studies/t.json", dirs, problems);
  REQUIRE(st);
  CHECK(st->gridPoints() == 4);
  CHECK(st->variations[0].low == Approx(59.5));
  CHECK(gridSettings(*st, 3) == std::vector<std::string>{"rho=3", "switching=sat"});
  const std::string canonical = studyToJson(*st);
  const auto again = parseStudy(canonical, "/tmp/x/study.json", dirs, problems);
  REQUIRE(again);
  CHECK(problems.empty());
  CHECK(studyToJson(*again) == canonical);
  CHECK(sampleStudy(*again).values == sampleStudy(*st).values);
}

TEST_CASE("Study files: bad ones are refused with the field, the rule and the value", "[study]") {
  const std::string f = kjosim::test::bundledProfilesDir() + "/studies/t.json: ";
  CHECK_THAT(parseErrors(R"({"kind": "study", "members": 5})"),
             Catch::Contains(f + "base: is missing (required)"));
  CHECK_THAT(parseErrors(studyText(R"("membres": 4)")),
             Catch::Contains(f + "membres: unknown field (did you mean \"members\"?)"));
  CHECK_THAT(parseErrors(std::string(R"({"kind": "study", "members": 0, )") + kBase + "}"),
             Catch::Contains(f + "members: must be a whole number from 1 to 100000 (got 0)"));
  CHECK_THAT(
      parseErrors(studyText(R"("variations": [{"field": "patient.body_mass", "percent": 10}])")),
      Catch::Contains(f + "variations[0].field: is not a numeric profile field (got "
                          "\"patient.body_mass\"); did you mean patient.body_mass_kg"));
  CHECK_THAT(
      parseErrors(studyText(
          R"("variations": [{"field": "patient.body_mass_kg", "percent": 10, "range": [1, 2]}])")),
      Catch::Contains(f + "variations[0]: give either \"percent\""));
  CHECK_THAT(parseErrors(studyText(
                 R"("variations": [{"field": "patient.height_m", "range": [1.5, 2.5]}])")),
             Catch::Contains(f + "variations[0].range: patient.height_m would span 1.5 to 2.5 m, "
                                 "but it must be >= 0.8 and <= 2.3 m (got 2.5)"));
  CHECK_THAT(parseErrors(
                 studyText(R"("variations": [{"field": "patient.shank_mass_kg", "percent": 10}])")),
             Catch::Contains(f + "variations[0].percent: the base profile derives"));
  CHECK_THAT(parseErrors(studyText(
                 R"("variations": [{"field": "drive.km_Nm_per_A", "percent": 5, "sigmas": 3}])")),
             Catch::Contains(f + "variations[0].sigmas: only applies to"));
  CHECK_THAT(parseErrors(studyText(R"("grid": [{"name": "rho", "values": [-1]}])")),
             Catch::Contains(f + "grid[0].values[0]: must be"));
  CHECK_THAT(parseErrors(studyText(R"("grid": [{"name": "switching", "values": ["soft"]}])")),
             Catch::Contains(f + "grid[0].values[0]: must be one of \"pseudo\", \"sign\", "
                                 "\"sat\", \"tanh\" (got \"soft\")"));
  CHECK_THAT(parseErrors(studyText(R"("grid": [{"name": "roh", "values": [1]}])")),
             Catch::Contains(f + "grid[0].name: is not a controller parameter (got \"roh\")"));
  CHECK_THAT(parseErrors(studyText(R"("spasm_seeds": true)")),
             Catch::Contains(f + "spasm_seeds: needs the base profile's human_torque.mode "
                                 "\"spasm\" (got \"none\")"));
  CHECK_THAT(parseErrors(std::string(R"({"kind": "study", "members": 100000, "base": {"profile":
                 "reference-adult", "trajectory": "../trajectories/seated-extension.json", "run":
                 {"duration_s": 600, "theta0_deg": 90}}})")),
             Catch::Contains(f + "members: the study has 60000100000 control steps in all"));
  CHECK_THAT(parseErrors(std::string(R"({"kind": "study", "members": 2, "base": {"profile":
                 "reference-adult", "trajectory": "../trajectories/seated-extension.json",
                 "run": {"duration_s": 1, "theta0_deg": 90, "dt_s": 0}}})")),
             Catch::Contains(f + "base.run.dt_s: must be >= 5e-05"));
  CHECK_THAT(parseErrors(studyText(R"("envelope_bin_s": 5)")),
             Catch::Contains(f + "envelope_bin_s: must be >= 0.001 and <= 0.5 s (got 5)"));
  CHECK_THAT(parseErrors(R"({"kind": "study", "members": 1, "members": 2})"),
             Catch::Contains(f + "members: appears twice"));
}

TEST_CASE("A member whose sampled profile breaks a cross-field rule is a result", "[study]") {
  Study st = smallStudy(6);
  st.variations.clear();
  st.base.profile.patient.shank_mass_kg = 10.0;  // 15 % of 66.7 kg: lighter members break it
  StudyVariation mass;
  mass.field = "patient.body_mass_kg";
  mass.relative = false;
  mass.low = 50.0;
  mass.high = 70.0;
  mass.nominal = 70.0;
  st.variations.push_back(mass);
  StudyRunOptions o;
  o.jobs = 2;
  const StudyRunResult r = runStudy(st, o);
  REQUIRE(r.runs_done == 6);
  const StudySamples s = sampleStudy(st);
  int refused = 0;
  for (std::size_t m = 0; m < 6; ++m) {
    const bool breaks = s.values[m][0] * 0.15 < 10.0;
    INFO("member " << m << " mass " << s.values[m][0]);
    CHECK(breaks == (r.results[m].reasons.rfind("cannot run: ", 0) == 0));
    if (breaks) {
      ++refused;
      CHECK(r.results[m].level == VerdictLevel::NotOk);
      CHECK_THAT(r.results[m].reasons, Catch::Contains("15 % of the body mass"));
    }
  }
  CHECK(refused >= 3);  // the range below 66.7 kg is 84 % of it
  CHECK_THAT(membersCsv(st, s, r.results), Catch::Contains("cannot run: "));
}

TEST_CASE("The kernel fit every run of a study asks for is the same bits when kept", "[study]") {
  // fitPowerKernel() keeps its fits per process (a study's runs all ask for the same one); a
  // kept fit must be the fit itself, and other arguments must get their own.
  const SumOfExponentials a = fitPowerKernel(0.99, 1e-3, 20.0, 1e-10);
  const SumOfExponentials b = fitPowerKernel(0.99, 1e-3, 20.0, 1e-10);
  CHECK(a.rate == b.rate);
  CHECK(a.weight == b.weight);
  CHECK(a.max_relative_error == b.max_relative_error);
  const SumOfExponentials longer = fitPowerKernel(0.99, 1e-3, 1000.0, 1e-10);
  CHECK(longer.rate.size() > a.rate.size());  // a longer horizon needs more exponentials
  const SumOfExponentials other_beta = fitPowerKernel(0.5, 1e-3, 20.0, 1e-10);
  CHECK(other_beta.weight != a.weight);
  CHECK_THROWS_AS(fitPowerKernel(0.99, 1e-3, std::nan(""), 1e-10), std::invalid_argument);
}
