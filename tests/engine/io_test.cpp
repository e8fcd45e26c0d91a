// Validation of every input (profile, trajectory, session JSON; trajectory CSV): each rule has a
// bad file and the message the user reads. Plus atomic writes and round trips.
#include "engine/io/io.h"

#include <sys/stat.h>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../support/test_paths.h"
#include "field_walk.h"
#include "test_support.h"

using namespace kjosim;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  static const fs::path dir = [] {
    char tmpl[] = "/tmp/kjosim-io-test-XXXXXX";
    REQUIRE(mkdtemp(tmpl) != nullptr);
    return fs::path(tmpl);
  }();
  return dir;
}

std::string writeFile(const std::string& name, const std::string& content) {
  const fs::path p = tempDir() / name;
  std::ofstream(p, std::ios::binary) << content;
  return p.string();
}

const std::string kGoodProfile = R"({
  "kind": "profile", "version": 1, "name": "Test",
  "patient": {"body_mass_kg": 70, "height_m": 1.7},
  "orthosis": {"mass_kg": 0.8},
  "drive": {"km_Nm_per_A": 8, "i_max_A": 8}
})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  return text.replace(pos, from.size(), to);
}

struct BadInput {
  const char* rule;
  std::string content;
  std::string where;    // expected field path or line
  std::string message;  // expected start of the message
};

void expectProblem(const BadInput& bad, const std::string& ext,
                   const std::function<bool(const std::string&, Problems&)>& load) {
  CAPTURE(bad.rule);
  const std::string path = writeFile(std::string("bad") + ext, bad.content);
  Problems problems;
  CHECK_FALSE(load(path, problems));
  REQUIRE_FALSE(problems.empty());
  CAPTURE(problems.front().str());
  CHECK(problems.front().file.find(path) == 0);
  CHECK(problems.front().where == bad.where);
  CHECK_THAT(problems.front().what, Catch::StartsWith(bad.message));
}

}  // namespace

TEST_CASE("A good profile loads and round-trips through JSON", "[io]") {
  Problems problems;
  const auto p = parseProfile(kGoodProfile, "good.json", problems);
  REQUIRE(problems.empty());
  REQUIRE(p);
  CHECK(p->patient.body_mass_kg == 70);
  CHECK(p->orthosis.length_m == 0.35);  // default kept
  const auto again = parseProfile(profileToJson(*p), "again.json", problems);
  REQUIRE(problems.empty());
  CHECK(profileToJson(*again) == profileToJson(*p));
}

