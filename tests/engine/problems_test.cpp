// Problems as data: each check returns FieldProblem {path, rule, value}, and the one formatting
// function gives the exact text the CLI, the files' messages and the exceptions showed before
// (issue 10 item 2: the old strings are rebuilt here the way the old code built them).
#include <catch2/catch.hpp>
#include <string>

#include "engine/io/io.h"
#include "engine/run/simulator.h"
#include "test_support.h"

using namespace kjosim;

TEST_CASE("a range violation is {path, rule, value}", "[problems]") {
  Profile p = test::referenceAdult();
  p.patient.body_mass_kg = 5.0;
  const FieldProblems problems = checkFields(p);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].path == "patient.body_mass_kg");
  CHECK(problems[0].rule == "must be >= 10 and <= 250 kg");
  CHECK(problems[0].value == "5");
  CHECK(problems[0].message() == "must be >= 10 and <= 250 kg (got 5)");
  CHECK(problems[0].str() == "patient.body_mass_kg: must be >= 10 and <= 250 kg (got 5)");

  // In a scenario the path starts at the scenario's root.
  Scenario sc = test::defaultScenario();
  sc.profile = p;
  const FieldProblems in_scenario = checkScenario(sc);
  REQUIRE(in_scenario.size() == 1);
  CHECK(in_scenario[0].path == "profile.patient.body_mass_kg");
  CHECK(in_scenario[0].rule == problems[0].rule);
  CHECK(in_scenario[0].value == "5");
  CHECK(in_scenario[0].section() == "profile");
  CHECK(in_scenario[0].str() ==
        "profile.patient.body_mass_kg: must be >= 10 and <= 250 kg (got 5)");
  // The form of the profile gets it on its own row's path.
  const FieldProblems for_form = problemsUnder(in_scenario, "profile");
  REQUIRE(for_form.size() == 1);
  CHECK(for_form[0] == problems[0]);
  CHECK(problemsUnder(in_scenario, "run").empty());
  CHECK(problemsUnder(in_scenario, "prof").empty());  // a section is a whole path component

  // A whole-number field: the same shape.
  sc = test::defaultScenario();
  sc.run.substeps = 0;
  const FieldProblems whole = checkScenario(sc);
  REQUIRE(whole.size() == 1);
  CHECK(whole[0].path == "run.substeps");
  CHECK(whole[0].rule == "must be a whole number from 1 to 1000");
  CHECK(whole[0].value == "0");
  CHECK(whole[0].str() == "run.substeps: must be a whole number from 1 to 1000 (got 0)");
}

TEST_CASE("a consistency violation is {path, rule, value}, and a file names it the same way",
          "[problems]") {
  Profile p = test::referenceAdult();
  p.patient.shank_mass_kg = 20.0;  // 29 % of 70 kg
  const FieldProblems problems = checkConsistency(p);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].path == "patient.shank_mass_kg");
  CHECK(problems[0].rule == "must be at most 15 % of the body mass");
  CHECK(problems[0].value == "20 kg of 70 kg");
  const std::string old_text =
      "patient.shank_mass_kg: must be at most 15 % of the body mass (got " + formatNumber(20.0) +
      " kg of " + formatNumber(70.0) + " kg)";
  CHECK(problems[0].str() == old_text);

  // Read from a file: {file, where = path, what = message()}, "file: path: rule (got value)".
  Problems file_problems;
  CHECK_FALSE(parseProfile(profileToJson(p), "p.json", file_problems));
  REQUIRE(file_problems.size() == 1);
  CHECK(file_problems[0].file == "p.json");
  CHECK(file_problems[0].where == "patient.shank_mass_kg");
  CHECK(file_problems[0].what == problems[0].message());
  CHECK(file_problems[0].str() == "p.json: " + old_text);

  // Inline in a session: under "profile".
  Scenario sc = test::defaultScenario();
  sc.profile = p;
  Problems session_problems;
  CHECK_FALSE(parseSession(sessionToJson(sc), "s.json", ProfileDirs{}, session_problems));
  REQUIRE(session_problems.size() == 1);
  CHECK(session_problems[0].where == "profile.patient.shank_mass_kg");
  CHECK(session_problems[0].str() == "s.json: profile." + old_text);

  // A rule without a value: the rule alone.
  const FieldProblem no_value{"overrides.inertia_kgm2", "the total inertia J must be > 0 kg m^2",
                              ""};
  CHECK(no_value.str() == "overrides.inertia_kgm2: the total inertia J must be > 0 kg m^2");
}

TEST_CASE("a scenario-level problem (too many steps) is {path, rule, value}", "[problems]") {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 86400.0;
  sc.run.dt_s = 5e-5;  // 1.7e9 control steps
  const FieldProblems problems = checkScenario(sc);
  REQUIRE(problems.size() == 1);
  const double steps = sc.run.duration_s / sc.run.dt_s;
  CHECK(problems[0].path == "run.duration_s");
  CHECK(problems[0].rule == "more than 1e9 control steps");
  CHECK(problems[0].value == formatNumber(steps));
  CHECK(problems[0].value_label == "duration / dt_s =");
  const std::string old_text =
      "run.duration_s: more than 1e9 control steps (duration / dt_s = " + formatNumber(steps) + ")";
  CHECK(problems[0].str() == old_text);
  // The simulation refuses it with the same text ("; " between several).
  try {
    Simulation sim(sc);
    FAIL("the scenario was accepted");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()) == old_text);
  }
  // The GUI's run form gets it on the duration_s row.
  const FieldProblems run_form = problemsUnder(problems, "run");
  REQUIRE(run_form.size() == 1);
  CHECK(run_form[0].path == "duration_s");
  CHECK(run_form[0].message() ==
        "more than 1e9 control steps (duration / dt_s = " + formatNumber(steps) + ")");
}

TEST_CASE("controller-change and trajectory problems keep their old texts", "[problems]") {
  Scenario sc = test::defaultScenario();
  sc.run.duration_s = 5.0;
  sc.controller_changes = {{1.0, "k", 1.5, {}}, {0.5, "rho", 2.0, {}}};
  const FieldProblems problems = checkScenario(sc);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].path == "controller_changes[1]");
  CHECK(problems[0].section() == "controller_changes[1]");
  CHECK(problems[0].rule == "t_s must not decrease");
  CHECK(problems[0].value == "0.5 s after 1 s");
  CHECK(problems[0].str() == "controller_changes[1]: t_s must not decrease (got 0.5 s after 1 s)");
  CHECK(problemsUnder(problems, "controller").empty());  // not the controller form's

  // A trajectory beyond the patient's limits: a problem of the trajectory as a whole.
  sc = test::defaultScenario();
  sc.profile.limits.max_velocity_deg_s = 1.0;
  const FieldProblems limits = checkScenario(sc);
  REQUIRE_FALSE(limits.empty());
  CHECK(limits[0].path == "trajectory");
  CHECK(limits[0].value.empty());
  CHECK(limits[0].str() == "trajectory: " + limits[0].rule);
  const FieldProblems for_panel = problemsUnder(limits, "trajectory");
  REQUIRE(for_panel.size() == limits.size());
  CHECK(for_panel[0].path.empty());
  CHECK(for_panel[0].str() == limits[0].rule);
}
