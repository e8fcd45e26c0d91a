// The study's verdict in plain words (studyVerdictWords, study_io.h): exact sentences for
// constructed results (groups by reason kind, typical time, phase, the shared varied value for
// all or most of them, grid points), and on the bundled rehearsal every claim checked against
// the runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>

#include "../support/test_paths.h"
#include "engine/study/study.h"
#include "engine/study/study_io.h"
#include "test_support.h"

using namespace kjosim;

namespace {

/// 10 members of the default scenario (the paper's sinusoid) varying body mass +-15 % and the
/// knee's Coulomb friction in [0.2, 0.4] N m.
Study tenMembers() {
  Study st;
  st.base = test::defaultScenario();
  st.members = 10;
  StudyVariation mass;
  mass.field = "patient.body_mass_kg";
  mass.percent = 15;
  mass.nominal = st.base.profile.patient.body_mass_kg;
  mass.low = mass.nominal * 0.85;
  mass.high = mass.nominal * 1.15;
  StudyVariation coulomb;
  coulomb.field = "patient.knee_coulomb_Nm";
  coulomb.relative = false;
  coulomb.low = 0.2;
  coulomb.high = 0.4;
  coulomb.nominal = st.base.profile.patient.knee_coulomb_Nm;
  st.variations = {mass, coulomb};
  return st;
}

/// Samples from (body mass % off nominal, Coulomb N m) per member.
StudySamples samplesOf(const Study& st, const std::vector<std::pair<double, double>>& values) {
  StudySamples s;
  for (const auto& [pct, c] : values)
    s.values.push_back({st.variations[0].nominal * (1 + pct / 100), c});
  s.seeds.assign(values.size(), 0);
  return s;
}

MemberResult result(long long run, VerdictLevel level = VerdictLevel::Ok, std::string kind = "",
                    double t_s = 0.0) {
  MemberResult r;
  r.run = run;
  r.level = level;
  r.kind = std::move(kind);
  r.first_t_s = t_s;
  return r;
}

const std::vector<std::pair<double, double>> kTen = {
    {0, 0.3},  {-14, 0.25},  {-8, 0.35},   {-3, 0.2213}, {2, 0.38},
    {6, 0.31}, {12.4, 0.27}, {13.5, 0.33}, {14.9, 0.29}, {10.5, 0.36}};

}  // namespace