TEST_CASE("Every profile rule has a message", "[io]") {
  const std::vector<BadInput> cases = {
      {"syntax", "{\"kind\": \"profile\",", "", "is not valid JSON: parse error at line 1"},
      {"not an object", "[1, 2]", "", "must be a JSON object"},
      {"missing kind", replaced(kGoodProfile, "\"kind\": \"profile\",", ""), "kind",
       "is missing (required)"},
      {"wrong kind", replaced(kGoodProfile, "\"profile\"", "\"trajectory\""), "kind",
       "must be \"profile\""},
      {"wrong version", replaced(kGoodProfile, "\"version\": 1", "\"version\": 7"), "version",
       "must be 1"},
      {"unknown key", replaced(kGoodProfile, "\"height_m\"", "\"heigth_m\""), "patient.heigth_m",
       "unknown field (did you mean \"height_m\"?)"},
      {"missing required", replaced(kGoodProfile, "\"height_m\": 1.7", "\"shank_mass_kg\": 4"),
       "patient.height_m", "is missing (required)"},
      {"missing object",
       replaced(kGoodProfile, ",\n  \"drive\": {\"km_Nm_per_A\": 8, \"i_max_A\": 8}", ""), "drive",
       "is missing (required)"},
      {"wrong type", replaced(kGoodProfile, "\"body_mass_kg\": 70", "\"body_mass_kg\": \"70\""),
       "patient.body_mass_kg", "must be a number (got text \"70\")"},
      {"negative mass", replaced(kGoodProfile, "\"body_mass_kg\": 70", "\"body_mass_kg\": -3"),
       "patient.body_mass_kg", "must be >= 10 and <= 250 kg (got -3)"},
      {"height 10 m", replaced(kGoodProfile, "\"height_m\": 1.7", "\"height_m\": 10"),
       "patient.height_m", "must be >= 0.8 and <= 2.3 m (got 10)"},
      {"zero km", replaced(kGoodProfile, "\"km_Nm_per_A\": 8", "\"km_Nm_per_A\": 0"),
       "drive.km_Nm_per_A", "must be > 0 and <= 100 N m/A (got 0)"},
      {"negative inertia", replaced(kGoodProfile, "\"mass_kg\": 0.8", "\"inertia_kgm2\": -0.1"),
       "orthosis.inertia_kgm2", "must be >= 0 and <= 2 kg m^2 (got -0.1)"},
      {"NaN is not JSON", replaced(kGoodProfile, "\"body_mass_kg\": 70", "\"body_mass_kg\": NaN"),
       "", "is not valid JSON"},
      {"huge number", replaced(kGoodProfile, "\"body_mass_kg\": 70", "\"body_mass_kg\": 1e999"), "",
       "is not valid JSON: number overflow"},
      {"duplicate key",
       replaced(kGoodProfile, "\"height_m\": 1.7", "\"height_m\": 1.7, \"height_m\": 1.8"),
       "height_m", "appears twice in the same object"},
      {"object expected",
       replaced(kGoodProfile, "\"orthosis\": {\"mass_kg\": 0.8}", "\"orthosis\": 3"), "orthosis",
       "must be an object"},
      {"bad choice",
       replaced(kGoodProfile, "\"name\": \"Test\",",
                "\"name\": \"Test\", \"human_torque\": {\"mode\": \"tremor\"},"),
       "human_torque.mode",
       "must be one of \"none\", \"constant\", \"sinusoid\", \"spasm\", \"spasticity\""},
      {"whole number",
       replaced(kGoodProfile, "\"name\": \"Test\",",
                "\"name\": \"Test\", \"human_torque\": {\"seed\": 1.5},"),
       "human_torque.seed", "must be a whole number"},
      {"bad table row",
       replaced(kGoodProfile, "\"name\": \"Test\",",
                "\"name\": \"Test\", \"human_torque\": {\"spasm_onsets_s\": [1, \"x\"]},"),
       "human_torque.spasm_onsets_s[1]", "must be a list of 1 numbers"},
      {"too long text", replaced(kGoodProfile, "\"Test\"", "\"" + std::string(200, 'a') + "\""),
       "name", "must be at most 80 characters (got 200)"},
      {"implausible shank",
       replaced(kGoodProfile, "\"height_m\": 1.7", "\"height_m\": 1.7, \"shank_mass_kg\": 20"),
       "patient.shank_mass_kg", "must be at most 15 % of the body mass"},
      {"notes not an object",
       replaced(kGoodProfile, "\"name\": \"Test\",", "\"name\": \"Test\", \"notes\": 3,"), "notes",
       "must be an object of explanations"},
  };
  for (const auto& c : cases) {
    expectProblem(c, ".json", [](const std::string& path, Problems& p) {
      return loadProfile(path, p).has_value();
    });
  }
}

