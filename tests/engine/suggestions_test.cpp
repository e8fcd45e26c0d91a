// Suggestions for verdict reasons (engine/run/suggestions.h): every reason kind has one, applying
// one changes exactly the fields it names, the skip rules hold, a protocol's edits are of the
// reason's block, and where a suggestion clearly helps a rerun shows it.
#include "engine/run/suggestions.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/io/protocol_io.h"
#include "test_support.h"

namespace kjosim {
namespace {

/// Every reason kind the judge gives (verdict.cpp) and withEmergencyStop adds.
const std::vector<std::string> kReasonKinds = {
    "abort",      "stop_contact",     "error",     "current",       "current_limit",
    "chattering", "chattering_burst", "short_run", "emergency_stop"};

VerdictReason reason(const std::string& what, double t_s = 5.0) {
  return {VerdictLevel::NotOk, what, t_s, "test reason", ""};
}

bool hasId(const std::vector<Suggestion>& list, const std::string& id) {
  return std::any_of(list.begin(), list.end(), [&](const Suggestion& s) { return s.id == id; });
}

Suggestion byId(const std::vector<Suggestion>& list, const std::string& id) {
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const Suggestion& s) { return s.id == id; });
  REQUIRE(it != list.end());
  return *it;
}

/// The setup each kind typically comes from: PD on a 0-120 deg sinusoid at 0.3 Hz, which
/// overshoots into the flexion stop, for stop_contact, a run shorter than its start-up for
/// short_run, the default scenario otherwise.
Scenario setupFor(const std::string& what) {
  Scenario sc = test::shortDefaultScenario(8.0);
  if (what == "stop_contact") {
    sc.trajectory.offset_deg = 60.0;
    sc.trajectory.amplitude_deg = 60.0;
    sc.trajectory.frequency_Hz = 0.3;
    sc.controller.type = ControllerType::Pd;
  }
  if (what == "short_run") sc.run.duration_s = 1.0;
  return sc;
}

std::vector<VerdictReason> reasonsOf(const Scenario& sc) {
  Simulation sim(sc);
  while (sim.advance()) {
  }
  REQUIRE_FALSE(sim.fault());
  return sim.metrics().verdict.reasons;
}

const VerdictReason* find(const std::vector<VerdictReason>& reasons, const std::string& what) {
  for (const VerdictReason& r : reasons) {
    if (r.what == what) return &r;
  }
  return nullptr;
}

/// The whole scenario as text (the session file and the protocol's), to compare two setups.
std::string whole(const Scenario& sc) {
  return sessionToJson(sc) + "\n" + (sc.protocol ? protocolToJson(sc) : std::string());
}

/// Checks that applying `s` to `sc` sets each named field to its value and nothing else.
void checkAppliesExactly(const Scenario& sc, const Suggestion& s) {
  INFO(s.id << ": " << s.words);
  Scenario after = sc;
  REQUIRE(applySuggestion(after, s).empty());
  for (const ScenarioEdit& e : s.edits) CHECK(scenarioFieldText(after, e.path) == e.value);
  // Put the named fields back: what is left must be the scenario as it was.
  Scenario back = after;
  for (const ScenarioEdit& e : s.edits)
    REQUIRE(setScenarioField(back, e.path, scenarioFieldText(sc, e.path)).empty());
  CHECK(whole(back) == whole(sc));
  if (!s.edits.empty()) CHECK(whole(after) != whole(sc));
}

ProtocolSpec twoSinusoidBlocks() {
  ProtocolBlock a;
  a.name = "Warm-up";
  a.exercise.frequency_Hz = 0.25;
  a.exercise.phase_deg = -90.0;  // from 15 deg at rest: the moves between blocks are easy
  a.reps = 2;
  ProtocolBlock b = a;
  b.name = "Wide";
  b.exercise.offset_deg = 60.0;
  b.exercise.amplitude_deg = 50.0;
  ProtocolSpec p;
  p.blocks = {a, b};
  return p;
}

}  // namespace

TEST_CASE("Every reason kind has a suggestion, and each applies exactly as it says",
          "[suggestions]") {
  for (const std::string& what : kReasonKinds) {
    const Scenario sc = setupFor(what);
    const std::vector<Suggestion> list = suggestionsFor(reason(what), sc);
    INFO(what);
    REQUIRE_FALSE(list.empty());
    for (const Suggestion& s : list) {
      CHECK_FALSE(s.id.empty());
      CHECK_FALSE(s.words.empty());
      CHECK_FALSE(s.why.empty());
      CHECK((!s.edits.empty() || s.action == kTuneAction));
      checkAppliesExactly(sc, s);
    }
  }
}

