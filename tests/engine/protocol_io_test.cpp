// Protocol files (engine/io/protocol_io.h): the base, the blocks and their exercises (a bundled
// name, a CSV, a motion file, inline), the round trip through protocolToJson, and the bad files
// refused with the file, the path and the rule.
#include "engine/io/protocol_io.h"

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "../support/test_paths.h"

namespace {

using namespace kjosim;
namespace fs = std::filesystem;

struct Folder {
  fs::path dir;
  Folder() {
    char tmpl[] = "/tmp/kjosim-protocol-test-XXXXXX";
    REQUIRE(mkdtemp(tmpl) != nullptr);
    dir = tmpl;
  }
  Folder(Folder&& o) noexcept : dir(std::move(o.dir)) { o.dir.clear(); }
  Folder(const Folder&) = delete;
  ~Folder() {
    std::error_code ec;
    if (!dir.empty()) fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  }
};

ProfileDirs bundledDirs() {
  return {test::bundledProfilesDir(), "/nonexistent-user-dir"};
}

const char* const kCsv = "t_s,theta_deg\n0,30\n1,40\n2,50\n3,40\n4,30\n";
const char* const kMot =
    "walk\nversion=1\nnRows=3\nnColumns=2\ninDegrees=yes\nendheader\ntime\tknee_angle_r\n"
    "0\t-20\n0.5\t-40\n1\t-20\n";

// Four blocks, one of each kind of exercise: a bundled name, a CSV and a motion file beside the
// protocol, an inline trajectory.
const char* const kGood = R"({
  "kind": "protocol", "version": 1, "name": "Test session",
  "description": "For the tests", "notes": {"why": "free text"},
  "profile": "reference-adult",
  "controller": {"type": "ffoasmc"},
  "run": {"dt_s": 0.001},
  "blocks": [
    {"name": "Extensions", "exercise": "seated-extension", "sets": 2, "reps": 2, "rest_s": 5,
     "rest": "return_to_rest", "speed_first_percent": 80, "speed_last_percent": 110},
    {"exercise": "ramp.csv", "reps": 1},
    {"exercise": "walk.mot", "reps": 2},
    {"exercise": {"type": "sinusoid", "offset_deg": 40, "amplitude_deg": 20,
                  "frequency_Hz": 0.1}, "sets": 2, "range_step_deg": 5, "range_max_deg": 70}
  ]
})";

std::optional<Scenario> parseIn(const Folder& f, const std::string& text, Problems& problems,
                                const std::string& name = "p.json") {
  const std::string path = f.write(name, text);
  return parseProtocol(text, path, bundledDirs(), problems);
}

Folder withExercises() {
  Folder f;
  f.write("ramp.csv", kCsv);
  f.write("walk.mot", kMot);
  REQUIRE(mkfifo((f.dir / "pipe.csv").c_str(), 0600) == 0);  // an exercise that is a FIFO
  return f;
}

/// The problems of a protocol text, joined: it must be refused.
std::string refusal(const std::string& text) {
  const Folder f = withExercises();
  Problems problems;
  const auto sc = parseIn(f, text, problems);
  CHECK_FALSE(sc);
  REQUIRE_FALSE(problems.empty());
  std::string all;
  for (const Problem& p : problems) all += p.str() + "\n";
  return all;
}

/// kGood with one block replaced.
std::string withBlock(const std::string& block) {
  return R"({"kind": "protocol", "name": "x", "profile": "reference-adult", "blocks": [)" + block +
         "]}";
}

}  // namespace

TEST_CASE("A protocol file: the base, four kinds of exercise, the run fitted to the plan") {
  const Folder f = withExercises();
  Problems problems;
  const auto sc = parseIn(f, kGood, problems);
  for (const Problem& p : problems) UNSCOPED_INFO(p.str());
  REQUIRE(problems.empty());
  REQUIRE(sc);
  REQUIRE(sc->protocol);
  const ProtocolSpec& spec = *sc->protocol;
  CHECK(spec.name == "Test session");
  REQUIRE(spec.blocks.size() == 4);
  CHECK(spec.blocks[0].exercise_ref == "seated-extension");
  CHECK(spec.blocks[0].exercise.type == TrajectoryType::Waypoints);
  CHECK(spec.blocks[0].rest == RestMode::ReturnToRest);
  CHECK(spec.blocks[0].speed_last_percent == 110.0);
  CHECK(spec.blocks[1].exercise_ref == "ramp.csv");
  CHECK(spec.blocks[1].exercise.samples.size() == 5);
  CHECK(spec.blocks[2].exercise_ref == "walk.mot");
  CHECK(spec.blocks[2].exercise.samples.size() == 3);
  CHECK(spec.blocks[3].exercise_ref.empty());
  CHECK(spec.blocks[3].exercise.type == TrajectoryType::Sinusoid);
  // fitRunToProtocol: the run lasts the plan, not the default 20 s.
  const auto plan = protocolPlanOf(*sc);
  REQUIRE(plan);
  CHECK(sc->run.duration_s > 20.0);
  CHECK_FALSE(sc->run.continuous);
}