TEST_CASE("File-level rules: missing, empty, huge, not UTF-8, folder", "[io]") {
  Problems p;
  CHECK_FALSE(loadProfile((tempDir() / "nope.json").string(), p));
  CHECK_THAT(p.back().what, Catch::StartsWith("cannot be read: no such file"));
  CHECK_FALSE(loadProfile(writeFile("empty.json", "  \n"), p));
  CHECK(p.back().what == "is empty");
  CHECK_FALSE(loadProfile(writeFile("huge.json", std::string(kMaxInputBytes + 1, ' ') + "{}"), p));
  CHECK_THAT(p.back().what, Catch::StartsWith("is larger than 10 MiB"));
  CHECK_FALSE(loadProfile(writeFile("latin1.json", "{\"name\": \"Jos\xe9\"}"), p));
  CHECK_THAT(p.back().what, Catch::StartsWith("is not UTF-8 text"));
  CHECK(p.back().where == "line 1");
  CHECK_FALSE(loadProfile(writeFile("truncated.json", kGoodProfile.substr(0, 60)), p));
  CHECK_THAT(p.back().what, Catch::StartsWith("is not valid JSON"));
  CHECK_FALSE(loadProfile(tempDir().string(), p));
  CHECK(p.back().what == "is a folder, not a file");
}

TEST_CASE("Every trajectory rule has a message", "[io]") {
  const std::string wp =
      R"({"kind": "trajectory", "type": "waypoints", "waypoints": [[0, 30], [2, 90], [4, 30]]})";
  const std::vector<BadInput> cases = {
      {"type missing", R"({"kind": "trajectory"})", "type", "is missing (required)"},
      {"bad type", R"({"kind": "trajectory", "type": "spline"})", "type",
       "must be one of \"sinusoid\""},
      {"waypoints missing", R"({"kind": "trajectory", "type": "waypoints"})", "waypoints",
       "is missing (required for type"},
      {"first time", replaced(wp, "[0, 30]", "[1, 30]"), "waypoints[0].t_s",
       "the first time must be 0 s (got 1)"},
      {"time order", replaced(wp, "[4, 30]", "[2, 30]"), "waypoints[2].t_s",
       "times must increase strictly (2 s after 2 s)"},
      {"angle range", replaced(wp, "[2, 90]", "[2, 130]"), "waypoints[1].angle_deg",
       "must be >= 0 and <= 120 deg (got 130)"},
      {"row shape", replaced(wp, "[2, 90]", "[2]"), "waypoints[1]",
       "must be a list of 2 numbers [t_s, angle_deg]"},
      {"too few rows", replaced(wp, "[[0, 30], [2, 90], [4, 30]]", "[[0, 30]]"), "waypoints",
       "must have 2 to 100000 rows (got 1)"},
      {"repeat mismatch",
       replaced(replaced(wp, "[4, 30]", "[4, 40]"), "\"type\"", "\"repeat\": true, \"type\""),
       "repeat", "needs the last waypoint angle (40 deg) equal to the first (30 deg)"},
      {"sinusoid range",
       R"({"kind": "trajectory", "type": "sinusoid", "offset_deg": 100, "amplitude_deg": 30})",
       "amplitude_deg", "offset +- amplitude spans 70 to 130 deg, outside the 0 to 120 deg range"},
      {"zero frequency", R"({"kind": "trajectory", "type": "sinusoid", "frequency_Hz": 0})",
       "frequency_Hz", "must be > 0 and <= 5 Hz (got 0)"},
      {"ramp zero", R"({"kind": "trajectory", "type": "ramp_hold", "ramp_s": 0})", "ramp_s",
       "must be > 0 and <= 600 s (got 0)"},
      {"csv both",
       R"({"kind": "trajectory", "type": "csv", "csv_file": "a.csv", "samples": [[0, 1], [1, 1]]})",
       "csv_file", "give either csv_file or samples, not both"},
      {"csv nothing", R"({"kind": "trajectory", "type": "csv"})", "samples",
       "a csv trajectory needs csv_file or at least 2"},
      {"csv angle", R"({"kind": "trajectory", "type": "csv", "samples": [[0, 1], [1, 3]]})",
       "samples[1].angle_rad", "must be >= 0 and <= 2.0943951023931953 rad (got 3)"},
  };
  for (const auto& c : cases) {
    expectProblem(c, ".json", [](const std::string& path, Problems& p) {
      return loadTrajectory(path, p).has_value();
    });
  }
  Problems p;
  CHECK_FALSE(loadTrajectory(
      writeFile("ref.json", R"({"kind": "trajectory", "type": "csv", "csv_file": "missing.csv"})"),
      p));
  CHECK_THAT(p.back().str(), Catch::EndsWith("missing.csv: cannot be read: no such file"));
}