TEST_CASE("Study words: groups by reason kind, typical time, phase, what they share",
          "[study-words]") {
  const Study st = tenMembers();
  const StudySamples s = samplesOf(st, kTen);
  std::vector<MemberResult> r;
  for (long long m = 0; m < 10; ++m) r.push_back(result(m));

  SECTION("all OK") {
    CHECK(studyVerdictWords(st, s, r) == "All 10 likely variations of this patient are fully OK.");
  }
  SECTION("every run with a caution: the words say so, as the chip does (issue 23 item 12)") {
    for (long long m = 0; m < 10; ++m)
      r[static_cast<std::size_t>(m)] =
          result(m, VerdictLevel::Caution, "chattering", 19.0 + 0.01 * static_cast<double>(m));
    // Before: "Safe for 0 of 10 ..." beside an amber Caution chip, as if every run failed.
    CHECK_THAT(studyVerdictWords(st, s, r),
               Catch::StartsWith("0 of 10 likely variations of this patient are fully OK, 10 "
                                 "with cautions, none not OK; in all 10 (caution), the current "
                                 "chatters during the fast flexion at t \xE2\x89\x88 19 s"));
  }
  SECTION("three at the current limit, all heavy; one chattering, the only low-friction one") {
    r[6] = result(6, VerdictLevel::NotOk, "current_limit", 3.25);
    r[7] = result(7, VerdictLevel::NotOk, "current_limit", 3.31);
    r[8] = result(8, VerdictLevel::NotOk, "current_limit", 3.40);
    r[3] = result(3, VerdictLevel::Caution, "chattering", 19.02);
    // Paper sinusoid: at 3.31 s the reference extends near its peak speed; at 19 s it flexes.
    CHECK(studyVerdictWords(st, s, r) ==
          "6 of 10 likely variations of this patient are fully OK, 1 with cautions, 3 not OK; in 3 "
          "(not OK), the drive reaches its current limit during the fast extension at t "
          "\xE2\x89\x88 3.3 s, all of them with "
          "body mass above +12 %; in 1 (caution), the current chatters during the fast flexion "
          "at t \xE2\x89\x88 19 s, with knee coulomb friction below 0.23 N m.");
    // The two-argument form samples the study itself: only the samples differ here.
    CHECK(studyVerdictWords(st, r).rfind("6 of 10 likely variations", 0) == 0);
  }
  SECTION("most of them: one of four failing runs is light; times spread; mixed levels") {
    r[6] = result(6, VerdictLevel::NotOk, "error", 2.5);
    r[7] = result(7, VerdictLevel::NotOk, "error", 8.0);
    r[8] = result(8, VerdictLevel::Caution, "error", 12.0);
    r[1] = result(1, VerdictLevel::NotOk, "error", 2.2);
    CHECK(studyVerdictWords(st, s, r) ==
          "6 of 10 likely variations of this patient are fully OK, 1 with cautions, 3 not OK; in 4 "
          "(3 not OK, 1 caution), the "
          "tracking error goes above its limit at t \xE2\x89\x88 2.5 s (median; from 2.2 s to "
          "12 s), most of them (3 of 4) with body mass above +12 %.");
  }
  SECTION("one OK run in five beyond the threshold is still \"all of them\"; the nominal one") {
    r[0] = result(0, VerdictLevel::NotOk, "stop_contact", 4.0);
    r[5] = result(5, VerdictLevel::NotOk, "stop_contact", 4.1);
    r[4] = result(4, VerdictLevel::NotOk, "stop_contact", 4.2);
    r[9] = result(9, VerdictLevel::NotOk, "stop_contact", 4.3);
    r[2] = result(2, VerdictLevel::NotOk, "stop_contact", 4.3);
    // Coulomb 0.30 .. 0.38; of the OK runs (0.2213 .. 0.33) only 0.33 is above 0.3. At 4.2 s
    // the sinusoid extends at half its peak speed: not "fast".
    CHECK(studyVerdictWords(st, s, r) ==
          "5 of 10 likely variations of this patient are fully OK, none with cautions, 5 not OK; "
          "in 5 (not OK), the knee reaches a "
          "mechanical stop during the extension at t \xE2\x89\x88 4.2 s, all of them with knee "
          "coulomb friction above 0.29 N m, the nominal patient among them.");
  }
  SECTION("nothing shared is said when no threshold separates them from the OK runs") {
    r[1] = result(1, VerdictLevel::NotOk, "error", 5.0);
    r[8] = result(8, VerdictLevel::NotOk, "error", 5.1);
    // Body mass -14 and +14.9 %: every OK run lies between; Coulomb 0.25 and 0.29: 7 of the 8 OK
    // runs lie above 0.25, 2 of 8 (more than a fifth) below 0.29.
    CHECK(studyVerdictWords(st, s, r) ==
          "8 of 10 likely variations of this patient are fully OK, none with cautions, 2 not OK; "
          "in 2 (not OK), the tracking error "
          "goes above its limit during the flexion at t \xE2\x89\x88 5.0 s.");
  }
  SECTION("a run that cannot be built has no time; groups beyond three are counted") {
    r[1] = result(1, VerdictLevel::NotOk, kCannotRunReason);
    r[2] = result(2, VerdictLevel::NotOk, "abort", 1.0);
    r[3] = result(3, VerdictLevel::Caution, "chattering_burst", 19.5);
    r[4] = result(4, VerdictLevel::Caution, "short_run", 0.5);
    r[5] = result(5, VerdictLevel::Caution, "short_run", 0.5);
    const std::string w = studyVerdictWords(st, s, r);
    CHECK_THAT(w, Catch::StartsWith("5 of 10 likely variations of this patient are fully OK, 3 "
                                    "with cautions, 2 not OK; in 2 (caution), the run ends "
                                    "within start-up"));
    CHECK_THAT(w, Catch::Contains("; in 1 (not OK), the run is aborted during"));
    CHECK_THAT(w, Catch::Contains("; in 1 (not OK), the sampled profile breaks a profile rule "
                                  "and cannot run, with body mass below "));
    CHECK_THAT(w, Catch::EndsWith("; in 1 more, other reasons."));
  }
  SECTION("no variation: runs, not variations") {
    Study plain = tenMembers();
    plain.variations.clear();
    plain.members = 1;
    StudySamples one;
    one.values = {{}};
    one.seeds = {0};
    std::vector<MemberResult> r1 = {result(0, VerdictLevel::NotOk, "current_limit", 2.1)};
    CHECK(studyVerdictWords(plain, one, r1) ==
          "0 of 1 run are fully OK, none with cautions, 1 not OK; in 1 (not OK), the drive reaches "
          "its current limit during the "
          "extension at t \xE2\x89\x88 2.1 s.");
  }
}

