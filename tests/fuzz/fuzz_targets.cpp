#include "fuzz_targets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "../engine/field_walk.h"
#include "../support/test_paths.h"
#include "engine/identify/identify.h"
#include "engine/io/io.h"
#include "engine/io/motion_io.h"
#include "engine/io/protocol_io.h"
#include "engine/run/simulator.h"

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

// Field-by-field equality of what was parsed and what its saved file parses back to (except
// the keys in `not_kept`: a trajectory file keeps only its own type's fields): a writer that
// drops or rewrites a field fails here even if its output is a fixed point.
void requireSameFields(const test::FieldList& parsed, const test::FieldList& back,
                       const std::vector<std::string>& not_kept, const char* what) {
  require(parsed.size() == back.size(), what);
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    if (std::find(not_kept.begin(), not_kept.end(), parsed[i].first) != not_kept.end()) continue;
    if (parsed[i] != back[i]) {
      std::fprintf(stderr, "%s: %s = %s, read back as %s\n", what, parsed[i].first.c_str(),
                   parsed[i].second.c_str(), back[i].second.c_str());
      require(false, what);
    }
  }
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
  requireSameFields(test::collectFields(*p), test::collectFields(*back), {},
                    "profile: a field changed in save/load");
  derivePlant(*p);
  return 0;
}

int trajectoryTarget(const std::uint8_t* data, std::size_t size) {
  Problems problems;
  const auto t = parseTrajectory(text(data, size), "fuzz.json", problems);
  require(t.has_value() == problems.empty(), "trajectory: result and problems disagree");
  if (!t) return 0;
  if (t->type == TrajectoryType::Csv && !t->csv_file.empty()) return 0;  // refers to a file
  if (t->type == TrajectoryType::Motion && !t->motion_file.empty()) return 0;
  const std::string saved = trajectoryToJson(*t);
  Problems again;
  const auto back = parseTrajectory(saved, "saved.json", again);
  require(back.has_value(), "trajectory: a saved trajectory does not load again");
  require(trajectoryToJson(*back) == saved, "trajectory: save/load is not a fixed point");
  requireSameFields(test::collectFields(*t), test::collectFields(*back),
                    test::trajectoryFieldsNotKept(static_cast<int>(t->type)),
                    "trajectory: a field changed in save/load");
  exercise(*t);
  return 0;
}

int sessionTarget(const std::uint8_t* data, std::size_t size) {
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), ""};
  Problems problems;
  const auto sc = parseSession(
      text(data, size), kjosim::test::bundledProfilesDir() + "/fuzz-session.json", dirs, problems);
  require(sc.has_value() == problems.empty(), "session: result and problems disagree");
  if (!sc) return 0;
  const std::string saved = sessionToJson(*sc);
  Problems again;
  const auto back =
      parseSession(saved, kjosim::test::bundledProfilesDir() + "/fuzz-session.json", dirs, again);
  require(back.has_value(), "session: a saved session does not load again");
  requireSameFields(test::collectFields(sc->profile), test::collectFields(back->profile), {},
                    "session: a profile field changed in save/load");
  requireSameFields(test::collectFields(sc->controller), test::collectFields(back->controller), {},
                    "session: a controller field changed in save/load");
  requireSameFields(test::collectFields(sc->run), test::collectFields(back->run), {},
                    "session: a run field changed in save/load");
  require(back->external_torque == sc->external_torque,
          "session: the external torque changed in save/load");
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

int protocolTarget(const std::uint8_t* data, std::size_t size) {
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), ""};
  const std::string file = kjosim::test::bundledProfilesDir() + "/protocols/fuzz-protocol.json";
  Problems problems;
  const auto sc = parseProtocol(text(data, size), file, dirs, problems);
  require(sc.has_value() == problems.empty(), "protocol: result and problems disagree");
  if (!sc) return 0;
  require(sc->protocol.has_value(), "protocol: a protocol file read without its protocol");
  const std::string saved = protocolToJson(*sc);
  Problems again;
  const auto back = parseProtocol(saved, file, dirs, again);
  require(back.has_value(), "protocol: a saved protocol does not load again");
  require(protocolToJson(*back) == saved, "protocol: save/load is not a fixed point");
  require(back->run.duration_s == sc->run.duration_s, "protocol: the run's length changed");
  return 0;
}

int motionTarget(const std::uint8_t* data, std::size_t size) {
  Problems problems;
  const auto m = parseMotionFile(text(data, size), "fuzz.mot", MotionImportOptions{}, problems);
  require(m.has_value() == problems.empty(), "motion: result and problems disagree");
  if (m) exercise(m->spec);
  motionKneeColumns(text(data, size));
  return 0;
}

int csvTarget(const std::uint8_t* data, std::size_t size) {
  Problems problems;
  const auto t = parseTrajectoryCsv(text(data, size), "fuzz.csv", problems);
  require(t.has_value() == problems.empty(), "csv: result and problems disagree");
  if (t) exercise(*t);
  return 0;
}

int recordingTarget(const std::uint8_t* data, std::size_t size) {
  Problems problems;
  const auto rec = parseRecordingCsv(text(data, size), "fuzz.csv", {}, problems);
  require(rec.has_value() == problems.empty(), "recording: result and problems disagree");
  if (!rec) return 0;
  require(rec->t_s.size() == rec->theta_rad.size() && rec->t_s.size() == rec->current_A.size(),
          "recording: columns of different lengths");
  // Whatever the numbers, the estimator gives a fit or says why not, and never throws.
  IdentifyOptions options = identifyOptionsFor(Profile{});
  options.startup_s = 0.0;  // short inputs: fit from the first row
  const IdentifyOutcome out = identifyPlant(*rec, options);
  require(out.fit.has_value() == out.refusal.empty(), "identify: fit and refusal disagree");
  if (out.fit) {
    for (const ParameterFit& p : out.fit->parameters)
      require(std::isfinite(p.value) && p.low <= p.value && p.value <= p.high,
              "identify: an estimate outside its interval");
  }
  return 0;
}

}  // namespace kjosim::fuzz
