// Controller changes during a run (controller_changes.h) and the engine's emergency stop
// (Simulation::emergencyStop): applied between two steps at the recorded time, reproducible from
// a session, validated like every other file field; the stop row strictly after the last row.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>

#include "engine/control/controller_changes.h"
#include "engine/io/recorder.h"
#include "test_support.h"

using namespace kjosim;

namespace {

using test::csvOfRun;
using test::shortDefaultScenario;

}  // namespace

TEST_CASE("a scheduled change applies from the first row at or after its time", "[changes]") {
  Scenario sc = shortDefaultScenario();
  sc.controller_changes = {{1.2345, "k", 1.2, {}}, {2.0, "switching", 0.0, "sign"}};
  Simulation sim(sc);
  Scenario plain = shortDefaultScenario();
  Simulation reference(plain);
  long long first_different = -1;
  while (sim.advance()) {
    REQUIRE(reference.advance());
    if (first_different < 0 && sim.sample().surface_rad_s != reference.sample().surface_rad_s)
      first_different = sim.stepsDone() - 1;
  }
  // 1.2345 s is not a control instant: the change applies at t = 1.235 s (row 1235).
  CHECK(first_different == 1235);
  REQUIRE(sim.appliedChanges().size() == 2);
  CHECK(sim.appliedChanges()[0] == ControllerChange{1.235, "k", 1.2, {}});
  CHECK(sim.appliedChanges()[1] == ControllerChange{2.0, "switching", 0.0, "sign"});
  CHECK(sim.scenario().controller.k == 1.2);
  CHECK(sim.scenario().controller.switching == SwitchingFunction::Sign);
}

TEST_CASE("live changes recorded by the engine, saved as a session, reproduce the run bit for bit",
          "[changes]") {
  // GUI-style: the bridge applies the user's changes between two steps of a running Simulation.
  Scenario sc = shortDefaultScenario();
  Simulation live(sc);
  std::string live_csv = csvHeader(live.regressorSize());
  while (live.advance()) {
    appendCsvRow(live_csv, live.sample(), live.regressorSize());
    if (live.stepsDone() == 777) REQUIRE(live.applyControllerChanges({{0.0, "k", 1.5, {}}}) == "");
    if (live.stepsDone() == 1500) {
      ControllerParams p = live.scenario().controller;
      p.rho = 4.25;
      p.eta = 0.3;
      REQUIRE(live.applyControllerParams(p) == "");  // the older whole-parameter path
    }
    if (live.stepsDone() == 2222)
      REQUIRE(live.applyControllerChanges({{0.0, "i_max", 6.5, {}}}) == "");
  }
  REQUIRE(live.appliedChanges().size() == 4);
  CHECK(live.appliedChanges()[0].t_s == 0.777);
  CHECK(live.appliedChanges()[1].t_s == 1.5);
  CHECK(live.appliedChanges()[3].t_s == 2.222);

  Scenario session = sc;
  session.controller_changes = live.appliedChanges();
  Problems problems;
  const auto loaded = parseSession(sessionToJson(session), "s.json", {}, problems);
  REQUIRE(problems.empty());
  REQUIRE(loaded);
  CHECK(loaded->controller_changes == live.appliedChanges());
  Simulation replay(*loaded);
  const std::string replay_csv = csvOfRun(replay);
  CHECK(replay_csv.size() == live_csv.size());
  CHECK(replay_csv == live_csv);  // identical bytes: shortest round-trip digits of every value
  // And the changes did change the run.
  Simulation plain(sc);
  CHECK(csvOfRun(plain) != live_csv);
}

