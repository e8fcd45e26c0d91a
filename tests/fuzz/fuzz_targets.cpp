#include "fuzz_targets.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "kjosim/io.h"
#include "kjosim/simulator.h"

namespace kjosim::fuzz {

namespace {

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz property violated: %s\n", what);
    std::abort();
  }
}

std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Builds the trajectory and checks its limits over a bounded window (the call the CLI and the
// GUI make on every file they load).
void exercise(const TrajectorySpec& spec) {
  try {
    const auto tr = makeTrajectory(spec);
    checkLimits(*tr, MotionLimits{}, 60.0, 1e-3);
    tr->sample(0.5);
  } catch (const std::invalid_argument&) {
    // A spec the parser accepted but the builder refuses must say why: that is fine.
  }
}

}  // namespace

int profileTarget(const std::uint8_t* data, std::size_t size) {
  Problems problems;
  const auto p = parseProfile(text(data, size), "fuzz.json", problems);
  require(p.has_value() == problems.empty(), "profile: result and problems disagree");
  if (!p) return 0;
  const std::string saved = profileToJson(*p);
  Problems again;
  const auto back = parseProfile(saved, "saved.json", again);
  require(back.has_value(), "profile: a saved profile does not load again");
  require(profileToJson(*back) == saved, "profile: save/load is not a fixed point");
  derivePlant(*p);
  return 0;
}

int trajectoryTarget(const std::uint8_t* data, std::size_t size) {
  Problems problems;
  const auto t = parseTrajectory(text(data, size), "fuzz.json", problems);
  require(t.has_value() == problems.empty(), "trajectory: result and problems disagree");
  if (!t) return 0;
  if (t->type == TrajectoryType::Csv && !t->csv_file.empty()) return 0;  // refers to a file
  const std::string saved = trajectoryToJson(*t);
  Problems again;
  const auto back = parseTrajectory(saved, "saved.json", again);
  require(back.has_value(), "trajectory: a saved trajectory does not load again");
  require(trajectoryToJson(*back) == saved, "trajectory: save/load is not a fixed point");
  exercise(*t);
  return 0;
}

int sessionTarget(const std::uint8_t* data, std::size_t size) {
  const ProfileDirs dirs{KJOSIM_FUZZ_PROFILES_DIR, ""};
  Problems problems;
  const auto sc =
      parseSession(text(data, size), KJOSIM_FUZZ_PROFILES_DIR "/fuzz-session.json", dirs, problems);
  require(sc.has_value() == problems.empty(), "session: result and problems disagree");
  if (!sc) return 0;
  // A valid session must simulate without crashing: a few hundred steps, faults allowed.
  Scenario short_run = *sc;
  short_run.run.continuous = false;
  short_run.run.duration_s = std::min(short_run.run.duration_s, 300 * short_run.run.dt_s);
  if (!checkScenario(short_run).empty()) return 0;
  Simulation sim(short_run);
  while (sim.advance()) {
  }
  return 0;
}

int csvTarget(const std::uint8_t* data, std::size_t size) {
  Problems problems;
  const auto t = parseTrajectoryCsv(text(data, size), "fuzz.csv", problems);
  require(t.has_value() == problems.empty(), "csv: result and problems disagree");
  if (t) exercise(*t);
  return 0;
}

}  // namespace kjosim::fuzz