TEST_CASE("Every trajectory CSV rule has a message with its line", "[io]") {
  const std::vector<BadInput> cases = {
      {"no header", "0,10\n1,20\n", "line 1",
       "the first line must be a header naming a time column t_s"},
      {"no data", "t_s,theta_deg\n0,10\n", "", "needs at least 2 data rows (got 1)"},
      {"comma decimal", "t_s,theta_deg\n0,10\n0,5,20\n", "line 3",
       "has 3 fields, the header has 2"},
      {"not a number", "t_s,theta_deg\n0,10\n0.5,abc\n", "line 3",
       "angle: not a finite number (got \"abc\")"},
      {"nan", "t_s,theta_deg\n0,10\n0.5,nan\n", "line 3", "angle: not a finite number"},
      {"first time", "t_s,theta_deg\n0.2,10\n0.5,20\n", "line 2",
       "t_s: the first time must be 0 s (got 0.2)"},
      {"time order", "t_s,theta_deg\n0,10\n0.5,20\n0.5,30\n", "line 4",
       "t_s: time must increase (got 0.5 s after 0.5 s)"},
      {"angle range", "# comment\nt_s,theta_deg\n0,10\n0.5,130\n", "line 4",
       "angle: must be within 0 to 120 deg (got 130 deg)"},
      {"radians range", "t_s,theta_rad\n0,0.1\n0.5,2.5\n", "line 3",
       "angle: must be within 0 to 120 deg (got 2.5 rad)"},
  };
  for (const auto& c : cases) {
    expectProblem(c, ".csv", [](const std::string& path, Problems& p) {
      return loadTrajectory(path, p).has_value();
    });
  }
  Problems p;
  std::string many = "t_s,theta_deg\n";
  for (int i = 0; i < 100; ++i) many += "x,1\n";
  CHECK_FALSE(loadTrajectory(writeFile("many.csv", many), p));
  CHECK(p.size() == 21);  // 20 reported, then a summary line
  CHECK(p.back().what == "... and 80 more problems");
  p.clear();
  const auto ok =
      loadTrajectory(writeFile("ok.csv", "t_s,theta_deg,extra\r\n0,10,x\r\n1,20,y\r\n"), p);
  REQUIRE(ok);
  CHECK(ok->samples[1][1] == Approx(20 * M_PI / 180));
}

TEST_CASE("Messages quote no more of a file than a short excerpt, and none of a foreign one",
          "[io][hostile]") {
  // Issue 22, item 8: a trajectory naming a password file as its csv_file printed
  // `got "root:*:20228:..."`; a file starting with '"' had its whole first line printed.
  const std::string secret = "root:*:20228:0:99999:7:::\ndaemon:*:20228:0:99999:7:::\n";
  const std::string shadow = writeFile("shadow", secret);
  Problems p;
  CHECK_FALSE(loadTrajectory(
      writeFile("leak.json",
                R"({"kind": "trajectory", "type": "csv", "csv_file": ")" + shadow + R"("})"),
      p));
  REQUIRE_FALSE(p.empty());
  for (const auto& problem : p) {
    INFO(problem.str());
    CHECK(problem.str().find("root") == std::string::npos);
    CHECK(problem.str().find("20228") == std::string::npos);
  }
  CHECK_THAT(p.back().what, Catch::Contains("is this a trajectory CSV?"));

  p.clear();
  const std::string line = "\"secret-token-0123456789 and the rest of a long first line\n";
  CHECK_FALSE(loadProfile(writeFile("quoted.json", line), p));
  REQUIRE(p.size() == 1);
  CHECK_THAT(p[0].what, Catch::StartsWith("is not valid JSON: parse error at line "));
  CHECK(p[0].str().find("secret") == std::string::npos);

  // A file of ours: a short excerpt, cut between characters (never inside a UTF-8 sequence).
  p.clear();
  std::string long_choice;
  for (int i = 0; i < 200; ++i) long_choice += "\u00e9";  // é, 2 bytes each
  CHECK_FALSE(loadTrajectory(
      writeFile("choice.json", R"({"kind": "trajectory", "type": ")" + long_choice + R"("})"), p));
  REQUIRE_FALSE(p.empty());
  std::string cut;
  for (int i = 0; i < 37; ++i) cut += "\xc3\xa9";
  CHECK_THAT(p[0].what, Catch::EndsWith("(got \"" + cut + "...\")"));
  p.clear();
  CHECK_FALSE(loadProfile(
      writeFile("key.json", R"({"kind": "profile", ")" + std::string(5000, 'k') + R"(": 1})"), p));
  REQUIRE_FALSE(p.empty());
  CHECK(p[0].where == std::string(57, 'k') + "...");
}