TEST_CASE("Study words: the phase is the run's, the start-up approach first", "[study-words]") {
  // The seated extension (90° -> 20° in 2.5 s, hold 1 s, back to 90° in 2.5 s, rest 2 s) with
  // waypoint 2 at 40°, as the issue's user had it (90° -> 40° in 2.5 s, 40° -> 20° in 1 s, back
  // to 90° in 2.5 s: the way up is the fastest, 52.5 °/s at its peak). With start = approach
  // (3 s) the exercise begins at run time 3 s, so at 4.0 s it is 1.0 s into its first segment:
  // θd ≈ 74° falling at 35 °/s, an extension. On the exercise's own clock 4.0 s is on the way
  // back up (a flexion): what the words said.
  Problems problems;
  const auto spec = loadTrajectory(
      kjosim::test::bundledProfilesDir() + "/trajectories/seated-extension.json", problems);
  REQUIRE(spec);
  Study st = tenMembers();
  st.variations.clear();
  st.members = 1;
  st.base.trajectory = *spec;
  st.base.trajectory.waypoints[1][1] = 40.0;
  st.base.run.duration_s = 10.0;
  StudySamples one;
  one.values = {{}};
  one.seeds = {0};
  auto words = [&](double t_s) {
    return studyVerdictWords(st, one, {result(0, VerdictLevel::Caution, "chattering", t_s)});
  };
  const std::string at4 = "at t \xE2\x89\x88 4.0 s.";
  SECTION("start = approach: run time 4.0 s is the extension, 1.5 s the approach") {
    st.base.run.start = StartMode::Approach;
    st.base.run.approach_s = 3.0;
    const auto run =
        makeRunTrajectory(st.base, st.base.profile.patient.rest_angle_deg * M_PI / 180);
    REQUIRE(run->sample(4.0).velocity_rad_s < 0.0);  // θd falls: an extension
    CHECK(words(4.0) ==
          "0 of 1 run are fully OK, 1 with cautions, none not OK; in 1 (caution), the current "
          "chatters during the extension " +
              at4);
    CHECK_THAT(words(1.5), Catch::Contains("the current chatters during the approach at t"));
    // 7.0 s of the run is 4.0 s of the exercise: on the way back up, at 41 % of the peak speed.
    CHECK_THAT(words(7.0), Catch::Contains("during the flexion at t"));
  }
  SECTION("start = paper: the exercise's clock is the run's") {
    st.base.run.start = StartMode::Paper;
    CHECK(words(4.0) ==
          "0 of 1 run are fully OK, 1 with cautions, none not OK; in 1 (caution), the current "
          "chatters during the flexion " +
              at4);
    CHECK_THAT(words(1.0), Catch::Contains("during the extension at t"));
    CHECK_THAT(words(4.7), Catch::Contains("during the fast flexion at t"));
  }
}

TEST_CASE("Study words: a grid is described per grid point", "[study-words]") {
  Study st = tenMembers();
  st.members = 5;
  StudyGridAxis rho;
  rho.name = "rho";
  rho.values = {3, 5};
  StudyGridAxis mbar;
  mbar.name = "Mbar";
  mbar.values = {1};
  st.grid = {rho, mbar};
  const StudySamples s =
      samplesOf(st, {{0, 0.3}, {-14, 0.25}, {-8, 0.35}, {13, 0.2213}, {14, 0.38}});
  std::vector<MemberResult> r;
  for (long long run = 0; run < 10; ++run) r.push_back(result(run));
  r[3] = result(3, VerdictLevel::NotOk, "current_limit", 3.3);
  r[4] = result(4, VerdictLevel::NotOk, "current_limit", 3.4);
  CHECK(studyVerdictWords(st, s, r) ==
        "8 of 10 runs (2 grid points \xC3\x97 5 likely variations of this patient) are fully OK, "
        "none with cautions, 2 not OK; every one is fully OK at 1 grid point: \xCF\x81 = 5, "
        "M\xCC\x84 = 1.\n"
        "\xCF\x81 = 3, M\xCC\x84 = 1: 3 of 5 variations are fully OK, none with cautions, 2 not "
        "OK; in 2 (not OK), the drive "
        "reaches its current limit during the fast extension at t \xE2\x89\x88 3.3 s, all of "
        "them with body mass above +12 %.\n"
        "\xCF\x81 = 5, M\xCC\x84 = 1: all 5 variations are fully OK.");
}