TEST_CASE("a session's controller_changes are validated like any other field", "[changes]") {
  const std::string head = sessionToJson(shortDefaultScenario(2.0));
  auto withChanges = [&](const std::string& changes) {
    std::string text = head;
    text.insert(text.rfind('}'), ",\n  \"controller_changes\": " + changes + "\n");
    return text;
  };
  auto problemsOf = [&](const std::string& changes) {
    Problems problems;
    parseSession(withChanges(changes), "s.json", {}, problems);
    std::string all;
    for (const auto& p : problems) all += p.str() + "\n";
    return all;
  };
  CHECK(problemsOf("[[0.5, \"k\", 2], [0.5, \"rho\", 4], [1.0, \"switching\", \"tanh\"]]") == "");
  CHECK_THAT(problemsOf("[[0.5, \"kp\", 2]]"),
             Catch::Contains("controller_changes[0]: unknown parameter \"kp\""));
  CHECK_THAT(problemsOf("[[0.5, \"beta\", 0.9]]"),
             Catch::Contains("beta can only change between runs"));
  CHECK_THAT(problemsOf("[[0.5, \"rho\", -1]]"), Catch::Contains("controller_changes[0]: rho"));
  CHECK_THAT(problemsOf("[[2.5, \"k\", 1]]"),
             Catch::Contains("t_s must be within the run, 0 to 2 s (got 2.5 s)"));
  CHECK_THAT(problemsOf("[[1, \"k\", 1], [0.5, \"k\", 2]]"),
             Catch::Contains("controller_changes[1]: t_s must not decrease"));
  CHECK_THAT(problemsOf("[[1, \"k\", 1], [1, \"k\", 2]]"),
             Catch::Contains("k is changed twice at t = 1 s"));
  CHECK_THAT(problemsOf("[[1, \"k\"]]"), Catch::Contains("must be [t_s, name, value]"));
  CHECK_THAT(problemsOf("[[1, \"k\", \"big\"]]"), Catch::Contains("k must be a number"));
  CHECK_THAT(problemsOf("[[1, \"switching\", \"bang\"]]"),
             Catch::Contains("switching must be pseudo|sign|sat|tanh"));
  CHECK_THAT(problemsOf("{}"), Catch::Contains("must be a list of [t_s, name, value]"));
  // An old session without the field still loads, with no changes; and one is written only
  // when there are changes.
  Problems problems;
  const auto old = parseSession(head, "old.json", {}, problems);
  REQUIRE(old);
  CHECK(old->controller_changes.empty());
  CHECK(head.find("controller_changes") == std::string::npos);
}

TEST_CASE("emergencyStop(): a zero-current row one control period after the last row",
          "[changes][stop]") {
  Scenario sc = shortDefaultScenario();
  Simulation sim(sc);
  CHECK_FALSE(Simulation(sc).emergencyStop());  // nothing commanded yet: no row
  for (int i = 0; i < 1234; ++i) REQUIRE(sim.advance());
  const Sample last = sim.sample();
  REQUIRE(last.t_s == 1.233);
  REQUIRE(last.current_A != 0.0);
  const long long steps = sim.metrics().steps;
  REQUIRE(sim.emergencyStop());
  const Sample& stop = sim.sample();
  CHECK(stop.t_s == 1.234);  // strictly increasing time, the next control instant
  CHECK(stop.t_s > last.t_s);
  CHECK(stop.current_A == 0.0);
  CHECK(stop.current_cmd_A == 0.0);
  CHECK_FALSE(stop.saturated);
  CHECK(stop.emergency_stop);
  CHECK_FALSE(last.emergency_stop);
  // The state reached under the last command, not a copy of the last row.
  CHECK(stop.theta_rad != last.theta_rad);
  CHECK(stop.theta_d_rad != last.theta_d_rad);
  CHECK(std::isfinite(stop.surface_rad_s));
  CHECK(sim.emergencyStopped());
  CHECK_FALSE(sim.advance());
  CHECK_FALSE(sim.emergencyStop());
  CHECK(sim.metrics().steps == steps + 1);
  CHECK(sim.metrics().duration_s == Approx(1.234).epsilon(1e-12));
  std::string row;
  appendCsvRow(row, stop, 4);
  // saturated, stop_contact, emergency_stop, the measured angle and velocity (§9), then the
  // external torque (§10).
  std::vector<std::string> cells;
  std::stringstream cells_in(row.substr(0, row.size() - 1));
  for (std::string c; std::getline(cells_in, c, ',');) cells.push_back(c);
  REQUIRE(cells.size() >= 6);
  CHECK(cells[cells.size() - 6] + cells[cells.size() - 5] + cells[cells.size() - 4] == "001");
  CHECK(std::strtod(cells[cells.size() - 3].c_str(), nullptr) == stop.theta_meas_rad);
  CHECK(std::strtod(cells[cells.size() - 2].c_str(), nullptr) == stop.omega_meas_rad_s);
  CHECK(cells.back() == "0");
}

TEST_CASE("the fields that wait for the next run are refused with one message each, live or file",
          "[changes]") {
  // The simulator's rule: the fields that are not live (FieldTraits::live) cannot change during
  // a run; the first one that differs is said, in field order.
  Simulation sim(test::defaultScenario());
  ControllerParams p = test::defaultScenario().controller;
  p.adaptation_when_saturated = SaturatedAdaptation::Freeze;
  CHECK(sim.applyControllerParams(p) ==
        "the adaptation while saturated can only change between runs");
  p.psi0 = InitialEstimate::Nominal;
  CHECK(sim.applyControllerParams(p) == "the initial estimate only matters at the start of a run");
  p = test::defaultScenario().controller;
  p.beta = 0.8;
  CHECK(sim.applyControllerParams(p) ==
        "beta can only change between runs (the fractional memory depends on it)");
  Profile profile;
  CHECK(applyControllerChange({0.0, "beta", 0.8, {}}, p, profile) ==
        "beta can only change between runs (the fractional memory depends on it)");
  p = test::defaultScenario().controller;
  p.rho = 4.0;
  p.switching = SwitchingFunction::Sat;
  CHECK(sim.applyControllerParams(p).empty());
}