TEST_CASE("Every session rule has a message", "[io]") {
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), (tempDir() / "user").string()};
  const std::string good = R"({"kind": "session", "profile": "reference-adult",
      "trajectory": {"type": "sinusoid"}, "controller": {"rho": 4}, "run": {"duration_s": 5}})";
  auto load = [&](const std::string& path, Problems& p) {
    return loadSession(path, dirs, p).has_value();
  };
  Problems p;
  const auto sc = loadSession(writeFile("good-session.json", good), dirs, p);
  REQUIRE(p.empty());
  CHECK(sc->controller.rho == 4);
  CHECK(sc->run.duration_s == 5);
  const std::vector<BadInput> cases = {
      {"missing profile", replaced(good, "\"profile\": \"reference-adult\",", ""), "profile",
       "is missing (required)"},
      {"unknown key", replaced(good, "\"run\"", "\"runn\""), "runn", "unknown field"},
      {"controller range", replaced(good, "\"rho\": 4", "\"rho\": -1"), "controller.rho",
       "must be > 0 and <= 1000 1/s (got -1)"},
      {"controller unknown", replaced(good, "\"rho\": 4", "\"roh\": 4"), "controller.roh",
       "unknown field (did you mean \"rho\"?)"},
      {"run range", replaced(good, "\"duration_s\": 5", "\"dt_s\": 0.5"), "run.dt_s",
       "must be >= 5e-05 and <= 0.01 s (got 0.5)"},
      {"inline profile",
       replaced(good, "\"reference-adult\"",
                "{\"name\": \"x\", \"patient\": {\"height_m\": 1.7}, \"orthosis\": {}, \"drive\": "
                "{\"km_Nm_per_A\": 8, \"i_max_A\": 8}}"),
       "profile.patient.body_mass_kg", "is missing (required)"},
      {"trajectory over limits",
       replaced(good, "{\"type\": \"sinusoid\"}", "{\"type\": \"sinusoid\", \"frequency_Hz\": 2}"),
       "trajectory", "velocity 377.0 deg/s exceeds the 180 deg/s limit at t = 0.000 s"},
      {"reference path too long",
       replaced(good, "\"duration_s\": 5", "\"duration_s\": 500, \"fractional\": \"reference\""),
       "run.fractional", "the full-memory reference path is O(n) per step"},
      {"missing trajectory", replaced(good, "\"trajectory\": {\"type\": \"sinusoid\"},", ""),
       "trajectory", "is missing (required)"},
      {"profile type", replaced(good, "\"reference-adult\"", "42"), "profile",
       "must be a profile name, a file path or an object"},
      {"trajectory type", replaced(good, "{\"type\": \"sinusoid\"}", "[1]"), "trajectory",
       "must be a file path or an object"},
      {"controller type", replaced(good, "{\"rho\": 4}", "\"fast\""), "controller",
       "must be an object"},
      {"controller choice", replaced(good, "\"rho\": 4", "\"type\": \"pid\""), "controller.type",
       "must be one of \"ffoasmc\", \"itsmc\", \"ismc\""},
      {"run whole number", replaced(good, "\"duration_s\": 5", "\"substeps\": 2.5"), "run.substeps",
       "must be a whole number"},
  };
  for (const auto& c : cases) expectProblem(c, ".json", load);
  CHECK_FALSE(loadSession(writeFile("s.json", replaced(good, "\"reference-adult\"", "\"nobody\"")),
                          dirs, p));
  CHECK_THAT(p.back().str(),
             Catch::StartsWith("nobody: is not a bundled or user profile (known: large-adult"));
  // A profile name longer than a file name may be: a problem, not an exception (fuzzing find,
  // tests/fuzz/crashes/session/profile-name-too-long.json).
  const std::string long_name(300, 'c');
  CHECK_FALSE(resolveProfile(long_name, dirs, p));
  CHECK_THAT(p.back().str(), Catch::StartsWith(long_name + ": is not a bundled or user profile"));
}