TEST_CASE("The words and edits of each suggestion", "[suggestions]") {
  const Scenario sc = test::shortDefaultScenario(8.0);  // paper sinusoid 0.16 Hz, FFOASMC, pseudo
  const auto chatter = suggestionsFor(reason("chattering_burst"), sc);
  const Suggestion chi = byId(chatter, "chi_floor");
  CHECK(chi.words == "Keep a minimum boundary layer: \xCF\x87 floor 0.01 rad/s");
  CHECK(chi.edits.size() == 1);
  CHECK(chi.edits[0].str() == "controller.chi_min=0.01");
  CHECK(byId(chatter, "smoother_switching").edits[0].str() == "controller.switching=tanh");
  CHECK(byId(chatter, "tune_gains").action == "tune");
  CHECK(byId(chatter, "tune_gains").edits.empty());

  const Suggestion slow = byId(suggestionsFor(reason("error"), sc), "slow_down");
  CHECK(slow.words == "Slow the exercise to 80 %");
  REQUIRE(slow.edits.size() == 1);
  CHECK(slow.edits[0].str() == "trajectory.frequency_Hz=0.128");

  const Suggestion& range =
      byId(suggestionsFor(reason("stop_contact"), setupFor("stop_contact")), "reduce_range");
  CHECK(range.words ==
        "Reduce the range to 10\xE2\x80\x93"
        "100\xC2\xB0");
  REQUIRE(range.edits.size() == 2);
  CHECK(range.edits[0].str() == "trajectory.offset_deg=55");
  CHECK(range.edits[1].str() == "trajectory.amplitude_deg=45");

  const Suggestion& longer =
      byId(suggestionsFor(reason("short_run"), setupFor("short_run")), "run_longer");
  CHECK(longer.words == "Run for 12 s, past the 2 s start-up");
  REQUIRE(longer.edits.size() == 1);
  CHECK(longer.edits[0].str() == "run.duration_s=12");
}

TEST_CASE("A waypoint exercise is slowed and narrowed through its table", "[suggestions]") {
  Scenario sc = test::shortDefaultScenario(8.0);
  Problems problems;
  auto t =
      loadTrajectory(test::bundledProfilesDir() + "/trajectories/seated-extension.json", problems);
  REQUIRE(t);
  sc.trajectory = *t;  // 90 -> 20 deg in 2.5 s, 1 s hold, back in 2.5 s, 2 s rest
  const Suggestion slow = byId(suggestionsFor(reason("current"), sc), "slow_down");
  REQUIRE(slow.edits.size() == 1);
  CHECK(slow.edits[0].str() ==
        "trajectory.waypoints=[[0.0,90.0],[3.125,20.0],[4.375,20.0],[7.5,90.0],[10.0,90.0]]");
  checkAppliesExactly(sc, slow);
  // 20-90 deg is inside 10-100 deg already: no range to reduce.
  CHECK_FALSE(hasId(suggestionsFor(reason("stop_contact"), sc), "reduce_range"));
}

TEST_CASE("Suggestions that would change nothing or break a rule are not offered",
          "[suggestions]") {
  Scenario sc = test::shortDefaultScenario(8.0);
  SECTION("a chi floor already set") {
    sc.controller.chi_min = 0.005;
    CHECK_FALSE(hasId(suggestionsFor(reason("chattering"), sc), "chi_floor"));
  }
  SECTION("tanh already, and no chi floor for a switching function without chi") {
    sc.controller.switching = SwitchingFunction::Tanh;
    const auto list = suggestionsFor(reason("chattering"), sc);
    CHECK_FALSE(hasId(list, "smoother_switching"));
    CHECK_FALSE(hasId(list, "chi_floor"));
    CHECK(hasId(list, "tune_gains"));
  }
  SECTION("a law that reads neither (STA): tuning only") {
    sc.controller.type = ControllerType::Sta;
    const auto list = suggestionsFor(reason("chattering"), sc);
    REQUIRE(list.size() == 1);
    CHECK(list[0].id == "tune_gains");
  }
  SECTION("a range already inside the suggestion") {
    CHECK_FALSE(hasId(suggestionsFor(reason("stop_contact"), sc), "reduce_range"));  // 15-75
  }
  SECTION("a recorded exercise is not re-timed") {
    sc.trajectory.type = TrajectoryType::Csv;
    sc.trajectory.samples = {{0.0, 0.5}, {1.0, 0.8}, {2.0, 0.5}};
    CHECK_FALSE(hasId(suggestionsFor(reason("error"), sc), "slow_down"));
  }
  SECTION("not slower than a protocol block may go (10 % at the least)") {
    ProtocolSpec p = twoSinusoidBlocks();
    p.blocks[0].speed_first_percent = 12.0;  // 80 % of it is 9.6 %
    sc.run.start = StartMode::Approach;
    sc.protocol = p;
    fitRunToProtocol(sc);
    REQUIRE(checkScenario(sc).empty());
    CHECK_FALSE(hasId(suggestionsFor(reason("error", 1.0), sc), "slow_down"));
    CHECK(hasId(suggestionsFor(reason("error", 1.0), sc), "tune_gains"));
  }
  SECTION("a run long enough already") {
    sc.run.duration_s = 30.0;
    CHECK(suggestionsFor(reason("short_run"), sc).empty());
  }
  SECTION("a kind it does not know") {
    CHECK(suggestionsFor(reason("something_new"), sc).empty());
  }
}