TEST_CASE("two parameter sets are the same only when every field is, live or not", "[changes]") {
  // The Tune page offers Apply only when the tuned set differs from the controller's: a set that
  // differs in a field that waits for the next run (adaptation_when_saturated, the simulator
  // refuses it during a run like beta and psi0) is a different set.
  const ControllerParams a;
  ControllerParams b = a;
  CHECK(sameControllerSettings(a, b));
  b.adaptation_when_saturated = SaturatedAdaptation::Freeze;
  CHECK(diffControllerParams(a, b, 0.0).empty());  // not a live change...
  CHECK_FALSE(sameControllerSettings(a, b));       // ...but another set
  for (auto change : {+[](ControllerParams& p) { p.beta = 0.8; },
                      +[](ControllerParams& p) { p.psi0 = InitialEstimate::Nominal; },
                      +[](ControllerParams& p) { p.regressor = RegressorKind::Extended; },
                      +[](ControllerParams& p) { p.type = ControllerType::Ismc; },
                      +[](ControllerParams& p) { p.Kd = 7.0; }}) {
    ControllerParams c = a;
    change(c);
    CHECK_FALSE(sameControllerSettings(a, c));
  }
}

TEST_CASE("a schedule names a field as --set does: a dotted path, or a key one field has",
          "[changes]") {
  // One lookup (scenario_fields.h) for --set and the schedule: "controller.rho" and
  // "drive.i_max_A" are the names --set takes; the file keeps the short name.
  const std::string head = sessionToJson(shortDefaultScenario(2.0));
  auto read = [&](const std::string& changes, std::string& problems_text) {
    std::string text = head;
    text.insert(text.rfind('}'), ",\n  \"controller_changes\": " + changes + "\n");
    Problems problems;
    auto sc = parseSession(text, "s.json", {}, problems);
    for (const auto& p : problems) problems_text += p.str() + "\n";
    return sc;
  };
  std::string problems;  // two names for the drive's limit at one time: one name, twice
  read("[[0.5, \"drive.i_max_A\", 5], [0.5, \"i_max_A\", 6]]", problems);
  CHECK(problems == "s.json: controller_changes[1]: i_max is changed twice at t = 0.5 s\n");
  std::string clean;
  const auto ok = read(
      "[[0.5, \"controller.rho\", 4], [0.5, \"drive.i_max_A\", 5], "
      "[1, \"controller.switching\", \"tanh\"], [1, \"k\", 2]]",
      clean);
  REQUIRE(ok);
  CHECK(clean.empty());
  REQUIRE(ok->controller_changes.size() == 4);
  CHECK(ok->controller_changes[0] == ControllerChange{0.5, "rho", 4.0, {}});
  CHECK(ok->controller_changes[1] == ControllerChange{0.5, "i_max", 5.0, {}});
  CHECK(ok->controller_changes[2] == ControllerChange{1.0, "switching", 0.0, "tanh"});
  CHECK(ok->controller_changes[3] == ControllerChange{1.0, "k", 2.0, {}});
  ControllerParams params;
  Profile profile;
  CHECK(applyControllerChange({0.0, "controller.rho", 3.5, {}}, params, profile).empty());
  CHECK(params.rho == 3.5);
  CHECK(applyControllerChange({0.0, "drive.i_max_A", 4.5, {}}, params, profile).empty());
  CHECK(profile.drive.i_max_A == 4.5);
  CHECK(applyControllerChange({0.0, "controller.beta", 0.8, {}}, params, profile) ==
        "beta can only change between runs (the fractional memory depends on it)");
  // Not a field a change may reach: unknown, with the list of the names it may carry.
  for (const char* name : {"controller.nonsense", "orthosis.coulomb_Nm", "coulomb_Nm"}) {
    CAPTURE(name);
    CHECK_THAT(applyControllerChange({0.0, name, 1.0, {}}, params, profile),
               Catch::StartsWith("unknown parameter \"" + std::string(name) + "\" (known: rho k"));
  }
  CHECK(canonicalChangeName("controller.k") == "k");
  CHECK(canonicalChangeName("nonsense") == "nonsense");
}