TEST_CASE("Sessions round-trip and the schema documents every field", "[io]") {
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), ""};
  Scenario sc = test::defaultScenario();
  sc.controller.switching = SwitchingFunction::Tanh;
  sc.trajectory.type = TrajectoryType::Waypoints;
  const std::string text = sessionToJson(sc);
  Problems p;
  const auto back = parseSession(text, "mem.json", dirs, p);
  REQUIRE(p.empty());
  CHECK(sessionToJson(*back) == text);
  const std::string doc = schemaMarkdown();
  for (const char* field :
       {"`patient.body_mass_kg`", "`drive.i_max_A`", "`human_torque.spasm_onsets_s`", "`waypoints`",
        "`rho`", "`chi_n`", "`dt_s`", "`soe_tolerance`"}) {
    CHECK_THAT(doc, Catch::Contains(field));
  }
  CHECK_THAT(
      doc,
      Catch::Contains(
          "| `patient.body_mass_kg` | number | kg | >= 10 and <= 250 kg; **required** | 70 |"));
}

TEST_CASE("Atomic writes leave the old file intact on failure", "[io]") {
  const std::string path = writeFile("atomic.json", "old");
  std::string err;
  REQUIRE(writeFileAtomically(path, "new", &err));
  std::ifstream in(path);
  std::string content((std::istreambuf_iterator<char>(in)), {});
  CHECK(content == "new");
  // A folder we cannot write into: the write fails and nothing appears.
  const fs::path ro = tempDir() / "readonly";
  fs::create_directories(ro);
  const std::string target = (ro / "p.json").string();
  REQUIRE(writeFileAtomically(target, "keep", &err));
  ::chmod(ro.c_str(), 0555);
  const bool wrote = writeFileAtomically(target, "lost", &err);
  ::chmod(ro.c_str(), 0755);
  if (::geteuid() != 0) {  // root ignores permissions; the rename path is covered above
    CHECK_FALSE(wrote);
    CHECK_THAT(err, Catch::Contains("cannot create a temporary file"));
    std::ifstream again(target);
    CHECK(std::string((std::istreambuf_iterator<char>(again)), {}) == "keep");
  }
  CHECK_FALSE(writeFileAtomically((tempDir() / "no-such-dir" / "x.json").string(), "x", &err));
  CHECK_FALSE(fs::exists(tempDir() / "no-such-dir"));
}