TEST_CASE("A protocol run's suggestions edit the block the reason is in", "[suggestions]") {
  Scenario sc = test::shortDefaultScenario();
  sc.run.start = StartMode::Approach;
  sc.protocol = twoSinusoidBlocks();
  fitRunToProtocol(sc);
  REQUIRE(checkScenario(sc).empty());
  const auto plan = protocolPlanOf(sc);
  REQUIRE(plan);
  const double second_block_t =
      exerciseStart_s(sc.run) + 0.5 * (plan->blocks()[1].t_begin_s + plan->blocks()[1].t_end_s);
  const auto list = suggestionsFor(reason("stop_contact", second_block_t), sc);
  const Suggestion slow = byId(list, "slow_down");
  CHECK(slow.words == "Slow block 2 (Wide) to 80 % of its speed");
  REQUIRE(slow.edits.size() == 2);
  CHECK(slow.edits[0].str() == "protocol.blocks[1].speed_first_percent=80");
  CHECK(slow.edits[1].str() == "protocol.blocks[1].speed_last_percent=80");
  const Suggestion range = byId(list, "reduce_range");  // 10-110 deg: above 100
  REQUIRE(range.edits.size() == 1);
  CHECK(range.edits[0].str() == "protocol.blocks[1].range_max_deg=100");
  for (const Suggestion& s : list) checkAppliesExactly(sc, s);
  // The first block (15-75 deg) has no range to reduce; the approach counts as the first block.
  const auto first = suggestionsFor(reason("stop_contact", 0.5), sc);
  CHECK_FALSE(hasId(first, "reduce_range"));
  CHECK(byId(first, "slow_down").edits[0].path == "protocol.blocks[0].speed_first_percent");
}

TEST_CASE("The field edits refuse what their fields refuse", "[suggestions]") {
  Scenario sc = test::shortDefaultScenario();
  CHECK(setScenarioField(sc, "controller.chi_min", "5").find("must be") != std::string::npos);
  CHECK(setScenarioField(sc, "controller.switching", "smooth").find("must be") !=
        std::string::npos);
  CHECK(setScenarioField(sc, "nowhere.x", "1") == "unknown field");
  CHECK(setScenarioField(sc, "protocol.blocks[0].reps", "2") == "no such protocol block");
  CHECK(setScenarioField(sc, "trajectory.waypoints", "[[0, \"a\"]]").find("rows of numbers") !=
        std::string::npos);
  Suggestion bad{"x", "x", "x", {{"trajectory.frequency_Hz", "9"}}, ""};
  const Scenario before = sc;
  CHECK_FALSE(applySuggestion(sc, bad).empty());
  CHECK(whole(sc) == whole(before));
}

namespace {
/// Runs `sc`, applies the suggestion `id` its reason `what` gets, runs again: the reason is gone
/// (and `also`, a kind of the same cause, is not there instead).
void checkClears(const Scenario& sc, const std::string& what, const std::string& id,
                 const std::string& also = {}) {
  INFO(what << " / " << id);
  const auto before = reasonsOf(sc);
  const VerdictReason* r = find(before, what);
  REQUIRE(r);
  Scenario fixed = sc;
  REQUIRE(applySuggestion(fixed, byId(suggestionsFor(*r, sc), id)).empty());
  const auto after = reasonsOf(fixed);
  CHECK_FALSE(find(after, what));
  if (!also.empty()) CHECK_FALSE(find(after, also));
}
}  // namespace

TEST_CASE("Applied suggestions clear the reasons they are for", "[suggestions][runs]") {
  // The chattering burst of the decaying chi at 19 s: the chi floor, or tanh.
  checkClears(test::shortDefaultScenario(20.0), "chattering_burst", "chi_floor", "chattering");
  checkClears(test::shortDefaultScenario(20.0), "chattering_burst", "smoother_switching",
              "chattering");
  // PD's overshoot into the flexion stop: the range reduced.
  checkClears(setupFor("stop_contact"), "stop_contact", "reduce_range");
  // FFOASMC's 5.3 deg at the seated extension's reversal: the exercise slowed.
  Scenario extension = test::shortDefaultScenario(8.0);
  Problems problems;
  extension.trajectory =
      *loadTrajectory(test::bundledProfilesDir() + "/trajectories/seated-extension.json", problems);
  checkClears(extension, "error", "slow_down");
  // A run inside its start-up: run longer.
  checkClears(setupFor("short_run"), "short_run", "run_longer");
}

}  // namespace kjosim
