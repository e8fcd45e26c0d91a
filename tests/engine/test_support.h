// Shared fixtures for engine tests: the bundled reference-adult profile and the default scenario.
#pragma once

#include <catch2/catch.hpp>
#include <string>

#include "../support/test_paths.h"
#include "engine/io/io.h"
#include "engine/io/recorder.h"
#include "engine/run/simulator.h"

namespace kjosim::test {

inline Profile referenceAdult() {
  Problems problems;
  auto p = loadProfile(bundledProfilesDir() + "/reference-adult.json", problems);
  REQUIRE(problems.empty());
  REQUIRE(p.has_value());
  return *p;
}

/// The default scenario (docs/model.md §6): reference-adult, paper sinusoid, FFOASMC, 20 s at 1 ms.
inline Scenario defaultScenario() {
  Scenario sc;
  sc.profile = referenceAdult();
  return sc;
}

/// The default scenario, shortened to duration_s.
inline Scenario shortDefaultScenario(double duration_s = 3.0) {
  Scenario sc = defaultScenario();
  sc.run.duration_s = duration_s;
  return sc;
}

/// The CSV text of a run to its end (header and every row); fails the test on a fault.
inline std::string csvOfRun(Simulation& sim) {
  std::string csv = csvHeader(sim.regressorSize());
  while (sim.advance()) appendCsvRow(csv, sim.sample(), sim.regressorSize());
  REQUIRE_FALSE(sim.fault());
  return csv;
}

/// Runs a scenario and calls f(sample) for every row; fails the test on a fault.
template <class F>
RunMetrics runWith(const Scenario& sc, F&& f) {
  Simulation sim(sc);
  while (sim.advance()) f(sim.sample());
  if (sim.fault()) FAIL(sim.fault()->message());
  return sim.metrics();
}

}  // namespace kjosim::test