TEST_CASE("Bundled data: every file is valid and every profile runs the default scenario", "[io]") {
  // The full default scenario (paper sinusoid, FFOASMC, 20 s at 1 ms: ~20 ms of CPU each).
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), ""};
  const auto entries = listProfiles(dirs);
  CHECK(entries.size() >= 5);
  for (const auto& e : entries) {
    CAPTURE(e.name, e.problem);
    REQUIRE(e.profile);
    CHECK_FALSE(e.profile->description.empty());
    Scenario sc;
    sc.profile = *e.profile;
    REQUIRE(checkScenario(sc).empty());
    double early_max = 0.0, late_max = 0.0;
    long long rows = 0;
    std::optional<Fault> fault;
    Simulation sim(sc);
    while (sim.advance()) {
      const Sample& r = sim.sample();
      ++rows;
      (r.t_s < 10.0 ? early_max : late_max) =
          std::max(r.t_s < 10.0 ? early_max : late_max, std::fabs(r.error_rad));
    }
    CAPTURE(early_max, late_max);
    CHECK_FALSE(sim.fault());
    CHECK(rows == 20001);
    CHECK(early_max >= M_PI / 4);  // starts 45 deg off the reference
    // Every patient is brought onto the reference: over the second half the error stays below
    // a quarter of the start-up error (the paper's model gap keeps it from reaching 0).
    CHECK(late_max < 0.25 * early_max);
  }
  for (const auto& f :
       fs::directory_iterator(fs::path(kjosim::test::bundledProfilesDir()) / "trajectories")) {
    CAPTURE(f.path().string());
    Problems p;
    const auto tr = loadTrajectory(f.path().string(), p);
    CHECK(p.empty());
    CHECK(tr);
  }
}

namespace {

// Compares two field lists entry by entry, naming the first field that differs.
void checkSameFields(const test::FieldList& got, const test::FieldList& expected) {
  REQUIRE(got.size() == expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    CAPTURE(expected[i].first, expected[i].second, got[i].second);
    CHECK(got[i].first == expected[i].first);
    CHECK(got[i].second == expected[i].second);
  }
}

// Every field of `changed` differs from the default object's, except the keys in `same`.
void checkAllChanged(const test::FieldList& changed, const test::FieldList& defaults,
                     const std::vector<std::string>& same = {}) {
  REQUIRE(changed.size() == defaults.size());
  for (std::size_t i = 0; i < changed.size(); ++i) {
    if (std::find(same.begin(), same.end(), changed[i].first) != same.end()) continue;
    CAPTURE(changed[i].first, changed[i].second);
    CHECK(changed[i].second != defaults[i].second);
  }
}

Profile everyFieldChangedProfile() {
  Profile p;
  test::perturbFields(p);
  p.human_torque.spasm_onsets_s = {{1.5}, {4.25}};
  return p;
}

TrajectorySpec everyFieldChangedTrajectory(TrajectoryType type) {
  TrajectorySpec t;
  test::perturbFields(t, {"type", "csv_file"});
  t.type = type;
  t.waypoints = {{0, 35}, {1.5, 70}, {3.5, 35}};  // repeat is now true: last = first
  t.samples = {{0, 0.5}, {0.7, 0.9}, {1.4, 0.6}};
  return t;
}

// The trajectory's fields as a saved file keeps them: its type's fields; the others as the
// reader leaves a key that is absent (a minimal file of that type; note that the reader leaves
// an absent table empty, not at the struct's default waypoints).
test::FieldList keptTrajectoryFields(const TrajectorySpec& t) {
  const auto all = test::collectFields(t);
  Problems problems;
  const char* required[4] = {R"("name": "n"})", R"("waypoints": [[0, 30], [1, 40]]})",
                             R"("name": "n"})", R"("samples": [[0, 0.5], [1, 0.6]]})"};
  const auto minimal =
      parseTrajectory(std::string(R"({"kind": "trajectory", "type": ")") +
                          std::string(kTrajectoryTypeNames[static_cast<int>(t.type)]) + "\", " +
                          required[static_cast<int>(t.type)],
                      "minimal.json", problems);
  REQUIRE(minimal);
  auto defaults = test::collectFields(*minimal);
  const auto not_kept = test::trajectoryFieldsNotKept(static_cast<int>(t.type));
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (std::count(not_kept.begin(), not_kept.end(), all[i].first) == 0) {
      defaults[i].second = all[i].second;
    }
  }
  return defaults;
}

}  // namespace

