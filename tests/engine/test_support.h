// Shared fixtures for engine tests: the bundled reference-adult profile and the default scenario.
#pragma once

#include <catch2/catch.hpp>
#include <string>

#include "../support/test_paths.h"
#include "engine/io/io.h"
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

/// Runs a scenario and calls f(sample) for every row; fails the test on a fault.
template <class F>
RunMetrics runWith(const Scenario& sc, F&& f) {
  Simulation sim(sc);
  while (sim.advance()) f(sim.sample());
  if (sim.fault()) FAIL(sim.fault()->message());
  return sim.metrics();
}

}  // namespace kjosim::test
