// `run --set` (app/set_option.h): dotted paths, a bare key where it is unique, an ambiguous key
// refused with its candidates, an unknown name told every settable name in short lines.
#include "set_option.h"

#include <catch2/catch.hpp>
#include <sstream>

using namespace kjosim;

namespace {

/// The one problem of applying `argument` to a default scenario ("" if none).
std::string problemOf(const std::string& argument, Scenario* out = nullptr) {
  Scenario sc;
  Problems problems;
  cli::applySetOption(argument, sc, problems);
  if (out) *out = sc;
  REQUIRE(problems.size() <= 1);
  return problems.empty() ? std::string() : problems.front().str();
}

}  // namespace

TEST_CASE("--set takes a dotted path, or a key that one settable field alone has", "[cli]") {
  Scenario sc;
  CHECK(problemOf("controller.k=2", &sc).empty());
  CHECK(sc.controller.k == 2.0);
  CHECK(problemOf("k=3", &sc).empty());
  CHECK(sc.controller.k == 3.0);
  CHECK(problemOf("orthosis.coulomb_Nm=0.5", &sc).empty());
  CHECK(sc.profile.orthosis.coulomb_Nm == 0.5);
  CHECK(problemOf("overrides.coulomb_Nm=1.5", &sc).empty());
  CHECK(sc.profile.overrides.coulomb_Nm == 1.5);
  CHECK(problemOf("knee_coulomb_Nm=0.4", &sc).empty());
  CHECK(sc.profile.patient.knee_coulomb_Nm == 0.4);
  CHECK(problemOf("sensing.angle_noise_deg=0.02", &sc).empty());
  CHECK(sc.profile.sensing.angle_noise_deg == 0.02);
  CHECK(problemOf("i_max=6", &sc).empty());
  CHECK(sc.profile.drive.i_max_A == 6.0);
  CHECK(problemOf("drive.i_max_A=7", &sc).empty());
  CHECK(sc.profile.drive.i_max_A == 7.0);
}

TEST_CASE("--set refuses an ambiguous key, naming the paths it may mean", "[cli]") {
  Scenario sc;
  CHECK(problemOf("coulomb_Nm=1", &sc) ==
        "--set coulomb_Nm: is ambiguous: name orthosis.coulomb_Nm or overrides.coulomb_Nm");
  CHECK(sc.profile.orthosis.coulomb_Nm == Scenario().profile.orthosis.coulomb_Nm);
  CHECK(problemOf("inertia_kgm2=0.1") ==
        "--set inertia_kgm2: is ambiguous: name orthosis.inertia_kgm2 or overrides.inertia_kgm2");
}

TEST_CASE("--set names the field's rule, a bad value and a malformed argument", "[cli]") {
  CHECK(problemOf("rho") == "--set rho: must be NAME=VALUE");
  CHECK(problemOf("=3") == "--set =3: must be NAME=VALUE");
  CHECK(problemOf("rho=abc") == "--set rho: value must be a number (got \"abc\")");
  CHECK(problemOf("controller.rho=-2") ==
        "--set controller.rho: must be > 0 and <= 1000 1/s (got -2)");
  CHECK(problemOf("delay_periods=2") ==
        "--set delay_periods: must be a whole number from 0 to 1 (got 2)");
  // A choice by its path from the scenario's root (what verdict_suggestions write): its tokens.
  Scenario sc;
  Problems problems;
  cli::applySetOption("controller.switching=1", sc, problems);
  REQUIRE(problems.size() == 1);
  CHECK(problems.front().str() ==
        "--set controller.switching: must be pseudo|sign|sat|tanh (got \"1\")");
  problems.clear();
  cli::applySetOption("controller.switching=tanh", sc, problems);
  CHECK(problems.empty());
  CHECK(sc.controller.switching == SwitchingFunction::Tanh);
}

TEST_CASE("an unknown --set name is told every settable name, grouped, in short lines", "[cli]") {
  Scenario sc;
  Problems problems;
  cli::applySetOption("zeta=1", sc, problems);
  REQUIRE(problems.size() > 5);
  CHECK(problems.front().str() ==
        "--set zeta: unknown parameter. NAME is a path below, or its last part where no other "
        "field has it:");
  std::string told;
  for (std::size_t i = 1; i < problems.size(); ++i) {
    const std::string line = problems[i].str();
    CAPTURE(line);
    CHECK(line.size() <= 100);
    CHECK(line.rfind("  ", 0) == 0);
    told += line + "\n";
  }
  CHECK(told.rfind("  controller.   rho k alpha Mbar lambda beta", 0) == 0);
  CHECK(told.find("\n  orthosis.     mass_kg") != std::string::npos);
  CHECK(told.find("\n  sensing.      encoder_counts_per_rev") != std::string::npos);
}

TEST_CASE("every name the list shows sets its own field", "[cli]") {
  // Each group's keys, with the group's prefix, are paths --set accepts.
  std::string group;
  int paths = 0;
  for (const std::string& line : cli::settableNameLines()) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "and") break;
    std::string key;
    if (line.rfind("   ", 0) != 0) {  // a group's first line starts with its prefix
      group = first;
    } else {
      key = first;
    }
    do {
      if (key.empty()) continue;
      CAPTURE(group + key);
      // A value inside most rules; a value outside one is still found (its rule is named).
      const std::string problem = problemOf(group + key + "=1");
      CHECK(problem.find("unknown") == std::string::npos);
      CHECK(problem.find("ambiguous") == std::string::npos);
      ++paths;
    } while (words >> key);
  }
  CHECK(paths > 60);
}