TEST_CASE("A profile with every field changed round-trips field by field", "[io]") {
  const Profile p = everyFieldChangedProfile();
  checkAllChanged(test::collectFields(p), test::collectFields(Profile{}));
  Problems problems;
  const auto back = parseProfile(profileToJson(p), "saved.json", problems);
  INFO((problems.empty() ? std::string() : problems.front().str()));
  REQUIRE(back);
  checkSameFields(test::collectFields(*back), test::collectFields(p));
}

TEST_CASE("A trajectory of each type with every field changed round-trips field by field", "[io]") {
  for (auto type : {TrajectoryType::Sinusoid, TrajectoryType::Waypoints, TrajectoryType::RampHold,
                    TrajectoryType::Csv}) {
    CAPTURE(static_cast<int>(type));
    const TrajectorySpec t = everyFieldChangedTrajectory(type);
    auto other_types = test::trajectoryFieldsNotKept(static_cast<int>(type));
    other_types.push_back("type");  // the sinusoid is the default type
    checkAllChanged(keptTrajectoryFields(t), test::collectFields(TrajectorySpec{}), other_types);
    Problems problems;
    const auto back = parseTrajectory(trajectoryToJson(t), "saved.json", problems);
    INFO((problems.empty() ? std::string() : problems.front().str()));
    REQUIRE(back);
    checkSameFields(test::collectFields(*back), keptTrajectoryFields(t));
  }
}

TEST_CASE("A session with every field changed round-trips field by field", "[io]") {
  const ProfileDirs dirs{kjosim::test::bundledProfilesDir(), ""};
  Scenario sc;
  sc.profile = everyFieldChangedProfile();
  sc.trajectory = everyFieldChangedTrajectory(TrajectoryType::Waypoints);
  test::perturbFields(sc.controller);
  test::perturbFields(sc.run);
  checkAllChanged(test::collectFields(sc.controller), test::collectFields(ControllerParams{}));
  checkAllChanged(test::collectFields(sc.run), test::collectFields(RunSettings{}));
  Problems problems;
  const auto back = parseSession(sessionToJson(sc), "saved.json", dirs, problems);
  INFO((problems.empty() ? std::string() : problems.front().str()));
  REQUIRE(back);
  checkSameFields(test::collectFields(back->profile), test::collectFields(sc.profile));
  checkSameFields(test::collectFields(back->trajectory), keptTrajectoryFields(sc.trajectory));
  checkSameFields(test::collectFields(back->controller), test::collectFields(sc.controller));
  checkSameFields(test::collectFields(back->run), test::collectFields(sc.run));
}

TEST_CASE("a session's external torque is written one row a line and its largest fits the reader",
          "[io]") {
  Scenario sc = test::defaultScenario();
  sc.external_torque = {{0.5, 2.0}, {1.25, -3.5}};
  const std::string small = sessionToJson(sc);
  CHECK_THAT(small, Catch::EndsWith(
                        "  \"external_torque\": [\n    [0.5,2.0],\n    [1.25,-3.5]\n  ]\n}\n"));
  sc.external_torque.clear();
  sc.run.duration_s = 0.001 * static_cast<double>(kMaxExternalTorqueRows) + 1.0;
  for (std::size_t k = 0; k < kMaxExternalTorqueRows; ++k)
    sc.external_torque.push_back(
        {0.001 * static_cast<double>(k) + 0.0001, k % 2 ? -149.875 : 149.875});
  const std::string text = sessionToJson(sc);
  CHECK(text.size() < kMaxInputBytes);
  Problems problems;
  const auto back = parseSession(text, "big.json", ProfileDirs{}, problems);
  INFO((problems.empty() ? "" : problems.front().str()));
  REQUIRE(back);
  CHECK(back->external_torque.size() == kMaxExternalTorqueRows);
  CHECK(sessionToJson(*back) == text);
}