TEST_CASE("A session as the base: its profile, controller and run, its trajectory replaced") {
  const Folder f = withExercises();
  f.write("base.json", R"({"kind": "session", "profile": "small-elderly",
    "trajectory": {"type": "sinusoid"}, "controller": {"type": "ffoasmc", "rho": 2.5}})");
  Problems problems;
  const auto sc = parseIn(
      f,
      R"({"kind": "protocol", "name": "s", "session": "base.json", "blocks": [{"exercise": "slow-cpm"}]})",
      problems);
  for (const Problem& p : problems) UNSCOPED_INFO(p.str());
  REQUIRE(sc);
  CHECK(sc->controller.rho == 2.5);
  CHECK(sc->trajectory.name == "Continuous passive motion, slow");
}

TEST_CASE("protocolToJson round-trips: parse, write, parse gives the same scenario") {
  const Folder f = withExercises();
  Problems problems;
  const auto first = parseIn(f, kGood, problems);
  REQUIRE(first);
  const std::string written = protocolToJson(*first);
  // The referenced exercises are written as their references, the inline one inline.
  CHECK(written.find("\"exercise\": \"seated-extension\"") != std::string::npos);
  CHECK(written.find("\"exercise\": \"ramp.csv\"") != std::string::npos);
  CHECK(written.find("\"exercise\": \"walk.mot\"") != std::string::npos);
  const auto second = parseIn(f, written, problems, "again.json");
  for (const Problem& p : problems) UNSCOPED_INFO(p.str());
  REQUIRE(second);
  CHECK(protocolToJson(*second) == written);
  CHECK(sessionToJson(*second) == sessionToJson(*first));
  CHECK(second->run.duration_s == first->run.duration_s);
}

TEST_CASE("Bad protocol files: each refused with the file, the path and the rule") {
  struct Case {
    const char* what;
    std::string text;
    const char* expect;  // a fragment of the joined problems
  };
  std::string many = "";
  for (int i = 0; i < 51; ++i) many += std::string(i ? "," : "") + R"({"exercise": "slow-cpm"})";
  const std::vector<Case> cases = {
      {"not JSON", "{\"kind\": \"protocol\",", "is not valid JSON"},
      {"wrong kind", R"({"kind": "session"})", "kind: must be \"protocol\""},
      {"no blocks", R"({"kind": "protocol", "profile": "reference-adult", "blocks": []})",
       "blocks"},
      {"blocks missing", R"({"kind": "protocol", "profile": "reference-adult"})",
       "blocks: is missing (required)"},
      {"51 blocks", withBlock(many), "at most 50 blocks (got 51)"},
      {"sets 0", withBlock(R"({"exercise": "slow-cpm", "sets": 0})"), "blocks[0].sets"},
      {"reps 1001", withBlock(R"({"exercise": "slow-cpm", "reps": 1001})"), "blocks[0].reps"},
      {"negative rest", withBlock(R"({"exercise": "slow-cpm", "rest_s": -1})"), "blocks[0].rest_s"},
      {"unknown rest mode", withBlock(R"({"exercise": "slow-cpm", "rest": "nap"})"),
       "blocks[0].rest: must be one of \"hold\", \"return_to_rest\""},
      {"speed 0 %", withBlock(R"({"exercise": "slow-cpm", "speed_first_percent": 0})"),
       "blocks[0].speed_first_percent"},
      {"range_max above 120", withBlock(R"({"exercise": "slow-cpm", "range_max_deg": 130})"),
       "blocks[0].range_max_deg"},
      {"exercise file missing", withBlock(R"({"exercise": "gone.csv"})"), "blocks[0].exercise: "},
      {"exercise a FIFO", withBlock(R"({"exercise": "pipe.csv"})"), "FIFO"},
      {"unknown bundled name", withBlock(R"({"exercise": "no-such-exercise"})"),
       "is not a bundled trajectory (known: "},
      {"exercise missing", withBlock(R"({"sets": 2})"), "blocks[0].exercise: is missing"},
      {"motion outside the limits",
       withBlock(R"({"exercise": {"type": "sinusoid", "offset_deg": 60, "amplitude_deg": 50,
                     "frequency_Hz": 3}})"),
       "deg/s"},
      {"range step on a constant exercise",
       withBlock(R"({"exercise": {"type": "sinusoid", "offset_deg": 60, "amplitude_deg": 0},
                     "range_step_deg": 5, "sets": 2})"),
       "blocks[0].range_step_deg"},
      {"a session over 8 h", withBlock(R"({"exercise": "slow-cpm", "sets": 100, "reps": 1000})"),
       "blocks"},
      {"unknown key", withBlock(R"({"exercise": "slow-cpm", "repz": 3})"),
       "blocks[0].repz: unknown field (did you mean \"reps\"?)"},
      {"unknown root key",
       R"({"kind": "protocol", "profile": "reference-adult", "blokcs": [], "blocks": [{"exercise": "slow-cpm"}]})",
       "blokcs: unknown field"},
      {"both session and profile",
       R"({"kind": "protocol", "session": "s.json", "profile": "reference-adult", "blocks": [{"exercise": "slow-cpm"}]})",
       "give either a session or a profile as the base, not both"},
      {"no base", R"({"kind": "protocol", "blocks": [{"exercise": "slow-cpm"}]})",
       "profile: is missing (required): the base is a profile"},
      {"a block not an object", withBlock("3"), "blocks[0]: must be a block object"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const std::string all = refusal(c.text);
    INFO(all);
    CHECK(all.find(c.expect) != std::string::npos);
    CHECK(all.find("p.json") != std::string::npos);  // every problem names the file
  }
}