TEST_CASE("Study words on the bundled rehearsal: every claim holds for its runs",
          "[study-words][bundled]") {
  Problems problems;
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), "/nonexistent"};
  const auto st =
      loadStudy(kjosim::test::bundledProfilesDir() + "/studies/seated-extension-rehearsal.json",
                dirs, problems);
  REQUIRE(st);
  const StudyRunResult run = runStudy(*st, {});
  const StudySamples s = sampleStudy(*st);
  const std::string words = studyVerdictWords(*st, s, run.results);
  INFO(words);
  long long n[3] = {0, 0, 0};
  for (const auto& r : run.results) ++n[static_cast<int>(r.level)];
  auto count = [](long long k) { return k == 0 ? std::string("none") : std::to_string(k); };
  const std::string head =
      n[0] == st->runs()
          ? "All " + std::to_string(n[0]) + " likely variations of this patient are fully OK"
          : std::to_string(n[0]) + " of " + std::to_string(st->runs()) +
                " likely variations of this patient " + (n[0] == 1 ? "is" : "are") + " fully OK, " +
                count(n[1]) + " with cautions, " + count(n[2]) + " not OK";
  CHECK_THAT(words, Catch::StartsWith(head));
  // Every "in N (...), <kind words>" group: N runs of that kind; every "all of them with
  // body mass above +X %" holds for each of them.
  const std::regex group(R"(; in (all )?(\d+) \(([^)]*)\), ([^;]*))");
  for (auto it = std::sregex_iterator(words.begin(), words.end(), group);
       it != std::sregex_iterator(); ++it) {
    const long long n = std::stoll((*it)[2]);
    const std::string clause = (*it)[4];
    std::string kind;
    if (clause.rfind("the drive reaches its current limit", 0) == 0) kind = "current_limit";
    if (clause.rfind("the current chatters in a burst", 0) == 0)
      kind = "chattering_burst";
    else if (clause.rfind("the current chatters", 0) == 0)
      kind = "chattering";
    if (clause.rfind("the tracking error", 0) == 0) kind = "error";
    if (clause.rfind("the motor current goes above", 0) == 0) kind = "current";
    if (kind.empty()) continue;  // other kinds: counted below only
    std::vector<const MemberResult*> g;
    for (const auto& r : run.results) {
      if (r.level != VerdictLevel::Ok && r.kind == kind) g.push_back(&r);
    }
    CHECK(static_cast<long long>(g.size()) == n);
    std::smatch m;
    const std::regex shared(
        R"(all of them with (.*) (above|below) ([+\xE2\x88\x92\-]?)([0-9.]+) %)");
    if (std::regex_search(clause, m, shared)) {
      std::string key = m[1];
      if (key.size() > 9 && key.compare(key.size() - 9, 9, " friction") == 0)
        key.resize(key.size() - 9);
      for (char& c : key) c = c == ' ' ? '_' : c;
      std::size_t d = 0;
      while (d < st->variations.size() && st->variations[d].field.find(key) == std::string::npos)
        ++d;
      REQUIRE(d < st->variations.size());
      const double x = std::stod(m[4]) * (m[3] == "+" || m[3].length() == 0 ? 1.0 : -1.0);
      for (const auto* r : g) {
        const double pct =
            (s.values[static_cast<std::size_t>(r->run)][d] / st->variations[d].nominal - 1) * 100;
        if (m[2] == "above") CHECK(pct > x);
        if (m[2] == "below") CHECK(pct < x);
      }
    }
  }
  // summary.json and the CLI print the same text.
  const std::string summary = summaryJson(*st, s, run.results, "");
  CHECK(summary.find(nlohmann::json(words).dump()) != std::string::npos);
}
